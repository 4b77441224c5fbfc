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
# METIS 5.1 (libmetis-dev: a header and a library, no CMake package), the
# partition of a model between MPI ranks (engine/ranks/).
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(METIS::metis UNKNOWN IMPORTED)
set_target_properties(METIS::metis PROPERTIES IMPORTED_LOCATION ${METIS_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${METIS_INCLUDE_DIR})
# MPI (Debian's Open MPI: libopenmpi-dev, openmpi-bin), the distributed run
# of issue 17: its parts build where MPI is found (engine/ranks/README.md).
find_package(MPI COMPONENTS CXX)
option(IMPACT_MPI "Build the MPI parts (engine/ranks, the mpiexec tests)" ${MPI_CXX_FOUND})
if(IMPACT_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "IMPACT_MPI is ON but find_package(MPI) found no MPI for C++ "
                      "(Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()

add_subdirectory(materials)
add_subdirectory(broadphase)
add_subdirectory(engine)
add_subdirectory(demos)

# One precompiled header for our libraries: Eigen and the standard library,
# which every engine file includes and parses again otherwise (about 2 s of
# a file's compile here). System headers only, none that reads a macro some
# libraries define and others not (TBB reads TBB_USE_DEBUG): GCC refuses a
# PCH built under other macros, and -Winvalid-pch (CMake adds it) makes
# that an error under -Werror, not a silent slowdown. The tests have their
# own, with GoogleTest (tests/CMakeLists.txt).
option(IMPACT_PCH "Precompile the system headers our files share" ON)
function(impact_static_libraries dir out)  # every static library under dir
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  set(found "")
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "STATIC_LIBRARY")
      list(APPEND found ${t})
    endif()
  endforeach()
  foreach(d ${subdirs})
    impact_static_libraries(${d} more)
    list(APPEND found ${more})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()
if(IMPACT_PCH)
  file(WRITE ${CMAKE_BINARY_DIR}/impact_pch.cpp "// holds the libraries' precompiled header\n")
  add_library(impact_pch STATIC ${CMAKE_BINARY_DIR}/impact_pch.cpp)
  target_link_libraries(impact_pch PRIVATE Eigen3::Eigen impact_warnings)
  target_precompile_headers(impact_pch PRIVATE
    <Eigen/Core> <Eigen/Geometry> <Eigen/LU> <algorithm> <array> <cmath> <cstdint> <cstring>
    <filesystem> <fstream> <functional> <limits> <map> <memory> <optional> <span> <sstream>
    <stdexcept> <string> <string_view> <variant> <vector>)
  foreach(dir materials broadphase engine)
    impact_static_libraries(${CMAKE_CURRENT_SOURCE_DIR}/${dir} libraries)
    foreach(lib ${libraries})
      target_precompile_headers(${lib} REUSE_FROM impact_pch)
    endforeach()
  endforeach()
endif()

# A unity build of the libraries (CMake's UNITY_BUILD: batches of a
# library's sources compiled as one file), for a build from scratch as CI's:
# the template code of Eigen and the standard library is compiled once per
# batch instead of once per file. Off by default, where one edited file
# should recompile alone. Same code, same results: IEEE arithmetic without
# contraction (impact_warnings' -ffp-contract=off) does not depend on which
# functions the compiler inlines. Files with options of their own (the lane
# kernels, sym_eigen.cpp, vtk_child.cpp) stay single, as CMake does for any
# file with its own COMPILE_OPTIONS.
option(IMPACT_UNITY "Unity build of the libraries (quicker from scratch)" OFF)
if(IMPACT_UNITY)
  foreach(dir materials broadphase engine)
    impact_static_libraries(${CMAKE_CURRENT_SOURCE_DIR}/${dir} libraries)
    set_target_properties(${libraries} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endforeach()
endif()

if(IMPACT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(IMPACT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
