# ranks/: the model divided between MPI ranks (issue 17): the METIS partition.
add_library(impact_ranks STATIC partition.cpp exchange_plan.cpp local_model.cpp frame_pieces.cpp)
target_link_libraries(impact_ranks PUBLIC impact_model impact_output PRIVATE METIS::metis TBB::tbb impact_warnings)
# The MPI parts, where MPI is built (IMPACT_MPI): the exchange, the
# coupling of a rank's Simulation to the others and `mpirun impact run`.
if(IMPACT_MPI)
  add_library(impact_ranks_mpi STATIC halo_exchange.cpp mpi_coupling.cpp rank_run.cpp)
  target_link_libraries(impact_ranks_mpi PUBLIC impact_ranks impact_run MPI::MPI_CXX
    PRIVATE impact_warnings)
endif()
