# Penumbra: a modular C++20 game runtime with penumbra-wedge soft shadows.
# One project; every dependency is a Debian 12 package (scripts/bootstrap installs them).
cmake_minimum_required(VERSION 3.25)
project(Penumbra VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PENUMBRA_TESTS "Build the unit tests" ON)
option(PENUMBRA_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(PENUMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(PENUMBRA_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "The shared folder beside the checkout (sample glTF assets); tests skip without it")
set(PENUMBRA_CONTENT_DIR "${CMAKE_SOURCE_DIR}/content")

include(cmake/PenumbraDeps.cmake)
include(cmake/PenumbraHelpers.cmake)

if(PENUMBRA_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(runtime)
add_subdirectory(modules)
add_subdirectory(game)
if(PENUMBRA_TESTS)
  add_subdirectory(tests)
endif()
