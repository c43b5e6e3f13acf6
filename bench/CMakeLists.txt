find_package(benchmark REQUIRED)
# One program with every benchmark in this folder (one file per issue's targets).
file(GLOB RINGSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ringsim_bench ${RINGSIM_BENCH_SOURCES})
target_link_libraries(ringsim_bench PRIVATE ringsim_core benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(ringsim_bench PRIVATE RINGSIM_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
