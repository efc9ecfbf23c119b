#include "seat/energy_absorber.hpp"

#include <algorithm>

namespace seatsim {

double absorber_operating_load(const EnergyAbsorberModel& m, double sp) {
  return m.load_vs_stroke.x.empty() ? m.operating_load : interpolate(m.load_vs_stroke, sp);
}

namespace {
// Force on the bottomed device: elastic on k_e up to F_op(limit), then the stop (k_b) in series
// with nothing (the stroked device is a solid block): continuous, reversible.
double bottomed_force(const EnergyAbsorberModel& m, double s) {
  const double f0 = absorber_operating_load(m, m.stroke_limit);
  const double x = s - m.stroke_limit;
  if (x <= 0.0) return 0.0;
  const double fe = m.onset_stiffness * x;
  if (fe <= f0) return fe;
  return f0 + m.bottoming_stiffness * (x - f0 / m.onset_stiffness);
}
}  // namespace

EnergyAbsorberResponse compute_energy_absorber_force(const EnergyAbsorberModel& m, const EnergyAbsorberState& st,
                                                     double s, double rate) {
  EnergyAbsorberResponse r;
  r.plastic_stroke = st.plastic_stroke;
  r.bottomed = st.bottomed;
  if (st.bottomed) {
    r.force = bottomed_force(m, s);
    return r;
  }
  const double rate_factor = 1.0 + m.rate_coefficient * std::max(rate, 0.0);
  const double trial = m.onset_stiffness * (s - st.plastic_stroke);
  if (trial <= 0.0) return r;  // separated / reversed: no force
  if (trial <= rate_factor * absorber_operating_load(m, st.plastic_stroke)) {
    r.force = trial;
    return r;
  }
  // Stroking: k_e (s − s_p) = (1 + C ṡ) F_op(s_p). Fixed point (contracts while the table's slope
  // is small against k_e, which holds for absorbers: kN/m–slopes against MN/m).
  double sp = st.plastic_stroke;
  for (int it = 0; it < 30; ++it) sp = std::max(st.plastic_stroke, s - rate_factor * absorber_operating_load(m, sp) / m.onset_stiffness);
  if (sp >= m.stroke_limit) {
    r.plastic_stroke = m.stroke_limit;
    r.bottomed = true;
    r.force = bottomed_force(m, s);
    return r;
  }
  r.plastic_stroke = sp;
  r.stroking = true;
  r.force = m.onset_stiffness * (s - sp);
  return r;
}

void commit_energy_absorber(const EnergyAbsorberModel& m, EnergyAbsorberState& st, double s, double rate) {
  const EnergyAbsorberResponse r = compute_energy_absorber_force(m, st, s, rate);
  const double dsp = r.plastic_stroke - st.plastic_stroke;
  if (dsp > 0.0) {
    // Plastic work at the mean operating load over the increment (exact for a constant F_op).
    const double rate_factor = 1.0 + m.rate_coefficient * std::max(rate, 0.0);
    st.absorbed_energy +=
        rate_factor * 0.5 * (absorber_operating_load(m, st.plastic_stroke) + absorber_operating_load(m, r.plastic_stroke)) * dsp;
  }
  st.plastic_stroke = r.plastic_stroke;
  st.bottomed = r.bottomed;
  st.stroke = s;
  st.force = r.force;
}

}  // namespace seatsim
