# elements/: element geometry, reference geometry and masses, the kernels.
add_library(impact_elements STATIC
  hex8.cpp reference_geometry.cpp compute_internal_forces.cpp simplex_kernels.cpp hex8_full.cpp)
target_link_libraries(impact_elements PUBLIC impact_model TBB::tbb PRIVATE impact_warnings)
