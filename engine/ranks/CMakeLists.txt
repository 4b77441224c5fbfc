# ranks/: the model divided between MPI ranks (issue 17): the METIS partition.
add_library(impact_ranks STATIC partition.cpp exchange_plan.cpp)
target_link_libraries(impact_ranks PUBLIC impact_model PRIVATE METIS::metis TBB::tbb impact_warnings)
