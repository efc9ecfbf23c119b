// One evaluation of the equations of motion, Eq. (2): A(q) qdd = B + P + R + Q, in the order
// the paper's "Solution Procedure" describes: aircraft motion first (it moves the seat, floor and
// anchors), then the occupant's kinematics, the external forces Q (cushions, floor, belts), and
// the solve for the accelerations (joint resistance R, gravity P and the velocity terms B inside).
#include "sim/step.hpp"

#include <cstring>

#include "contact/contact_forces.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/kinematics.hpp"
#include "restraint/restraint_system.hpp"

namespace seatsim {
namespace {

// 1. Aircraft (or sled) axes: position, attitude, velocities at t. While settling they rest at
// their t = 0 attitude.
void compute_aircraft_motion(const Model& m, SimData& d, double t) {
  if (d.crash_active) {
    evaluate_aircraft(m.crash, *m.trajectory, t, d.aircraft);
  } else {
    d.aircraft = AircraftState{};
    d.aircraft.rotation = m.crash.initial_attitude;
  }
  RigidMotion& f = d.frames[0];
  f.position = d.aircraft.position;
  f.rotation = d.aircraft.rotation;
  f.velocity = d.aircraft.velocity;
  f.angular_velocity = d.aircraft.angular_velocity;
}

// 2. Occupant kinematics from (q, v).
void compute_occupant_kinematics(const Model& m, SimData& d, const SimState& y) {
  d.occupant.q = y.head<kNq>();
  d.occupant.v = y.segment<kNv>(kNq);
  compute_kinematics(m.occupant, d.occupant);
  // Plain copies (the same bits): memcpy moves a 3 x 3 in two AVX registers and a double,
  // Eigen's assignment in four SSE ones and a double.
  for (std::size_t i = 0; i < kNumSegments; ++i) {
    RigidMotion& s = d.segment_motion[i];
    std::memcpy(s.position.data(), d.occupant.position[i].data(), sizeof(Vec3));
    std::memcpy(s.rotation.data(), d.occupant.rotation[i].data(), sizeof(Mat3));
    std::memcpy(s.velocity.data(), d.occupant.velocity[i].data(), sizeof(Vec3));
    std::memcpy(s.angular_velocity.data(), d.occupant.angular_velocity[i].data(), sizeof(Vec3));
  }
  // The paper applies the pan cushion force on the pelvis midway between the hip joints.
  const auto& hl = m.occupant.joints[index(Joint::kHipL)].in_parent;
  const auto& hr = m.occupant.joints[index(Joint::kHipR)].in_parent;
  d.reference_points[0] = d.occupant.position[0] + d.occupant.rotation[0] * (0.5 * (hl + hr));
}

ContactInputs contact_inputs(SimData& d) {
  ContactInputs in;
  in.segments = d.segment_motion;
  in.frames = d.frames;
  in.reference_points = d.reference_points;
  return in;
}

// 3. Cushions, floor and cabin (contact/; the surfaces' motions from the segments' there).
void compute_contact_forces(const Model& m, SimData& d, double t) {
  evaluate_contacts(m.contact, d.contact, t, contact_inputs(d), d.contact_wrench);
}

RestraintBodyMotion body_motion(const SimData& d, Segment s) {
  const auto i = static_cast<std::size_t>(index(s));
  return {d.occupant.position[i], d.occupant.rotation[i], d.occupant.velocity[i], d.occupant.angular_velocity[i]};
}

}  // namespace

// Anchors move with the aircraft (the rigid seat and the airframe are one body here).
void update_restraint_input(const Model& m, SimData& d) {
  RestraintInput& in = d.restraint_input;
  for (std::size_t a = 0; a < kBeltSectionCount; ++a) {
    const Vec3 r = d.aircraft.rotation * m.anchors[a];
    in.anchor_position[a] = d.aircraft.position + r;
    in.anchor_velocity[a] = d.aircraft.velocity + d.aircraft.angular_velocity.cross(r);
  }
  move_seat_anchors(m, d);  // anchors on the seat follow its deflection and stroke
  in.pelvis = body_motion(d, Segment::kPelvis);
  in.upper_torso = body_motion(d, Segment::kChest);
}

namespace {

// 4. Belts (restraint/), their slide over the body from the integrated state.
void compute_belt_forces(const Model& m, SimData& d, const SimState& y, EvaluationUse use) {
  update_restraint_input(m, d);
  set_restraint_slide(m.restraint, d.restraint, y.segment<kRestraintSlideSize>(kRestraintStateOffset));
  compute_restraint_forces(m.restraint, d.restraint, d.restraint_input, d.restraint_forces,
                           use == EvaluationUse::derivative ? SlideRates::compute : SlideRates::skip);
}

// 5. Sum the external loads Q on each segment.
void apply_external_loads(const Model& m, SimData& d) {
  if (d.crash_active) {
    // Each sum starts at its contact wrench: 0 + w, the bits of clearing and then adding (a -0
    // becomes +0 as before), without the clearing pass.
    for (int i = 0; i < kNumSegments; ++i) {
      const auto& w = d.contact_wrench[static_cast<std::size_t>(i)];
      d.occupant.external_force[i] = Vec3::Zero() + w.force;
      d.occupant.external_moment[i] = Vec3::Zero() + w.moment;
    }
  } else {
    clear_external_wrenches(d.occupant);
    for (int i = 0; i < kNumSegments; ++i) {
      const auto k = static_cast<std::size_t>(i);
      add_wrench(d.occupant, i, -kSettleDrag * m.occupant.segments[k].mass * d.occupant.velocity[k], Vec3::Zero());
    }
    for (int i = 0; i < kNumSegments; ++i) {
      const auto& w = d.contact_wrench[static_cast<std::size_t>(i)];
      add_wrench(d.occupant, i, w.force, w.moment);
    }
  }
  if (d.belts_active) {
    add_wrench(d.occupant, index(Segment::kPelvis), d.restraint_forces.pelvis.force, d.restraint_forces.pelvis.moment);
    add_wrench(d.occupant, index(Segment::kChest), d.restraint_forces.upper_torso.force,
               d.restraint_forces.upper_torso.moment);
  }
}

}  // namespace

void evaluate_step(const Model& m, SimData& d, double t, const SimState& y, SimState& dydt, EvaluationUse use) {
  ++d.evaluations;
  compute_aircraft_motion(m, d, t);
  compute_seat_frames(m, d, y(kNq + kNv), y(kNq + kNv + 1));  // cushion planes on the deflected seat
  compute_occupant_kinematics(m, d, y);
  compute_contact_forces(m, d, t);
  if (d.belts_active) compute_belt_forces(m, d, y, use);
  apply_external_loads(m, d);
  const Vec3 gravity(0.0, 0.0, -m.crash.gravity);
  compute_forward_dynamics(m.occupant, d.occupant, gravity);
  if (use == EvaluationUse::derivative) {
    VecQ qdot;
    compute_position_derivative(m.occupant, d.occupant.q, d.occupant.v, qdot);
    dydt.head<kNq>() = qdot;
  } else {
    dydt.head<kNq>().setZero();  // nothing recorded or committed reads dq/dt
  }
  dydt.segment<kNv>(kNq) = d.occupant.vdot;
  dydt.segment<kSeatStateSize>(kSeatStateOffset) = compute_absorber_rate(m, d);  // the stroking seat
  if (d.belts_active)
    dydt.segment<kRestraintSlideSize>(kRestraintStateOffset) = d.restraint_forces.slide_rate;
  else
    dydt.segment<kRestraintSlideSize>(kRestraintStateOffset).setZero();
  EvaluationMemo& e = d.evaluated;
  e.valid = true;
  e.derivative = use == EvaluationUse::derivative;
  e.crash_active = d.crash_active;
  e.belts_active = d.belts_active;
  e.history = d.history;
  e.t = t;
  // A plain copy (the same bits): Eigen's assignment of the 82-vector is an out-of-line
  // unrolled loop of ~240 instructions, memcpy ~40.
  std::memcpy(e.y.data(), y.data(), sizeof(double) * kStateSize);
}

bool holds_evaluation(const SimData& d, double t, const SimState& y, EvaluationUse use) {
  const EvaluationMemo& e = d.evaluated;
  // Bit for bit (memcmp): -0.0 and +0.0 are different states here, a NaN is never matched.
  return e.valid && e.history == d.history && e.crash_active == d.crash_active && e.belts_active == d.belts_active &&
         (e.derivative || use == EvaluationUse::forces_only) && std::memcmp(&e.t, &t, sizeof t) == 0 &&
         std::memcmp(e.y.data(), y.data(), sizeof(double) * kStateSize) == 0;
}

void copy_committed_state(const SimData& from, SimData& to) {
  // Vectors and Eigen vectors of equal sizes (and reserved capacities) are copied in place.
  // Of the contacts, what an evaluation reads from the committed state: the elements' hysteresis
  // and the pairs' sides (contact_forces.cpp, compute_pair_result). The rest is the commit's own
  // (idle, geometry, events, plane_was_active, deployed_behind), the model's (offsets, radii,
  // cells), or an evaluation's scratch, which an evaluation in `to` writes before it reads it
  // (results and touching in pairs: each evaluation first clears the pairs it left touching;
  // contact_hint only spares work, the results are the same either way). The whole state was
  // 4.8k instructions a copy (~1.9M a cami-sled run), mostly results and surface motions.
  to.contact.elements = from.contact.elements;
  to.contact.side = from.contact.side;
  to.restraint = from.restraint;
  to.restraint_input = from.restraint_input;    // evaluated, but cheap: as if evaluated in `from`
  to.restraint_forces = from.restraint_forces;
  // The seat: what compute_seat_frames, move_seat_anchors, compute_absorber_rate and the seat
  // channels read (seat_coupling.cpp, seat_outputs.cpp). The finite-element state only after a
  // new analysis (copy_seat_history: no allocation); trial and best are accept_seat's own.
  const SeatCouplingData& a = from.seat;
  SeatCouplingData& b = to.seat;
  b.plane_center = a.plane_center;
  b.plane_translation = a.plane_translation;
  b.plane_rotation = a.plane_rotation;
  b.anchor_displacement = a.anchor_displacement;
  b.absorber = a.absorber;
  b.max_stroke = a.max_stroke;
  b.collapsed = a.collapsed;
  b.collapse_time = a.collapse_time;
  b.deflection_out_of_range = a.deflection_out_of_range;
  b.event_limit_hits = a.event_limit_hits;
  if (b.analyses != a.analyses) {
    if (a.fe && b.fe) copy_seat_history(*a.fe, *b.fe);
    b.load = a.load;
    b.group_force = a.group_force;
    b.analysed_force = a.analysed_force;
    b.reactions = a.reactions;
    b.peak_reaction_force = a.peak_reaction_force;
    b.peak_reaction_moment = a.peak_reaction_moment;
    b.largest_residual = a.largest_residual;
    b.relaxation = a.relaxation;
    b.analyses = a.analyses;
  }
  to.t_last_accept = from.t_last_accept;
  to.belts_active = from.belts_active;
  to.crash_active = from.crash_active;
  invalidate_evaluation(to);
}

bool accept_step(const Model& m, SimData& d, double t, const SimState& y) {
  // The commits read d evaluated at the accepted, projected state. Dormand-Prince's FSAL stage
  // was that evaluation (dormand_prince.hpp; the Recorder samples into its own SimData); the
  // other methods' last evaluation was a corrector or stage at another state: evaluate again.
  if (!holds_evaluation(d, t, y)) {
    SimState scratch;
    evaluate_step(m, d, t, y, scratch, EvaluationUse::forces_only);
  }
  ++d.history;  // from here the committed state changes: no earlier evaluation is current
  // d's last evaluation (of the contacts too) was at (t, y): the commit measures only what it did not.
  commit_contacts(m.contact, d.contact, t, contact_inputs(d), true);
  bool moved = false;
  if (d.belts_active) {
    commit_restraint_state(m.restraint, d.restraint, d.restraint_input, d.restraint_forces, t, t - d.t_last_accept);
    // Without integrated sliding, belts and latch plate slide quasi-statically at accepted steps.
    if (!m.restraint.integrated_sliding) {
      relax_restraint_positions(m.restraint, d.restraint, d.restraint_input, d.restraint_forces);
      moved = true;
    }
  }
  const long analyses = d.seat.analyses;
  accept_seat(m, d, t);  // absorber commit; seat analysis when due
  d.t_last_accept = t;
  return moved || d.seat.analyses != analyses;  // an analysis moves the cushion planes and anchors
}

void SimSystem::project(SimState& y) {
  VecQ q = y.head<kNq>();
  normalize_positions(model.occupant, q);
  y.head<kNq>() = q;
}

void turn_with_initial_attitude(const Model& m, OccupantData& occ) {
  if (m.crash.initial_attitude == Mat3::Identity()) return;  // level: the same bits as before
  const Quat att(m.crash.initial_attitude);
  const Quat pel(occ.q[3], occ.q[4], occ.q[5], occ.q[6]);
  const Quat turned = (att * pel).normalized();
  occ.q.head<3>() = m.crash.initial_attitude * occ.q.head<3>().eval();
  occ.q.segment<4>(3) << turned.w(), turned.x(), turned.y(), turned.z();
  compute_kinematics(m.occupant, occ);
}

BeltFit fit_belts(Model& m, SimData& d, BeltFitStop stop) {
  update_restraint_input(m, d);
  RestraintModel& r = m.restraint;
  const auto& pel = d.restraint_input.pelvis;
  // Buckle: in front of the pelvis belt surface on the body's mid-plane.
  const Vec3 buckle = pel.position + pel.rotation * (r.pelvis_surface.center + Vec3(r.pelvis_surface.semi_axes.x(), 0, 0));
  auto fit = [&](const RestraintState& st, double trial_preload) {
    for (int s = 0; s < kBeltSectionCount; ++s) {
      if (!section_active(r.configuration, s)) continue;
      BeltSectionModel& sec = r.sections[static_cast<std::size_t>(s)];
      const double path = section_path_length(r, st, d.restraint_input, s);
      sec.webbing.curve = webbing_curve_from_strain(m.belt_strain, m.belt_force, path, m.belt_rate_coefficient);
      sec.webbing.free_length = trial_preload > 0 ? fit_free_length(sec.webbing.curve, path, 0.0, trial_preload)
                                                  : fit_free_length(sec.webbing.curve, path, m.belt_slack, m.belt_preload);
    }
  };
  // First let the unloaded belts slide over the body to where they lie (their contact points and
  // buckle settle with the sections slack), then fit the free lengths to those paths.
  // Each pass fits the sections to their current paths with a small trial preload (so that the
  // buckle's equilibrium is defined), lets belts and buckle find their places, and refits; the
  // last fit applies the case's slack or preload to the paths found.
  constexpr double kTrialPreload = 20.0;  // N, small against crash loads (kN)
  RestraintState st = make_restraint_state(r, d.restraint_input, buckle);
  if (r.buckle_friction > 0.0) {
    // The latch plate starts resting on the pelvis; friction then holds it or lets it slide.
    st.buckle_on_pelvis = true;
    st.buckle_on_pelvis_at = pel.rotation.transpose() * (buckle - pel.position);
  }
  // A pass and each of its relaxations are functions of st alone (the input is fixed, the
  // sections' fit is made from st, the forces are recomputed from it): a relaxation that leaves
  // st unchanged leaves it so for the rest of the pass, and an unchanged pass for all later
  // passes. Stopping there gives the bits of the full count (many cases reach such a fixed
  // point in a few passes; others end in a round-off cycle and run all passes).
  BeltFit out;
  for (int pass = 0; pass < kBeltFitPasses; ++pass) {
    const RestraintState pass_start = st;
    fit(st, kTrialPreload);
    ++out.passes;
    for (int i = 0; i < kBeltFitRelaxations; ++i) {
      const RestraintState before = st;
      compute_restraint_forces(r, st, d.restraint_input, d.restraint_forces);
      commit_restraint_state(r, st, d.restraint_input, d.restraint_forces, 0.0, 1e-4);
      relax_restraint_positions(r, st, d.restraint_input, d.restraint_forces);
      ++out.relaxations;
      if (stop == BeltFitStop::fixed_point && same_restraint_state(st, before)) break;
    }
    if (stop == BeltFitStop::fixed_point && same_restraint_state(st, pass_start)) {
      out.fixed_point = true;
      break;
    }
  }
  fit(st, 0.0);
  reset_restraint_slide_origin(st);  // the run's slide state starts at 0 here (pack_state)
  invalidate_evaluation(d);
  d.restraint = st;
  compute_restraint_forces(r, d.restraint, d.restraint_input, d.restraint_forces);
  d.belts_active = true;
  return out;
}

SimState pack_state(const OccupantData& occ) {
  SimState y;
  y.head<kNq>() = occ.q;
  y.segment<kNv>(kNq) = occ.v;
  y.tail<kSeatStateSize + kRestraintSlideSize>().setZero();
  return y;
}

}  // namespace seatsim
