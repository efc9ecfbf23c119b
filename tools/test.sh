#!/usr/bin/env bash
# `make test`: the whole suite in stages, each one's wall time printed at the end (issue 11).
#   deps        tools/deps.sh (Debian and npm packages)
#   build       Release build in $BUILD (default build/) with clang: the default targets (the benches
#               are not among them: bench/CMakeLists.txt); the test
#               programs' own code at -O0 but for the numeric folders (tests/CMakeLists.txt); lld links
#   tests       ctest in $BUILD
#   asan-build  clang build in $ASAN_BUILD (default build-asan/) of seatsim_core, the CLI, the test
#               programs and the case-loader fuzzer, with AddressSanitizer and
#               UndefinedBehaviorSanitizer (-fno-sanitize-recover: the first report fails): the
#               modules at -O2, the test programs' own code at -O0 (tests/CMakeLists.txt)
#   asan-tests+fuzz  the ctest suite on those binaries, and beside it (one process, one core)
#               fuzz_case_loader for a fixed $FUZZ_SECONDS (60) on a copy of tests/fuzz/corpus/ and
#               tests/cli/bad_cases/ in $ASAN_BUILD/fuzz-corpus; a finding fails the stage.
#               Left out of the sanitizer run: the headless-browser test (it exercises JavaScript,
#               not C++), the regression references (not built: they rerun the example cases end
#               to end against the Release build's figures), the longest physics runs and two CLI repeats of a run
#               (asan_long_tests below), whose code paths shorter tests cover under the sanitizers.
# SEATSIM_SANITIZERS=0 skips the three sanitizer stages (a quick local run; CI never sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
ASAN_BUILD=${ASAN_BUILD:-build-asan}
JOBS=${JOBS:-$(nproc)}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
CMAKE_FLAGS=${CMAKE_FLAGS:-}

names=()
times=()
report() {
  echo
  echo "== make test: stage times (wall)"
  local total=0
  for i in "${!names[@]}"; do
    printf '   %-16s %7.1f s\n' "${names[$i]}" "${times[$i]}"
    total=$(awk -v a="$total" -v b="${times[$i]}" 'BEGIN { print a + b }')
  done
  printf '   %-16s %7.1f s\n' total "$total"
}
trap report EXIT

stage() {
  local name=$1
  shift
  echo "== stage $name: $*"
  local t0 t1
  t0=$(date +%s.%N)
  local rc=0
  "$@" || rc=$?
  t1=$(date +%s.%N)
  names+=("$name")
  times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')")
  if ((rc != 0)); then
    echo "== stage $name FAILED (exit $rc)"
    exit "$rc"
  fi
}

# Ninja for a new build folder (faster no-op and parallel scheduling); an existing folder keeps
# the generator it was configured with (CMake refuses to switch).
generator() {
  if [[ ! -f "$1/CMakeCache.txt" ]] && command -v ninja >/dev/null 2>&1; then echo "-G Ninja"; fi
}

# The Release build uses clang too, in a new folder (an existing one keeps its compiler): on this
# code clang takes 0.71x GCC 12's CPU time (five of the largest files compiled by both at the same
# time; the test programs share precompiled headers with clang, tests/CMakeLists.txt), and the 11
# example cases give the same bytes as GCC's build (no FMA, the same libm; callgrind on
# cami-sled: 309.2M against 311.1M instructions). docs/performance.md, "Session 11". GCC still
# builds the project (-DCMAKE_CXX_COMPILER=g++); CI no longer does.
release_compiler() {
  if [[ ! -f "$1/CMakeCache.txt" ]] && command -v clang++ >/dev/null 2>&1; then echo "-DCMAKE_CXX_COMPILER=clang++"; fi
}

configure_and_build() {
  # shellcheck disable=SC2046,SC2086
  cmake -S . -B "$BUILD" $(generator "$BUILD") $(release_compiler "$BUILD") -DCMAKE_BUILD_TYPE=Release $CMAKE_FLAGS
  cmake --build "$BUILD" -j "$JOBS"
}

asan_build() {
  # -O2 for the modules: clang compiles them at -O2 in about the time of -O1 here, and the
  # sanitized suite runs about a third faster (Eigen's small fixed-size code needs the inliner);
  # -O2 keeps ASan reports exact. The test programs' own code at -O0 (SEATSIM_TEST_COMPILE_OPTIONS;
  # tests/CMakeLists.txt names the folders that keep -O2). Line tables give reports file:line at
  # little cost. The fuzz target adds libFuzzer's coverage to the loader sources it compiles itself
  # (tests/fuzz/CMakeLists.txt). The modules that never run in a time step (io, report, sweep, the
  # CLI) at -O0 (SEATSIM_COLD_COMPILE_OPTIONS, CMakeLists.txt), and so is the fuzzer's loader.
  # The test programs share precompiled headers (SEATSIM_PCH, on with clang: tests/CMakeLists.txt).
  # Executables linked -no-pie: a sanitizer test program carried ~210 000 dynamic relocations
  # (ASan's global metadata, vtables) that the loader applied at every start, against ~5 600
  # non-PIE, and the suite starts ~450 test processes and ~150 seatsim runs here.
  # Built for the baseline x86-64 instruction set (SEATSIM_AVX=OFF, CMakeLists.txt) while the
  # Release stage builds for AVX where the machine has it: the suite then passes under both.
  # shellcheck disable=SC2046
  cmake -S . -B "$ASAN_BUILD" $(generator "$ASAN_BUILD") -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELEASE="-O2 -gline-tables-only" \
    -DSEATSIM_TEST_COMPILE_OPTIONS=-O0 -DSEATSIM_COLD_COMPILE_OPTIONS=-O0 \
    -DSEATSIM_SANITIZE=address,undefined -DSEATSIM_FUZZ=ON -DSEATSIM_BENCH=OFF \
    -DCMAKE_EXE_LINKER_FLAGS=-no-pie -DSEATSIM_AVX=OFF
  cmake --build "$ASAN_BUILD" -j "$JOBS"
}

