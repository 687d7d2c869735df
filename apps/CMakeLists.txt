file(GLOB pilco_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pilco/*.cpp)
add_executable(pilco ${pilco_app_sources})
target_link_libraries(pilco PRIVATE pilco_lib CLI11::CLI11 spdlog::spdlog yaml-cpp pilco_options)
