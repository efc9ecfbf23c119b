# The libFuzzer target for the case-file loader (clang only: -fsanitize=fuzzer). tools/test.sh
# builds it in build-asan (-DSEATSIM_FUZZ=ON -DSEATSIM_SANITIZE=address,undefined).
# It compiles the loader itself — src/io, src/units and the case -> Model sources of src/sim —
# with libFuzzer's coverage instrumentation (fuzzer-no-link), so the fuzzer is steered by what it
# explores there, and links the modules under them (occupant, contact, ...) as the test suite
# uses them: coverage everywhere would slow the sanitizer test run many times over.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SEATSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# record and seat_outputs give validate_model the channel names; seat_coupling.cpp (the seat's
# coupling in a run, 30 s of this target's 71 s unity compile under ASan) is not reached by a load.
set(loader_srcs compile_case compile_occupant compile_restraint compile_seat compile_standard_test validate_model
                record seat_outputs)
list(TRANSFORM loader_srcs PREPEND ${PROJECT_SOURCE_DIR}/src/sim/)
list(TRANSFORM loader_srcs APPEND .cpp)
file(GLOB io_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp ${PROJECT_SOURCE_DIR}/src/units/*.cpp)
add_executable(fuzz_case_loader case_loader_fuzz.cpp ${loader_srcs} ${io_srcs})
target_include_directories(fuzz_case_loader PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(fuzz_case_loader PRIVATE seatsim_crash seatsim_occupant seatsim_dynamics seatsim_contact seatsim_seat
                                               seatsim_restraint seatsim_injury yaml-cpp nlohmann_json::nlohmann_json
                                               fmt::fmt)
# At the build's level (-O2 in `make test`), not SEATSIM_COLD_COMPILE_OPTIONS: at -O0 the
# loader's Eigen code (the occupant's compile, the seat) made each input ~25x slower (205 inputs in
# 10 s against ~470 a second), and the fuzzer runs for a fixed time, so it would explore that much less.
target_compile_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
