find_package(GTest REQUIRED)
include(GoogleTest)

# tests/<folder>/*.cpp -> test_<folder>, one gtest program per source folder (plus physics/ and
# regression/), each linked against the whole core so a test may use any module it needs.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT name STREQUAL "fuzz")  # fuzz/: the libFuzzer target, below
    file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(srcs)
      add_executable(test_${name} ${srcs})
      # The unity build (SEATSIM_UNITY) batches a folder's test files; the two files that replace
      # the global allocation functions stay translation units of their own (GCC checks new/delete
      # pairs across what it can see inline, and a replacement belongs alone anyway).
      set_source_files_properties(${dir}/no_allocation_test.cpp ${dir}/counting_allocator.cpp
        TARGET_DIRECTORY test_${name} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
      target_link_libraries(test_${name} PRIVATE seatsim_core GTest::gtest GTest::gtest_main)
      target_compile_definitions(test_${name} PRIVATE
        SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEATSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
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

# The case-loader fuzzer (issue 11), in the sanitizer build of `make test` (tools/test.sh).
option(SEATSIM_FUZZ "Build the libFuzzer target tests/fuzz (clang)" OFF)
if(SEATSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
