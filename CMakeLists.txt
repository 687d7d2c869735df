cmake_minimum_required(VERSION 3.25)
project(pilco VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Off: binaries that run on any x86-64 (Eigen still vectorises with SSE2). On (the release
# preset): AVX2/FMA for the build machine, and for every program built against this build.
option(PILCO_NATIVE "Optimise for the build machine's CPU (vectorised exponentials and GEMMs)" OFF)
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
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)  # the ode plant's expressions

# Warnings and optimisation flags shared by every target of the project.
add_library(pilco_options INTERFACE)
target_compile_options(pilco_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# The instruction set and the sanitizers are part of the library's interface: Eigen's
# fixed-size types are laid out for the instruction set, and under AddressSanitizer Eigen
# allocates its aligned blocks itself (a block the library allocates cannot be freed by code
# compiled without it), so code that links the library must be compiled the same way
# (pilco_core links this publicly, and the installed package carries it).
add_library(pilco_arch INTERFACE)
if(PILCO_NATIVE)
  # AVX2/FMA for the whole build (Eigen's vectorisation included; GCC 12 warns inside the
  # unmasked AVX-512 intrinsics). The GP pair kernels, where the work is, take AVX-512 at run
  # time where the CPU has it (lib/pilco/gp/internal/pair_sums.cpp).
  target_compile_options(pilco_arch INTERFACE -march=native -mno-avx512f)
endif()
if(PILCO_SANITIZE)
  target_compile_options(pilco_arch INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(pilco_arch INTERFACE -fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
add_subdirectory(lib)
add_subdirectory(apps)
include(cmake/Install.cmake)
if(PILCO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
