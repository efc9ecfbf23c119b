#pragma once
// Static strength check of the seat under the emergency-landing ultimate inertia load factors of
// 14 CFR 23.561 / 25.561 (data.md §5.3, tag [V]): the occupant's inertia load n·g·m in one
// direction, applied at the occupant's load points, plus (optionally) the seat structure's own
// inertia, increased event to event until the seat collapses.
#include <string_view>
#include <vector>

#include "math/types.hpp"
#include "seat/seat_analysis.hpp"
#include "seat/seat_model.hpp"

namespace seatsim {

enum class CertificationPart { Part23, Part25 };

// Ultimate inertia load factors for occupants and seats (g, positive magnitudes).
struct EmergencyLandingLoadFactors {
  CertificationPart part;
  std::string_view paragraph;
  double upward, forward, sideward, downward, rearward;  // g; 0 = not a condition of the paragraph
  std::string_view note;
};

// The table (values as transcribed in data.md §5.3 from 14 CFR, tag [V]).
const EmergencyLandingLoadFactors& emergency_landing_load_factors(CertificationPart part);

enum class LoadDirection { Forward, Rearward, Sideward, Upward, Downward };

// Unit vector of the occupant's inertia force in aircraft axes (X forward, Y left, Z up):
// forward +X, rearward −X, sideward +Y (to the left; mirror for the right), upward +Z, downward −Z.
Vec3 load_direction_vector(LoadDirection direction);
double load_factor_for(const EmergencyLandingLoadFactors& factors, LoadDirection direction);

// Share of the occupant's inertia load taken at a node (cushion, lap-belt and shoulder-harness
// attachments, foot rest...). Fractions should sum to 1.
struct OccupantLoadPoint {
  int node = -1;
  double fraction = 0.0;
};

struct StaticStrengthCase {
  std::string_view name;               // e.g. "25.561(b)(3)(ii) forward"
  Vec3 direction = Vec3::UnitX();      // unit vector of the inertia force, aircraft axes
  double design_load_factor = 0.0;     // g (ultimate)
  double occupant_mass = 0.0;          // kg (e.g. 77 kg = 170 lb, 25.561(b))
  std::vector<OccupantLoadPoint> load_points;
  bool include_seat_mass = true;       // add the frame's lumped mass (ρ A L) times n g
  double max_load_factor = 200.0;      // g; the search stops here if nothing collapses
};

StaticStrengthCase make_emergency_landing_case(CertificationPart part, LoadDirection direction, double occupant_mass,
                                               std::vector<OccupantLoadPoint> load_points);

struct StaticStrengthResult {
  double design_load_factor = 0.0;     // g
  bool design_load_reached = false;    // equilibrium exists at the design load factor
  bool collapsed = false;              // a mechanism formed below max_load_factor
  double collapse_load_factor = 0.0;   // g (the max_load_factor if not collapsed)
  double margin_of_safety = 0.0;       // collapse / design − 1
  bool has_first_hinge = false;
  HingeEvent first_hinge;              // parameter = load factor (g) at which it formed
  std::vector<FloorReaction> reactions_at_design;    // floor on seat, N / N m (empty if not reached)
  std::vector<FloorReaction> reactions_at_collapse;  // at the last equilibrium
  std::vector<HingeEvent> events;      // all hinge events, parameter = load factor (g)
  SeatUpdateStatus status = SeatUpdateStatus::Reached;
};

// Load vector for a load factor of 1 g in the case's direction, N.
Eigen::VectorXd build_unit_load_factor_loads(const SeatModel& model, const StaticStrengthCase& c);

StaticStrengthResult run_static_strength(const SeatModel& model, const StaticStrengthCase& c);

}  // namespace seatsim
