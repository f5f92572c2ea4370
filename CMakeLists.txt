cmake_minimum_required(VERSION 3.25)
project(mdesc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Motion-descriptor domains: lint, ground, score, explain, eval, live")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MDESC_WERROR "Treat compiler warnings as errors" OFF)
set(MDESC_SANITIZE "" CACHE STRING "Sanitizers, e.g. address;undefined")
option(MDESC_BUILD_TESTS "Build the test suite" ON)
option(MDESC_BUILD_BENCH "Build the benchmarks in bench/" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)

include(cmake/MdescWarnings.cmake)
include(cmake/MdescModule.cmake)
include(GNUInstallDirs)

add_subdirectory(src)

if(MDESC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MDESC_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
