# The libFuzzer target for the case-file loader (clang only: -fsanitize=fuzzer). Configure with
# -DSEATSIM_FUZZ=ON -DSEATSIM_SANITIZE=fuzzer-no-link,address,undefined so the whole core carries
# coverage instrumentation and the sanitizers; tools/test.sh does this in build-asan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SEATSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_case_loader case_loader_fuzz.cpp)
target_link_libraries(fuzz_case_loader PRIVATE seatsim_core)
target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
