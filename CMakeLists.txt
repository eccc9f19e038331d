cmake_minimum_required(VERSION 3.22)
project(bendcap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(BENDCAP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BENDCAP_BUILD_BENCHMARKS "Build the benchmark binaries" ON)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Dependencies.cmake)

if(BENDCAP_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

if(BENDCAP_FUZZ)
  # A fuzzing build holds the readers under test (with the solvers' configuration schemas) and
  # their fuzz targets, nothing else.
  enable_testing()
  add_subdirectory(common)
  add_subdirectory(axisym)
  add_subdirectory(threed)
  add_subdirectory(common/fuzz)
  return()
endif()

add_subdirectory(common)
add_subdirectory(axisym)
add_subdirectory(threed)
add_subdirectory(validation)
add_subdirectory(python)

include(cmake/Install.cmake)
if(BENDCAP_BUILD_TESTS)
  include(common/tests/CliTests.cmake)
endif()
