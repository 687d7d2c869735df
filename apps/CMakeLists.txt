file(GLOB pilco_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pilco/*.cpp)
add_executable(pilco ${pilco_app_sources})
target_link_libraries(pilco PRIVATE pilco_lib CLI11::CLI11 spdlog::spdlog yaml-cpp pilco_options)
target_compile_definitions(pilco PRIVATE PILCO_VERSION="${PROJECT_VERSION}")

if(PILCO_BUILD_BENCH)
  # Timing figures of the moment-matching core (see README, "Performance").
  add_executable(pilco_bench pilco_bench/main.cpp)
  target_link_libraries(pilco_bench PRIVATE pilco_lib CLI11::CLI11 pilco_options)
endif()
