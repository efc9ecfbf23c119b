#pragma once
// Energy absorber (paper: "a device, operating in tension or compression ... between the seat pan
// and supporting structure ... described by input of its operating load and stroke limit").
//
// One-dimensional, rigid–plastic with a small elastic onset: the force rises with the onset
// stiffness k_e until it reaches the operating (stroking) load F_op, then the device strokes at
// F_op (or at F_op(plastic stroke) from an optional table) — that plastic stroke is permanent.
// When the plastic stroke reaches the stroke limit the device bottoms out: beyond the elastic
// range the stop adds the bottoming stiffness. Unloading is elastic along k_e; the device does
// not push back against its working sense (a crushed honeycomb or a wire bender carries no
// reversed load), so the force is never negative. Optional rate factor of the paper's Eq. (3)
// form on the stroking load: F = F_op (1 + C·ṡ) for ṡ > 0.
//
// Stroke s is measured in the working sense (shortening for Compression, extension for Tension),
// m; the force is the magnitude resisting that stroke, N. The seat pan above the absorber has its
// own mass and one stroking DOF integrated with the occupant: evaluate the force at the
// integrator's stages with compute_energy_absorber_force, and call commit_energy_absorber once
// per accepted step.
#include <string_view>

#include "math/table.hpp"

namespace seatsim {

enum class AbsorberMode { Compression, Tension };

// Onset stiffness default: data.md §5.3 [D] gives 1–5 MN/m "small elastic onset"; 2 MN/m puts the
// elastic deflection at a 10 kN operating load at 5 mm, small against strokes of 0.1–0.3 m.
inline constexpr double kDefaultAbsorberOnsetStiffness = 2.0e6;  // N/m
inline constexpr std::string_view kAbsorberOnsetAssumption =
    "energy absorber onset stiffness 2 MN/m (data.md §5.3 [D] range 1-5 MN/m; chosen, not measured)";
// Bottoming stiffness default: a metal-to-metal stop through the seat's post/bucket structure; taken
// 25 x the onset stiffness (50 MN/m: 1 mm per 50 kN) so the stop is stiff against the stroke but
// does not make the integrator's step collapse. Physical reasoning only; replace with test data.
inline constexpr double kDefaultAbsorberBottomingStiffness = 5.0e7;  // N/m
inline constexpr std::string_view kAbsorberBottomingAssumption =
    "energy absorber bottoming stiffness 50 MN/m (25 x onset; physical reasoning, not measured)";

struct EnergyAbsorberModel {
  AbsorberMode mode = AbsorberMode::Compression;
  double operating_load = 0.0;   // F_op, N (used when load_vs_stroke is empty)
  Table load_vs_stroke;          // optional F_op (N) against plastic stroke (m), held past its ends
  double stroke_limit = 0.0;     // plastic stroke available before bottoming, m
  double onset_stiffness = kDefaultAbsorberOnsetStiffness;        // k_e, N/m
  double bottoming_stiffness = kDefaultAbsorberBottomingStiffness;  // k_b, N/m
  double rate_coefficient = 0.0; // C, s/m (Eq. (3) form); 0 = rate independent
};

struct EnergyAbsorberState {
  double plastic_stroke = 0.0;   // permanent stroke, m
  double stroke = 0.0;           // total stroke at the last commit, m
  double force = 0.0;            // force at the last commit, N
  double absorbed_energy = 0.0;  // plastic work Σ F_op Δs_p, J
  bool bottomed = false;         // plastic stroke has reached the limit
};

struct EnergyAbsorberResponse {
  double force = 0.0;            // N, >= 0, resisting the stroke
  double plastic_stroke = 0.0;   // m, what the plastic stroke would become if committed
  bool stroking = false;         // on the operating load
  bool bottomed = false;
};

// Operating load at a plastic stroke (table or constant), N.
double absorber_operating_load(const EnergyAbsorberModel& model, double plastic_stroke);

// Force for a trial stroke and stroke rate from the committed state (does not change it).
EnergyAbsorberResponse compute_energy_absorber_force(const EnergyAbsorberModel& model, const EnergyAbsorberState& state,
                                                     double stroke, double stroke_rate);

// Accepts the step: the plastic stroke becomes permanent, absorbed energy is accumulated.
void commit_energy_absorber(const EnergyAbsorberModel& model, EnergyAbsorberState& state, double stroke,
                            double stroke_rate);

}  // namespace seatsim
