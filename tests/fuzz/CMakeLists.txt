# libFuzzer targets (clang only: the `fuzz` preset). Each links the
# sanitizers and libFuzzer's main; tests/run_tests.sh runs them for a while
# on their seed corpora (tests/fuzz/README.md).
set(fuzz_flags -fsanitize=fuzzer,address,undefined)
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE impact_scene)
foreach(format msh vtk vtu)
  add_executable(fuzz_${format} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE FUZZ_SUFFIX=".${format}")
  target_link_libraries(fuzz_${format} PRIVATE impact_mesh)
endforeach()
foreach(t fuzz_scene fuzz_msh fuzz_vtk fuzz_vtu)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${t} PRIVATE ${fuzz_flags})
  target_link_options(${t} PRIVATE ${fuzz_flags})
endforeach()
