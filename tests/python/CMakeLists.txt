# The Python module's tests (pytest from Debian's python3-pytest, run by /usr/bin/python3): one
# ctest test per test file, with the built module on sys.path and the built CLI to compare with.
if(NOT TARGET rivulet_python)
  return()
endif()
file(GLOB rivulet_pytest_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_file ${rivulet_pytest_files})
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME python.${test_name}
           COMMAND "${RIVULET_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT
    "RIVULET_PYTHON_DIR=${RIVULET_PYTHON_DIR};RIVULET_BINARY=$<TARGET_FILE:rivulet>;RIVULET_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  if(RIVULET_SANITIZE)
    # An ASan-instrumented extension cannot load into an uninstrumented interpreter without
    # preloading the runtime; the sanitizer pass leaves these out (label `long`).
    set_tests_properties(python.${test_name} PROPERTIES LABELS long)
  endif()
endforeach()
