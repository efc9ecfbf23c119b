#pragma once
// A measured or simulated time history read for comparison: a name, its SI unit and samples.
#include <string>
#include <vector>

namespace seatsim {

struct Signal {
  std::string name;         // base name without the unit (CSV) or the ISO-MME channel code
  std::string unit;         // SI unit of `value` ("m/s^2", "N", "N m", "m", "m/s", "rad", "1")
  std::vector<double> time;   // s, strictly increasing
  std::vector<double> value;  // SI
};

}  // namespace seatsim
