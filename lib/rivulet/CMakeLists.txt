# One library target per module; each may link only modules above it:
# core <- sim <- field <- io, color <- comp <- cli. Sources are the *.cpp of the module folder and
# its sub-folders (comp/optics/, comp/image/).
function(rivulet_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(sources)
    add_library(rivulet_${name} STATIC ${sources})
    target_include_directories(rivulet_${name} PUBLIC "${PROJECT_SOURCE_DIR}/lib")
    target_link_libraries(rivulet_${name} PUBLIC ${ARG_DEPENDS} PRIVATE rivulet::warnings)
  else()  # a module that so far has headers only
    add_library(rivulet_${name} INTERFACE)
    target_include_directories(rivulet_${name} INTERFACE "${PROJECT_SOURCE_DIR}/lib")
    target_link_libraries(rivulet_${name} INTERFACE ${ARG_DEPENDS})
  endif()
  add_library(rivulet::${name} ALIAS rivulet_${name})
endfunction()

rivulet_module(core DEPENDS PkgConfig::LIBYAML fmt::fmt TBB::tbb nlohmann_json::nlohmann_json
               Threads::Threads)
target_compile_definitions(rivulet_core PUBLIC
  RIVULET_VERSION="${PROJECT_VERSION}"
  RIVULET_SOURCE_CONFIG_DIR="${RIVULET_SOURCE_CONFIG_DIR}"
  RIVULET_INSTALL_CONFIG_DIR="${RIVULET_INSTALL_CONFIG_DIR}")

rivulet_module(sim DEPENDS rivulet::core)
rivulet_module(field DEPENDS rivulet::sim)
rivulet_module(io DEPENDS rivulet::field OpenEXR::OpenEXR OpenEXR::OpenEXRCore Imath::Imath OpenVDB::openvdb
               PkgConfig::OIIO)
rivulet_module(color DEPENDS rivulet::core PkgConfig::OCIO)
rivulet_module(comp DEPENDS rivulet::io rivulet::color embree)
