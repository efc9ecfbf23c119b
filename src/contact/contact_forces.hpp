#pragma once
// Contact forces of all surface x plane pairs for given poses, and the per-segment wrenches they
// produce (the contact part of the generalised forces {Q} of Eq. (2)). No allocation, no throw.
#include <span>

#include "contact/contact_model.hpp"
#include "math/types.hpp"
#include "math/wrench.hpp"

namespace seatsim {

struct ContactInputs {
  std::span<const RigidMotion> segments;       // per segment: CoM position, rotation, velocities (world)
  std::span<const RigidMotion> frames;         // plane-carrying frames (aircraft, seat, ...), world
  std::span<const Vec3> reference_points = {}; // world points for ForceApplication::reference_point
};

// World pose and velocities of every surface from its segment's motion (rigid attachment). The
// evaluations derive them from ContactInputs::segments themselves, the centres of all surfaces and
// the rest only for the surfaces near a plane (surface_motion.hpp); this is the same for all.
void compute_surface_motions(const ContactModel&, std::span<const RigidMotion> segments, std::span<RigidMotion> surfaces);

// Evaluates every pair at time t (s) and adds nothing to the hysteresis: fills state.results and
// overwrites wrenches[0 .. segment_count) with the summed contact wrenches. Safe to call for
// trial states of the integrator.
void evaluate_contacts(const ContactModel&, ContactState&, double time, const ContactInputs&,
                       std::span<SegmentWrench> wrenches);

// Accepts a step: evaluates at the accepted state (t, poses), advances each pair's
// force-deflection state and records contact events (start, impact velocity and point, peaks, end).
// `evaluated`: the caller vouches that the last evaluate_contacts of this state was at these
// same inputs (and committed state); the commit then measures only what that evaluation did not,
// with the same result bit for bit (sim/step.cpp's accept_step, which evaluates there first).
void commit_contacts(const ContactModel&, ContactState&, double time, const ContactInputs&, bool evaluated = false);

}  // namespace seatsim
