cmake_minimum_required(VERSION 3.22)
project(tvmpc VERSION 0.1.0 LANGUAGES C CXX)

# Time-varying MPC locomotion stack for the MIT Mini Cheetah (see README.md, docs/architecture.md).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TVMPC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(TVMPC_BUILD_TESTS "Build unit and integration tests" ON)
option(TVMPC_BUILD_BENCHMARKS "Build benchmark executables" ON)

include(cmake/tvmpc_helpers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CycloneDDS REQUIRED)
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(TVMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(TVMPC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Layers, bottom-up (docs/architecture.md). Each folder owns its CMakeLists.txt.
add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(sim_bridge)
add_subdirectory(services)
add_subdirectory(tests)
