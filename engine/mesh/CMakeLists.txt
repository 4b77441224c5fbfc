# mesh/: generators and readers (VTK stays inside the readers).
add_library(impact_mesh STATIC mesh_generators.cpp mesh_readers.cpp)
target_link_libraries(impact_mesh PUBLIC impact_scene
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy impact_warnings)
