cmake_minimum_required(VERSION 3.25)
project(seatsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEATSIM_TESTS "Build the test suite" ON)
option(SEATSIM_BENCH "Build the Google Benchmark programs" ON)
option(SEATSIM_WERROR "Treat warnings as errors" ON)
# Unity build (CMake's, batches of source files of one target compiled as one translation unit):
# most of a file's compile time here is parsing Eigen, fmt, nlohmann-json and GoogleTest, so
# batching cuts the whole build about in half (issue 11, docs/performance.md). Off: one
# translation unit per file (what an IDE or a single-file edit-compile cycle may prefer). Batches
# of 16 hold most folders whole (src/sim's 13 files, tests/sim's 11): with the test code at -O0
# the shared headers' front-end work is most of a test file's cost, and it is paid once per batch.
option(SEATSIM_UNITY "Unity build (batches of sources per translation unit)" ON)
set(SEATSIM_UNITY_BATCH 16 CACHE STRING "Source files per unity translation unit")
if(SEATSIM_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${SEATSIM_UNITY_BATCH})
endif()
# lld (Debian's lld, installed by tools/deps.sh): links the test programs, benches and the CLI in
# about half the CPU time of GNU ld and a third of its wall time here (a sanitizer test program:
# 1.5 against 0.65 s CPU, 5-7 against 2-3 s wall; issue 11). Code generation is the compiler's, so
# results are unchanged.
option(SEATSIM_LLD "Link with lld when it is installed" ON)
if(SEATSIM_LLD)
  find_program(SEATSIM_LLD_PROGRAM ld.lld)
  if(SEATSIM_LLD_PROGRAM)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
set(SEATSIM_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined (hardening issue)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# PLplot (Debian libplplot-dev; PNG output needs plplot-driver-cairo at run time): the static
# plots of `--plots png`. Through pkg-config: its CMake package also exports every binding.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SEATSIM_WERROR)
  add_compile_options(-Werror)
endif()
# AVX (x86-64 processors since 2011): the same double-precision arithmetic in the three-operand
# VEX encoding, which drops most of SSE2's register copies (the belt wrap: 8.9k -> 7.3k
# instructions a call; the whole cami-sled run 1137M -> 993M, docs/performance.md "Session 7").
# No FMA (-mavx has none, and -ffp-contract=off says so): every product and sum rounds as in the
# SSE2 build, so the example cases give the same bytes either way, but for fe-seat-example,
# whose 189-DOF seat matrices Eigen sums in 4-wide packets (peaks within 1 %). AUTO: on when
# the machine that builds can run it; a binary for other machines needs -DSEATSIM_AVX=OFF. The
# sanitizer stage of `make test` builds with it off, so the suite passes under both.
set(SEATSIM_AVX AUTO CACHE STRING "Compile with -mavx -ffp-contract=off: AUTO (when this machine has AVX), ON or OFF")
set_property(CACHE SEATSIM_AVX PROPERTY STRINGS AUTO ON OFF)
if(SEATSIM_AVX STREQUAL "AUTO")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx\") ? 0 : 1; }" SEATSIM_HOST_HAS_AVX)
  unset(CMAKE_REQUIRED_FLAGS)
  set(SEATSIM_USE_AVX ${SEATSIM_HOST_HAS_AVX})
else()
  set(SEATSIM_USE_AVX ${SEATSIM_AVX})
endif()
if(SEATSIM_USE_AVX)
  add_compile_options(-mavx -ffp-contract=off)
  set(SEATSIM_ISA "avx")
else()
  set(SEATSIM_ISA "baseline")
  # The four-wide packs (dynamics/, restraint/belt_wrap.cpp) are file-local types passed by value
  # between file-local functions, so the ABI note -Wpsabi gives without AVX concerns no interface;
  # GCC 12 reports it for a returned pack without a location, where the files' pragmas cannot
  # reach it (the clang build honours the pragmas).
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
endif()
message(STATUS "seatsim instruction set: ${SEATSIM_ISA}")
if(SEATSIM_SANITIZE)
  add_compile_options(-fsanitize=${SEATSIM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SEATSIM_SANITIZE})
