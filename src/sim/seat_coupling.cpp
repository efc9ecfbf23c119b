// Seat structure <-> occupant coupling (seat_coupling.hpp): loads from the cushions and belts onto
// the seat, the seat's deflection and the absorber stroke back onto the cushion planes and anchors.
#include "sim/seat_coupling.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "seat/seat_loads.hpp"
#include "sim/model.hpp"
#include "sim/sim_data.hpp"

namespace seatsim {
namespace {

// While settling, the stroke rate feels the same drag as the occupant's segments (kSettleDrag).

Mat3 small_rotation(const Vec3& theta) {
  const double a = theta.norm();
  if (a < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(a, theta / a).toRotationMatrix();
}

Vec3 node_position(const SeatModel& fe, int n) { return fe.description.nodes[static_cast<std::size_t>(n)].position; }

// Occupant loads on the seat, aircraft axes: group resultants, the stroking seat's resultant and
// its moment about the absorber node, and (optionally) the nodal load vector of the FE seat.
struct SeatLoads {
  std::array<Vec3, kSeatLoadGroups> group{};
  Vec3 stroking_force = Vec3::Zero();   // on the stroking seat, N
  Vec3 stroking_moment = Vec3::Zero();  // about the absorber node (FE seat), N m
};

SeatLoads gather_seat_loads(const Model& m, const SimData& d, Eigen::VectorXd* nodal) {
  const SeatStructureModel& ss = m.seat_structure;
  const bool fe = ss.finite_element;
  const bool ea = ss.absorber.present;
  const Mat3 rt = d.aircraft.rotation.transpose();
  const Vec3& origin = d.aircraft.position;
  const Vec3 ea_node = fe && ea ? node_position(*ss.fe, ss.absorber.node) : Vec3::Zero();
  SeatLoads l;
  l.group.fill(Vec3::Zero());  // Eigen does not zero on {}
  for (std::size_t i = 0; i < m.contact.pairs.size(); ++i) {
    const ContactPair& pair = m.contact.pairs[i];
    const bool pan = pair.plane == m.seat.pan_plane, back = pair.plane == m.seat.back_plane;
    const PairResult& r = d.contact.results[i];
    if (!(pan || back) || !r.in_contact || pair.record_only) continue;
    const Vec3 force = -(rt * (r.normal * r.normal_force + r.friction_force));  // on the seat
    const Vec3 point = rt * (r.contact_point - origin);
    l.group[static_cast<std::size_t>(pan ? kPanGroup : kBackGroup)] += force;
    if (ea) {
      l.stroking_force += force;
      l.stroking_moment += (point - ea_node).cross(force);
    } else if (fe && nodal) {
      // Paper: the pan cushion load over the nine pan nodes nearest the occupant's current
      // position, the back load along the back's side members.
      if (pan) distribute_pan_load(*ss.fe, point, force, *nodal);
      else distribute_back_load(*ss.fe, point, force, *nodal);
    }
  }
  if (d.belts_active)
    for (int s = 0; s < kBeltSectionCount; ++s) {
      if (!section_active(m.restraint.configuration, s)) continue;
      const int a = m.restraint.sections[static_cast<std::size_t>(s)].anchor;
      const Vec3 force = rt * d.restraint_forces.sections[static_cast<std::size_t>(s)].anchor_force;
      const Vec3& at = m.anchors[static_cast<std::size_t>(a)];
      l.group[static_cast<std::size_t>(kFirstAnchorGroup + a)] += force;
      if (ea && ss.absorber.carries_anchor[static_cast<std::size_t>(a)]) {
        l.stroking_force += force;
        l.stroking_moment += (at - ea_node).cross(force);
      } else if (fe && nodal && ss.anchor_node[static_cast<std::size_t>(a)] >= 0) {
        const int n = ss.anchor_node[static_cast<std::size_t>(a)];
        add_nodal_load(*ss.fe, *nodal, n, force, (at - node_position(*ss.fe, n)).cross(force));
      }
    }
  return l;
}

// Gravity minus the aircraft's acceleration, aircraft axes (the apparent field on the stroking seat).
Vec3 apparent_gravity(const Model& m, const SimData& d) {
  const Mat3 rt = d.aircraft.rotation.transpose();
  return rt * (Vec3(0, 0, -m.crash.gravity) - d.aircraft.acceleration);
}

// Absorber force on the stroking seat against the stroke at (s, ds/dt), N: the device (never
// pulling, energy_absorber.hpp) plus the stop at zero stroke (onset stiffness) against upward motion.
double absorber_force(const AbsorberCoupling& a, const EnergyAbsorberState& st, double s, double sdot) {
  double f = compute_energy_absorber_force(a.device, st, s, sdot).force;
  if (s < 0.0) f += a.device.onset_stiffness * s;
  return f;
}

// Displacement of a point x of the seat that rides on FE node n, aircraft axes.
Vec3 rides_on(const SeatModel& fe, const SeatState& st, int n, const Vec3& x) {
  return node_translation(st, n) + node_rotation(st, n).cross(x - node_position(fe, n));
}

void update_plane_motion(const Model& m, SeatCouplingData& sd) {
  const SeatStructureModel& ss = m.seat_structure;
  const SeatModel& fe = *ss.fe;
  const SeatState& st = *sd.fe;
  if (ss.absorber.present) {
    // The stroking seat rides on the absorber node (its guides and the device bear there).
    const int n = ss.absorber.node;
    sd.plane_center = {node_position(fe, n), node_position(fe, n)};
    sd.plane_translation = {node_translation(st, n), node_translation(st, n)};
    sd.plane_rotation = {node_rotation(st, n), node_rotation(st, n)};
    return;
  }
  const RigidFit* fits[2] = {&ss.pan_fit, &ss.back_fit};
  for (std::size_t k = 0; k < 2; ++k) {
    const RigidFit& f = *fits[k];
    Vec3 mean = Vec3::Zero();
    for (int n : f.nodes) mean += node_translation(st, n);
    mean /= static_cast<double>(f.nodes.size());
    Vec3 b = Vec3::Zero();
    for (int n : f.nodes) b += (node_position(fe, n) - f.centroid).cross(node_translation(st, n) - mean);
    sd.plane_center[k] = f.centroid;
    sd.plane_translation[k] = mean;
    sd.plane_rotation[k] = f.inverse * b;
  }
}

}  // namespace

SeatCouplingData make_seat_coupling_data(const Model& m) {
  SeatCouplingData sd;
  sd.group_force.fill(Vec3::Zero());  // Eigen does not zero on {}
  sd.analysed_force.fill(Vec3::Zero());
  const SeatStructureModel& ss = m.seat_structure;
  if (ss.finite_element) {
    sd.fe = make_seat_state(*ss.fe);
    sd.load = make_seat_load_vector(*ss.fe);
    sd.reactions = compute_floor_reactions(*ss.fe, *sd.fe);
    sd.peak_reaction_force.assign(sd.reactions.size(), 0.0);
    sd.peak_reaction_moment.assign(sd.reactions.size(), 0.0);
    update_plane_motion(m, sd);
  }
  return sd;
}

void compute_seat_frames(const Model& m, SimData& d, double stroke, double stroke_rate) {
  SeatCouplingData& sd = d.seat;
  sd.stroke = stroke;
  sd.stroke_rate = stroke_rate;
  const AbsorberCoupling& ea = m.seat_structure.absorber;
  const RigidMotion& f0 = d.frames[0];
  for (std::size_t k = 0; k < 2; ++k) {
    // Plane point x (aircraft axes) goes to c + t + R_θ (x − c) + s e.
    const Mat3 r = small_rotation(sd.plane_rotation[k]);
    Vec3 p = sd.plane_center[k] + sd.plane_translation[k] - r * sd.plane_center[k];
    Vec3 v_rel = Vec3::Zero();
    if (ea.present) {
      p += stroke * ea.direction;
      v_rel = stroke_rate * ea.direction;
    }
    RigidMotion& f = d.frames[k + 1];
    const Vec3 pw = f0.rotation * p;
    f.position = f0.position + pw;
    f.rotation = f0.rotation * r;
    f.velocity = f0.velocity + f0.angular_velocity.cross(pw) + f0.rotation * v_rel;
    f.angular_velocity = f0.angular_velocity;
  }
}

void move_seat_anchors(const Model& m, SimData& d) {
  const SeatStructureModel& ss = m.seat_structure;
  const SeatCouplingData& sd = d.seat;
  RestraintInput& in = d.restraint_input;
  for (std::size_t a = 0; a < kBeltSectionCount; ++a) {
    const bool carried = ss.absorber.present && ss.absorber.carries_anchor[a];
    const int node = carried ? ss.absorber.node : ss.anchor_node[a];
    if (!carried && node < 0) continue;
    const Vec3& a0 = m.anchors[a];
    Vec3 disp = Vec3::Zero(), v_rel = Vec3::Zero();
    if (node >= 0 && sd.fe) disp = rides_on(*ss.fe, *sd.fe, node, a0);
    if (carried) {
      disp += sd.stroke * ss.absorber.direction;
      v_rel = sd.stroke_rate * ss.absorber.direction;
    }
    const Vec3 r = d.aircraft.rotation * (a0 + disp);
    in.anchor_position[a] = d.aircraft.position + r;
    in.anchor_velocity[a] = d.aircraft.velocity + d.aircraft.angular_velocity.cross(r) + d.aircraft.rotation * v_rel;
  }
}

Eigen::Vector2d compute_absorber_rate(const Model& m, SimData& d) {
  const AbsorberCoupling& ea = m.seat_structure.absorber;
  SeatCouplingData& sd = d.seat;
  if (!ea.present) {
    sd.absorber_force = 0.0;
    sd.stroke_acceleration = 0.0;
    return Eigen::Vector2d::Zero();
  }
  // Stroking seat along its guide e: m_s (s̈ + a_aircraft·e) = F_occupant·e + m_s g·e − F_absorber.
  const SeatLoads l = gather_seat_loads(m, d, nullptr);
  const double f = absorber_force(ea, sd.absorber, sd.stroke, sd.stroke_rate);
  double sdd = (l.stroking_force.dot(ea.direction) - f) / ea.stroking_mass + apparent_gravity(m, d).dot(ea.direction);
  if (!d.crash_active) sdd -= kSettleDrag * sd.stroke_rate;
  sd.absorber_force = f;
  sd.stroke_acceleration = sdd;
  return {sd.stroke_rate, sdd};
}

void accept_seat(const Model& m, SimData& d, double t) {
  const SeatStructureModel& ss = m.seat_structure;
  SeatCouplingData& sd = d.seat;
  if (ss.absorber.present) {
    commit_energy_absorber(ss.absorber.device, sd.absorber, std::max(sd.stroke, 0.0), sd.stroke_rate);
    sd.max_stroke = std::max(sd.max_stroke, sd.stroke);
  }
  if (!ss.finite_element || sd.collapsed) return;
  sd.load.setZero();
  const SeatLoads l = gather_seat_loads(m, d, &sd.load);
  sd.group_force = l.group;
  if (ss.absorber.present) {
    // The stroking seat bears on the absorber node: the device's force along e, the guides'
    // the other components of its loads (occupant and its own apparent weight) and their moment.
    const Vec3& e = ss.absorber.direction;
    const Vec3 carried = l.stroking_force + ss.absorber.stroking_mass * apparent_gravity(m, d);
    const Vec3 force = carried - carried.dot(e) * e + sd.absorber_force * e;
    add_nodal_load(*ss.fe, sd.load, ss.absorber.node, force, l.stroking_moment);
    sd.group_force[kAbsorberGroup] = sd.absorber_force * e;
  }
  bool due = ss.mode == SeatCouplingMode::every_step || sd.analyses == 0;
  if (!due) {
    const double inc = sd.fe->plastic_hinge_count > 0 ? ss.yielded_increment : ss.load_increment;
    for (std::size_t g = 0; g < kSeatLoadGroups && !due; ++g)
      due = (sd.group_force[g] - sd.analysed_force[g]).norm() >= inc;
  }
  if (!due) return;
  const double t_prev = sd.analyses == 0 ? t : sd.fe->parameter;
  const SeatUpdateStatus status = advance_seat_state(*ss.fe, *sd.fe, sd.load, {t_prev, t});
  ++sd.analyses;
  sd.analysed_force = sd.group_force;
  if (status == SeatUpdateStatus::Collapsed) {
    sd.collapsed = true;
    sd.collapse_time = sd.fe->collapse_parameter;
  } else if (status == SeatUpdateStatus::EventLimit) {
    ++sd.event_limit_hits;
  }
  // Small-displacement analysis: a translation beyond a tenth of the seat's size means the frame
  // has become a mechanism the linear analysis cannot follow. Treated as collapse; the occupant
  // keeps seeing the last deflection within range.
  double largest = 0.0;
  for (Eigen::Index j = 0; j < sd.fe->displacement.size(); j += 6)
    largest = std::max(largest, sd.fe->displacement.segment<3>(j).norm());
  if (largest > ss.deflection_limit) {
    sd.collapsed = true;
    sd.collapse_time = t;
    sd.deflection_out_of_range = true;
    return;
  }
  update_plane_motion(m, sd);
  sd.reactions = compute_floor_reactions(*ss.fe, *sd.fe);  // allocates: once per analysis, not per evaluation
  for (std::size_t k = 0; k < sd.reactions.size(); ++k) {
    sd.peak_reaction_force[k] = std::max(sd.peak_reaction_force[k], sd.reactions[k].force.norm());
    sd.peak_reaction_moment[k] = std::max(sd.peak_reaction_moment[k], sd.reactions[k].moment.norm());
  }
}

}  // namespace seatsim
