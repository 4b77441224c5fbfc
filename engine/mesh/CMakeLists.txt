# mesh/: generators by family and readers by format (VTK stays inside the readers).
add_library(impact_mesh STATIC
  mesh_generators.cpp generate_grid.cpp generate_ogrid.cpp generate_sphere.cpp generate_rod.cpp
  mesh_readers.cpp read_gmsh.cpp read_vtk.cpp vtk_child.cpp mesh_size.cpp)
# Compiled as C++17 (vtk_child.cpp says why), so not with our C++20 PCH.
set_source_files_properties(vtk_child.cpp PROPERTIES COMPILE_OPTIONS -std=c++17
  SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(impact_mesh PUBLIC impact_scene
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy impact_warnings)
