#pragma once
// Case -> Model: turns the checked, SI case tree into the run's const Model. Throws CaseError
// for problems only visible across keys (e.g. a pulse given three ways).
#include "io/case.hpp"
#include "sim/model.hpp"

namespace seatsim {

Model compile_model(const Case& c);

}  // namespace seatsim
