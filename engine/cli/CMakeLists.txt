# cli/: the command line (`impact run | check | study`) and main.
add_library(impact_cli STATIC cli.cpp)
target_link_libraries(impact_cli PUBLIC impact_study impact_run impact_setup impact_ranks impact_scene TBB::tbb
  PRIVATE CLI11::CLI11 impact_warnings)

# `impact run --plot` carries demos/plot_history.py inside the binary.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/plot_history.py)
file(READ ${PROJECT_SOURCE_DIR}/demos/plot_history.py IMPACT_PLOT_SCRIPT)
configure_file(plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/plot_script.hpp @ONLY)
target_include_directories(impact_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# `mpirun -np N impact run` (issue 17) where MPI is built.
if(IMPACT_MPI)
  target_link_libraries(impact_cli PRIVATE impact_ranks_mpi)
  target_compile_definitions(impact_cli PRIVATE IMPACT_MPI)
endif()

add_executable(impact main.cpp)
target_link_libraries(impact PRIVATE impact_cli impact_warnings)
set_target_properties(impact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/engine)
