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
// Finite-element seat and energy absorber (compile_seat.cpp); after the seat planes and anchors.
void compile_seat_structure(const Case& c, Model& m);

}  // namespace seatsim
