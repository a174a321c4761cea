# The `rivulet` executable: main.cpp plus one file per command; farm/ holds what `rivulet farm`
# needs besides its command file.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/farm/*.cpp")
add_executable(rivulet ${sources})
target_include_directories(rivulet PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(rivulet PRIVATE rivulet::comp CLI11::CLI11 rivulet::warnings)
if(NOT RIVULET_SANITIZE)
  # jemalloc's malloc replaces glibc's in this process (cli/malloc_conf.cpp).
  target_link_libraries(rivulet PRIVATE PkgConfig::JEMALLOC)
endif()
set_target_properties(rivulet PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
install(TARGETS rivulet RUNTIME DESTINATION bin)
