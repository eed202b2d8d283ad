cmake_minimum_required(VERSION 3.25)
project(benthic VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Offline photogrammetry for underwater stereo surveys")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BENTHIC_BUILD_TESTS "Build the test suite" ON)
option(BENTHIC_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(BenthicDependencies)
include(BenthicModule)

configure_file(include/benthic/core/version.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/benthic/core/version.h" @ONLY)

# Modules, from the bottom up. A module may link only modules above it in this list.
add_subdirectory(src/core)
add_subdirectory(src/geometry)
add_subdirectory(src/camera)
add_subdirectory(src/water)
add_subdirectory(src/image)
add_subdirectory(src/model)
add_subdirectory(src/colour)
add_subdirectory(src/features)
add_subdirectory(src/matching)
add_subdirectory(src/init)
add_subdirectory(src/sfm)
add_subdirectory(src/mvs)
add_subdirectory(src/mesh)
add_subdirectory(src/eval)
add_subdirectory(src/synth)
benthic_write_layers()
add_subdirectory(tools)
add_subdirectory(benchmarks)

if(BENTHIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
