#pragma once
// Settings and outcome of a time integration (methods of the paper's "Solution Procedure":
// Adams-Moulton predictor-corrector, started here by Dormand-Prince steps where the paper used
// classical RK4, plus Dormand-Prince 5(4) and RK4 alone).
// Units: times and steps in s; tolerances in the units of each state component.
#include <string>
#include <string_view>
#include <vector>

namespace seatsim {

enum class IntegrationMethod {
  adams_moulton,   // variable-coefficient Adams-Bashforth-Moulton 4 (PECE), Dormand-Prince start (the paper's: RK4)
  dormand_prince,  // embedded Runge-Kutta 5(4), FSAL, PI control, 4th-order dense output
  runge_kutta4,    // classical RK4 alone (step doubling for error control); the paper's ABM starter
  chebyshev_rkc,   // Runge-Kutta-Chebyshev, 2nd order, s stages for stiff real modes (the settle)
};

// Source tag of the default step bounds and tolerances below, for the run's `assumptions`
// list: engineering judgement (docs/integrators.md, "Defaults"), not values from the paper,
// which leaves them to the case's first input block.
inline constexpr std::string_view kIntegratorDefaultsAssumption =
    "integrate/defaults: h_initial 1e-5 s, h_min 1e-9 s, h_max 1e-3 s, rtol 1e-6, atol 1e-8 (SI); "
    "chosen from crash-pulse, contact and 20 kHz output time scales (docs/integrators.md)";

struct IntegratorSettings {
  IntegrationMethod method = IntegrationMethod::adams_moulton;
  // Step bounds, s. The paper's first input block gives an initial step and upper and lower
  // limits; these defaults suit a 0.1-0.3 s crash pulse (docs/integrators.md explains them).
  double h_initial = 1.0e-5;
  double h_min = 1.0e-9;
  double h_max = 1.0e-3;
  // Local error test per component i: |err_i| <= atol_i + rtol_i * max(|y_i(t)|, |y_i(t+h)|),
  // combined as a root-mean-square over the components (Hairer, Norsett & Wanner, Solving ODEs I,
  // Eq. (4.11) of Sec. II.4). Empty vectors use the scalars for every component.
  double rtol = 1.0e-6;
  double atol = 1.0e-8;
  std::vector<double> rtol_components;
  std::vector<double> atol_components;
  // Components that enter the mean of the norm (empty: all). A component that is not part of
  // this problem (an absent seat's stroke, slides that are not integrated) stays zero; counted,
  // it would only dilute the mean and loosen the test on the others.
  std::vector<bool> counted_components;
  // Testing mode: every step is h_initial (the last one shortened to land on t_end), no error
  // control and no rejection. Used to measure the order of each method.
  bool fixed_step = false;
};

enum class IntegrationStatus {
  completed,       // t_end reached
  step_underflow,  // the error test would need a step below h_min
  nonfinite,       // a state or derivative stayed NaN/Inf after retrying smaller steps
  stopped,         // the observer returned false
};

struct IntegrationResult {
  IntegrationStatus status = IntegrationStatus::completed;
  std::string message;         // one line for the run log, filled after the loop
  double t_reached = 0.0;      // time of the last accepted state, s
  long steps = 0;              // accepted steps
  long rhs_evaluations = 0;    // calls of System::derivative
  long rejected_steps = 0;     // steps refused by the error test or retried after NaN/Inf
  double h_last = 0.0;         // last accepted step, s
  double h_min_used = 0.0;     // smallest accepted step, s (0 when no step was taken)
};

// Throws std::invalid_argument naming the offending field when the settings cannot work
// (non-positive or inverted step bounds, negative tolerances, atol = 0 with error control, component
// vectors of the wrong size). `size` is the number of state components.
void check_settings(const IntegratorSettings& settings, long size);

std::string_view to_string(IntegrationMethod method);
std::string_view to_string(IntegrationStatus status);

}  // namespace seatsim
