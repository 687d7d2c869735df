# libFuzzer harnesses of the file readers (scenario, model, policy and trajectory files).
#
# A project of its own, so that the top-level CMakeLists.txt needs no hook: it builds the
# library modules the readers need (from lib/CMakeLists.txt, EXCLUDE_FROM_ALL, so only what the
# harnesses link is compiled) with clang, -fsanitize=fuzzer-no-link,address,undefined, and links
# each harness with -fsanitize=fuzzer. Assertions stay on (no NDEBUG): a failed assert() or
# eigen_assert is a finding too.
#
#   cmake -S tests/fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build/fuzz -j2
# or, from tests/fuzz: cmake --preset fuzz && cmake --build --preset fuzz
# (tests/fuzz/run_fuzzers.sh does this and runs them; see the README, "Testing").
cmake_minimum_required(VERSION 3.25)
project(pilco_fuzz LANGUAGES CXX)

get_filename_component(PILCO_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzzers need clang with libFuzzer (Debian: clang, libclang-rt-14-dev); "
                      "configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Fuzz CACHE STRING "Build type" FORCE)
endif()
# Optimised enough to fuzz fast, with debug information and assertions (no NDEBUG).
set(CMAKE_CXX_FLAGS_FUZZ "-O1 -g" CACHE STRING "Flags of the Fuzz build type")

# The same packages as the top-level project (those the readers' modules link).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Odeint (plant)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # opt, below train (model_io)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)  # plant (the ode plant)

set(PILCO_FUZZ_SANITIZERS address,undefined)
# lib/CMakeLists.txt links every module with pilco_options: here it carries the instrumentation.
add_library(pilco_options INTERFACE)
add_library(pilco_arch INTERFACE)  # the instruction set: the compiler's default here
target_compile_options(pilco_options INTERFACE
  -fsanitize=fuzzer-no-link,${PILCO_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
target_link_options(pilco_options INTERFACE -fsanitize=${PILCO_FUZZ_SANITIZERS})

# The library, with its binary directory inside this build; nothing is built unless a harness needs it.
add_subdirectory(${PILCO_SOURCE_DIR}/lib ${CMAKE_CURRENT_BINARY_DIR}/lib EXCLUDE_FROM_ALL)

# clang 14 with GCC 12's libstdc++ rejects lib/pilco/scenario/spec.cpp as C++20 (a std::vector of
# a type still incomplete where std::variant instantiates it: clang instantiates the constexpr
# destructor eagerly; GCC does not). The file is valid C++17 and compiles as such (same ABI).
set_source_files_properties(${PILCO_SOURCE_DIR}/lib/pilco/scenario/spec.cpp TARGET_DIRECTORY pilco_scenario
                            PROPERTIES COMPILE_OPTIONS -std=c++17 SKIP_PRECOMPILE_HEADERS ON)

set(PILCO_FUZZ_SCENARIO_FILE "${PILCO_SOURCE_DIR}/configs/cartpole.yaml" CACHE FILEPATH
    "The scenario the model, policy and trajectory harnesses check their files against")

# fuzz_<reader>.cpp -> fuzz_<reader>, linked with the modules given.
function(pilco_fuzzer reader)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_include_directories(fuzz_${reader} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fuzz_${reader} PRIVATE PILCO_FUZZ_SCENARIO_FILE="${PILCO_FUZZ_SCENARIO_FILE}")
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,${PILCO_FUZZ_SANITIZERS}
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,${PILCO_FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${reader} PRIVATE ${ARGN})
endfunction()

pilco_fuzzer(scenario pilco_scenario)
pilco_fuzzer(model_file pilco_train)
pilco_fuzzer(policy_file pilco_scenario)
pilco_fuzzer(trajectory_file pilco_train)
