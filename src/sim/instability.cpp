#include "sim/instability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace seatsim {
namespace {

std::string_view segment_name(int s) { return kSegmentLayout[static_cast<std::size_t>(s)].name; }

// The segment owning generalised velocity k (kSegmentLayout's v ranges) or position coordinate k.
int segment_of_v(int k) {
  int s = 0;
  for (int i = 0; i < kNumSegments; ++i)
    if (kSegmentLayout[static_cast<std::size_t>(i)].v_index <= k) s = i;
  return s;
}
int segment_of_q(int k) {
  int s = 0;
  for (int i = 0; i < kNumSegments; ++i)
    if (kSegmentLayout[static_cast<std::size_t>(i)].q_index <= k) s = i;
  return s;
}

}  // namespace

InstabilityBounds instability_bounds(const Model& m) {
  InstabilityBounds b;
  // Speed scale V: a part moving freely keeps its velocity while the aircraft's changes, so its
  // speed relative to the aircraft is at most the aircraft's velocity change (a rebound off padding
  // reverses it, no more), plus what gravity adds over the run, plus the aircraft's rotation
  // carrying a point 2 m from its origin (a seat is within 2 m of the aircraft axes' origin in any
  // case file we know). 1 m/s more keeps the bound meaningful for a case with no pulse.
  double dv = 0.0, w = m.crash.initial_angular_velocity.norm();
  const Mat3 r0 = m.crash.initial_attitude;
  const Vec3 v0 = r0 * m.crash.initial_velocity;
  for (const Vec3& v : m.trajectory->velocity) dv = std::max(dv, (v - v0).norm());
  for (const Vec3& r : m.trajectory->body_rate) w = std::max(w, r.norm());  // one entry when constant
  b.speed_scale = dv + m.crash.gravity * m.sim.duration + 2.0 * w + 1.0;
  // Joints pass momentum from the torso to the limbs (a whip), so a light part may outrun the
  // body, but not by an order of magnitude (the energy bound below caps the whole body); an
  // exponential blow-up crosses a factor 10 on V within a few steps. An engineering margin, not
  // a measured value.
  b.max_speed = 10.0 * b.speed_scale;
  // The same speed at the tip of the smallest segment, about 5 cm from its centre (the neck):
  // a rotation faster than that has no physical cause.
  b.max_angular_speed = b.max_speed / 0.05;
  // Energy: the crash can give the occupant at most 1/2 M V^2 relative to the aircraft (the
  // springs of cushions, belts and joints only give back what they took); 10 times that is lost.
  b.max_kinetic_energy = 10.0 * 0.5 * total_mass(m.occupant) * b.speed_scale * b.speed_scale;
  // Penetration: deeper than a surface's own largest diameter, the plane has cut through the part.
  for (const ContactSurface& s : m.contact.surfaces) b.max_penetration.push_back(2.0 * s.shape.semi_axes.maxCoeff());
  return b;
}

std::string check_instability(const Model& m, const InstabilityBounds& b, const SimData& d, double t) {
  const OccupantData& o = d.occupant;
  for (int k = 0; k < kNq; ++k)
    if (!std::isfinite(o.q[k]))
      return fmt::format("non-finite state at t = {:.6g} s: segment {}, position coordinate q[{}] = {}", t,
                         segment_name(segment_of_q(k)), k, o.q[k]);
  for (int k = 0; k < kNv; ++k)
    if (!std::isfinite(o.v[k]))
      return fmt::format("non-finite state at t = {:.6g} s: segment {}, velocity coordinate v[{}] = {}", t,
                         segment_name(segment_of_v(k)), k, o.v[k]);
  // Motion relative to the aircraft (its point under the segment's mass centre).
  const AircraftState& ac = d.aircraft;
  double energy = 0.0, worst_energy = 0.0;
  int worst = 0;
  for (int s = 0; s < kNumSegments; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const Vec3 v_rel = o.velocity[i] - ac.velocity - ac.angular_velocity.cross(o.position[i] - ac.position);
    const Vec3 w_rel = o.angular_velocity[i] - ac.angular_velocity;
    if (v_rel.norm() > b.max_speed)
      return fmt::format("unstable at t = {:.6g} s: segment {} moves at {:.4g} m/s relative to the aircraft, more than "
                         "the bound {:.4g} m/s (10 x the {:.4g} m/s the crash can give)",
                         t, segment_name(s), v_rel.norm(), b.max_speed, b.speed_scale);
    if (w_rel.norm() > b.max_angular_speed)
      return fmt::format("unstable at t = {:.6g} s: segment {} turns at {:.4g} rad/s relative to the aircraft, more "
                         "than the bound {:.4g} rad/s",
                         t, segment_name(s), w_rel.norm(), b.max_angular_speed);
    const SegmentProperties& p = m.occupant.segments[i];
    const Vec3 w_body = o.rotation[i].transpose() * w_rel;
    const double e = 0.5 * p.mass * v_rel.squaredNorm() + 0.5 * w_body.dot(p.inertia.cwiseProduct(w_body));
    energy += e;
    if (e > worst_energy) {
      worst_energy = e;
      worst = s;
    }
  }
  if (energy > b.max_kinetic_energy)
    return fmt::format("unstable at t = {:.6g} s: the occupant's kinetic energy relative to the aircraft is {:.4g} J, "
                       "more than the bound {:.4g} J (10 x 1/2 M V^2); most in segment {} ({:.4g} J)",
                       t, energy, b.max_kinetic_energy, segment_name(worst), worst_energy);
  // Penetration of force-carrying contacts (record-only planes let a body pass, by design).
  for (std::size_t k = 0; k < d.contact.touching_count; ++k) {
    const std::size_t pi = d.contact.touching[k];
    const ContactPair& pair = m.contact.pairs[pi];
    if (pair.record_only) continue;
    const double depth = d.contact.results[pi].penetration;
    const auto si = static_cast<std::size_t>(pair.surface);
    if (depth > b.max_penetration[si])
      return fmt::format("unstable at t = {:.6g} s: segment {}: surface '{}' is {:.4g} m into plane '{}', deeper than "
                         "its own size {:.4g} m",
                         t, segment_name(m.contact.surfaces[si].segment), m.contact.surfaces[si].name, depth,
                         m.contact.planes[static_cast<std::size_t>(pair.plane)].name, b.max_penetration[si]);
  }
  return {};
}

std::string describe_stiffest_dof(const Model& m, SimData& d, double t, const SimState& y) {
  SimState dydt;
  evaluate_step(m, d, t, y, dydt);
  const auto vdot = dydt.segment<kNv>(kNq);
  for (int k = 0; k < kNv; ++k)
    if (!std::isfinite(vdot[k]))
      return fmt::format("segment {}: acceleration coordinate {} is {} at t = {:.6g} s", segment_name(segment_of_v(k)), k,
                         vdot[k], t);
  // Linear accelerations are the pelvis's 0..2; every other coordinate is a rotation.
  int rot = 3;
  for (int k = 3; k < kNv; ++k)
    if (std::abs(vdot[k]) > std::abs(vdot[rot])) rot = k;
  return fmt::format("at t = {:.6g} s the largest angular acceleration is {:.4g} rad/s^2 (segment {}, coordinate {}), "
                     "the pelvis acceleration {:.4g} m/s^2",
                     t, std::abs(vdot[rot]), segment_name(segment_of_v(rot)), rot, vdot.head<3>().norm());
}

}  // namespace seatsim
