# Benchmarks (Google Benchmark). Each *_bench.cpp is its own program; comparisons against
# oiiotool are run side by side by tests/bench/compare.sh.
file(GLOB benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rivulet::comp benchmark::benchmark rivulet::warnings)
endforeach()
