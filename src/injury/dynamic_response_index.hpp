#pragma once
// Dynamic Response Index: lumped spine d2x/dt2 + 2 zeta wn dx/dt + wn^2 x = A(t), x = spinal
// compression, A = seat/pelvis acceleration along the spine (positive = eyeballs-down, seat
// accelerating upward); DRI = wn^2 x_max / g (criteria.md §3.1; SOM-LA "Program Output": driven by
// the component of pelvic acceleration parallel to the spine). And the Brinkley multi-axis
// dynamic-response model (criteria.md §3.2, parameters UNVERIFIED).
#include <array>
#include <span>
#include <string_view>
#include <vector>

namespace seatsim {

struct SdofParameters {
  double omega_rad_s = 0.0;  // undamped natural frequency, rad/s
  double zeta = 0.0;         // damping ratio
};

// DRI spine model, omega_n = 52.9 rad/s, zeta = 0.224 [V] (criteria.md §3.1, MIL-S-9479 lineage).
inline constexpr SdofParameters kDriSpine{52.9, 0.224};

// Initial state of the spine model. kEquilibrium: x = u_0 / wn^2, x' = 0 (static equilibrium
// under the first sample). It equals criteria.md's rest condition (x = x' = 0) for a record that
// starts at zero, and, for a record that carries gravity (an accelerometer reads 1 g at rest),
// keeps the 1 g preload from being applied as a step at t0 (which would add a spurious
// 0.49 g overshoot). kRest: x = x' = 0 whatever the first sample.
enum class SdofStart { kEquilibrium, kRest };

// Response x(t_k) (m) of the SDOF to the input sampled every dt_s (m/s^2) and taken piecewise
// linear between samples. The solution is exact for that input: one ramp-invariant step
// x_{k+1} = Phi x_k + G0 u_k + G1 (u_{k+1} - u_k), Phi, G0, G1 from the exponential of the
// augmented 4x4 system matrix.
std::vector<double> compute_sdof_response(std::span<const double> input_m_s2, double dt_s,
                                          SdofParameters p,
                                          SdofStart start = SdofStart::kEquilibrium);

struct DriResult {
  double dri = 0.0;                // wn^2 x_max / g (dimensionless); 0 if never compressed
  double t_s = 0.0;                // time of the maximum compression, s
  double max_compression_m = 0.0;  // x_max, m
};

// DRI of `spinal_accel_m_s2` (positive = eyeballs-down), first sample at t0_s.
DriResult compute_dri(std::span<const double> spinal_accel_m_s2, double dt_s, double t0_s,
                      SdofParameters p = kDriSpine, SdofStart start = SdofStart::kEquilibrium);

// ---- Brinkley model (criteria.md §3.2; every number [R], UNVERIFIED) ----
inline constexpr std::string_view kBrinkleySource =
    "Brinkley, Specker & Mosher, AGARD CP-472 (1989/90), as recalled in criteria.md §3.2 [R, "
    "UNVERIFIED]: parameters and limits not checked against a primary source";

struct BrinkleyDirection {
  SdofParameters sdof;
  std::array<double, 3> limits;  // low, medium, high risk |DR| limits (positive magnitudes)
};

// Axes of the seat/occupant interface: x eyeballs in (+) / out (-), y lateral, z eyeballs
// down (+) / up (-).
struct BrinkleyModel {
  std::array<BrinkleyDirection, 3> positive{{{{62.8, 0.20}, {35.0, 40.0, 46.0}},
                                             {{58.0, 0.09}, {14.0, 17.0, 22.0}},
                                             {{52.9, 0.224}, {15.2, 18.0, 22.8}}}};
  std::array<BrinkleyDirection, 3> negative{{{{60.8, 0.04}, {28.0, 35.0, 46.0}},
                                             {{58.0, 0.09}, {14.0, 17.0, 22.0}},
                                             {{47.1, 0.24}, {13.4, 16.5, 20.4}}}};
};

struct BrinkleyResult {
  std::array<double, 3> dr_max{};  // peak positive DR per axis (from the + direction model)
  std::array<double, 3> dr_min{};  // peak negative DR per axis (from the - direction model)
  std::array<double, 3> beta{};    // max over t of beta(t) for the low, medium, high limits
  std::array<double, 3> beta_t_s{};  // time of each maximum, s
  bool verified = false;           // parameters are [R] (criteria.md §3.2)
  std::string_view source = kBrinkleySource;
};

// Inputs: accelerations of the seat/occupant interface along the Brinkley axes, m/s^2 (x:
// forward seat acceleration = eyeballs in; z: upward seat acceleration = eyeballs down). Each axis
// is solved twice, with the + and the - direction parameters; at each instant the axis ratio is
// the larger of max(DR+, 0)/L+ and max(-DR-, 0)/L- (conservative reading of "the limit chosen
// by the sign"), and beta(t) = sqrt(sum of squared ratios).
BrinkleyResult compute_brinkley(std::span<const double> ax_m_s2, std::span<const double> ay_m_s2,
                                std::span<const double> az_m_s2, double dt_s, double t0_s,
                                const BrinkleyModel& model = {});
// The same from the six SDOF displacement responses (m; dr_pos[a], dr_neg[a]: axis a with its
// + and - parameters, n samples each): compute_brinkley's second half, scaled in place to DR.
BrinkleyResult brinkley_from_responses(std::array<std::vector<double>, 3>& dr_pos,
                                       std::array<std::vector<double>, 3>& dr_neg, std::size_t n, double dt_s,
                                       double t0_s, const BrinkleyModel& model);

}  // namespace seatsim
