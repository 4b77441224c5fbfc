# run/: Simulation, the step loop, the instability checks and checkpoints.
add_custom_target(impact_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_id.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/build_id.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_id.hpp
  COMMENT "" VERBATIM)
add_library(impact_run STATIC simulation.cpp checkpoint.cpp)
add_dependencies(impact_run impact_build_id)
target_include_directories(impact_run PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(impact_run PUBLIC impact_step impact_output TBB::tbb PRIVATE impact_warnings)
