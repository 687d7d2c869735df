# One library per concept; dependencies only point down:
#   core <- moments <- gp <- policy ; moments <- cost ; {gp, policy, cost} <- propagation
#   core <- plant ; core <- io (yaml-cpp) ; core <- opt (Ipopt) ; {propagation, plant, io} <- scenario
#   {scenario, opt} <- train (the dynamics model from trajectories)

# DEPS: what the module's public headers expose; PRIVATE_DEPS: what only its sources use.
# Helpers that are not the module's API live in pilco/<module>/internal/.
function(pilco_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pilco/${name}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/pilco/${name}/internal/*.cpp)
  add_library(pilco_${name} STATIC ${sources})
  target_include_directories(pilco_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pilco_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} pilco_options)
  target_compile_features(pilco_${name} PUBLIC cxx_std_20)
  set_target_properties(pilco_${name} PROPERTIES LINKER_LANGUAGE CXX)
  # Eigen dominates the compile time of every source file.
  target_precompile_headers(pilco_${name} PRIVATE <Eigen/Dense> <vector> <string>)
endfunction()

pilco_module(core DEPS Eigen3::Eigen Threads::Threads)
# Threads are spent on independent GP output pairs; Eigen's own GEMM threading would only add
# fork/join overhead on the small products of the chain rule.
target_compile_definitions(pilco_core PUBLIC EIGEN_DONT_PARALLELIZE)
pilco_module(moments DEPS pilco_core)
pilco_module(gp DEPS pilco_moments)
pilco_module(policy DEPS pilco_gp pilco_moments)
pilco_module(cost DEPS pilco_moments)
pilco_module(propagation DEPS pilco_gp pilco_policy pilco_cost)
pilco_module(plant DEPS pilco_core PRIVATE_DEPS Boost::headers)
pilco_module(io DEPS pilco_core PRIVATE_DEPS yaml-cpp)
pilco_module(opt DEPS pilco_core PRIVATE_DEPS PkgConfig::IPOPT ${CMAKE_DL_LIBS})
pilco_module(scenario DEPS pilco_propagation pilco_plant pilco_io yaml-cpp)
pilco_module(train DEPS pilco_scenario pilco_opt)
pilco_module(learn DEPS pilco_train yaml-cpp)

# Everything, for the application and the tests.
add_library(pilco_lib INTERFACE)
target_link_libraries(pilco_lib INTERFACE pilco_learn)
