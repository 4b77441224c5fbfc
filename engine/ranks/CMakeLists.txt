# ranks/: the model divided between MPI ranks (issue 17): the METIS partition.
add_library(impact_ranks STATIC partition.cpp exchange_plan.cpp)
target_link_libraries(impact_ranks PUBLIC impact_model PRIVATE METIS::metis TBB::tbb impact_warnings)
# The MPI exchange, where MPI is built (IMPACT_MPI): a library of its own,
# so that the impact binary does not link MPI before it runs distributed.
if(IMPACT_MPI)
  add_library(impact_ranks_mpi STATIC halo_exchange.cpp)
  target_link_libraries(impact_ranks_mpi PUBLIC impact_ranks MPI::MPI_CXX PRIVATE impact_warnings)
endif()
