# One library per concept; dependencies only point down:
#   core <- moments <- gp <- policy ; moments <- cost ; {gp, policy, cost} <- propagation
#   core <- plant ; core <- io (yaml-cpp: files, the document spec) ; core <- opt (Ipopt) ; {propagation, plant, io} <- scenario
#   {scenario, opt} <- train (the dynamics model from trajectories) <- learn <- sweep <- report
#   scenario <- deploy (policies outside pilco)

# DEPS: what the module's public headers expose; PRIVATE_DEPS: what only its sources use.
# Helpers that are not the module's API live in pilco/<module>/internal/.
function(pilco_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pilco/${name}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/pilco/${name}/internal/*.cpp)
  add_library(pilco_${name} STATIC ${sources})
  add_library(pilco::${name} ALIAS pilco_${name})
  target_include_directories(pilco_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(pilco_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} pilco_options)
  target_compile_features(pilco_${name} PUBLIC cxx_std_20)
  set_target_properties(pilco_${name} PROPERTIES LINKER_LANGUAGE CXX EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY PILCO_MODULES pilco_${name})
  # Eigen dominates the compile time of every source file.
  target_precompile_headers(pilco_${name} PRIVATE <Eigen/Dense> <vector> <string>)
endfunction()

pilco_module(core DEPS Eigen3::Eigen Threads::Threads pilco_arch)
# Threads are spent on independent GP output pairs; Eigen's own GEMM threading would only add
# fork/join overhead on the small products of the chain rule.
target_compile_definitions(pilco_core PUBLIC EIGEN_DONT_PARALLELIZE)
pilco_module(moments DEPS pilco_core)
pilco_module(gp DEPS pilco_moments)
pilco_module(policy DEPS pilco_gp pilco_moments)
pilco_module(cost DEPS pilco_moments)
pilco_module(propagation DEPS pilco_gp pilco_policy pilco_cost)
pilco_module(plant DEPS pilco_core PRIVATE_DEPS Boost::headers PkgConfig::MUPARSER)
# The document spec (io/spec.hpp) speaks yaml-cpp nodes, so io exposes yaml-cpp.
pilco_module(io DEPS pilco_core yaml-cpp)
pilco_module(opt DEPS pilco_core PRIVATE_DEPS PkgConfig::IPOPT ${CMAKE_DL_LIBS})
pilco_module(scenario DEPS pilco_propagation pilco_plant pilco_io yaml-cpp)
pilco_module(train DEPS pilco_scenario pilco_opt)
pilco_module(learn DEPS pilco_train yaml-cpp)
pilco_module(sweep DEPS pilco_learn PRIVATE_DEPS yaml-cpp)
pilco_module(report DEPS pilco_sweep PRIVATE_DEPS yaml-cpp)
pilco_module(deploy DEPS pilco_scenario)

# The report page's charting libraries (pinned npm packages, fetched at configure time) and
# its own script and style sheet, embedded into pilco_report.
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/WebAssets.cmake)
pilco_web_asset(VEGA vega 6.4.0
  ac75c2ab62e911608b3235c1123ee1a1c63d1b4fe2e5319845ac861928f4e954c5e3e976206d99ee87992828d66d487fee14c4fe65616da38f07bdb0084961ea
  build/vega.min.js)
pilco_web_asset(VEGA_LITE vega-lite 6.5.0
  7cc5c5eacd0cac88345135a72c87de16d8122f3561cb348aa1bcc6ae1e6b852fa62fa14e6051b79bba2e278536de08fae442be825f452084f9c3bc0b35a03390
  build/vega-lite.min.js)
pilco_web_asset(VEGA_EMBED vega-embed 7.5.0
  c8c5844a9a2143f97d50846d8d9482ef7a4c8d07dac494b105cefb4c57ef594e69a5ccdda9c97289d58ad3e84ceb6b9a63e871e31f130e01496f01be31bc8651
  build/vega-embed.min.js)
set(report_web ${CMAKE_CURRENT_SOURCE_DIR}/pilco/report/web)
set(embedded ${VEGA_FILE} ${VEGA_LICENSE} ${VEGA_LITE_FILE} ${VEGA_LITE_LICENSE} ${VEGA_EMBED_FILE}
    ${VEGA_EMBED_LICENSE} ${report_web}/report.js ${report_web}/report.css)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/pilco/report/web_assets.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON
  OBJECT_DEPENDS "${embedded}"
  COMPILE_DEFINITIONS "PILCO_ASSET_VEGA=\"${VEGA_FILE}\";PILCO_ASSET_VEGA_LICENSE=\"${VEGA_LICENSE}\";PILCO_ASSET_VEGA_VERSION=\"${VEGA_VERSION}\";PILCO_ASSET_VEGA_LITE=\"${VEGA_LITE_FILE}\";PILCO_ASSET_VEGA_LITE_LICENSE=\"${VEGA_LITE_LICENSE}\";PILCO_ASSET_VEGA_LITE_VERSION=\"${VEGA_LITE_VERSION}\";PILCO_ASSET_VEGA_EMBED=\"${VEGA_EMBED_FILE}\";PILCO_ASSET_VEGA_EMBED_LICENSE=\"${VEGA_EMBED_LICENSE}\";PILCO_ASSET_VEGA_EMBED_VERSION=\"${VEGA_EMBED_VERSION}\";PILCO_ASSET_REPORT_JS=\"${report_web}/report.js\";PILCO_ASSET_REPORT_CSS=\"${report_web}/report.css\"")

# Everything, for the application, the tests and other projects (pilco::pilco).
add_library(pilco_lib INTERFACE)
set_target_properties(pilco_lib PROPERTIES EXPORT_NAME pilco)
target_link_libraries(pilco_lib INTERFACE pilco_report pilco_sweep pilco_deploy)
