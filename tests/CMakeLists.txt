# Tests mirror lib/: tests/<module>/*_test.cpp build into one GoogleTest program per module.
# tests/cli/ holds whole-command tests of the `rivulet` binary, and tests of what only the CLI
# has (tests/cli/demo/ for cli/demo/). Sub-folders mirror lib/'s (tests/comp/optics/, ...).
include(GoogleTest)

set(RIVULET_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The shared/ folder with plates (tests that need it skip when it is absent)")

function(rivulet_test_module name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(rivulet_${name}_tests ${sources})
  target_link_libraries(rivulet_${name}_tests PRIVATE ${ARGN} GTest::gtest_main GTest::gmock
                        rivulet::warnings)
  target_include_directories(rivulet_${name}_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(rivulet_${name}_tests PRIVATE
    RIVULET_SHARED_DIR="${RIVULET_SHARED_DIR}"
    RIVULET_BINARY="$<TARGET_FILE:rivulet>"
    RIVULET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Tests whose name starts with Long (suite or test, e.g. DemoLong.*, X.LongRun) are demo-like
  # or slow: they get the label `long`, which the sanitizer run leaves out (ctest -LE long).
  gtest_discover_tests(rivulet_${name}_tests DISCOVERY_TIMEOUT 60
                       TEST_FILTER "-Long*:*.Long*"
                       PROPERTIES ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1")
  gtest_discover_tests(rivulet_${name}_tests DISCOVERY_TIMEOUT 60
                       TEST_FILTER "Long*:*.Long*"
                       PROPERTIES LABELS long
                                  ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1")
endfunction()

rivulet_test_module(core rivulet::core)
rivulet_test_module(sim rivulet::sim)
rivulet_test_module(field rivulet::field)
rivulet_test_module(io rivulet::io)
rivulet_test_module(color rivulet::color)
rivulet_test_module(comp rivulet::comp)
rivulet_test_module(cli rivulet::core rivulet::demo rivulet::color)
if(TARGET rivulet_cli_tests)
  add_dependencies(rivulet_cli_tests rivulet)
endif()
# The plugins' tests: the Python module (pytest) and the Blender add-on (headless Blender).
add_subdirectory(python)
add_subdirectory(plugins/blender)
# Host integrations (plugins/): tests/plugins/<plugin>/ when the plugin is built.
if(TARGET rivulet_openfx)
  add_subdirectory(plugins/openfx)
endif()
