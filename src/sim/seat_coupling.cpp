// Seat structure <-> occupant coupling (seat_coupling.hpp): loads from the cushions and belts onto
// the seat, the seat's deflection and the absorber stroke back onto the cushion planes and anchors.
#include "sim/seat_coupling.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/contact_forces.hpp"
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

// What the occupant sees of the seat: the rigid motions of the pan and back cushion planes and
// the displacements of the anchors on the seat, aircraft axes (stroke excluded).
struct SeatInterface {
  std::array<Vec3, 2> translation{Vec3::Zero(), Vec3::Zero()};  // m
  std::array<Vec3, 2> rotation{Vec3::Zero(), Vec3::Zero()};     // rad
  std::array<Vec3, kBeltSectionCount> anchor{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // m
};
// The interface as one vector for the fixed point, m: rotations times the seat's size, so every
// component is the motion of a point of the seat (a rotation θ moves a point at distance L by θL).
constexpr int kInterfaceSize = 12 + 3 * kBeltSectionCount;
using InterfaceVector = Eigen::Matrix<double, kInterfaceSize, 1>;

InterfaceVector pack(const SeatInterface& x, double length) {
  InterfaceVector v;
  for (int k = 0; k < 2; ++k) {
    v.segment<3>(6 * k) = x.translation[static_cast<std::size_t>(k)];
    v.segment<3>(6 * k + 3) = length * x.rotation[static_cast<std::size_t>(k)];
  }
  for (int a = 0; a < kBeltSectionCount; ++a) v.segment<3>(12 + 3 * a) = x.anchor[static_cast<std::size_t>(a)];
  return v;
}

SeatInterface unpack(const InterfaceVector& v, double length) {
  SeatInterface x;
  for (int k = 0; k < 2; ++k) {
    x.translation[static_cast<std::size_t>(k)] = v.segment<3>(6 * k);
    x.rotation[static_cast<std::size_t>(k)] = v.segment<3>(6 * k + 3) / length;
  }
  for (int a = 0; a < kBeltSectionCount; ++a) x.anchor[static_cast<std::size_t>(a)] = v.segment<3>(12 + 3 * a);
  return x;
}

// The interface of a seat state: planes on the least-squares rigid motion of their carriers (or on
// the absorber node), anchors on their nodes.
SeatInterface interface_of(const Model& m, const SeatState& st) {
  const SeatStructureModel& ss = m.seat_structure;
  const SeatModel& fe = *ss.fe;
  SeatInterface x;
  if (ss.absorber.present) {
    // The stroking seat rides on the absorber node (its guides and the device bear there).
    const int n = ss.absorber.node;
    x.translation = {node_translation(st, n), node_translation(st, n)};
    x.rotation = {node_rotation(st, n), node_rotation(st, n)};
  } else {
    const RigidFit* fits[2] = {&ss.pan_fit, &ss.back_fit};
    for (std::size_t k = 0; k < 2; ++k) {
      const RigidFit& f = *fits[k];
      Vec3 mean = Vec3::Zero();
      for (int n : f.nodes) mean += node_translation(st, n);
      mean /= static_cast<double>(f.nodes.size());
      Vec3 b = Vec3::Zero();
      for (int n : f.nodes) b += (node_position(fe, n) - f.centroid).cross(node_translation(st, n) - mean);
      x.translation[k] = mean;
      x.rotation[k] = f.inverse * b;
    }
  }
  for (std::size_t a = 0; a < kBeltSectionCount; ++a) {
    const bool carried = ss.absorber.present && ss.absorber.carries_anchor[a];
    const int node = carried ? ss.absorber.node : ss.anchor_node[a];
    if (node >= 0) x.anchor[a] = rides_on(fe, st, node, m.anchors[a]);
  }
  return x;
}

void set_interface(SeatCouplingData& sd, const SeatInterface& x) {
  sd.plane_translation = x.translation;
  sd.plane_rotation = x.rotation;
  sd.anchor_displacement = x.anchor;
}

void update_plane_motion(const Model& m, SeatCouplingData& sd) {
  const SeatStructureModel& ss = m.seat_structure;
  if (ss.absorber.present) {
    const Vec3 c = node_position(*ss.fe, ss.absorber.node);
    sd.plane_center = {c, c};
  } else {
    sd.plane_center = {ss.pan_fit.centroid, ss.back_fit.centroid};
  }
  set_interface(sd, interface_of(m, *sd.fe));
}

// The occupant's loads on the seat (nodal vector sd.load and the group resultants), from the
// contact and belt forces of the last evaluation.
void assemble_seat_load(const Model& m, SimData& d) {
  const SeatStructureModel& ss = m.seat_structure;
  SeatCouplingData& sd = d.seat;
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
}

// The cushion and belt forces again with the occupant frozen at the accepted state (segment
// motions of the accept evaluation) and the seat at the interface in sd: the pan and back
// frames, the contacts, the seat anchors and the belts. Their committed states are not changed
// (evaluate_contacts and compute_restraint_forces are pure); the next evaluation redoes all this.
void reevaluate_occupant_loads(const Model& m, SimData& d, double t) {
  compute_seat_frames(m, d, d.seat.stroke, d.seat.stroke_rate);
  ContactInputs in;
  in.segments = d.segment_motion;
  in.frames = d.frames;
  in.reference_points = d.reference_points;
  evaluate_contacts(m.contact, d.contact, t, in, d.contact_wrench);
  if (d.belts_active) {
    move_seat_anchors(m, d);
    compute_restraint_forces(m.restraint, d.restraint, d.restraint_input, d.restraint_forces);
  }
}

// Largest deflection for the small-displacement rule: from the undeformed geometry (a zero
// rigid motion: subtracting zeros leaves each norm as it was), or with a floor-deformation
// preload from the supports' rigid motion under it.
double largest_deflection(const SeatStructureModel& ss, const SeatState& st) {
  return largest_deflection_from(*ss.fe, st, ss.floor_deformation.present ? ss.floor_deformation.rigid : SupportRigidMotion{});
}

// The test-2 floor-deformation preload: the seat, unloaded, taken event to event to the full
// prescribed support displacements; a mechanism or a deflection beyond the small-displacement
// range on the way is collapse before the dynamic test.
void apply_preload(const Model& m, SeatCouplingData& sd) {
  const SeatStructureModel& ss = m.seat_structure;
  const FloorDeformationModel& fd = ss.floor_deformation;
  FloorPreloadResult& p = sd.preload;
  SeatState& st = *sd.fe;
  p.status = apply_floor_deformation(*ss.fe, st, fd.support_displacement);
  p.events = st.events.size();
  for (const HingeEvent& e : st.events) p.hinges_formed += e.kind == HingeEventKind::Formed;
  p.plastic_hinges = st.plastic_hinge_count;
  p.plastic_work = st.plastic_work;
  p.largest_deflection = largest_deflection_from(*ss.fe, st, SupportRigidMotion{}, &p.largest_node);
  p.largest_from_rigid = largest_deflection_from(*ss.fe, st, fd.rigid, &p.largest_from_rigid_node);
  if (p.status == SeatUpdateStatus::EventLimit) ++sd.event_limit_hits;
  p.out_of_range = p.status != SeatUpdateStatus::Collapsed && p.largest_from_rigid > ss.deflection_limit;
  p.collapsed = p.status == SeatUpdateStatus::Collapsed || p.out_of_range;
  if (p.collapsed) {
    sd.collapsed = true;
    sd.collapse_time = 0.0;  // before the dynamic test
    sd.deflection_out_of_range = p.out_of_range;
  }
}

}  // namespace

