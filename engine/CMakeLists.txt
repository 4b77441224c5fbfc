# engine/: the model, elements, the step loop, contact, energy, scene, I/O, CLI.
# Depends on materials/, broadphase/, Eigen, TBB, VTK and yaml-cpp.

# The scene loader: YAML in, SceneDef out (yaml-cpp only).
add_library(impact_scene STATIC scene_loader.cpp scene_def.cpp yaml_reader.cpp analytic_surface.cpp)
target_include_directories(impact_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impact_scene PUBLIC Eigen3::Eigen PRIVATE yaml-cpp impact_warnings)

# Mesh generators.
add_library(impact_mesh STATIC mesh_generators.cpp)
target_link_libraries(impact_mesh PUBLIC impact_scene PRIVATE impact_warnings)

# Mesh files: Gmsh .msh 4.1, VTK .vtu / .vtk (VTK stays inside this target).
add_library(impact_mesh_readers STATIC mesh_readers.cpp)
target_link_libraries(impact_mesh_readers PUBLIC impact_scene
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy impact_warnings)

# VTK frames and the .pvd collection (VTK stays inside this target).
add_library(impact_io STATIC frame_writer.cpp)
target_include_directories(impact_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impact_io PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML impact_warnings)

# The engine: model, elements, the stages of the step, the run loop, outputs.
add_library(impact_engine STATIC
  build_model.cpp
  hex8.cpp
  hex8_full.cpp
  simplex_kernels.cpp
  compute_internal_forces.cpp
  apply_loads.cpp
  predict_velocities.cpp
  detect_contacts.cpp
  contact_geometry.cpp
  mortar.cpp
  body_contact.cpp
  solve_contacts.cpp
  advance_positions.cpp
  account_energy.cpp
  write_outputs.cpp
  simulation.cpp
  cli.cpp)
target_include_directories(impact_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impact_engine
  PUBLIC impact_materials impact_scene impact_mesh impact_mesh_readers impact_io impact_broadphase
         Eigen3::Eigen TBB::tbb
  PRIVATE impact_warnings)

add_executable(impact main.cpp)
target_link_libraries(impact PRIVATE impact_engine impact_warnings)

# `impact run --plot` carries demos/plot_history.py inside the binary.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/plot_history.py)
file(READ ${PROJECT_SOURCE_DIR}/demos/plot_history.py IMPACT_PLOT_SCRIPT)
configure_file(plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/plot_script.hpp @ONLY)
target_include_directories(impact_engine PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
