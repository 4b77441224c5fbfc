# run/: Simulation, the step loop and the instability checks.
add_library(impact_run STATIC simulation.cpp)
target_link_libraries(impact_run PUBLIC impact_step impact_output TBB::tbb PRIVATE impact_warnings)
