find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per module folder (tests/ mirrors the modules).
file(GLOB RINGSIM_TEST_MODULES LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(module IN LISTS RINGSIM_TEST_MODULES)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module} OR module STREQUAL "data" OR module STREQUAL "common")
    continue()
  endif()
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT module_sources)
    continue()
  endif()
  set(target test_${module})
  add_executable(${target} ${module_sources} ${CMAKE_CURRENT_SOURCE_DIR}/common/test_main.cpp)
  # White-box tests may include the modules' private headers (src/<module>/*.hpp).
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE ringsim_core nlohmann_json::nlohmann_json GTest::gtest)
  target_compile_definitions(${target} PRIVATE
    RINGSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RINGSIM_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems"
    RINGSIM_CLI_PATH="$<TARGET_FILE:ringsim>")
  if(RINGSIM_CHOLMOD_INCLUDE_DIR AND RINGSIM_CHOLMOD_LIBRARY)  # white-box tests of the CHOLMOD glue
    target_include_directories(${target} PRIVATE ${RINGSIM_CHOLMOD_INCLUDE_DIR})
    target_compile_definitions(${target} PRIVATE RINGSIM_HAVE_CHOLMOD)
  endif()
  add_dependencies(${target} ringsim)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endforeach()

# `mpirun -n 2 ringsim uq` writes the files of a 1-thread run (issue 8); only
# when the top level found MPI and built ringsim with it.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME UqMpi.TwoRanksEqualOneThread
           COMMAND ${CMAKE_COMMAND} -DRINGSIM=$<TARGET_FILE:ringsim> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data -DWORK=${CMAKE_CURRENT_BINARY_DIR}/uq_mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/uq_mpi_test.cmake)
endif()

# Robustness sweep sample (issue 9, part 3): 24 random valid problems, each in
# a child process with a 30 s limit. It fails on any silent failure (NaN, an
# unbalanced row, an unclear error, a crash, a hang) and on more than 2
# reported solver errors (the whole sweep's rate and its causes are in
# docs/reliability.md; the target is < 1 %). The full sweep (300 problems)
# is the documented command there.
add_test(NAME Robustness.SweepSample
         COMMAND ringsim_robustness --count 24 --seed 1 --timeout-s 30 --max-reported 2)
set_tests_properties(Robustness.SweepSample PROPERTIES TIMEOUT 300)
