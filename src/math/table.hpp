#pragma once
// Piecewise-linear table y(x): acceleration-time pulses, force-deflection curves.
#include <span>
#include <vector>

namespace seatsim {

struct Table {
  std::vector<double> x;  // strictly increasing abscissae (unit of the quantity, SI)
  std::vector<double> y;  // ordinates (SI)
};

// Linear interpolation; outside [x.front(), x.back()] the end value is held.
double interpolate(const Table& table, double x);
// Linear interpolation; outside the range the end segments' slopes continue.
double interpolate_extrapolate(const Table& table, double x);
// Exact integral of the piecewise-linear y from x.front() to x (end values held outside).
double integrate_to(const Table& table, double x);

}  // namespace seatsim
