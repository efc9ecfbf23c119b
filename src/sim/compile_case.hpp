#pragma once
// Case -> Model: turns the checked, SI case tree into the run's const Model. Throws CaseError
// for problems only visible across keys (e.g. a pulse given three ways).
#include "io/case.hpp"
#include "sim/model.hpp"

namespace seatsim {

Model compile_model(const Case& c);
// Occupant, rigid seat, cushions and floor; the initial position before settling.
void compile_occupant_and_seat(const Case& c, Model& m);
// Restraint configuration, anchors and webbing (free lengths fitted after settling).
void compile_restraint(const Case& c, Model& m);
// crash.standard (compile_standard_test.cpp): rejects pulse and attitude keys beside it (call
// before the pulse is compiled); replaces the pulse and attitude; lists [R] test values.
void check_standard_test_keys(const Case& c);
void compile_standard_test(const Case& c, CrashModel& m);
void add_standard_test_assumptions(const Case& c, Model& m);
// For `seatsim show`: with crash.standard, the pulse and attitude keys it sets are not keys of the
// case (their defaults are not the values used, and given beside it they are an error), so they
// are marked absent and the expanded case parses back.
void omit_standard_test_keys(Case& c);
// Finite-element seat and energy absorber (compile_seat.cpp); after the seat planes and anchors.
void compile_seat_structure(const Case& c, Model& m);

}  // namespace seatsim
