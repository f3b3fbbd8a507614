cmake_minimum_required(VERSION 3.25)
project(tfsph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TFSPH_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(TFSPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TFSPH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TFSPH_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

if(TFSPH_SANITIZE OR TFSPH_FUZZ)
  # Every target, library included, so that a fault in tfsph's own code is caught where it is.
  set(TFSPH_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${TFSPH_SANITIZER_FLAGS})
  add_link_options(${TFSPH_SANITIZER_FLAGS})
endif()
if(TFSPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TFSPH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback from the library's code, not only from the fuzz target's.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

set(TFSPH_WARNINGS -Wall -Wextra -Wpedantic)

add_subdirectory(src)
add_subdirectory(applications)

if(TFSPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TFSPH_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

# share/tfsph: the defaults and the environment (etc/tfsphSetup.sh, sourced by users; it finds
# the installed layout by tfsphInstallDirs.sh), the tutorials' Python helpers, the reference
# data they compare with, and the tutorials themselves (to copy from).
install(DIRECTORY etc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tfsph/etc)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/tfsphInstallDirs.sh
  "# Written by CMake: the installed layout, relative to the prefix (read by tfsphSetup.sh).\n"
  "TFSPH_INSTALL_BINDIR=${CMAKE_INSTALL_BINDIR}\n"
  "TFSPH_INSTALL_DATADIR=${CMAKE_INSTALL_DATADIR}\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tfsphInstallDirs.sh
  DESTINATION ${CMAKE_INSTALL_DATADIR}/tfsph/etc)
install(DIRECTORY tutorials/common/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tfsph/python
  FILES_MATCHING PATTERN "*.py" PATTERN __pycache__ EXCLUDE)
install(DIRECTORY tests/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tfsph/data)
# Run output of an in-tree run (VTK/, logs, pluginEOS's build/, lib/, install/) is left out.
install(DIRECTORY tutorials/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tfsph/tutorials
  USE_SOURCE_PERMISSIONS
  PATTERN common EXCLUDE PATTERN VTK EXCLUDE PATTERN postProcessing EXCLUDE
  PATTERN checkpoint EXCLUDE PATTERN tallCut EXCLUDE PATTERN "log.*" EXCLUDE
  PATTERN install EXCLUDE PATTERN build EXCLUDE PATTERN lib EXCLUDE PATTERN __pycache__ EXCLUDE)

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/tfsphConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tfsphConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tfsph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tfsphConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tfsphConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/tfsphConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tfsph)
install(EXPORT tfsphTargets NAMESPACE tfsph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tfsph)
