#pragma once
// Contact model (what does not change during a run) and contact state (what does): rigid body
// surfaces fixed to occupant segments, planes fixed to moving frames (aircraft floor and cabin,
// seat pan and back cushions, inflatable restraint), and the surface x plane pairs that may touch,
// each with its own Fig. 4 force-deflection element, Eq. (3) rate coefficient and friction.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "contact/force_deflection.hpp"
#include "contact/friction.hpp"
#include "contact/surface_plane.hpp"
#include "math/types.hpp"

namespace seatsim {

// Where a pair's normal and friction forces act on the segment.
enum class ForceApplication : std::uint8_t {
  contact_point,    // the deepest point of the surface: the force has a moment about the CoM
  mass_center,      // the paper's placement: the segment mass centre (no moment)
  reference_point,  // a point the caller passes each evaluation (the paper's pan cushion on the
                    // pelvis: the midpoint between the hip joints)
};

// A rigid contact surface fixed to an occupant segment (one of the paper's 23, Fig. 6).
struct ContactSurface {
  std::string name;
  SurfaceShape shape;
  int segment = 0;                       // index of the carrying segment
  Vec3 offset = Vec3::Zero();            // surface centre from the segment CoM, segment axes, m
  Mat3 orientation = Mat3::Identity();   // surface axes in segment axes (columns)
  double bounding_radius = 0.0;          // m, derived by add_surface (cheap rejection)
  // Derived by add_surface (compute_surface_motions' shortcuts; check_contact_model verifies them):
  bool identity_orientation = false;     // orientation is exactly I (+0 off the diagonal): surface axes are the segment's
  bool zero_offset = false;              // offset is exactly (+0, +0, +0): centred on the segment CoM
};

// A plane fixed to a moving frame (index into the frames passed at evaluation).
struct ContactPlane {
  std::string name;
  Plane plane;                           // in the carrying frame's axes
  int frame = 0;                         // 0 = aircraft by convention
  // s: no contact before this time (inflatable restraint trigger); -inf = always present.
  double active_from = -std::numeric_limits<double>::infinity();
};

struct ContactPair {
  int surface = 0;
  int plane = 0;
  ForceDeflectionCurve curve{};          // padding / cushion characteristic (Fig. 4, Eq. (3))
  FrictionModel friction;
  ForceApplication application = ForceApplication::contact_point;
  int reference_point = -1;              // index into ContactInputs::reference_points
  bool record_only = false;              // contact recorded, no force (the paper's cabin planes)
};

struct ContactModel {
  std::vector<ContactSurface> surfaces;
  std::vector<ContactPlane> planes;
  std::vector<ContactPair> pairs;
  int segment_count = 0;                 // wrenches are returned for segments [0, segment_count)
  int aircraft_frame = 0;                // frame whose axes event impact points are given in
  std::size_t event_capacity = 1024;     // events kept; later ones are counted, not stored
};

// Builders (case compilation only; they allocate). Each returns the new index.
int add_surface(ContactModel&, std::string name, const SurfaceShape&, int segment, const Vec3& offset = Vec3::Zero(),
                const Mat3& orientation = Mat3::Identity());
int add_plane(ContactModel&, std::string name, const Plane&, int frame = 0,
              double active_from = -std::numeric_limits<double>::infinity());
int add_pair(ContactModel&, const ContactPair&);
// A cabin plane that only records contact (no force), paired with every surface: the paper's
// treatment of its 10 cabin planes.
void add_record_only_pairs(ContactModel&, int plane);

// Throws std::invalid_argument naming the item unless indices, shapes, normals, bounds and
// curves are valid (non-record pairs need a valid curve). For case checking only.
void check_contact_model(const ContactModel&);

// Modelling choices made in this module that a run should list in its `assumptions`.
std::span<const std::string_view> contact_assumptions();

// -------------------------------------------------------------------------------------------
// State.
// Filled by evaluate_contacts. in_contact is exact for every pair; the other members are those of
// the last evaluation in which the pair was in contact (stale otherwise).
struct PairResult {
  bool in_contact = false;               // penetrating, inside bounds, active
  double penetration = 0.0;              // m
  double rate = 0.0;                     // m/s, d(penetration)/dt
  double normal_force = 0.0;             // N, >= 0 (0 for record_only)
  Vec3 normal = Vec3::Zero();            // unit, world: direction of the normal force on the body
  Vec3 friction_force = Vec3::Zero();    // N, world, on the body
  Vec3 application_point = Vec3::Zero(); // world, m: where the forces act
  Vec3 contact_point = Vec3::Zero();     // world, m: deepest point projected on the plane
};

struct ContactEvent {                    // one contact from first touch to separation
  int surface = 0;
  int plane = 0;
  double start_time = 0.0;               // s, first accepted step in contact
  double end_time = std::numeric_limits<double>::quiet_NaN();  // s, first step out (NaN: open)
  double impact_velocity = 0.0;          // m/s, normal approach speed at first contact
  Vec3 impact_point = Vec3::Zero();      // m, contact point on the plane at first contact, aircraft axes
  double peak_force = 0.0;               // N, largest normal force (0 for record_only)
  double peak_penetration = 0.0;         // m
};

// Which side of its plane a pair's surface came from (commit_contacts, per pair). The planes are
// one-sided: a surface that crossed the plane's (infinite) surface outside its bounds, or while
// the plane was not yet deployed, has come round the edge or was already behind the face; it is
// not pushed out through the face but passes freely until it is in front again (or, within the
// bounds, no deeper than its curve's point 3: inside the padding).
enum class PairSide : std::uint8_t {
  front,    // at the last accepted step wholly in front of the plane (or no step accepted yet)
  engaged,  // penetrating, and the penetration began in front of the face within its bounds
  behind,   // penetrating, but it began outside the bounds or before the plane was deployed
};

// The length of the broad phase's per-surface columns: the surface count rounded up to a multiple
// of four (whole vectors). The padding entries are no surface: centre 0, radius -inf, so that
// every test finds them clear of every plane.
constexpr std::size_t padded_surface_count(std::size_t surfaces) { return (surfaces + 3) / 4 * 4; }

struct ContactState {
  // commit_contacts: the hysteresis of each pair's element (model.pairs order).
  std::vector<ForceDeflectionState> elements;
  // commit_contacts: the side each pair's surface came from (model.pairs order).
  std::vector<PairSide> side;
  // commit_contacts: 1 for a pair committed clear of its plane (geometry kClear), and so at rest:
  // element reset to zero deformation, no open event, side front. Such a pair stays so while it
  // is clear (commit_contacts skips it). 1 in a fresh state, which is at rest.
  std::vector<std::uint8_t> idle;
  // commit_contacts: 1 for a pair whose surface was behind its plane's face when the plane was
  // deployed (an inflatable restraint triggered with the occupant already past its face).
  std::vector<std::uint8_t> deployed_behind;
  // evaluate_contacts: per-pair results of the last evaluation.
  std::vector<PairResult> results;
  // evaluate_contacts scratch (sized by make_contact_state; never resized in a step):
  std::vector<Plane> world_planes;             // (planes) the planes in world axes (those with candidates)
  std::vector<double> plane_local_offset;      // (planes) n.q in the carrying frame's axes, m: from the model
  std::vector<std::uint8_t> plane_was_active;  // (planes) active at the last accepted step
  std::vector<std::uint8_t> geometry;          // (pairs) PairGeometry of the last commit evaluation
  // (padded: padded_surface_count entries) centres, world, m: the broad phase's, to a few ulps
  std::vector<double> surface_x, surface_y, surface_z;
  std::vector<double> surface_radius;          // (padded) bounding radii, m: copied from the model
  std::vector<RigidMotion> surface_motion;     // (surfaces) full motions, of the candidates' surfaces only:
  std::vector<std::uint8_t> surface_ready;     // (surfaces) surface_motion[j] is of this evaluation
  std::vector<Vec3> surface_form_axes2;        // (surfaces) bounding_ellipsoid_axes2, m^2: from the model
  std::vector<double> cell_test;               // (padded) per plane: clearance of the bounding sphere - margin, m; < 0: candidate
  std::vector<std::uint32_t> candidate_surfaces;  // (padded) per plane: the surfaces with cell_test < 0
  std::vector<std::uint32_t> cell_pair_begin;  // (planes x surfaces + 1) the pairs of cell i * surfaces + j:
  std::vector<std::uint32_t> cell_pairs;       // (pairs) cell_pairs[cell_pair_begin[c] .. cell_pair_begin[c + 1]), ascending
  std::vector<std::uint8_t> contact_hint;      // (pairs) in contact when last measured (a hint: may be stale)
  std::vector<std::uint32_t> touching;         // indices of the pairs in contact at the last evaluation
  std::size_t touching_count = 0;
  // What the last evaluation measured, for a commit at its inputs (commit_contacts, `evaluated`):
  std::uint64_t evaluation = 0;                // evaluations so far (compute_pair_results without commit)
  double evaluation_time = 0.0;                // s, the last one's t
  std::vector<std::uint64_t> measured_in;      // (pairs) the evaluation in which the pair was last measured
  std::vector<std::uint8_t> measured_geometry; // (pairs) its PairGeometry then
  std::vector<std::uint32_t> commit_candidates;  // (pairs) scratch: the broad phase of such a commit
  // commit_contacts: events, and the open event of each pair (-1: none).
  std::vector<ContactEvent> events;      // capacity model.event_capacity, never grows in a step
  std::vector<int> open_event;
  std::size_t dropped_events = 0;        // events not stored because the capacity was full
};
ContactState make_contact_state(const ContactModel&);

}  // namespace seatsim
