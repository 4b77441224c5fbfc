# Benchmarks on Google Benchmark: executables that print figures; not
# registered with ctest (each file's top says how to run it).
find_package(benchmark REQUIRED)  # benchmark::benchmark (1.7, Debian's libbenchmark-dev)
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE impact_engine benchmark::benchmark impact_warnings)
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE impact_engine benchmark::benchmark impact_warnings)
target_compile_definitions(bench_contact PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(diag_stable_step diag_stable_step.cpp)
target_link_libraries(diag_stable_step PRIVATE impact_engine impact_warnings)
target_compile_definitions(diag_stable_step PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
