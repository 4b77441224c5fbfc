# Tests mirror the source tree. impact_add_test(NAME SOURCE LIBS...) makes one
# GoogleTest executable and registers it with ctest.
include(GoogleTest)
function(impact_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main impact_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

add_subdirectory(materials)
add_subdirectory(engine)
add_subdirectory(broadphase)
add_subdirectory(verification)
if(IMPACT_BENCH)
  add_subdirectory(bench)
endif()
