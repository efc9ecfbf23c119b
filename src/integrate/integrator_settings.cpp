#include "integrate/integrator_settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seatsim {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("integrator settings: " + what);
}

void check_components(const std::vector<double>& v, long size, const char* name) {
  if (v.empty()) return;
  require(static_cast<long>(v.size()) == size,
          std::string(name) + " has " + std::to_string(v.size()) + " entries, expected " +
              std::to_string(size) + " (one per state component) or none");
  for (double x : v) require(std::isfinite(x) && x >= 0.0, std::string(name) + " entries must be >= 0");
}

}  // namespace

void check_settings(const IntegratorSettings& s, long size) {
  require(std::isfinite(s.h_min) && s.h_min > 0.0, "h_min must be > 0 s");
  require(std::isfinite(s.h_max) && s.h_max >= 2.0 * s.h_min,
          "h_max must be finite and at least 2 h_min");
  require(std::isfinite(s.h_initial) && s.h_initial >= s.h_min && s.h_initial <= s.h_max,
          "h_initial must lie in [h_min, h_max]");
  require(std::isfinite(s.rtol) && s.rtol >= 0.0, "rtol must be >= 0");
  require(std::isfinite(s.atol) && s.atol >= 0.0, "atol must be >= 0");
  check_components(s.rtol_components, size, "rtol_components");
  check_components(s.atol_components, size, "atol_components");
  if (!s.counted_components.empty()) {
    require(static_cast<long>(s.counted_components.size()) == size,
            "counted_components has " + std::to_string(s.counted_components.size()) + " entries, expected " +
                std::to_string(size) + " (one per state component) or none");
    require(std::find(s.counted_components.begin(), s.counted_components.end(), true) != s.counted_components.end(),
            "counted_components counts no component");
  }
  if (!s.fixed_step) {
    // Each component needs atol > 0, or a component that stays exactly zero would have a
    // zero error scale and demand an exact step.
    for (long i = 0; i < size; ++i) {
      const double a = s.atol_components.empty() ? s.atol : s.atol_components[i];
      require(a > 0.0, "component " + std::to_string(i) + " has atol = 0; give atol > 0");
    }
  }
}

std::string_view to_string(IntegrationMethod method) {
  switch (method) {
    case IntegrationMethod::adams_moulton: return "adams_moulton";
    case IntegrationMethod::dormand_prince: return "dormand_prince";
    case IntegrationMethod::runge_kutta4: return "runge_kutta4";
    case IntegrationMethod::chebyshev_rkc: return "chebyshev_rkc";
  }
  return "unknown";
}

std::string_view to_string(IntegrationStatus status) {
  switch (status) {
    case IntegrationStatus::completed: return "completed";
    case IntegrationStatus::step_underflow: return "step_underflow";
    case IntegrationStatus::nonfinite: return "nonfinite";
    case IntegrationStatus::stopped: return "stopped";
  }
  return "unknown";
}

}  // namespace seatsim
