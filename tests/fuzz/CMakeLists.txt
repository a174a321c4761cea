# libFuzzer targets (RIVULET_BUILD_FUZZERS, clang only): one per parser of files from anywhere.
# scripts/fuzz.sh builds them, makes their seed corpora and runs each for a fixed time.
function(rivulet_fuzzer name)
  add_executable(rivulet_${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(rivulet_${name}_fuzz PRIVATE ${ARGN} rivulet::warnings)
  target_link_options(rivulet_${name}_fuzz PRIVATE -fsanitize=fuzzer)
endfunction()

rivulet_fuzzer(config rivulet::sim)
rivulet_fuzzer(frames rivulet::core)
rivulet_fuzzer(corner_pin rivulet::comp)
rivulet_fuzzer(checkpoint rivulet::sim)
rivulet_fuzzer(aov_header rivulet::io)
rivulet_fuzzer(vdb_header rivulet::io)
