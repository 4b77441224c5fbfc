# elements/: element geometry, reference geometry and masses, the kernels.
add_library(impact_elements STATIC
  hex8.cpp reference_geometry.cpp compute_internal_forces.cpp simplex_kernels.cpp hex8_full.cpp erosion.cpp rod.cpp rod_forces.cpp
  hex8_lanes_portable.cpp hex8_lanes_avx2.cpp)
# The lane kernels' square roots as single vector instructions: errno is
# never read, and the results are the same IEEE roots (hex8_lanes.hpp). No
# precompiled header: GCC refuses one built with errno maths.
set_source_files_properties(hex8_lanes_portable.cpp hex8_lanes_avx2.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi" SKIP_PRECOMPILE_HEADERS ON)
# -Wno-psabi: the portable build passes 32-byte vectors between inline
# functions of one file, whose ABI note concerns no caller outside it.
target_link_libraries(impact_elements PUBLIC impact_model TBB::tbb PRIVATE impact_warnings)
