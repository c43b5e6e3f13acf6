# libFuzzer targets (RINGSIM_BUILD_FUZZERS, clang only; docs/reliability.md).
# Each takes arbitrary bytes to one of the file loaders; InputError and
# SolverError are the expected answers to bad input, anything else (a crash,
# a sanitizer report, another exception, a hang) is a finding.
set(RINGSIM_FUZZ_TARGETS fuzz_problem fuzz_csv fuzz_tables fuzz_study_sections)
foreach(target IN LISTS RINGSIM_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ringsim_core)
  target_compile_definitions(${target} PRIVATE RINGSIM_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
