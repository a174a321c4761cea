# The OpenFX plug-in through the project's own test host: the bundle is dlopened as a host
# would, and its frames are compared with `rivulet comp`'s.
add_executable(rivulet_openfx_tests ofx_test_host.cpp ofx_test_buffer.cpp ofx_test_properties.cpp
               openfx_plugin_test.cpp)
target_include_directories(rivulet_openfx_tests PRIVATE
  "${PROJECT_SOURCE_DIR}/plugins/openfx" "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(rivulet_openfx_tests PRIVATE rivulet::io GTest::gtest_main
                      rivulet::warnings ${CMAKE_DL_LIBS})
target_compile_definitions(rivulet_openfx_tests PRIVATE
  RIVULET_OFX_BUNDLE="$<TARGET_FILE:rivulet_openfx>"
  RIVULET_BINARY="$<TARGET_FILE:rivulet>")
add_dependencies(rivulet_openfx_tests rivulet_openfx rivulet)
gtest_discover_tests(rivulet_openfx_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1")
