find_package(benchmark REQUIRED)
add_executable(ringsim_bench cycle_bench.cpp reynolds_bench.cpp optimise_bench.cpp calibration_bench.cpp section_bench.cpp)
target_link_libraries(ringsim_bench PRIVATE ringsim_core benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(ringsim_bench PRIVATE RINGSIM_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
