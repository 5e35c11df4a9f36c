cmake_minimum_required(VERSION 3.25)
project(grainlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRAINLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRAINLAB_WERROR "Treat warnings as errors" ON)
option(GRAINLAB_BUILD_BENCH "Build the benchmarks" ON)
option(GRAINLAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang; tools/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRAINLAB_WERROR)
  add_compile_options(-Werror)
endif()
if(GRAINLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12's flow analysis under the sanitizers reports moves of std::variant members as
  # "maybe uninitialized" (false positives); the Release build keeps the warning as an error.
  add_compile_options(-Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRAINLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRAINLAB_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # Everything is instrumented for coverage and checked by ASan and UBSan; only the fuzz
  # targets link libFuzzer itself (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  # The sanitizers' checks keep clang from vectorising the loops marked for it
  # (engine/contact_batch.hpp); that costs speed here, and is no fault of the code.
  add_compile_options(-Wno-pass-failed)
  add_link_options(-fsanitize=address,undefined)
endif()
# No -ffast-math: the energy ledger relies on IEEE round-off behaviour. -fno-math-errno only
# lets std::sqrt compile to the bare instruction (no errno call on a negative argument); the
# results are the same IEEE values. -fno-trapping-math lets the compiler compute both sides
# of a select (the batched contact law runs in SIMD lanes, engine/contact_batch.hpp); it
# changes no value, only whether a division by zero on the side not taken could trap, and
# grainlab enables no floating-point traps. -ffp-contract=off: a product is rounded before
# it is added (no FMA, whose single rounding would change the bits with the instruction set;
# GCC fuses in C++ even in ISO mode when the target has FMA).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-fno-math-errno -fno-trapping-math -ffp-contract=off)
include(cmake/TargetArch.cmake)

# Shared-memory parallelism over particles and contacts. Results do not depend on the number
# of threads (see docs/ARCHITECTURE.md, Determinism).
option(GRAINLAB_OPENMP "Build the engine with OpenMP" ON)
if(GRAINLAB_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
else()
  add_compile_options(-Wno-unknown-pragmas)  # the omp pragmas then simply do nothing
endif()

find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# grainlab calibrate: NLopt's derivative-free local optimisers (Debian libnlopt-cxx-dev).
find_package(NLopt REQUIRED)
# `mpirun -np R grainlab run`: the pair loop split over ranks (docs/parallel-runs.md), with
# Debian's OpenMPI (libopenmpi-dev) when it is there; without it the build is the same but
# for that.
option(GRAINLAB_MPI "Build with MPI when it is found" ON)
if(GRAINLAB_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

file(GLOB_RECURSE GRAINLAB_SOURCES CONFIGURE_DEPENDS src/grainlab/*.cpp)
add_library(grainlab_core STATIC ${GRAINLAB_SOURCES})
target_include_directories(grainlab_core PUBLIC src)
target_compile_definitions(grainlab_core PUBLIC GRAINLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(grainlab_core PUBLIC fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      NLopt::nlopt)
if(GRAINLAB_OPENMP)
  target_link_libraries(grainlab_core PUBLIC OpenMP::OpenMP_CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(grainlab_core PUBLIC MPI::MPI_CXX)
  set_property(SOURCE src/grainlab/parallel/rank_team.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               GRAINLAB_WITH_MPI)
endif()

add_executable(grainlab apps/grainlab/main.cpp)
target_link_libraries(grainlab PRIVATE grainlab_core CLI11::CLI11)

# `grainlab report` runs share/grainlab/report.py (matplotlib) with the system Python: from
# PREFIX/share/grainlab when installed, else from this source tree.
include(GNUInstallDirs)
set(GRAINLAB_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with matplotlib, for grainlab report")
set_source_files_properties(src/grainlab/report/report_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRAINLAB_REPORT_SCRIPT_SOURCE=\"${CMAKE_SOURCE_DIR}/share/grainlab/report.py\";GRAINLAB_REPORT_SCRIPT_INSTALLED=\"${CMAKE_INSTALL_DATADIR}/grainlab/report.py\";GRAINLAB_PYTHON=\"${GRAINLAB_PYTHON}\"")
install(TARGETS grainlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS share/grainlab/report.py DESTINATION ${CMAKE_INSTALL_DATADIR}/grainlab)
install(FILES share/grainlab/report_runs.py share/grainlab/report_critical_state.py
              share/grainlab/report_roses.py share/grainlab/report_tables.py
              share/grainlab/report_campaign.py share/grainlab/report_calibration.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/grainlab)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(suite unit verification)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/${suite}/*.cpp)
  if(TEST_SOURCES)
    add_executable(grainlab_${suite}_tests ${TEST_SOURCES})
    target_include_directories(grainlab_${suite}_tests PRIVATE tests)
    target_link_libraries(grainlab_${suite}_tests PRIVATE grainlab_core GTest::gtest_main)
    target_compile_definitions(grainlab_${suite}_tests PRIVATE
      GRAINLAB_BINARY="$<TARGET_FILE:grainlab>"
      GRAINLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_dependencies(grainlab_${suite}_tests grainlab)
    gtest_discover_tests(grainlab_${suite}_tests PROPERTIES LABELS ${suite} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
# The set-up scripts' own checks (stubbed package tools; nothing is installed).
add_test(NAME tools.setup_packages COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/setup_packages_test.sh)
set_tests_properties(tools.setup_packages PROPERTIES LABELS tools)
add_test(NAME tools.slurm_campaign
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/slurm_campaign_test.sh $<TARGET_FILE:grainlab>)
set_tests_properties(tools.slurm_campaign PROPERTIES LABELS tools SKIP_RETURN_CODE 77 TIMEOUT 300)
# mpirun -np 1, 2, 3 give the same files as one process (docs/parallel-runs.md).
if(MPI_CXX_FOUND)
  add_test(NAME tools.mpi_runs
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/mpi_runs_test.sh $<TARGET_FILE:grainlab>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(tools.mpi_runs PROPERTIES LABELS tools SKIP_RETURN_CODE 77 TIMEOUT 600
                       RUN_SERIAL TRUE)
endif()

if(GRAINLAB_BUILD_BENCH)
  # bench/*_bench.cpp are the benchmark programs; the other sources (packing readers, tiling,
  # prepared assemblies) form a library that the tests under tests/bench also use.
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  set(BENCH_MAINS ${BENCH_SOURCES})
  list(FILTER BENCH_MAINS INCLUDE REGEX "_bench\\.cpp$")
  list(FILTER BENCH_SOURCES EXCLUDE REGEX "_bench\\.cpp$")
  if(BENCH_MAINS)
    add_library(grainlab_bench_support STATIC ${BENCH_SOURCES})
    target_include_directories(grainlab_bench_support PUBLIC bench)
    target_link_libraries(grainlab_bench_support PUBLIC grainlab_core)
    add_executable(grainlab_bench ${BENCH_MAINS})
    target_link_libraries(grainlab_bench PRIVATE grainlab_bench_support)
    file(GLOB BENCH_TEST_SOURCES CONFIGURE_DEPENDS tests/bench/*.cpp)
    if(BENCH_TEST_SOURCES)
      add_executable(grainlab_bench_tests ${BENCH_TEST_SOURCES})
      target_include_directories(grainlab_bench_tests PRIVATE tests)
      target_link_libraries(grainlab_bench_tests PRIVATE grainlab_bench_support GTest::gtest_main)
      gtest_discover_tests(grainlab_bench_tests PROPERTIES LABELS bench DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endif()

if(GRAINLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
