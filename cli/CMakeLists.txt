# The `rivulet` executable: main.cpp plus one file per command, and what only the CLI needs.
# cli/demo/: the demo's procedural plate, a small library the executable and its test link.
# cli/farm/: what `rivulet farm` needs besides its command file.
add_library(rivulet_demo STATIC demo/street_plate.cpp)
target_include_directories(rivulet_demo PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(rivulet_demo PUBLIC rivulet::io PRIVATE rivulet::warnings)
add_library(rivulet::demo ALIAS rivulet_demo)

file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/farm/*.cpp")
add_executable(rivulet ${sources})
target_include_directories(rivulet PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(rivulet PRIVATE rivulet::comp rivulet::demo CLI11::CLI11 rivulet::warnings)
if(NOT RIVULET_SANITIZE)
  # jemalloc's malloc replaces glibc's in this process (cli/malloc_conf.cpp).
  target_link_libraries(rivulet PRIVATE PkgConfig::JEMALLOC)
endif()
set_target_properties(rivulet PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
install(TARGETS rivulet RUNTIME DESTINATION bin)