sanitizer_env() {
  export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/tools/lsan-suppressions.txt:print_suppressions=0"
}

# The longest physics runs, 25-90 s each under the sanitizers against 1-5 s in Release (they
# integrate for long at tight tolerances, or settle by forward Euler over up to 200 000
# evaluations); the same code runs under the sanitizers in shorter tests (LoadIncrementCoupling and
# the weak seat's collapse; the other joint-override tests; the other finite-element seat tests;
# the other SlideLaw and the belted-sled tests; cami-sled itself in the CLI tests, for the
# convergence test's three runs of it). They run in the Release stage.
# Also left to the Release stage, for the same reason: the two CLI tests that only repeat a
# cami-sled run the sanitizers already see in Cli.RunWritesTheFourFilesAndQuietPrintsOnlyTheSummary
# (byte-identical outputs of two runs; show's settled position against a run's, the settle itself
# being Cli.ShowPrintsTheExpandedCaseThatParsesBack's), 22 and 13 s there; and the submarining
# probe's seven runs of its case (the same belt-sliding code as the belted-sled tests).
asan_long_tests='SubmariningProbe\.|Cli\.SameCaseGivesByteIdenticalOutputs|Cli\.ShowPrintsTheSettledInitialPositionOfTheRun|Convergence\.|YieldingSeatCoupling\.|OccupantOverrides\.JointLimitOverrideMovesWhereThePendulumHitsItsStop|FiniteElementSeat\.FloorCarriesTheRestingOccupantsPanLoad|SlideLaw\.FrictionlessBeltSettlesOnTheLeastLengthPlane'

# Each ctest's status is kept explicitly: the stage runs this function on the left of `||`, where
# bash ignores `set -e`, so a failing first ctest would otherwise be masked by a passing second one
# (it was, once: 16 report tests failing under clang went unnoticed in a passing stage).
asan_tests() {
  sanitizer_env
  local mpi_test='SameSweepCsvForOneTwoThreadsAndThreeMpiRanks' rc=0
  (cd "$ASAN_BUILD" && ctest --output-on-failure -j "$JOBS" \
    -E "^report\\.BrowserShowsRunData\$|$asan_long_tests|$mpi_test") || rc=$?
  # OpenMPI's run-time plugins (dlopen'ed, so LeakSanitizer cannot name them in a suppression)
  # leave allocations at exit: the MPI sweep test runs with leak detection off, address and
  # undefined-behaviour checks on.
  (cd "$ASAN_BUILD" && ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 ctest --output-on-failure -R "$mpi_test") || rc=$?
  return "$rc"
}

fuzz() {
  sanitizer_env
  local corpus="$ASAN_BUILD/fuzz-corpus" findings="$ASAN_BUILD/fuzz-findings"
  rm -rf "$corpus" "$findings"
  mkdir -p "$corpus" "$findings"
  cp tests/fuzz/corpus/* tests/cli/bad_cases/* "$corpus"/
  # One process, fixed wall time; an input may take at most 10 s (a hang is a finding too).
  if ! "$ASAN_BUILD/tests/fuzz/fuzz_case_loader" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus"; then
    echo "fuzz: finding(s) in $findings/: fix the bug, then add the input to tests/fuzz/regressions/"
    return 1
  fi
}

# The fuzzer runs beside the sanitizer tests: it is one process for a fixed wall time, so alone
# it would leave the second core idle for a minute.
asan_tests_and_fuzz() {
  local log="$ASAN_BUILD/fuzz.log" rc=0 fuzz_rc=0
  fuzz >"$log" 2>&1 &
  local pid=$!
  asan_tests || rc=$?
  wait "$pid" || fuzz_rc=$?
  echo "== fuzz (beside the tests): $log"
  tail -n 25 "$log"
  ((rc == 0)) || return "$rc"
  return "$fuzz_rc"
}

stage deps bash tools/deps.sh
stage build configure_and_build
stage tests bash -c "cd '$BUILD' && ctest --output-on-failure -j '$JOBS'"
if [[ "${SEATSIM_SANITIZERS:-1}" != 0 ]]; then
  stage asan-build asan_build
  stage asan-tests+fuzz asan_tests_and_fuzz
fi
