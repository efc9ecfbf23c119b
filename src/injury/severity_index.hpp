#pragma once
// Gadd Severity Index SI = \int |a|^2.5 dt over the event, a in g, t in s (Gadd 1966; NHTSA
// interpretation nht71-5.44; criteria.md §2). SOM-LA reports it for the head and the chest.
#include <limits>
#include <span>

namespace seatsim {

// Trapezoidal integral of |a_g|^2.5 from t0_s (first sample) up to min(until_s, last sample);
// a partial last interval is integrated up to until_s with |a| interpolated linearly. Units
// g^2.5 s, reported dimensionless.
double compute_severity_index(std::span<const double> a_g, double dt_s, double t0_s,
                              double until_s = std::numeric_limits<double>::infinity());

}  // namespace seatsim
