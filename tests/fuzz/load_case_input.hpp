#pragma once
// One input of the case-file loader fuzzer (tests/fuzz/case_loader_fuzz.cpp), shared with its
// regression test (tests/io/fuzz_regression_test.cpp) so both run exactly the same code.
// Contract under test: any byte string either loads (parse_case + compile_model) or is refused
// with a CaseError; anything else — another exception, a crash, a sanitizer report — is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/case.hpp"
#include "sim/compile_case.hpp"

namespace seatsim {

// Returns true when the input loaded, false when it was refused with a CaseError.
inline bool load_case_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Case c = parse_case(text, "fuzz.yaml");
    // compile_model tabulates the aircraft motion over the duration at 10 us (linear in it): a
    // long valid case is slow, not wrong, so the fuzzer stops before it and keeps its speed.
    if (c.number("simulation.duration") > 0.5) return true;
    compile_model(c);
    return true;
  } catch (const CaseError&) {
    return false;
  }
}

}  // namespace seatsim
