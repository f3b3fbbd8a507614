# Builds the example drag-law plugin against an installed tfsph:
#   cmake -S src -B build -DCMAKE_PREFIX_PATH=<tfsph prefix> && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(kozenyCarmanDrag LANGUAGES CXX)
find_package(tfsph 0.1 REQUIRED)
add_library(kozenyCarmanDrag MODULE KozenyCarmanDrag.cpp)
target_link_libraries(kozenyCarmanDrag PRIVATE tfsph::tfsph)
set_target_properties(kozenyCarmanDrag PROPERTIES PREFIX "lib")
