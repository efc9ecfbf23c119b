// Energy absorber: a mass dropped onto it, integrated with small-step RK4, against the energy
// balance ½ m v² = ∫ F ds of the rigid–plastic device with elastic onset and bottoming stop.
#include <gtest/gtest.h>

#include <cmath>

#include "seat/energy_absorber.hpp"

namespace seatsim {
namespace energy_absorber_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace energy_absorber_test;
namespace energy_absorber_test {

struct DropResult {
  double max_stroke = 0.0, peak_force = 0.0, rebound_speed = 0.0;
  EnergyAbsorberState state;
};

// Mass m strikes the absorber at speed v (stroke rate v at s = 0), no gravity; RK4 with the
// absorber state committed after each step, until the mass has rebounded clear (s < s_p).
DropResult drop(const EnergyAbsorberModel& ea, double m, double v, double dt) {
  DropResult r;
  double s = 0.0, sd = v;
  auto accel = [&](double x, double xd) { return -compute_energy_absorber_force(ea, r.state, x, xd).force / m; };
  for (int step = 0; step < 10000000; ++step) {
    const double k1s = sd, k1v = accel(s, sd);
    const double k2s = sd + 0.5 * dt * k1v, k2v = accel(s + 0.5 * dt * k1s, sd + 0.5 * dt * k1v);
    const double k3s = sd + 0.5 * dt * k2v, k3v = accel(s + 0.5 * dt * k2s, sd + 0.5 * dt * k2v);
    const double k4s = sd + dt * k3v, k4v = accel(s + dt * k3s, sd + dt * k3v);
    s += dt / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s);
    sd += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    commit_energy_absorber(ea, r.state, s, sd);
    r.max_stroke = std::max(r.max_stroke, s);
    r.peak_force = std::max(r.peak_force, r.state.force);
    if (sd < 0.0 && r.state.force == 0.0) break;
  }
  r.rebound_speed = -sd;
  return r;
}

EnergyAbsorberModel seat_absorber() {
  EnergyAbsorberModel ea;
  ea.operating_load = 10.2e3;  // data.md §5.3 [D]: 14.5 g x 9.81 x (61.7 + 10) kg ≈ 10.2 kN
  ea.stroke_limit = 0.305;     // 12 in (data.md §5.3 [R])
  return ea;
}

TEST(EnergyAbsorber, DroppedMassStrokesAtOperatingLoadAndAbsorbsFTimesStroke) {
  const EnergyAbsorberModel ea = seat_absorber();
  const double m = 80.0, v = 8.0, f = ea.operating_load, k = ea.onset_stiffness;
  const DropResult r = drop(ea, m, v, 1e-6);
  // ½ m v² = F²/2k (onset) + F s_p (stroking); the onset energy comes back on rebound.
  const double e0 = 0.5 * m * v * v;
  const double sp = (e0 - f * f / (2 * k)) / f;
  EXPECT_FALSE(r.state.bottomed);
  EXPECT_NEAR(r.state.plastic_stroke / sp, 1.0, 1e-6);
  EXPECT_NEAR(r.state.absorbed_energy / (f * sp), 1.0, 1e-6);
  EXPECT_NEAR(r.max_stroke / (sp + f / k), 1.0, 1e-6);
  EXPECT_NEAR(r.peak_force / f, 1.0, 1e-9);
  EXPECT_NEAR(0.5 * m * r.rebound_speed * r.rebound_speed / (f * f / (2 * k)), 1.0, 1e-4);
}

TEST(EnergyAbsorber, BottomsOutAtStrokeLimitAndStopTakesTheRest) {
  const EnergyAbsorberModel ea = seat_absorber();
  const double m = 80.0, v = 10.0, f = ea.operating_load, k = ea.onset_stiffness, kb = ea.bottoming_stiffness;
  const DropResult r = drop(ea, m, v, 2e-7);
  // Energy left after onset and the full stroke goes into the stop:
  // ½ m v² = F²/2k + F s_lim + F x + ½ k_b x², peak force F + k_b x.
  const double rest = 0.5 * m * v * v - f * f / (2 * k) - f * ea.stroke_limit;
  ASSERT_GT(rest, 0.0);
  const double x = (-f + std::sqrt(f * f + 2 * kb * rest)) / kb;
  EXPECT_TRUE(r.state.bottomed);
  EXPECT_DOUBLE_EQ(r.state.plastic_stroke, ea.stroke_limit);
  EXPECT_NEAR(r.state.absorbed_energy / (f * ea.stroke_limit), 1.0, 1e-9);
  EXPECT_NEAR(r.peak_force / (f + kb * x), 1.0, 1e-4);
  EXPECT_NEAR(r.max_stroke / (ea.stroke_limit + f / k + x), 1.0, 1e-6);
}

TEST(EnergyAbsorber, UnloadsElasticallyAndKeepsPermanentStroke) {
  const EnergyAbsorberModel ea = seat_absorber();
  EnergyAbsorberState st;
  for (double s = 0.0; s <= 0.1; s += 1e-4) commit_energy_absorber(ea, st, s, 1.0);
  const double sp = st.plastic_stroke;
  EXPECT_NEAR(sp, 0.1 - ea.operating_load / ea.onset_stiffness, 1e-4 + 1e-12);
  // Back off 2 mm: force drops along the onset stiffness, plastic stroke unchanged.
  commit_energy_absorber(ea, st, 0.098, -1.0);
  EXPECT_DOUBLE_EQ(st.plastic_stroke, sp);
  EXPECT_NEAR(st.force, ea.onset_stiffness * (0.098 - sp), 1e-9);
  // Fully reversed: no tensile force from a compression device.
  commit_energy_absorber(ea, st, 0.0, -1.0);
  EXPECT_EQ(st.force, 0.0);
}

TEST(EnergyAbsorber, TableOperatingLoadAbsorbsItsIntegral) {
  // Rising load 8 -> 12 kN over 0.2 m: plastic work = ∫ F_op ds_p = 0.2 (8 + 12)/2 kJ... for the
  // stroke actually reached.
  EnergyAbsorberModel ea;
  ea.load_vs_stroke = {{0.0, 0.2}, {8e3, 12e3}};
  ea.stroke_limit = 0.3;
  EnergyAbsorberState st;
  for (double s = 0.0; s <= 0.2; s += 1e-5) commit_energy_absorber(ea, st, s, 1.0);
  const double sp = st.plastic_stroke;
  const double expected = 8e3 * sp + 0.5 * (4e3 / 0.2) * sp * sp;
  EXPECT_NEAR(st.absorbed_energy / expected, 1.0, 1e-6);
  EXPECT_NEAR(st.force / absorber_operating_load(ea, sp), 1.0, 1e-9);
}

TEST(EnergyAbsorber, RateFactorScalesStrokingLoadAsEquationThree) {
  EnergyAbsorberModel ea = seat_absorber();
  ea.rate_coefficient = 0.02;  // s/m
  EnergyAbsorberState st;
  st.plastic_stroke = 0.05;
  const auto r = compute_energy_absorber_force(ea, st, 0.1, 5.0);
  EXPECT_TRUE(r.stroking);
  EXPECT_NEAR(r.force / (ea.operating_load * (1.0 + 0.02 * 5.0)), 1.0, 1e-9);
}

}  // namespace
}  // namespace seatsim
