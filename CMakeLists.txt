cmake_minimum_required(VERSION 3.22)
project(ringsim VERSION 0.1.0 LANGUAGES CXX)

option(RINGSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RINGSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)
# Sanitizers: a list of -fsanitize= names, e.g. "address;undefined" (ON is
# that pair, OFF or "" none). LeakSanitizer comes with ASan on Linux. Any
# finding aborts the process (-fno-sanitize-recover), so a test fails on it.
set(RINGSIM_SANITIZE "OFF" CACHE STRING "Sanitizers to build with: a list such as address;undefined (ON = both, OFF = none)")
option(RINGSIM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Dependencies: Debian packages only, no downloads (see README).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
# Boost.Random's sobol (header-only) for the UQ studies' Sobol' points.
find_package(Boost 1.74 REQUIRED)
# NLopt (design optimisation): Debian ships a C config (NLopt::nlopt) and a
# C++ one (NLopt::nlopt_cxx, folder cmake/nlopt_cxx) with the same file name;
# link exactly one, the C++ one when present (DESIGN.md).
find_package(NLopt 2.7 QUIET CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
if(TARGET NLopt::nlopt_cxx)
  set(RINGSIM_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  find_package(NLopt 2.7 REQUIRED CONFIG)
  set(RINGSIM_NLOPT_TARGET NLopt::nlopt)
endif()

# Compile options shared by every target of the project (no global flags).
add_library(ringsim_warnings INTERFACE)
target_compile_features(ringsim_warnings INTERFACE cxx_std_20)
target_compile_options(ringsim_warnings INTERFACE -Wall -Wextra -Wpedantic)
include(cmake/sanitizers.cmake)

# The library: one source folder per module (src/ mirrors include/ringsim/).
file(GLOB_RECURSE RINGSIM_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/common/*.cpp
  ${PROJECT_SOURCE_DIR}/src/engine/*.cpp
  ${PROJECT_SOURCE_DIR}/src/lubricant/*.cpp
  ${PROJECT_SOURCE_DIR}/src/contact/*.cpp
  ${PROJECT_SOURCE_DIR}/src/film/*.cpp
  ${PROJECT_SOURCE_DIR}/src/reynolds/*.cpp
  ${PROJECT_SOURCE_DIR}/src/cycle/*.cpp
  ${PROJECT_SOURCE_DIR}/src/section/*.cpp
  ${PROJECT_SOURCE_DIR}/src/ring/*.cpp
  ${PROJECT_SOURCE_DIR}/src/io/*.cpp
  ${PROJECT_SOURCE_DIR}/src/inverse/*.cpp)
add_library(ringsim_core ${RINGSIM_CORE_SOURCES})
target_include_directories(ringsim_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(ringsim_core
  PUBLIC Eigen3::Eigen ringsim_warnings
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Ceres::ceres ${RINGSIM_NLOPT_TARGET}
          Boost::headers)

# CHOLMOD (Debian libsuitesparse-dev, which Ceres already pulls in) for the
# cross-section FE's sparse solve; without it the section module falls back
# to Eigen's SimplicialLDLT (same answers, slower on large meshes).
find_path(RINGSIM_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(RINGSIM_CHOLMOD_LIBRARY cholmod)
if(RINGSIM_CHOLMOD_INCLUDE_DIR AND RINGSIM_CHOLMOD_LIBRARY)
  target_include_directories(ringsim_core PRIVATE ${RINGSIM_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(ringsim_core PRIVATE ${RINGSIM_CHOLMOD_LIBRARY})
  target_compile_definitions(ringsim_core PRIVATE RINGSIM_HAVE_CHOLMOD)
endif()

# The command-line program: a thin user of the library.
file(GLOB RINGSIM_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(ringsim ${RINGSIM_CLI_SOURCES})
target_link_libraries(ringsim PRIVATE ringsim_core CLI11::CLI11 nlohmann_json::nlohmann_json)
# `ringsim study` draws its figures with tools/plot_study.py from this tree.
target_compile_definitions(ringsim PRIVATE RINGSIM_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# MPI (optional): `mpirun -n N ringsim uq …` splits the runs across ranks
# (src/cli/uq_ranks.cpp); without it the program is the same, one process.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(ringsim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ringsim PRIVATE RINGSIM_HAVE_MPI)
endif()

# The robustness sweep (issue 9, docs/reliability.md): random valid problems,
# each cycle in a child process under a time limit. A sample runs in ctest.
add_executable(ringsim_robustness tools/robustness/robustness_sweep.cpp)
target_link_libraries(ringsim_robustness PRIVATE ringsim_core)
target_compile_definitions(ringsim_robustness PRIVATE RINGSIM_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/problems")

if(RINGSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RINGSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(RINGSIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
