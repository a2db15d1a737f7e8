cmake_minimum_required(VERSION 3.22)
project(reachgraph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REACHGRAPH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(REACHGRAPH_BUILD_BENCH "Build the benchmarks" ON)
option(REACHGRAPH_FUZZ "Build the libFuzzer targets (clang; see scripts/sanitize.sh)" OFF)

# Warnings apply to our targets only; third-party headers come in as SYSTEM.
add_library(reachgraph_warnings INTERFACE)
target_compile_options(reachgraph_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# OMPL 1.5 ships variables only, and its .pc forces -std=c++14: wrap the
# variables in an interface target of our own.
find_package(ompl REQUIRED)
add_library(reachgraph_ompl INTERFACE)
target_include_directories(reachgraph_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(reachgraph_ompl INTERFACE ${OMPL_LIBRARIES})

add_subdirectory(planning)
add_subdirectory(api)
add_subdirectory(cli)
add_subdirectory(server)

if(REACHGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REACHGRAPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(REACHGRAPH_FUZZ)
  add_subdirectory(fuzz)
endif()
