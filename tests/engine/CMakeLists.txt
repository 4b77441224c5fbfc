# Unit tests, mirroring engine/: tests/engine/<folder>/test_<file>.cpp.
impact_add_test(test_scene_loader scene/test_scene_loader.cpp impact_scene)
impact_add_test(test_load_materials scene/test_load_materials.cpp impact_scene)
impact_add_test(test_load_bodies scene/test_load_bodies.cpp impact_scene)
impact_add_test(test_load_surfaces scene/test_load_surfaces.cpp impact_scene)
impact_add_test(test_yaml_reader scene/test_yaml_reader.cpp impact_scene)
impact_add_test(test_mesh_generators mesh/test_mesh_generators.cpp impact_mesh)
impact_add_test(test_generate_grid mesh/test_generate_grid.cpp impact_mesh)
impact_add_test(test_generate_ogrid mesh/test_generate_ogrid.cpp impact_mesh)
impact_add_test(test_generate_sphere mesh/test_generate_sphere.cpp impact_mesh)
impact_add_test(test_mesh_size mesh/test_mesh_size.cpp impact_mesh)
impact_add_test(test_frame_writer output/test_frame_writer.cpp impact_frames VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
impact_add_test(test_elements elements/test_elements.cpp impact_engine)
impact_add_test(test_stable_step elements/test_stable_step.cpp impact_engine)
impact_add_test(test_internal_forces elements/test_internal_forces.cpp impact_engine)
impact_add_test(test_hex8_lanes elements/test_hex8_lanes.cpp impact_engine)
impact_add_test(test_erosion elements/test_erosion.cpp impact_engine)
impact_add_test(test_rod elements/test_rod.cpp impact_engine)
impact_add_test(test_run run/test_run.cpp impact_engine)
impact_add_test(test_checkpoint run/test_checkpoint.cpp impact_engine nlohmann_json::nlohmann_json)
impact_add_test(test_cli cli/test_cli.cpp impact_engine)
target_compile_definitions(test_cli PRIVATE IMPACT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  $<$<BOOL:${IMPACT_MPI}>:IMPACT_MPI>)
impact_add_test(test_exact_sum model/test_exact_sum.cpp impact_model)
impact_add_test(test_folded_sum model/test_folded_sum.cpp impact_model)
impact_add_test(test_partition ranks/test_partition.cpp impact_engine)
impact_add_test(test_exchange_plan ranks/test_exchange_plan.cpp impact_engine)
impact_add_test(test_local_model ranks/test_local_model.cpp impact_engine)
impact_add_test(test_analytic_surface geometry/test_analytic_surface.cpp impact_setup)
impact_add_test(test_boundary_conditions step/test_boundary_conditions.cpp impact_engine)
impact_add_test(test_prescribe_motion step/test_prescribe_motion.cpp impact_engine)
impact_add_test(test_contact_geometry contact/test_contact_geometry.cpp impact_engine)
impact_add_test(test_mortar contact/test_mortar.cpp impact_engine)
impact_add_test(test_contact_laws contact/test_contact_laws.cpp impact_engine)
impact_add_test(test_surface_candidates contact/test_surface_candidates.cpp impact_engine)
foreach(t test_mesh_readers test_read_gmsh test_read_vtk)
  impact_add_test(${t} mesh/${t}.cpp impact_mesh
    VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy)
  target_compile_definitions(${t} PRIVATE IMPACT_MESH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mesh/data")
endforeach()
# Frames read back by VTK's Python reader (python3-vtk9, Debian's /usr/bin/python3).
add_test(NAME test_frames_python
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output/test_frames_python.py
          $<TARGET_FILE:impact> ${PROJECT_SOURCE_DIR}/demos/bar/bar.yaml)
# The same bar as tet4 (VTK_TETRA cells) and hex8_full (cell data averaged
# over its 8 points).
add_test(NAME test_frames_python_tet4
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output/test_frames_python.py
          $<TARGET_FILE:impact> ${PROJECT_SOURCE_DIR}/demos/bar/bar.yaml tet4 600 VTK_TETRA)
add_test(NAME test_frames_python_hex8_full
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output/test_frames_python.py
          $<TARGET_FILE:impact> ${PROJECT_SOURCE_DIR}/demos/bar/bar.yaml hex8_full 100 VTK_HEXAHEDRON)
# The C++ API example of demos/ runs to completion.
add_test(NAME test_api_example COMMAND api_example)
# Includes point one way (engine/README.md): a folder includes only the
# folders below it.
add_test(NAME test_include_order
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_include_order.py ${PROJECT_SOURCE_DIR})
impact_add_test(test_allocations run/test_allocations.cpp impact_engine)
impact_add_test(test_write_outputs output/test_write_outputs.cpp impact_engine)
target_compile_definitions(test_write_outputs PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impact_add_test(test_reliability cli/test_reliability.cpp impact_engine)
target_compile_definitions(test_reliability PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACT_BINARY="$<TARGET_FILE:impact>")
add_dependencies(test_reliability impact)
# study/: the measures on a hand-made history; bad study files through
# cli_main (in process: refused before any run); a small study of the bar
# through the impact binary (its runs are child processes of it).
impact_add_test(test_measures study/test_measures.cpp impact_study)
impact_add_test(test_load_study study/test_load_study.cpp impact_engine)
target_compile_definitions(test_load_study PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impact_add_test(test_run_study study/test_run_study.cpp impact_engine)
target_compile_definitions(test_run_study PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACT_BINARY="$<TARGET_FILE:impact>")
add_dependencies(test_run_study impact)
impact_add_test(test_ranges scene/test_ranges.cpp impact_scene)
impact_add_test(test_input_checks cli/test_input_checks.cpp impact_engine)
target_compile_definitions(test_input_checks PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACT_BINARY="$<TARGET_FILE:impact>")
add_dependencies(test_input_checks impact)
# The longest under the sanitizers first (ctest -j starts by COST): 20-25 s
# each there, test_reliability had started last.
set_tests_properties(test_run test_reliability test_erosion PROPERTIES COST 200)
# ranks/ over real MPI ranks (IMPACT_MPI): mpiexec -n 2 and -n 3, with
# --oversubscribe (two cores here) and Open MPI's leave to run as root
# (CI runs as root). Its own main: MPI_Init around GoogleTest.
if(IMPACT_MPI)
  add_executable(test_halo_exchange_mpi ranks/test_halo_exchange_mpi.cpp)
  target_link_libraries(test_halo_exchange_mpi PRIVATE impact_ranks_mpi impact_engine GTest::gtest
                        impact_warnings)
  target_include_directories(test_halo_exchange_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(n 2 3)
    add_test(NAME test_halo_exchange_mpi_${n}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe ${MPIEXEC_PREFLAGS}
              $<TARGET_FILE:test_halo_exchange_mpi> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(test_halo_exchange_mpi_${n} PROPERTIES LABELS mpi PROCESSORS ${n}
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
  # mpirun -np N impact run SCENE against --threads 1 and 2 (issue 17):
  # history.csv, the frames and summary.json byte-identical
  # (ranks/compare_ranks.py). CI-sized meshes and end times; the full
  # demos give the same (engine/ranks/README.md).
  function(impact_ranks_test name scene ranks threads)
    set(sets)
    foreach(kv ${ARGN})
      list(APPEND sets --set ${kv})
    endforeach()
    add_test(NAME ranks_${name}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ranks/compare_ranks.py
              $<TARGET_FILE:impact> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/${scene}
              ${ranks} --threads-per-rank ${threads} ${sets})
    set_tests_properties(ranks_${name} PROPERTIES LABELS mpi PROCESSORS 2)
  endfunction()
  impact_ranks_test(bar_on_wall_3 demos/bar/bar.yaml 3 1)
  impact_ranks_test(taylor_bar_2x2 demos/taylor_bar/taylor_3d.yaml 2 2 bodies.0.mesh.cells.radial=4
                    bodies.0.mesh.cells.axial=30 end_time=30e-6)
  impact_ranks_test(taylor_bar_hex8_full_3 demos/taylor_bar/taylor_3d.yaml 3 1 bodies.0.element=hex8_full
                    bodies.0.mesh.cells.radial=3 bodies.0.mesh.cells.axial=20 end_time=20e-6)
  impact_ranks_test(cylinder_oblique_2 demos/cylinder_oblique.yaml 2 1 bodies.0.mesh.cells.radial=6
                    bodies.0.mesh.cells.axial=24 end_time=60e-6)
  impact_ranks_test(hertz_axisymmetric_2 demos/hertz/hertz_axisymmetric.yaml 2 1
                    bodies.0.mesh.cells.radial=20)
  impact_ranks_test(plate_quad4_2 demos/plate/plate.yaml 2 1 end_time=50e-6)
  impact_ranks_test(rubber_friction_2x2 demos/seeds/rubber_block.yaml 2 2 end_time=0.005)
  impact_ranks_test(shock_eos_2 demos/shock/plate_impact.yaml 2 1 end_time=1.5e-6)
  impact_ranks_test(block_on_block_friction_2 tests/engine/ranks/block_on_block.yaml 2 1)
  impact_ranks_test(block_on_block_friction_3x2 tests/engine/ranks/block_on_block.yaml 3 2)
  impact_ranks_test(rigid_ball_on_plate_2 demos/rigid/ball_on_plate.yaml 2 1 end_time=20e-6)
  # Penalty springs against a surface: each rank its nodes, the pair's
  # force re-summed on rank 0 in node order.
  impact_ranks_test(bar_penalty_3 demos/bar/bar.yaml 3 1 contacts.0.method=penalty)
  impact_ranks_test(rubber_friction_penalty_2 demos/seeds/rubber_block.yaml 2 1
                    contacts.0.method=penalty end_time=0.005)
  # Checkpoints per rank: the ranked run's folder resumed from its last
  # checkpoints gives the same outputs; another rank count is refused.
  add_test(NAME ranks_resume_bar_2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ranks/compare_ranks.py
            $<TARGET_FILE:impact> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/demos/bar/bar.yaml 2
            --resume --set output.checkpoint_interval=2.5e-5)
  add_test(NAME ranks_resume_block_on_block_3
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ranks/compare_ranks.py
            $<TARGET_FILE:impact> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/tests/engine/ranks/block_on_block.yaml 3
            --resume --set output.checkpoint_interval=1.5e-5)
  set_tests_properties(ranks_resume_bar_2 ranks_resume_block_on_block_3 PROPERTIES LABELS mpi
                       PROCESSORS 2)
  # SIGTERM to every rank (as mpirun forwards a user's): all stop at one
  # step with its row, frame pieces and summary.json.
  add_test(NAME ranks_interrupt_taylor_bar_3
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ranks/compare_ranks.py
            $<TARGET_FILE:impact> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/demos/taylor_bar/taylor_3d.yaml 3 --interrupt
            --set bodies.0.mesh.cells.radial=4 --set bodies.0.mesh.cells.axial=30)
  set_tests_properties(ranks_interrupt_taylor_bar_3 PROPERTIES LABELS mpi PROCESSORS 2)
  # What the first version does not divide: refused, exit 2, nothing written.
  add_test(NAME ranks_refuses_erosion
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ranks/compare_ranks.py
            $<TARGET_FILE:impact> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/demos/perforation/sphere_plate.yaml 2
            --refused "erosion (a material with erosion), which impact does not yet divide")
  set_tests_properties(ranks_refuses_erosion PROPERTIES LABELS mpi PROCESSORS 2)
endif()
