# CTest script (tests/CMakeLists.txt, only when MPI is found): the same
# [uq] study with `mpirun -n 2` and with one thread in one process must
# write the same files, byte for byte (issue 8: same seed → identical results
# with 2 MPI ranks). Variables: RINGSIM, MPIEXEC, DATA (tests/data), WORK.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# twin_fast on a coarser grid (6° steps, 30 nodes) with a small Saltelli design.
file(READ ${DATA}/inverse/twin_fast.toml text)
string(REPLACE "nodes = 50\n" "nodes = 30\n" text "${text}")
string(REPLACE "crank_step_deg = 3.0\n" "crank_step_deg = 6.0\n" text "${text}")
string(APPEND text "
[uq]
sampler = \"latin_hypercube\"
samples = 5
sobol_indices = true
seed = 9
bootstrap = 20

[[uq.input]]
path = \"ring.tangential_tension_N\"
distribution = \"normal\"
mean = 12
std = 1.5

[[uq.input]]
path = \"oil.kinematic_viscosity_40C_cSt\"
distribution = \"lognormal\"
mean = 60
std = 6
")
file(WRITE ${WORK}/uq_mpi.toml "${text}")

execute_process(COMMAND ${RINGSIM} uq ${WORK}/uq_mpi.toml -q --threads 1 -o ${WORK}/one
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ringsim uq --threads 1 failed: ${rc}")
endif()
# CI runs as root; OpenMPI refuses that unless told.
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
execute_process(COMMAND ${MPIEXEC} --oversubscribe -n 2 ${RINGSIM} uq ${WORK}/uq_mpi.toml -o ${WORK}/mpi
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun -n 2 ringsim uq failed: ${rc}\n${out}\n${err}")
endif()
if(NOT err MATCHES "\\[rank 1\\] sample ")
  message(FATAL_ERROR "rank 1 ran no sample:\n${err}")
endif()
foreach(f uq.json samples.csv bands.csv convergence.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/one/${f} ${WORK}/mpi/${f} RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${f} differs between 2 MPI ranks and 1 thread")
  endif()
endforeach()
file(GLOB left ${WORK}/mpi/uq.partial*)
if(left)
  message(FATAL_ERROR "checkpoints left behind: ${left}")
endif()