SeatCouplingData make_seat_coupling_data(const Model& m) {
  SeatCouplingData sd;
  sd.group_force.fill(Vec3::Zero());  // Eigen does not zero on {}
  sd.analysed_force.fill(Vec3::Zero());
  sd.anchor_displacement.fill(Vec3::Zero());
  const SeatStructureModel& ss = m.seat_structure;
  if (ss.finite_element) {
    sd.fe = make_seat_state(*ss.fe);
    sd.trial = make_seat_state(*ss.fe);
    sd.best = make_seat_state(*ss.fe);
    sd.load = make_seat_load_vector(*ss.fe);
    const FloorDeformationModel& fd = ss.floor_deformation;
    if (fd.present) apply_preload(m, sd);
    sd.reactions = compute_floor_reactions(*ss.fe, *sd.fe);
    sd.peak_reaction_force.assign(sd.reactions.size(), 0.0);
    sd.peak_reaction_moment.assign(sd.reactions.size(), 0.0);
    if (fd.present) {
      sd.preload.reactions = sd.reactions;
      for (std::size_t k = 0; k < sd.reactions.size(); ++k) {
        sd.peak_reaction_force[k] = sd.reactions[k].force.norm();
        sd.peak_reaction_moment[k] = sd.reactions[k].moment.norm();
      }
    }
    if (!sd.preload.out_of_range) update_plane_motion(m, sd);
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
    Vec3 disp = sd.anchor_displacement[a], v_rel = Vec3::Zero();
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
  assemble_seat_load(m, d);
  bool due = ss.mode == SeatCouplingMode::every_step || sd.analyses == 0;
  if (!due) {
    const double inc = sd.fe->plastic_hinge_count > 0 ? ss.yielded_increment : ss.load_increment;
    for (std::size_t g = 0; g < kSeatLoadGroups && !due; ++g)
      due = (sd.group_force[g] - sd.analysed_force[g]).norm() >= inc;
  }
  if (!due) return;
  // Fixed point on the interface x (cushion planes, seat anchors) with the occupant frozen:
  // x -> H(x) = interface of the seat analysed, from the committed hinge state, under the loads
  // the occupant puts on it with the seat at x. The staggered scheme is one pass of it (x = the
  // last analysis); once hinges make the seat softer at an anchor than the belt, |dH/dx| > 1 and
  // that pass overshoots (the loop diverged from step to step). Interface quasi-Newton with an
  // inverse Jacobian from least squares, IQN-ILS (Degroote, Bathe & Vierendeels, Comput Struct
  // 87 (2009) 793, Eqs. (26)-(29)): with the differences V = [Δr], W = [ΔH̃] of the iterates so far,
  // c = argmin |V c + r_k|, x_{k+1} = H(x_k) + W c — the secant (Newton) step on the modes seen,
  // plain substitution H(x_k) on the others. The first step is relaxed, x_1 = x_0 + ω r_0, with
  // Aitken's factor of the last analysis (Küttler & Wall, Comput Mech 43 (2008) 61, Eq. (44)).
  const double length = ss.interface_length;
  const double t_prev = sd.analyses == 0 ? t : sd.fe->parameter;
  const SeatInterface last{sd.plane_translation, sd.plane_rotation, sd.anchor_displacement};
  InterfaceVector x = pack(last, length);
  InterfaceVector r_prev = InterfaceVector::Zero(), h_prev = InterfaceVector::Zero();
  using Basis = Eigen::Matrix<double, kInterfaceSize, Eigen::Dynamic, 0, kInterfaceSize, kInterfaceSize>;
  Basis v(kInterfaceSize, 0), w(kInterfaceSize, 0);  // fixed capacity: no heap allocation
  double omega = std::clamp(std::abs(sd.relaxation), 0.05, 1.0);
  SeatUpdateStatus status = SeatUpdateStatus::Reached;
  double residual = 0.0, best = std::numeric_limits<double>::infinity();
  int iterations = 0;
  bool converged = false;
  for (int k = 0; k < ss.max_iterations; ++k) {
    if (k > 0) {
      set_interface(sd, unpack(x, length));
      reevaluate_occupant_loads(m, d, t);
      assemble_seat_load(m, d);
    }
    copy_seat_history(*sd.fe, *sd.trial);
    status = advance_seat_state(*ss.fe, *sd.trial, sd.load, {t_prev, t});
    ++iterations;
    // A mechanism under the loads of this iterate: the seat cannot carry them (collapse).
    if (status == SeatUpdateStatus::Collapsed) break;
    const InterfaceVector h = pack(interface_of(m, *sd.trial), length);
    const InterfaceVector r = h - x;
    residual = r.cwiseAbs().maxCoeff();
    if (residual < best) {  // kept in case the iteration stops at max_iterations
      best = residual;
      copy_seat_history(*sd.trial, *sd.best);
      sd.best_force = sd.group_force;
    }
    if (residual <= ss.tolerance) { converged = true; break; }
    if (k == 0) {
      x += omega * r;
    } else {
      const InterfaceVector dr = r - r_prev;
      if (dr.squaredNorm() > 0.0) omega = -omega * r_prev.dot(dr) / dr.squaredNorm();  // Aitken, for the next analysis
      if (v.cols() == kInterfaceSize) {  // full: drop the oldest difference
        v.leftCols(kInterfaceSize - 1) = v.rightCols(kInterfaceSize - 1).eval();
        w.leftCols(kInterfaceSize - 1) = w.rightCols(kInterfaceSize - 1).eval();
      } else {
        v.conservativeResize(Eigen::NoChange, v.cols() + 1);
        w.conservativeResize(Eigen::NoChange, w.cols() + 1);
      }
      v.col(v.cols() - 1) = dr;
      w.col(w.cols() - 1) = h - h_prev;
      const Eigen::ColPivHouseholderQR<Basis> qr(v);
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kInterfaceSize, 1> c = qr.solve(-r);
      x = h + w * c;
    }
    r_prev = r;
    h_prev = h;
  }
  sd.relaxation = omega;
  if (!converged && status != SeatUpdateStatus::Collapsed) {
    // Stopped at max_iterations: commit the iterate closest to the fixed point.
    ++sd.unconverged_analyses;
    copy_seat_history(*sd.best, *sd.trial);
    sd.group_force = sd.best_force;
    residual = best;
  }
  sd.coupling_iterations += iterations;
  sd.most_iterations = std::max(sd.most_iterations, iterations);
  if (!converged && status != SeatUpdateStatus::Collapsed) ++sd.unconverged_analyses;
  if (status != SeatUpdateStatus::Collapsed) sd.largest_residual = std::max(sd.largest_residual, residual);
  copy_seat_history(*sd.trial, *sd.fe);  // commit the last trial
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
  // With a floor-deformation preload, measured from the rigid motion of the supports under it.
  if (largest_deflection(ss, *sd.fe) > ss.deflection_limit) {
    sd.collapsed = true;
    sd.collapse_time = t;
    sd.deflection_out_of_range = true;
    set_interface(sd, last);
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
