# A program of your own that uses the pilco library, found as an installed CMake package:
#   cmake --install build/release --prefix $HOME/pilco
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=$HOME/pilco
#   cmake --build build/consumer && build/consumer/pilco_consumer configs/pendulum.yaml
cmake_minimum_required(VERSION 3.25)
project(pilco_consumer LANGUAGES CXX)

find_package(pilco 0.1 REQUIRED)

add_executable(pilco_consumer main.cpp)
target_link_libraries(pilco_consumer PRIVATE pilco::pilco)
