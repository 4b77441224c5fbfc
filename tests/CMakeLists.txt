# Tests mirror the source tree. impact_add_test(NAME SOURCE LIBS... [FILTER F])
# makes one GoogleTest executable and registers it with ctest; FILTER (a
# --gtest_filter pattern) limits that entry to some of its cases, and
# impact_add_test_cases(NAME EXECUTABLE FILTER) registers others as an entry
# of their own, so that they can carry labels of their own (`long`).
include(GoogleTest)
# A filtered entry fails when its pattern selects no case (a renamed test
# would otherwise pass as "Running 0 tests").
function(impact_register_gtest name executable filter)
  if(filter)
    add_test(NAME ${name} COMMAND ${executable} --gtest_filter=${filter})
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "Running 0 tests")
  else()
    add_test(NAME ${name} COMMAND ${executable})
  endif()
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# One precompiled header for every test executable (IMPACT_PCH, the top
# CMakeLists.txt says the rules): GoogleTest, Eigen and the standard
# library, about 2 s of test_cli.cpp's 18 s at -O3, and each test is one
# file. Through a PCH, GCC 12 reports a false -Warray-bounds inside a
# std::string moved into a vector, which it hides in the system header
# otherwise: push a string literal onto a vector<string> with emplace_back.
if(IMPACT_PCH)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp "// holds the tests' precompiled header\n")
  add_library(impact_test_pch STATIC ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  target_link_libraries(impact_test_pch PRIVATE GTest::gtest Eigen3::Eigen impact_warnings)
  target_precompile_headers(impact_test_pch PRIVATE
    <gtest/gtest.h> <Eigen/Dense> <algorithm> <array> <chrono> <cmath> <cstdio> <cstdlib>
    <cstring> <filesystem> <fstream> <functional> <limits> <map> <memory> <numbers> <optional>
    <random> <regex> <set> <sstream> <stdexcept> <string> <tuple> <utility> <variant> <vector>)
endif()

function(impact_add_test name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "FILTER" "")
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main
                        impact_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(IMPACT_PCH)
    target_precompile_headers(${name} REUSE_FROM impact_test_pch)
  endif()
  impact_register_gtest(${name} ${name} "${arg_FILTER}")
endfunction()

function(impact_add_test_cases name executable filter)
  impact_register_gtest(${name} ${executable} "${filter}")
endfunction()

add_subdirectory(materials)
add_subdirectory(engine)
# Every input the fuzzers found, replayed (tests/fuzz/README.md).
impact_add_test(test_fuzz_regressions fuzz/test_fuzz_regressions.cpp impact_mesh)
target_compile_definitions(test_fuzz_regressions PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(broadphase)
# The bad-input corpus (bad_inputs/run_bad_inputs.py says the format): every
# case through the real impact binary, check and run: exit 2, file, line and
# key named, nothing written.
add_test(NAME test_bad_inputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_bad_inputs.py
          $<TARGET_FILE:impact> ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
# The sanitizer pass runs the unit tests only (ctest -LE verification), so
# its preset does not build the verification tests (IMPACT_VERIFICATION OFF).
option(IMPACT_VERIFICATION "Build the verification tests (whole scenes)" ON)
if(IMPACT_VERIFICATION)
  add_subdirectory(verification)
endif()
if(IMPACT_BENCH)
  add_subdirectory(bench)
endif()
