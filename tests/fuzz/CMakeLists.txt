# The libFuzzer target for the case-file loader (clang only: -fsanitize=fuzzer). Configure with
# -DSEATSIM_FUZZ=ON -DSEATSIM_SANITIZE=fuzzer-no-link,address,undefined so the code carries
# coverage instrumentation and the sanitizers; tools/test.sh does this in build-asan.
# It links only what parse_case + compile_model need (the case -> Model sources of src/sim and
# the modules under them), not the run, the report or the seat, so it is built first and fast.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SEATSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(loader_srcs compile_case compile_occupant compile_restraint validate_model record)
list(TRANSFORM loader_srcs PREPEND ${PROJECT_SOURCE_DIR}/src/sim/)
list(TRANSFORM loader_srcs APPEND .cpp)
add_executable(fuzz_case_loader case_loader_fuzz.cpp ${loader_srcs})
target_link_libraries(fuzz_case_loader PRIVATE seatsim_io seatsim_crash seatsim_occupant seatsim_dynamics
                                               seatsim_contact seatsim_restraint seatsim_injury)
target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
