# The pybind11 module `rivulet` (docs/python.md): pipeline scripts and the Blender add-on drive
# the library from Python. Built against Debian's /usr/bin/python3 (the interpreter that sees
# Debian's numpy, pyopenvdb and OpenImageIO, and the one Debian's Blender embeds), into
# <build>/python, which is the folder to put on sys.path; `cmake --install` puts it where that
# Python finds site packages.
if(NOT RIVULET_BUILD_PYTHON)
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
rivulet_require(Python3_FOUND "Python 3 headers and numpy" "python3-dev python3-numpy")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
rivulet_require(pybind11_FOUND "pybind11" pybind11-dev)

file(GLOB rivulet_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# NO_EXTRAS: no link-time optimisation (a minute of linking on a 2-core machine, for nothing
# measurable: the work is in the library).
pybind11_add_module(rivulet_python MODULE NO_EXTRAS ${rivulet_python_sources})
set_target_properties(rivulet_python PROPERTIES
  OUTPUT_NAME rivulet
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")
target_include_directories(rivulet_python PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rivulet_python PRIVATE rivulet::comp rivulet::warnings)
# The stub beside the module, for editors that read the build folder.
add_custom_command(TARGET rivulet_python POST_BUILD
  COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/rivulet.pyi"
          "${CMAKE_BINARY_DIR}/python/rivulet.pyi")
set(RIVULET_PYTHON_DIR "${CMAKE_BINARY_DIR}/python" CACHE INTERNAL "Folder of the built module")
set(RIVULET_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "The Python it is built for")

# Installed where Debian's Python looks for packages under the install prefix:
# <prefix>/lib/python3.X/dist-packages (both /usr and /usr/local are on its sys.path).
set(RIVULET_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where `cmake --install` puts the Python module, relative to the install prefix")
install(TARGETS rivulet_python LIBRARY DESTINATION "${RIVULET_PYTHON_INSTALL_DIR}")
install(FILES rivulet.pyi DESTINATION "${RIVULET_PYTHON_INSTALL_DIR}")
