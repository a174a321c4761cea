# The Blender add-on (docs/blender.md): the folder rivulet_blender/ is the add-on; the build
# zips it, with a defaults.json naming this build's Python module folder and `rivulet`
# executable, into <build>/rivulet_blender-<version>.zip for Edit > Preferences > Add-ons >
# Install. `cmake --install` puts the folder and the zip under share/rivulet/blender.
if(NOT RIVULET_BUILD_PLUGINS)
  return()
endif()

file(GLOB rivulet_blender_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/rivulet_blender/*.py")
set(stage "${CMAKE_CURRENT_BINARY_DIR}/stage")
set(zip "${CMAKE_BINARY_DIR}/rivulet_blender-${PROJECT_VERSION}.zip")
set(module_dir "")
if(TARGET rivulet_python)
  set(module_dir "${RIVULET_PYTHON_DIR}")
endif()
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/defaults.json"
     CONTENT "{\"module_dir\": \"${module_dir}\", \"executable\": \"$<TARGET_FILE:rivulet>\"}\n")
add_custom_command(
  OUTPUT "${zip}"
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${stage}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${stage}/rivulet_blender"
  COMMAND "${CMAKE_COMMAND}" -E copy ${rivulet_blender_sources}
          "${CMAKE_CURRENT_BINARY_DIR}/defaults.json" "${stage}/rivulet_blender/"
  COMMAND "${CMAKE_COMMAND}" -E chdir "${stage}" "${CMAKE_COMMAND}" -E tar cf "${zip}"
          --format=zip rivulet_blender
  DEPENDS ${rivulet_blender_sources} "${CMAKE_CURRENT_BINARY_DIR}/defaults.json"
  COMMENT "Zipping the Blender add-on")
add_custom_target(rivulet_blender_zip ALL DEPENDS "${zip}")
set(RIVULET_BLENDER_ZIP "${zip}" CACHE INTERNAL "The Blender add-on zip")

install(DIRECTORY rivulet_blender DESTINATION share/rivulet/blender
        PATTERN "__pycache__" EXCLUDE)
install(FILES "${zip}" DESTINATION share/rivulet/blender)
