// ISO/TS 18571 overall rating (criteria.md 7.1): R = 0.4 Z + 0.2 E_P + 0.2 E_M + 0.2 E_S, the
// corridor on the pair as given, the other three on the phase-shifted pair.
#include "compare/iso18571.hpp"

#include <stdexcept>

namespace seatsim {

Iso18571Rating rate_iso18571(std::span<const double> t, std::span<const double> c, double dt) {
  if (t.size() != c.size() || t.size() < 3)
    throw std::invalid_argument("ISO/TS 18571 needs two curves of the same length, at least 3 samples");
  Iso18571Rating r;
  r.corridor = corridor_rating(t, c);
  const PhaseResult p = phase_rating(t, c);
  r.phase = p.rating;
  r.phase_shift_samples = p.shift;
  const MagnitudeResult m = magnitude_rating(p.test, p.cae);
  r.magnitude = m.rating;
  r.magnitude_error = m.error;
  const SlopeResult s = slope_rating(p.test, p.cae, dt);
  r.slope = s.rating;
  r.slope_error = s.error;
  r.overall = kWeightCorridor * r.corridor + kWeightPhase * r.phase + kWeightMagnitude * r.magnitude +
              kWeightSlope * r.slope;
  return r;
}

std::string_view iso18571_grade(double r) {
  if (r > 0.94) return "excellent";
  if (r > 0.80) return "good";
  if (r > 0.58) return "fair";
  return "poor";
}

}  // namespace seatsim
