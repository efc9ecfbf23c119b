#include "seat/static_strength.hpp"

#include <stdexcept>
#include <utility>

#include "seat/seat_loads.hpp"

namespace seatsim {

const EmergencyLandingLoadFactors& emergency_landing_load_factors(CertificationPart part) {
  // data.md §5.3 [V] (14 CFR 23.561(b)(2), 25.561(b)(3)).
  static const EmergencyLandingLoadFactors kPart23{
      CertificationPart::Part23, "14 CFR 23.561(b)(2)", 3.0, 9.0, 1.5, 6.0, 0.0,
      "upward 4.5 g for acrobatic category; downward 6.0 g applies when exit credit under 23.807(d)(4) is "
      "sought; no rearward condition in 23.561"};
  static const EmergencyLandingLoadFactors kPart25{
      CertificationPart::Part25, "14 CFR 25.561(b)(3)", 3.0, 9.0, 4.0, 6.0, 1.5,
      "sideward 4.0 g on the seats and their attachments (3.0 g on the airframe)"};
  return part == CertificationPart::Part23 ? kPart23 : kPart25;
}

Vec3 load_direction_vector(LoadDirection d) {
  switch (d) {
    case LoadDirection::Forward: return Vec3::UnitX();
    case LoadDirection::Rearward: return -Vec3::UnitX();
    case LoadDirection::Sideward: return Vec3::UnitY();
    case LoadDirection::Upward: return Vec3::UnitZ();
    case LoadDirection::Downward: return -Vec3::UnitZ();
  }
  return Vec3::UnitX();
}

double load_factor_for(const EmergencyLandingLoadFactors& f, LoadDirection d) {
  switch (d) {
    case LoadDirection::Forward: return f.forward;
    case LoadDirection::Rearward: return f.rearward;
    case LoadDirection::Sideward: return f.sideward;
    case LoadDirection::Upward: return f.upward;
    case LoadDirection::Downward: return f.downward;
  }
  return 0.0;
}

StaticStrengthCase make_emergency_landing_case(CertificationPart part, LoadDirection d, double occupant_mass,
                                               std::vector<OccupantLoadPoint> points) {
  const auto& f = emergency_landing_load_factors(part);
  StaticStrengthCase c;
  c.name = f.paragraph;
  c.direction = load_direction_vector(d);
  c.design_load_factor = load_factor_for(f, d);
  c.occupant_mass = occupant_mass;
  c.load_points = std::move(points);
  return c;
}

Eigen::VectorXd build_unit_load_factor_loads(const SeatModel& m, const StaticStrengthCase& c) {
  Eigen::VectorXd p = make_seat_load_vector(m);
  const Vec3 dir = c.direction.normalized();
  for (const OccupantLoadPoint& lp : c.load_points) {
    if (lp.node < 0 || lp.node >= static_cast<int>(m.description.nodes.size()))
      throw std::invalid_argument("static strength: load point node " + std::to_string(lp.node) + " does not exist");
    add_nodal_load(m, p, lp.node, lp.fraction * c.occupant_mass * kStandardGravity * dir);
  }
  if (c.include_seat_mass)
    for (std::size_t n = 0; n < m.node_mass.size(); ++n)
      add_nodal_load(m, p, static_cast<int>(n), m.node_mass[n] * kStandardGravity * dir);
  return p;
}

StaticStrengthResult run_static_strength(const SeatModel& m, const StaticStrengthCase& c) {
  StaticStrengthResult r;
  r.design_load_factor = c.design_load_factor;
  const Eigen::VectorXd unit = build_unit_load_factor_loads(m, c);
  SeatState s = make_seat_state(m);
  // First to the design load (reactions there), then on to collapse.
  r.status = advance_seat_state(m, s, c.design_load_factor * unit, {0.0, c.design_load_factor});
  if (r.status == SeatUpdateStatus::Reached) {
    r.design_load_reached = true;
    r.reactions_at_design = compute_floor_reactions(m, s);
    r.status = advance_seat_state(m, s, c.max_load_factor * unit, {c.design_load_factor, c.max_load_factor});
  }
  r.collapsed = s.collapsed;
  r.collapse_load_factor = s.collapsed ? s.collapse_parameter : s.parameter;
  r.margin_of_safety = c.design_load_factor > 0.0 ? r.collapse_load_factor / c.design_load_factor - 1.0 : 0.0;
  r.reactions_at_collapse = compute_floor_reactions(m, s);
  r.events = s.events;
  for (const HingeEvent& e : s.events)
    if (e.kind == HingeEventKind::Formed) { r.first_hinge = e; r.has_first_hinge = true; break; }
  return r;
}

}  // namespace seatsim
