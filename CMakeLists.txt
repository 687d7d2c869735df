cmake_minimum_required(VERSION 3.25)
project(pilco VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PILCO_NATIVE "Optimise for the build machine's CPU (vectorised exponentials and GEMMs)" ON)
option(PILCO_BUILD_TESTS "Build the test suite" ON)
option(PILCO_BUILD_BENCH "Build the benchmark program" ON)
option(PILCO_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Odeint
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# Warnings and optimisation flags shared by every target of the project.
add_library(pilco_options INTERFACE)
target_compile_options(pilco_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(PILCO_NATIVE)
  # AVX2/FMA; AVX-512 stays off: it gains little here and GCC 12 warns inside its intrinsics.
  target_compile_options(pilco_options INTERFACE -march=native -mno-avx512f)
endif()
if(PILCO_SANITIZE)
  target_compile_options(pilco_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(pilco_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(lib)
add_subdirectory(apps)
if(PILCO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
