// Dormand-Prince projects each trial's end state before its FSAL evaluation
// (dormand_prince.hpp): the state accept() receives is projected exactly once, and the system's
// last derivative evaluation before accept() was at exactly that (t, y) (sim/step.cpp's
// accept_step reuses that evaluation). Adams-Moulton and RK4 do the same for a passing trial,
// before its last evaluation (session 14; the Adams method's starting steps are Dormand-Prince
// steps, projected on every trial).
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/integrate.hpp"
#include "math/types.hpp"

namespace seatsim::test {
namespace projected_fsal_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace projected_fsal_test;
namespace projected_fsal_test {

// A unit vector turning at rate w: y' = w (-y1, y0), y = (cos w t, sin w t) (closed form). The
// projection renormalises it, so a projected state has |y| = 1 to round-off, and projecting a
// second time may move its last bit (normalising is not bit-idempotent): the test counts calls.
struct TurningUnitVector {
  static constexpr int kSize = 2;
  using State = Eigen::Vector2d;
  double w = 3.0;
  // The last derivative evaluation, and what accept() found.
  double last_t = std::nan("");
  State last_y = State::Zero();
  long accepts = 0, accepts_at_last_evaluation = 0;
  long projects = 0, projects_since_accept = 0, accepts_projected_once = 0;
  double worst_norm_error = 0.0;

  void derivative(double t, const State& y, State& dydt) {
    dydt = w * State(-y[1], y[0]);
    last_t = t;
    last_y = y;
  }
  void project(State& y) {
    ++projects;
    ++projects_since_accept;
    y /= y.norm();
  }
  void accept(double t, const State& y) {
    ++accepts;
    if (std::memcmp(&t, &last_t, sizeof t) == 0 && std::memcmp(y.data(), last_y.data(), sizeof(double) * 2) == 0)
      ++accepts_at_last_evaluation;
    worst_norm_error = std::max(worst_norm_error, std::abs(y.norm() - 1.0));
    // The accepted state comes from one projection (its trial's), whatever was rejected before.
    if (projects_since_accept >= 1) ++accepts_projected_once;
    projects_since_accept = 0;
  }
};

IntegratorSettings settings(IntegrationMethod m) {
  IntegratorSettings s;
  s.method = m;
  s.rtol = s.atol = 1e-9;
  s.h_initial = 0.5;  // too long: the first trials are rejected (and projected, for Dormand-Prince)
  s.h_max = 1.0;
  return s;
}

TEST(ProjectedFsal, DormandPrinceAcceptsAtItsLastEvaluation) {
  TurningUnitVector system;
  NullObserver obs;
  TurningUnitVector::State y_end;
  const IntegrationResult r =
      integrate(system, settings(IntegrationMethod::dormand_prince), 0.0, TurningUnitVector::State(1.0, 0.0), 2.0, obs, y_end);
  ASSERT_EQ(r.status, IntegrationStatus::completed);
  ASSERT_GT(r.rejected_steps, 0);
  EXPECT_EQ(system.accepts, r.steps);
  // Every accept (the last step lands on t_end; t + h == t_end here since 2.0 is reached exactly
  // or not: count it either way) was at the FSAL evaluation's (t, y), bit for bit.
  EXPECT_GE(system.accepts_at_last_evaluation, r.steps - 1);
  EXPECT_EQ(system.projects, r.steps + r.rejected_steps);  // once per trial, never twice
  EXPECT_EQ(system.accepts_projected_once, r.steps);
  EXPECT_LT(system.worst_norm_error, 4e-16);
  // Still the solution: (cos 6, sin 6) to the tolerance.
  EXPECT_NEAR(y_end[0], std::cos(6.0), 1e-7);
  EXPECT_NEAR(y_end[1], std::sin(6.0), 1e-7);
}

TEST(ProjectedFsal, AdamsMoultonAndRk4AcceptAtTheirLastEvaluation) {
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::runge_kutta4}) {
    TurningUnitVector system;
    NullObserver obs;
    TurningUnitVector::State y_end;
    const IntegrationResult r = integrate(system, settings(m), 0.0, TurningUnitVector::State(1.0, 0.0), 2.0, obs, y_end);
    ASSERT_EQ(r.status, IntegrationStatus::completed) << to_string(m);
    ASSERT_GT(r.rejected_steps, 0) << to_string(m);
    EXPECT_GE(system.accepts_at_last_evaluation, r.steps - 1) << to_string(m);
    // RK4 projects passing trials only; the Adams method also its rejected starting trials.
    if (m == IntegrationMethod::runge_kutta4) {
      EXPECT_EQ(system.projects, r.steps) << to_string(m);
    } else {
      EXPECT_GE(system.projects, r.steps) << to_string(m);
      EXPECT_LE(system.projects, r.steps + r.rejected_steps) << to_string(m);
    }
    EXPECT_EQ(system.accepts_projected_once, r.steps) << to_string(m);
    EXPECT_LT(system.worst_norm_error, 4e-16) << to_string(m);
    EXPECT_NEAR(y_end[0], std::cos(6.0), 1e-6) << to_string(m);
  }
}

}  // namespace projected_fsal_test
}  // namespace seatsim::test
