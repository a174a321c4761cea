# Host integrations built from the same library as the CLI: an OpenFX image effect
# (plugins/openfx), the Python module (plugins/python) and the Blender add-on (plugins/blender).
# Each sub-folder adds itself when it exists; see docs/architecture.md.
foreach(plugin openfx python blender)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt")
    add_subdirectory(${plugin})
  endif()
endforeach()