endif()

# ---------------------------------------------------------------------------------------------
# One static library per folder of src/ (one mechanism family each): src/<m>/*.cpp -> seatsim_<m>.
# A folder with headers only becomes an INTERFACE library. Dependencies are declared here, in
# the order a time step needs them, so the whole graph is on one screen.
# ---------------------------------------------------------------------------------------------
function(seatsim_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(seatsim_${name} STATIC ${srcs})
    target_include_directories(seatsim_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(seatsim_${name} PUBLIC ${M_DEPS})
  else()
    add_library(seatsim_${name} INTERFACE)
    target_include_directories(seatsim_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(seatsim_${name} INTERFACE ${M_DEPS})
  endif()
  set_property(GLOBAL APPEND PROPERTY SEATSIM_MODULES seatsim_${name})
endfunction()

configure_file(src/version.hpp.in ${PROJECT_BINARY_DIR}/generated/version.hpp @ONLY)

seatsim_module(math      DEPS Eigen3::Eigen)
seatsim_module(units     DEPS fmt::fmt)
seatsim_module(crash     DEPS seatsim_math)
seatsim_module(dynamics  DEPS seatsim_math)
seatsim_module(occupant  DEPS seatsim_dynamics)
seatsim_module(integrate DEPS seatsim_math)
seatsim_module(contact   DEPS seatsim_math)
seatsim_module(restraint DEPS seatsim_contact seatsim_math)
seatsim_module(seat      DEPS seatsim_math)
seatsim_module(injury    DEPS seatsim_math nlohmann_json::nlohmann_json fmt::fmt)
seatsim_module(report    DEPS seatsim_io seatsim_injury nlohmann_json::nlohmann_json fmt::fmt PkgConfig::PLPLOT)
seatsim_module(io        DEPS seatsim_units seatsim_math yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
seatsim_module(compare   DEPS seatsim_injury nlohmann_json::nlohmann_json fmt::fmt)
seatsim_module(sim       DEPS seatsim_io seatsim_crash seatsim_occupant seatsim_dynamics seatsim_integrate
                              seatsim_contact seatsim_restraint seatsim_seat seatsim_injury seatsim_report)
target_include_directories(seatsim_io PUBLIC ${PROJECT_BINARY_DIR}/generated)
include(src/sweep/sweep.cmake)  # seatsim_module(sweep ...) with MPI

# seatsim_core: all physics and I/O in one target for the CLI, the tests and the benches.
get_property(_mods GLOBAL PROPERTY SEATSIM_MODULES)
# For developing one part while others are mid-edit: -DSEATSIM_CORE_MODULES="math;units;io"
# restricts seatsim_core to those modules (never set in `make`).
set(SEATSIM_CORE_MODULES "" CACHE STRING "Restrict seatsim_core to these modules (development only)")
if(SEATSIM_CORE_MODULES)
  list(TRANSFORM SEATSIM_CORE_MODULES PREPEND seatsim_ OUTPUT_VARIABLE _mods)
endif()
add_library(seatsim_core INTERFACE)
target_link_libraries(seatsim_core INTERFACE ${_mods} Threads::Threads)

file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
if(SEATSIM_CORE_MODULES)
  # Development builds of a subset leave out the commands of the modules not in it.
  foreach(pair "injury:injury" "check:injury" "report:report")
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 cmd)
    list(GET pair 1 mod)
    if(NOT mod IN_LIST SEATSIM_CORE_MODULES)
      list(REMOVE_ITEM cli_srcs ${PROJECT_SOURCE_DIR}/src/cli/${cmd}.cpp)
    endif()
  endforeach()
endif()
add_executable(seatsim ${cli_srcs})
# The processor check runs before any other code of the program (a constructor), so it must not
# be compiled for AVX itself, nor batched with files that are.
set_source_files_properties(src/cli/cpu_check.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(SEATSIM_USE_AVX)
  set_source_files_properties(src/cli/cpu_check.cpp PROPERTIES COMPILE_OPTIONS -mno-avx)
endif()
target_link_libraries(seatsim PRIVATE seatsim_core CLI11::CLI11)
target_compile_definitions(seatsim PRIVATE SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# PLplot and OpenMPI on demand (issue 8, start-up): their shared libraries cost about 8 ms of
# loading for every command (`seatsim run` included), so the CLI does not link them. Their users,
# `--plots png` and `sweep --mpi`, load them from two modules beside the executable
# (src/cli/plugins/, opened by src/cli/plugins.cpp), which resolve the rest of seatsim from the
# executable (ENABLE_EXPORTS). The PLplot and MPI sources are kept out of their folders' unity
# batches so the static libraries hold them as separate members that the CLI never pulls in
# (--as-needed then drops the libraries); the tests still link them statically via seatsim_core.
set_source_files_properties(src/report/png_plot.cpp src/report/png_plots.cpp src/sweep/mpi_sweep.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(seatsim PROPERTIES ENABLE_EXPORTS ON)
target_link_options(seatsim PRIVATE -Wl,--as-needed)
target_link_libraries(seatsim PRIVATE ${CMAKE_DL_LIBS})
function(seatsim_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;DEPS" ${ARGN})
  add_library(seatsim_${name}_module MODULE ${P_SOURCES})
  set_target_properties(seatsim_${name}_module PROPERTIES PREFIX "" OUTPUT_NAME seatsim_${name} UNITY_BUILD OFF)
  target_include_directories(seatsim_${name}_module PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(seatsim_${name}_module PRIVATE ${P_DEPS})
  target_compile_options(seatsim_${name}_module PRIVATE ${SEATSIM_COLD_COMPILE_OPTIONS})
  add_dependencies(seatsim seatsim_${name}_module)  # building the CLI builds what it loads
endfunction()
if(TARGET seatsim_report AND "seatsim_report" IN_LIST _mods)
  seatsim_plugin(png SOURCES src/cli/plugins/png_plugin.cpp src/report/png_plot.cpp src/report/png_plots.cpp
                 DEPS PkgConfig::PLPLOT Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
endif()
if(TARGET seatsim_sweep AND "seatsim_sweep" IN_LIST _mods)
  seatsim_plugin(mpi SOURCES src/cli/plugins/mpi_plugin.cpp src/sweep/mpi_sweep.cpp
                 DEPS MPI::MPI_CXX Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
endif()

# Extra compile options for the code that runs before and after a simulation, never in its time
# step: case loading and output files (io), the report (report), the sweep driver (sweep) and the
# CLI. The sanitizer build of `make test` sets -O0 (tools/test.sh): clang's optimiser is most of
# their compile time there (report 24 -> 10 s CPU, sweep 33 -> 21 s) and their run time in the
# suite is small beside the simulations, which keep the build's level. Empty by default.
# The CLI itself (argument parsing, printing, dispatch to the modules) at -O1 in every build: it
# does no numerical work, and its unity file, mostly CLI11, nlohmann-json and fmt templates, took
# 41.6 s user CPU at GCC's -O3 against 27.3 s at -O1 (25.3 at -O0; same machine, back to back).
target_compile_options(seatsim PRIVATE -O1)
set(SEATSIM_COLD_COMPILE_OPTIONS "" CACHE STRING "Extra compile options for io, report, sweep and the CLI")
foreach(target seatsim_io seatsim_report seatsim_sweep seatsim)
  target_compile_options(${target} PRIVATE ${SEATSIM_COLD_COMPILE_OPTIONS})
endforeach()

add_subdirectory(web)  # report front end: bundled at build time into seatsim_report

if(SEATSIM_TESTS)
  enable_testing()
  # The case-loader fuzzer (issue 11), in the sanitizer build of `make test` (tools/test.sh). Added
  # before tests/ so that Ninja, which starts the ready commands in the order of its manifest,
  # starts the fuzzer's compile as soon as the modules it links are built: added from tests/, it
  # came last and compiled alone on one core for the last 75 s of the sanitizer build.
  option(SEATSIM_FUZZ "Build the libFuzzer target tests/fuzz (clang)" OFF)
  if(SEATSIM_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
  add_subdirectory(tests)
endif()
if(SEATSIM_BENCH)
  add_subdirectory(bench)
endif()
