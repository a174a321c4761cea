# Warnings as an INTERFACE target that every rivulet target links (pbrt's pbrt_warnings idea).
add_library(rivulet_warnings INTERFACE)
add_library(rivulet::warnings ALIAS rivulet_warnings)
# -Wshadow=local is GCC's (clang, for the fuzz targets, has no such level).
target_compile_options(rivulet_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wnon-virtual-dtor
                       -Wno-deprecated-declarations)
if(RIVULET_WERROR)
  target_compile_options(rivulet_warnings INTERFACE -Werror)
  if(RIVULET_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's -Wmaybe-uninitialized gives false positives under -fsanitize=address (GCC's manual
    # says so); GCC 12 reports one inside libstdc++'s <regex>. It stays a warning there and an
    # error in the normal build.
    target_compile_options(rivulet_warnings INTERFACE -Wno-error=maybe-uninitialized)
  endif()
endif()
