#include "contact/contact_forces.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "contact/contact_broad_phase.hpp"
#include "contact/contact_events.hpp"
#include "contact/surface_motion.hpp"

namespace seatsim {

void compute_surface_motions(const ContactModel& m, std::span<const RigidMotion> segments, std::span<RigidMotion> surfaces) {
  assert(surfaces.size() >= m.surfaces.size());
  for (std::size_t i = 0; i < m.surfaces.size(); ++i) {
    const ContactSurface& s = m.surfaces[i];
    const RigidMotion& seg = segments[static_cast<std::size_t>(s.segment)];
    complete_surface_motion(s, seg, surface_centre(s, seg), surfaces[i]);
  }
}

namespace {

// What the narrow phase found of a pair's surface against its plane (ContactState::geometry).
enum PairGeometry : std::uint8_t {
  kClear = 0,          // wholly in front of the plane's (infinite) surface
  kOutsideBounds = 1,  // crossing the plane's surface beyond its bounding rectangle
  kInsideBounds = 2,   // crossing it within the bounds
};

// Narrow phase for one pair whose bounding sphere crosses its plane: exact geometry, Fig. 4 /
// Eq. (3) normal force and friction from the committed hysteresis state (not changed). The pair
// is in contact when it crosses within the bounds, the plane is deployed, and it did not come
// from behind (PairSide::behind). Returns the geometry.
PairGeometry compute_pair_result(const ContactModel& m, ContactState& s, std::size_t k, double t, const ContactInputs& in) {
  const ContactPair& p = m.pairs[k];
  PairResult& r = s.results[k];
  const ContactSurface& surface = m.surfaces[static_cast<std::size_t>(p.surface)];
  const ContactPlane& plane = m.planes[static_cast<std::size_t>(p.plane)];
  const Plane& w = s.world_planes[static_cast<std::size_t>(p.plane)];
  const RigidMotion& body = s.surface_motion[static_cast<std::size_t>(p.surface)];
  // Exact depth and deepest point (same geometry as compute_plane_penetration, without the
  // result struct); then bounds, and the velocities only for pairs really in contact.
  Vec3 deepest;
  const double depth = penetration_depth(surface.shape, body, w, &deepest);
  if (depth <= 0.0) return kClear;
  const Vec3 on_plane = deepest + depth * w.normal;
  if (w.bounded) {
    const Vec3 in_plane = on_plane - w.point;
    if (std::abs(in_plane.dot(w.axis_u)) > w.half_u || std::abs(in_plane.dot(w.axis_v)) > w.half_v) return kOutsideBounds;
  }
  // A pair that came from behind (round an edge, or past a bag's face when it deployed) acts
  // once it is within the padding itself: no deeper than the curve's point 3, where the padding
  // bottoms (its thickness). A part inside the padding is loaded by it whichever face it came
  // through (a head that settles onto the top of a seat back); deeper it is behind the padding,
  // in or beyond the structure, and passes without force.
  if (t < plane.active_from) return kInsideBounds;
  if (s.side[k] == PairSide::behind && (p.record_only || depth > p.curve.deflection[2])) return kInsideBounds;
  const Vec3 relative_velocity =
      point_velocity(body, deepest) - point_velocity(in.frames[static_cast<std::size_t>(plane.frame)], deepest);
  const double rate = -w.normal.dot(relative_velocity);  // d(depth)/dt, as in compute_plane_penetration
  r.in_contact = true;
  r.penetration = depth;
  r.rate = rate;
  r.normal = w.normal;
  r.contact_point = on_plane;
  r.friction_force.setZero();
  r.normal_force = 0.0;
  switch (p.application) {
    case ForceApplication::contact_point: r.application_point = deepest; break;
    case ForceApplication::mass_center:
      r.application_point = in.segments[static_cast<std::size_t>(surface.segment)].position;
      break;
    case ForceApplication::reference_point:
      r.application_point = in.reference_points[static_cast<std::size_t>(p.reference_point)];
      break;
  }
  if (p.record_only) return kInsideBounds;
  r.normal_force = contact_force(p.curve, s.elements[k], depth, rate);  // Eq. (3)
  const Vec3 slip = relative_velocity + rate * w.normal;  // tangential part: v - (v.n) n
  r.friction_force = friction_force(p.friction, r.normal_force, slip);
  return kInsideBounds;
}

// Pair k's surface, its full motion in s.surface_motion (computed unless surface_ready says so).
std::size_t ready_surface(const ContactModel& m, ContactState& s, std::uint32_t k, const ContactInputs& in) {
  const auto sf = static_cast<std::size_t>(m.pairs[k].surface);
  if (!s.surface_ready[sf]) {
    const ContactSurface& surface = m.surfaces[sf];
    const RigidMotion& seg = in.segments[static_cast<std::size_t>(surface.segment)];
    complete_surface_motion(surface, seg, surface_centre(surface, seg), s.surface_motion[sf]);
    s.surface_ready[sf] = 1;
  }
  return sf;
}

// All pairs: broad phase, then the narrow phase for the candidates; keeps the list of touching
// pairs (ascending pair index, the order their forces are summed in) so that only they are
// written. `commit`: also measures undeployed planes and stores every pair's geometry in
// s.geometry (for the side bookkeeping of commit_contacts).
void compute_pair_results(const ContactModel& m, ContactState& s, double t, const ContactInputs& in, bool commit) {
  assert(in.segments.size() >= static_cast<std::size_t>(m.segment_count));
  for (std::size_t i = 0; i < s.touching_count; ++i) s.results[s.touching[i]].in_contact = false;
  std::fill(s.surface_ready.begin(), s.surface_ready.end(), std::uint8_t{0});
  s.touching_count = 0;
  if (commit) std::fill(s.geometry.begin(), s.geometry.end(), std::uint8_t{kClear});
  // An evaluation's number and time, to which it ties the pairs it measures (commit_pair_geometry).
  if (!commit) {
    ++s.evaluation;
    s.evaluation_time = t;
  }
  // The candidates, grouped by plane; the narrow phase on the short list, in place.
  std::uint32_t* list = s.touching.data();
  const std::size_t candidates = find_candidate_pairs(m, s, t, in, commit, list);
  for (std::size_t i = 0; i < candidates; ++i) {
    const std::uint32_t k = list[i];
    const std::size_t pl = static_cast<std::size_t>(m.pairs[k].plane);
    // The exact depth only for pairs that may touch: not surely in front of the plane, nor (in an
    // evaluation; a commit records every crossing pair's geometry) wholly beyond an edge.
    // The surface's full motion, once per evaluation, for the surfaces that have candidates.
    const std::size_t sf = ready_surface(m, s, k, in);
    // The test only spares the exact depth of pairs apart: a pair in contact when last measured
    // most likely still is, and goes straight to it (either way the same result).
    if (!s.contact_hint[k] && surely_apart(s.world_planes[pl], s.surface_motion[sf], s.surface_form_axes2[sf], !commit))
      continue;
    const PairGeometry g = compute_pair_result(m, s, k, t, in);
    s.contact_hint[k] = s.results[k].in_contact ? 1 : 0;
    if (commit) {
      s.geometry[k] = g;
    } else {
      s.measured_in[k] = s.evaluation;
      s.measured_geometry[k] = g;
    }
    if (s.results[k].in_contact) list[s.touching_count++] = k;
  }
  // Back to ascending pair index (insertion sort: a few pairs, already sorted within each plane).
  for (std::size_t i = 1; i < s.touching_count; ++i) {
    const std::uint32_t k = list[i];
    std::size_t j = i;
    for (; j > 0 && list[j - 1] > k; --j) list[j] = list[j - 1];
    list[j] = k;
  }
}

// A commit's geometry at the inputs of the last evaluation (commit_contacts, `evaluated`): the
// same as compute_pair_results with `commit` gives, bit for bit, measuring only what that
// evaluation did not. A pair's measurement depends on the inputs and the committed state alone,
// so the pairs the evaluation measured keep its results and geometry. The commit's broad phase
// also takes the planes not yet deployed, and pairs beyond an edge (an evaluation skips both):
// measured here, they are never in contact (compute_pair_result returns before), so the
// evaluation's touching pairs are the commit's. On cami-sled the commits took 9.3M instructions
// before, 6.2M so (docs/performance.md, "Session 15"); the broad phase is the rest.
void commit_pair_geometry(const ContactModel& m, ContactState& s, double t, const ContactInputs& in) {
  std::fill(s.geometry.begin(), s.geometry.end(), std::uint8_t{kClear});
  std::uint32_t* list = s.commit_candidates.data();
  const std::size_t candidates = find_candidate_pairs(m, s, t, in, true, list);
  for (std::size_t i = 0; i < candidates; ++i) {
    const std::uint32_t k = list[i];
    if (s.measured_in[k] == s.evaluation) {
      s.geometry[k] = s.measured_geometry[k];
      continue;
    }
    const std::size_t pl = static_cast<std::size_t>(m.pairs[k].plane);
    // surface_ready still holds the evaluation's surfaces (the same inputs): only the others.
    const std::size_t sf = ready_surface(m, s, k, in);
    if (!s.contact_hint[k] && surely_apart(s.world_planes[pl], s.surface_motion[sf], s.surface_form_axes2[sf], false))
      continue;
    s.geometry[k] = compute_pair_result(m, s, k, t, in);
    assert(!s.results[k].in_contact);
    s.contact_hint[k] = 0;
  }
}

// The side each pair came from, after an accepted step (PairSide). A penetration that begins
// within the bounds of a deployed plane engages it; one that begins beyond an edge or before
// deployment is behind, until it is in front again or within the bounds no deeper than the
// padding's thickness, point 3 (compute_pair_result). An engaged pair that slides over an edge while still penetrating stays
// engaged (it may slide back onto the face); leaving the plane's half-space resets to front.
// Reads s.plane_was_active of the last accepted step.
void update_side(const ContactModel& m, ContactState& s, std::size_t k, double t) {
  const auto pl = static_cast<std::size_t>(m.pairs[k].plane);
  const bool active = t >= m.planes[pl].active_from;
  PairSide& side = s.side[k];
  const auto g = static_cast<PairGeometry>(s.geometry[k]);
  if (g == kClear) side = PairSide::front;
  else if (!active) side = PairSide::behind;
  else if (g == kInsideBounds) {
    if (s.results[k].in_contact) side = PairSide::engaged;
    else if (!s.plane_was_active[pl]) s.deployed_behind[k] = 1;  // behind, and the plane just deployed
  } else if (side == PairSide::front) side = PairSide::behind;  // crossed beyond an edge
}

// Eight pairs' geometry all kClear (0) and idle all 1.
bool all_idle_and_clear(const std::uint8_t* geometry, const std::uint8_t* idle) {
  std::uint64_t g = 0, i = 0;
  std::memcpy(&g, geometry, sizeof g);
  std::memcpy(&i, idle, sizeof i);
  return g == 0 && i == 0x0101010101010101ULL;
}

}  // namespace

void evaluate_contacts(const ContactModel& m, ContactState& s, double t, const ContactInputs& in,
                       std::span<SegmentWrench> wrenches) {
  assert(wrenches.size() >= static_cast<std::size_t>(m.segment_count));
  compute_pair_results(m, s, t, in, false);
  for (int i = 0; i < m.segment_count; ++i) wrenches[static_cast<std::size_t>(i)] = SegmentWrench{};
  for (std::size_t i = 0; i < s.touching_count; ++i) {
    const std::size_t k = s.touching[i];
    const PairResult& r = s.results[k];
    if (m.pairs[k].record_only) continue;
    const int seg = m.surfaces[static_cast<std::size_t>(m.pairs[k].surface)].segment;
    SegmentWrench& w = wrenches[static_cast<std::size_t>(seg)];
    const Vec3 f = r.normal_force * r.normal + r.friction_force;
    w.force += f;
    w.moment += (r.application_point - in.segments[static_cast<std::size_t>(seg)].position).cross(f);
  }
}

void commit_contacts(const ContactModel& m, ContactState& s, double t, const ContactInputs& in, bool evaluated) {
  // `evaluated` vouches that the last evaluation was at these inputs; its time must agree.
  if (evaluated && s.evaluation > 0 && std::memcmp(&s.evaluation_time, &t, sizeof t) == 0) commit_pair_geometry(m, s, t, in);
  else compute_pair_results(m, s, t, in, true);
  const RigidMotion& aircraft = in.frames[static_cast<std::size_t>(m.aircraft_frame)];
  const std::size_t np = m.pairs.size();
  for (std::size_t k = 0; k < np; ++k) {
    // A pair clear of its plane now and when last committed is at rest (element reset, no open
    // event, side front): committing it again would leave every bit as it is (ContactState::idle).
    // Most pairs are; eight at a time while all eight are.
    if (k % 8 == 0 && k + 8 <= np && all_idle_and_clear(s.geometry.data() + k, s.idle.data() + k)) {
      k += 7;
      continue;
    }
    const bool clear = s.geometry[k] == kClear;
    if (clear && s.idle[k]) continue;
    const PairResult& r = s.results[k];
    // Out of contact the element is at zero deformation (and so restarts on its loading curve).
    if (!m.pairs[k].record_only) commit_deflection(m.pairs[k].curve, s.elements[k], r.in_contact ? r.penetration : 0.0);
    record_contact_event(m, s, k, t, aircraft);
    update_side(m, s, k, t);
    s.idle[k] = clear ? 1 : 0;
  }
  for (std::size_t i = 0; i < m.planes.size(); ++i) s.plane_was_active[i] = t >= m.planes[i].active_from ? 1 : 0;
}

}  // namespace seatsim
