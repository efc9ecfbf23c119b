#pragma once
// seatsim's restraint system (Laananen, SOM-LA, "External Forces", Fig. 5): lap belt alone, lap
// belt with a diagonal shoulder belt over either shoulder, or lap belt with a double shoulder
// harness. Sections run from anchors A1..A4 (seat or airframe; the caller passes their current
// world positions and velocities) to the massless buckle B, wrap the lower-torso (lap) or
// upper-torso (shoulder) ellipsoid, and slide over it. Output: section tensions, the belt loads on
// the pelvis and chest and the wrenches to add to the occupant.
//
// Use: set_restraint_slide() then compute_restraint_forces() at every right-hand-side evaluation
// (pure: the state is const; it returns the slide rates to integrate), commit_restraint_state()
// once per accepted step (hysteresis, capstan splits, reel, buckle mode, submarining). Belt and
// latch-plate sliding over the body are integrated states (docs/restraint.md §5, §10).
// World (inertial) frame, SI units.
#include <Eigen/Core>
#include <array>
#include <span>
#include <string_view>

#include "math/wrench.hpp"
#include "restraint/belt_wrap.hpp"
#include "restraint/inertia_reel.hpp"
#include "restraint/submarining.hpp"
#include "restraint/webbing.hpp"

namespace seatsim {

inline constexpr int kBeltSectionCount = 4;
// Section slots. Diagonal belt: kShoulderSection from A3. Double harness: kShoulderSection is the
// left strap (A3 over the left shoulder), kShoulderRightSection the right strap (A4).
inline constexpr int kLapLeftSection = 0;        // A1 - B
inline constexpr int kLapRightSection = 1;       // A2 - B
inline constexpr int kShoulderSection = 2;       // A3 - B over the chest
inline constexpr int kShoulderRightSection = 3;  // A4 - B (double harness only)

// Integrated slide state (docs/restraint.md §5): 3 per section, the displacement of its contact
// point since the fit (segment frame, m), then 3 for the latch plate resting on the pelvis (its
// displacement since it came to rest there, pelvis frame, m). The occupant's integrator carries
// them; compute_restraint_forces() gives their rates from a regularised Coulomb law.
inline constexpr int kRestraintSlideSize = 3 * kBeltSectionCount + 3;

// A lower bound of the capstan ratio e^x (x = mu theta >= 0) without calling exp: the Taylor
// terms 1 + x + x^2/2, all positive, less a 1e-15 margin that covers their rounding (~3 ulp) and
// libm's (< 1 ulp). A belt held against this ratio is held against e^x, so the capstan test may
// skip exp (restraint_system.cpp). Tested against std::exp in tests/restraint/capstan_bound_test.cpp.
inline double capstan_ratio_lower_bound(double x) { return (1.0 + x * (1.0 + 0.5 * x)) * (1.0 - 1e-15); }
inline constexpr int kBuckleSlideOffset = 3 * kBeltSectionCount;
using RestraintSlide = Eigen::Matrix<double, kRestraintSlideSize, 1>;

enum class RestraintConfiguration { lap, lap_diagonal_left, lap_diagonal_right, lap_double_harness };
enum class RestraintBody { pelvis, upper_torso };

struct BeltSectionModel {
  WebbingModel webbing;                     // table, free length (slack included), friction on the body
  int anchor = 0;                           // 0..3 = A1..A4, index into RestraintInput anchors
  RestraintBody body = RestraintBody::pelvis;  // ellipsoid the section wraps
  Vec3 initial_contact = Vec3::Zero();      // segment frame, m: where the belt first lies on the body
  InertiaReelModel reel;                    // optional inertia reel at the anchor (shoulder straps)
  // Shoulder guide: the strap runs from its anchor straight to this point fixed on the body (the
  // top of the shoulder, between neck and acromion, where the clavicle holds it), then wraps the
  // ellipsoid to the buckle. It passes the guide like a frictionless slip ring. Without it a
  // strap on a lone chest ellipsoid slides off over the top as the torso flexes forward.
  bool guided = false;
  Vec3 guide = Vec3::Zero();                // segment frame, m (just outside the ellipsoid)
  // Lowest height (segment z, m) the belt's application point may slide to: the top of the thighs
  // for a lap belt, which a real lap belt cannot pass downward. -inf: no limit.
  double min_contact_z = -1e300;
};

struct RestraintModel {
  RestraintConfiguration configuration = RestraintConfiguration::lap_diagonal_left;
  std::array<BeltSectionModel, kBeltSectionCount> sections;  // unused slots are ignored
  BeltEllipsoid pelvis_surface;      // lower-torso belt surface, pelvis axes
  BeltEllipsoid upper_torso_surface; // upper-torso belt surface, upper-torso axes
  // Penalty stiffness of the buckle on the pelvis ellipsoid, N/m. Assumption (see
  // restraint_assumptions()): stiff enough that 10 kN of lap load sinks the buckle 1 cm.
  double buckle_contact_stiffness = 1.0e6;
  // Coulomb friction of the buckle on the pelvis, -. > 0: a buckle resting on the pelvis sticks
  // to it (moves with the pelvis) until the tangential pull exceeds mu N, then slides over it by
  // the regularised law (slide_relaxation_time). 0: the buckle slides freely (Newton equilibrium).
  double buckle_friction = 0.0;
  // Width of the latch plate along the lap-belt path, m (docs/restraint.md §4): a resting plate
  // spans an arc of this length on the pelvis ellipsoid, the lap halves end at its two edges and
  // leave them along the surface, so their pulls meet at an angle w / R (R the surface's radius
  // of curvature along the belt) and press the plate on with N = (T1 + T2) sin(w / 2R) (minus the
  // shoulder strap's outward pull). 0: a point plate, which the lap halves leave tangentially and
  // so press on with ~0 N (friction then holds nothing). The case default, 7 cm, is reasoned in
  // src/sim/compile_restraint.cpp (assumption restraint.latch_plate_width).
  double latch_plate_width = 0.0;
  Vec3 asis_point = Vec3::Zero();    // pelvis axes, m: anterior-superior iliac spine (submarining line)
  double submarining_min_tension = 1000.0;  // N, lap tension from which the criterion applies
  // Relaxation time of the regularised friction law for sliding (belt over the body, latch plate
  // over the pelvis), s: beyond the friction limit the slide rate is the excess force over
  // (tau x the stiffness that resists the slide), so the excess decays as exp(-t / tau).
  // Assumption restraint.sliding_lag: 0.1 ms. The law lags the Coulomb limit by an excess of about
  // tau k v (k the stiffness resisting the slide, v its speed): on cami-sled the latch plate slides
  // at ~4 m/s against k ~ 6e5 N/m, so at 0.5 ms (the first choice) it lagged by ~1.2 kN and the
  // head peak came out 22 % under the tau -> 0 answer (the quasi-static slide at accepted steps);
  // at 0.1 ms the peaks are within ~1-5 % of it (docs/validation.md, Numerical convergence).
  // Explicit integrators stay stable for h < ~3 tau, above cami-sled's ~30 us mean step.
  double slide_relaxation_time = 1e-4;
  // true (case: restraint.sliding: integrated): sliding is integrated by the regularised law
  // above (slide_rate), so the error control sees it. false (default, accepted_step): a
  // quasi-static slide at each accepted step (relax_restraint_positions, called by the run's
  // accept step), outside the error control. Not the default yet: the accepted-step latch plate
  // is glued by a failed Newton solve on cami-sled, and un-gluing it moves every belted case's
  // figures (docs/restraint.md §10), which the lead should judge first.
  bool integrated_sliding = false;
  int buckle_max_iterations = 12;          // Newton cap per evaluation
  // N, force residual accepted at the buckle, plus 1e-6 x the sum of tensions: 0.01 N is far below
  // any belt load of interest and above the geometric round-off floor (~1e-3 N at 1e5 N/m).
  double buckle_tolerance = 1e-2;
};

// Which slots a configuration uses.
bool section_active(RestraintConfiguration c, int section);

// Default ASIS point: on the pelvis ellipsoid's x-z section, 30 deg above its centre, in front.
// An assumption listed by restraint_assumptions(); replace it with a measured pelvis landmark.
Vec3 default_asis_point(const BeltEllipsoid& pelvis);

// Load-time check of the model; throws std::invalid_argument naming the section.
void check_restraint_model(const RestraintModel& m);

// Per-evaluation inputs from the seat, airframe and occupant modules.
struct RestraintInput {
  std::array<Vec3, kBeltSectionCount> anchor_position = zero_vec3s<kBeltSectionCount>();  // A1..A4, world, m
  std::array<Vec3, kBeltSectionCount> anchor_velocity = zero_vec3s<kBeltSectionCount>();  // world, m/s
  RestraintBodyMotion pelvis;       // lower-torso segment (mass centre, axes, velocities)
  RestraintBodyMotion upper_torso;  // upper-torso segment
};

struct BeltSectionState {
  Vec3 contact = Vec3::Zero();  // segment frame, m: belt position on its ellipsoid (plane of the path)
  Vec3 contact_origin = Vec3::Zero();  // segment frame, m: contact = contact_origin + slide displacement
  double split = 0.0;           // m, free length on the anchor side of the application point (capstan)
  std::array<ForceDeflectionState, 2> webbing{};  // [0] anchor side, [1] buckle side (mu = 0: equal)
  InertiaReelState reel;
};

// Everything of the restraint that changes during a run, updated by commit_restraint_state().
struct RestraintState {
  std::array<BeltSectionState, kBeltSectionCount> sections{};
  Vec3 buckle_position = Vec3::Zero();  // world, m, last accepted (warm start)
  bool buckle_on_pelvis = false;        // resting (stuck) on the pelvis; only with buckle_friction > 0
  Vec3 buckle_on_pelvis_at = Vec3::Zero();  // pelvis frame, m, where it rests then
  Vec3 buckle_origin = Vec3::Zero();  // pelvis frame, m: buckle_on_pelvis_at = on-surface(origin + slide)
  Vec3 buckle_slide = Vec3::Zero();   // pelvis frame, m: the latch plate's slide displacement last set
  SubmariningState submarining;
};

// What one section does at one evaluation.
struct BeltSectionForces {
  bool active = false;
  bool in_contact = false;        // wrapped over its ellipsoid and taut
  double length = 0.0;            // m, path length anchor -> buckle
  double rate = 0.0;              // m/s, dL/dt
  double tension_anchor = 0.0;    // N, anchor side (what a load cell near the anchor reads)
  double tension_buckle = 0.0;    // N, buckle side (differs only with friction on the body)
  double deflection_anchor = 0.0; // m, elongation fed to the webbing curve, anchor side
  double deflection_buckle = 0.0; // m, buckle side
  double split = 0.0;             // m, free length on the anchor side after capstan slip
  double wrap_angle = 0.0;        // rad
  double reel_payout = 0.0;       // m, webbing paid out by the reel (0 without a reel)
  double spool_deflection = 0.0;  // m, payout since the reel locked
  bool reel_locked = false;
  Vec3 body_force = Vec3::Zero();         // N, world: resultant normal load on the body
  Vec3 application_point = Vec3::Zero();  // world, m, where it acts (on the arc of contact)
  Vec3 contact_normal = Vec3::Zero();     // unit outward surface normal there
  Vec3 anchor_force = Vec3::Zero();       // N, world, on the anchor (for the seat/airframe)
  Vec3 buckle_force = Vec3::Zero();       // N, world, on the buckle
  Vec3 lift_anchor = Vec3::Zero();        // world, where the belt leaves the body toward the anchor
  Vec3 lift_buckle = Vec3::Zero();        // world, toward the buckle
  Vec3 guide_force = Vec3::Zero();        // N, world: load on the body at the shoulder guide (guided only)
  Vec3 guide_point = Vec3::Zero();        // world, m
};

struct RestraintForces {
  std::array<BeltSectionForces, kBeltSectionCount> sections{};
  Vec3 buckle_position = Vec3::Zero();       // world, m, equilibrium this evaluation
  Vec3 buckle_contact_force = Vec3::Zero();  // N, world, pelvis on buckle
  int buckle_iterations = 0;
  bool buckle_converged = false;
  bool buckle_stuck = false;                 // held by friction on the pelvis this evaluation
  // N, resting plate only: the sections' pull pressing it onto the pelvis along the surface normal
  // at its centre (< 0: pulled outward; it lifts off at the next accepted step), and the
  // tangential part of that pull (what friction mu_b N must hold).
  double buckle_normal_load = 0.0;
  double buckle_tangential_load = 0.0;
  // World, m: where the lap halves end (the plate's edges while it rests with a width; else B).
  std::array<Vec3, 2> plate_edges = zero_vec3s<2>();
  SegmentWrench pelvis;       // all restraint loads on the lower torso (lap sections + buckle)
  SegmentWrench upper_torso;  // shoulder sections
  Vec3 pelvis_belt_load = Vec3::Zero();  // N, resultant normal load of the belts on the pelvis
  Vec3 chest_belt_load = Vec3::Zero();   // N, on the upper torso
  bool lap_belt_loaded = false;          // some lap section above submarining_min_tension
  double lap_belt_height_above_asis = 0.0;  // m, highest loaded lap application point above the ASIS line
  bool submarining = false;              // lap belt loaded and above the ASIS line
  // d/dt of the slide state (layout of RestraintSlide): belt contact points and latch plate
  // sliding over the body where the load exceeds the friction limit; 0 while they stick.
  RestraintSlide slide_rate = RestraintSlide::Zero();
};

// One section between given end points P (anchor side) and Q (buckle side), with their
// velocities (world): path, tensions (capstan slip and reel included), body load. `stiffness`
// (dT/dL of the buckle side, N/m) and `straight_q` (m) feed the buckle Newton iteration; may be null.
void compute_section_forces(const BeltSectionModel& m, const BeltSectionState& s, const BeltEllipsoid& surface,
                            const RestraintBodyMotion& body, const Vec3& p, const Vec3& vp, const Vec3& q,
                            const Vec3& vq, BeltSectionForces& out, double* stiffness = nullptr,
                            double* straight_q = nullptr);

// Initial state: belts at their initial contact points (frictionless sections settled to their
// least-length position), buckle at `buckle_position` (world), fresh hysteresis.
RestraintState make_restraint_state(const RestraintModel& m, const RestraintInput& in, const Vec3& buckle_position);

// Whether two states are the same bit for bit: every field, doubles by their bits (so -0 and +0
// differ and a NaN equals itself). Everything the restraint functions read of a state is in it, so
// a fit loop whose pass leaves the state as it found it has reached a fixed point: further passes
// would repeat that pass exactly, and it may stop there with the same result.
bool same_restraint_state(const RestraintState& a, const RestraintState& b);

// Path length (m) of a section for the current state: use it with fit_free_length() to fit the
// belts at the initial position.
double section_path_length(const RestraintModel& m, const RestraintState& s, const RestraintInput& in, int section);

// Sets the state's belt contact points and the resting latch plate's position from the
// integrated slide displacements y (contact = origin + y; the latch plate projected on the pelvis
// surface). Call before each compute_restraint_forces() of a run.
void set_restraint_slide(const RestraintModel& m, RestraintState& s, const RestraintSlide& y);
// Makes the current positions the origins (call at the fit, with y = 0 from then on).
void reset_restraint_slide_origin(RestraintState& s);

// Quasi-static placement, for the fit and, without integrated_sliding, at each accepted step: moves each unguided belt to its
// friction-limited (or least-length) plane for the evaluated tensions, and the resting latch
// plate to where friction holds it, at once. A few calls with compute_restraint_forces() in
// between let belts and buckle find their places before the crash starts.
void relax_restraint_positions(const RestraintModel& m, RestraintState& s, const RestraintInput& in,
                               const RestraintForces& f);

// Whether an evaluation computes the slide rates (integrated sliding's derivative, §5): they cost a
// second evaluation of every section that slides (its stiffness by a difference), and an
// evaluation whose derivative is not used (an output sample, the commit at an accepted state)
// needs only the forces. With skip, out.slide_rate is zero; every other output is the same.
enum class SlideRates { compute, skip };

// One evaluation: buckle equilibrium, tensions, loads, wrenches and slide rates. Pure (state
// unchanged), no allocation, no exceptions.
void compute_restraint_forces(const RestraintModel& m, const RestraintState& s, const RestraintInput& in,
                              RestraintForces& out, SlideRates rates = SlideRates::compute);

// Accept a step at time t (s) of length dt (s): commit webbing and spool hysteresis, capstan
// splits, reel locking, buckle warm start and resting (a free buckle that touches the pelvis
// comes to rest there), submarining record. Sliding is not done here: it is integrated.
void commit_restraint_state(const RestraintModel& m, RestraintState& s, const RestraintInput& in,
                            const RestraintForces& f, double time, double dt);

// Numbers this module chose without a measured source, for a run's `assumptions` list.
struct RestraintAssumption {
  std::string_view key;
  std::string_view text;
};
std::span<const RestraintAssumption> restraint_assumptions();

}  // namespace seatsim
