# Builds the example plugin against an installed tfsph:
#   cmake -S src -B build -DCMAKE_PREFIX_PATH=<tfsph prefix> && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(morrisEOS LANGUAGES CXX)
find_package(tfsph 0.1 REQUIRED)
add_library(morrisEOS MODULE MorrisQuasiIncompressibleEOS.cpp)
target_link_libraries(morrisEOS PRIVATE tfsph::tfsph)
set_target_properties(morrisEOS PROPERTIES PREFIX "lib")
