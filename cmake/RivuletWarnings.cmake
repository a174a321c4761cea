# Warnings as an INTERFACE target that every rivulet target links (pbrt's pbrt_warnings idea).
add_library(rivulet_warnings INTERFACE)
add_library(rivulet::warnings ALIAS rivulet_warnings)
target_compile_options(rivulet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                       -Wnon-virtual-dtor -Wno-deprecated-declarations)
if(RIVULET_WERROR)
  target_compile_options(rivulet_warnings INTERFACE -Werror)
endif()
