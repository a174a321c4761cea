# Finds rivulet's dependencies the way that works with Debian 12's packages (DESIGN.md
# "Dependencies"). A missing dependency stops configure with the Debian package to install;
# scripts/install-deps.sh installs all of them.

include(FindPkgConfig)

macro(rivulet_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "rivulet: ${what} not found. Install the Debian package '${package}' "
                        "(apt-get install ${package}, or run scripts/install-deps.sh).")
  endif()
endmacro()

find_package(Threads REQUIRED)

# TBB must come before OpenVDB, or OpenVDB's FindTBB defines half of TBB's export set.
find_package(TBB CONFIG QUIET)
rivulet_require(TBB_FOUND "TBB" libtbb-dev)

# OpenVDB ships a Find module, not a config; it needs Boost iostreams.
find_package(Boost QUIET COMPONENTS iostreams)
rivulet_require(Boost_FOUND "Boost iostreams (needed by OpenVDB)" libboost-iostreams-dev)
list(APPEND CMAKE_MODULE_PATH "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB")
find_package(OpenVDB QUIET)
rivulet_require(OpenVDB_FOUND "OpenVDB" libopenvdb-dev)

find_package(Imath CONFIG QUIET)
rivulet_require(Imath_FOUND "Imath" libimath-dev)
find_package(OpenEXR CONFIG QUIET)
rivulet_require(OpenEXR_FOUND "OpenEXR" libopenexr-dev)

find_package(embree 3 CONFIG QUIET)
rivulet_require(embree_FOUND "Embree 3" libembree-dev)

# Debian's CMake configs for OCIO and OIIO point at wrong include folders: use pkg-config.
pkg_check_modules(OCIO QUIET IMPORTED_TARGET OpenColorIO)
rivulet_require(OCIO_FOUND "OpenColorIO" libopencolorio-dev)
pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
rivulet_require(OIIO_FOUND "OpenImageIO" libopenimageio-dev)

# libyaml, not yaml-cpp: a scene of 100k scripted drops parses in 0.1 s instead of 4-10 s
# (docs/building.md, "Why libyaml").
pkg_check_modules(LIBYAML QUIET IMPORTED_TARGET yaml-0.1)
rivulet_require(LIBYAML_FOUND "libyaml" libyaml-dev)
# jemalloc is the `rivulet` executable's allocator (cli/malloc_conf.cpp: every mapping on
# transparent huge pages). Sanitizer builds keep their own.
if(NOT RIVULET_SANITIZE)
  pkg_check_modules(JEMALLOC QUIET IMPORTED_TARGET jemalloc)
  rivulet_require(JEMALLOC_FOUND "jemalloc" libjemalloc-dev)
endif()
find_package(CLI11 CONFIG QUIET)
rivulet_require(CLI11_FOUND "CLI11" libcli11-dev)
find_package(fmt CONFIG QUIET)
rivulet_require(fmt_FOUND "fmt" libfmt-dev)
find_package(nlohmann_json CONFIG QUIET)
rivulet_require(nlohmann_json_FOUND "nlohmann-json" nlohmann-json3-dev)

if(RIVULET_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  rivulet_require(GTest_FOUND "GoogleTest" libgtest-dev)
endif()
if(RIVULET_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  rivulet_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()
