# The OpenFX image effect (docs/plugins.md): a MODULE library laid out as an OFX bundle,
# rivulet.ofx.bundle/Contents/Linux-x86-64/rivulet.ofx, in the build tree and at install.
if(NOT RIVULET_BUILD_PLUGINS)
  return()
endif()

set(RIVULET_OFX_DIR "/usr/OFX/Plugins" CACHE PATH
    "Where `cmake --install` puts rivulet.ofx.bundle (the OpenFX folder of Linux hosts)")
set(RIVULET_OFX_BUNDLE_DIR "${CMAKE_BINARY_DIR}/plugins/openfx/rivulet.ofx.bundle")

add_library(rivulet_openfx MODULE
  effect_describe.cpp effect_params.cpp effect_render.cpp host_image.cpp host_suites.cpp
  plugin_entry.cpp water_cache.cpp)
target_include_directories(rivulet_openfx PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rivulet_openfx PRIVATE rivulet::comp rivulet::warnings)
target_compile_definitions(rivulet_openfx PRIVATE
  RIVULET_OFX_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  RIVULET_OFX_VERSION_MINOR=${PROJECT_VERSION_MINOR})
# Only the two OFX entry points are exported; the library's and its dependencies' symbols stay
# inside the bundle, so a host loading several plug-ins never mixes their copies.
set_target_properties(rivulet_openfx PROPERTIES
  OUTPUT_NAME rivulet
  PREFIX ""
  SUFFIX ".ofx"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY "${RIVULET_OFX_BUNDLE_DIR}/Contents/Linux-x86-64")
target_link_options(rivulet_openfx PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")

install(TARGETS rivulet_openfx
        LIBRARY DESTINATION "${RIVULET_OFX_DIR}/rivulet.ofx.bundle/Contents/Linux-x86-64")
