cmake_minimum_required(VERSION 3.20)
project(impact VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(IMPACT_WERROR "Treat warnings as errors (CI)" OFF)
option(IMPACT_TESTS "Build the tests" ON)
option(IMPACT_BENCH "Build the benchmarks" ON)
option(IMPACT_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

# One warning set for all of our targets. -ffp-contract=off keeps the
# arithmetic the same whatever the compiler fuses, part of bitwise determinism.
add_library(impact_warnings INTERFACE)
target_compile_options(impact_warnings INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off
  $<$<BOOL:${IMPACT_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)         # CLI11::CLI11 (2.1), the command line
find_package(nlohmann_json 3 REQUIRED)      # nlohmann_json::nlohmann_json (3.11), summary.json

add_subdirectory(materials)
add_subdirectory(broadphase)
add_subdirectory(engine)
add_subdirectory(demos)

if(IMPACT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(IMPACT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
