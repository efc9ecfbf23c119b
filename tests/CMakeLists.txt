find_package(GTest REQUIRED)
include(GoogleTest)

# Extra compile options for the test programs' own sources (not the modules they test), -O0 by
# default in every build: a test file is mostly GoogleTest and Eigen template code that the
# optimiser spends about half its compile time on (GCC -O3 against -O0, tests/cli: 22 against 11 s
# CPU; clang's sanitizer build alike), while these folders' tests spend their run time in the
# modules, which keep the build's level (-O3 in Release). The folders in numeric_test_folders
# compute their independent answers with heavy numerics in the test code itself (RK4 of the model,
# brute-force sampling, second formulations): at -O0 they would run several times longer, so they
# keep the build's level (issue 11, docs/performance.md). -DSEATSIM_TEST_COMPILE_OPTIONS= (empty)
# compiles every test at the build's level.
set(SEATSIM_TEST_COMPILE_OPTIONS "-O0" CACHE STRING "Extra compile options for test sources (default -O0)")
set(numeric_test_folders contact crash dynamics occupant sim)
# crash: the aircraft-motion tests check the fast path against an RK4 loop of their own, 20 000
# points a run: 30 s of the sanitizer stage at -O0, 4 s in Release.

# Precompiled headers for the test programs (issue 11): GoogleTest, Eigen, nlohmann-json, fmt and
# the standard headers the tests use, parsed once per build instead of once per test program.
# Two hosts, one per set of flags, because a PCH is only valid for the flags it was made with
# (-O0 defines no __OPTIMIZE__): test_pch (SEATSIM_TEST_COMPILE_OPTIONS) and test_pch_numeric (the
# build's level). On by default with clang (both build folders of `make test`): tests/io's unity
# file at -O0 took 2.1-2.5 s user CPU with it against 5.6-5.9 s without, the PCH itself 5.1 s.
# Off by default with GCC: there it saved ~2 s a test file but a PCH took ~25 s to make (189 MB),
# no gain over the ~17 test programs; and GCC 12 -O3 then raised a false -Warray-bounds in
# tests/sim (std::string operator+ inlined differently). Keep includes honest: a test file that
# leans on a header only the PCH brings in still builds in `make test` (both folders use the
# PCH), but fails in a GCC build or with -DSEATSIM_PCH=OFF.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(_pch_default ON)
else()
  set(_pch_default OFF)
endif()
option(SEATSIM_PCH "Precompiled headers for the test programs" ${_pch_default})
set(test_pch_headers <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <fmt/format.h>
                     <algorithm> <array> <cmath> <filesystem> <fstream> <map> <optional> <random> <set>
                     <sstream> <string> <string_view> <vector>)
if(SEATSIM_PCH)
  foreach(host test_pch test_pch_numeric)
    add_library(${host} OBJECT pch_host.cpp)
    target_link_libraries(${host} PRIVATE seatsim_core GTest::gtest)
    target_compile_definitions(${host} PRIVATE
      SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEATSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
    target_precompile_headers(${host} PRIVATE ${test_pch_headers})
  endforeach()
  target_compile_options(test_pch PRIVATE ${SEATSIM_TEST_COMPILE_OPTIONS})
endif()

# tests/<folder>/*.cpp -> test_<folder>, one gtest program per source folder (plus physics/ and
# regression/), each linked against the whole core so a test may use any module it needs.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
# The programs that take longest to compile first: Ninja starts ready jobs in the order the
# targets are defined, and with tests/sim last (37-41 s) each build of `make test` ended on one
# core for ~20 s.
foreach(slow sim dynamics integrate)
  list(REMOVE_ITEM test_dirs ${CMAKE_CURRENT_SOURCE_DIR}/${slow})
endforeach()
list(PREPEND test_dirs ${CMAKE_CURRENT_SOURCE_DIR}/sim ${CMAKE_CURRENT_SOURCE_DIR}/dynamics ${CMAKE_CURRENT_SOURCE_DIR}/integrate)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  # fuzz/: the libFuzzer target, below. reference/ reruns the example cases end to end against
  # stored figures of the Release build: not built under the sanitizers (the cases' code paths are
  # the other folders' tests, and the stored figures are the optimised build's round-off).
  if(IS_DIRECTORY ${dir} AND NOT name STREQUAL "fuzz" AND NOT (SEATSIM_SANITIZE AND name STREQUAL "reference"))
    file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(srcs)
      # The two files that replace the global allocation functions are an object library of their
      # own: translation units of their own (GCC checks new/delete pairs across what it can see
      # inline, and a replacement belongs alone anyway, so outside the unity batches), at the
      # build's own level without SEATSIM_TEST_COMPILE_OPTIONS (a malloc replacement at -O0 calls
      # the out-of-line, instrumented std::atomic code before the sanitizer runtime is up).
      set(alloc_srcs ${srcs})
      list(FILTER alloc_srcs INCLUDE REGEX "/(no_allocation_test|counting_allocator)\\.cpp$")
      list(FILTER srcs EXCLUDE REGEX "/(no_allocation_test|counting_allocator)\\.cpp$")
      add_executable(test_${name} ${srcs})
      set(parts test_${name})
      if(alloc_srcs)
        add_library(test_${name}_allocation OBJECT ${alloc_srcs})
        set_target_properties(test_${name}_allocation PROPERTIES UNITY_BUILD OFF)
        target_link_libraries(test_${name}_allocation PRIVATE seatsim_core GTest::gtest)
        target_link_libraries(test_${name} PRIVATE test_${name}_allocation)
        list(APPEND parts test_${name}_allocation)
      endif()
      target_link_libraries(test_${name} PRIVATE seatsim_core GTest::gtest GTest::gtest_main)
      if(NOT name IN_LIST numeric_test_folders)
        target_compile_options(test_${name} PRIVATE ${SEATSIM_TEST_COMPILE_OPTIONS})
        set(pch_host test_pch)
      else()
        set(pch_host test_pch_numeric)
      endif()
      if(SEATSIM_PCH)
        target_precompile_headers(test_${name} REUSE_FROM ${pch_host})
      endif()
      foreach(part ${parts})
        target_compile_definitions(${part} PRIVATE
          SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEATSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
      endforeach()
      if(name STREQUAL "cli")
        add_dependencies(test_${name} seatsim)
      endif()
      gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
    endif()
  endif()
endforeach()

# The PNG plot test decodes the images with libpng (Debian libpng-dev), independently of PLplot.
if(TARGET test_report)
  find_package(PNG REQUIRED)
  target_link_libraries(test_report PRIVATE PNG::PNG)
endif()

# The case-loader fuzzer: tests/fuzz, added from the top-level CMakeLists.txt (SEATSIM_FUZZ).
