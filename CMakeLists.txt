# rivulet: water on glass for film pipelines. See docs/building.md.
cmake_minimum_required(VERSION 3.20)
project(rivulet VERSION 0.1.0 LANGUAGES CXX)

option(RIVULET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RIVULET_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" OFF)
option(RIVULET_BUILD_PLUGINS "Build the host plugins in plugins/ (OpenFX, Blender add-on)" ON)
option(RIVULET_BUILD_PYTHON "Build the Python module in plugins/python" ON)
option(RIVULET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIVULET_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(RIVULET_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang; ASan+UBSan)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(RIVULET_CCACHE ccache)
if(RIVULET_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # Paths relative to the source tree and no working directory in the hash, so that every clone
  # of the project (a CI checkout, a worktree) shares one compiler cache.
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}"
                                  CCACHE_NOHASHDIR=1 "${RIVULET_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RivuletWarnings)
include(RivuletDependencies)

if(RIVULET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(RIVULET_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RIVULET_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the installed project config and presets live; the build tree uses the source copies.
set(RIVULET_SOURCE_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/config")
set(RIVULET_INSTALL_CONFIG_DIR "${CMAKE_INSTALL_PREFIX}/share/rivulet/config")

add_subdirectory(lib/rivulet)
add_subdirectory(cli)
if(RIVULET_BUILD_PLUGINS OR RIVULET_BUILD_PYTHON)
  add_subdirectory(plugins)
endif()

if(RIVULET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIVULET_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(RIVULET_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY config/ DESTINATION share/rivulet/config)
