// The capstan split search of a section with friction on the body (restraint_system.cpp,
// SectionSolver::tensions) keeps its last evaluation instead of evaluating the root it returns
// again (bspeed8). Independent answer: the search as it was written before, kept here (the
// tensions at the start split, the exp-free held test, the Illinois search of scalar_root.hpp,
// then the tensions at its root), which compute_section_forces must match bit for bit in split,
// tensions and deflections over many random wrapped sections: slipping either way, held, and
// brackets whose ends already bound the root, on random curves and hysteresis states.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Geometry>

#include "restraint/restraint_system.hpp"
#include "restraint/scalar_root.hpp"

namespace seatsim {
namespace capstan_split_test {

struct Sides {
  double t1 = 0.0, t2 = 0.0, d1 = 0.0, d2 = 0.0, split = 0.0;
};

// The search before bspeed8, for a section at rest (zero rates; no reel: payout 0). l: path
// length, l1: its anchor side up to the application point, x = mu theta. `slipped` tells which
// branch it took (0 held, 1 toward the anchor side, 2 toward the buckle side).
Sides reference_capstan(const WebbingModel& w, const BeltSectionState& s, double l, double l1, double x,
                        int* slipped) {
  const double l0 = w.free_length, l2 = l - l1, payout = 0.0;
  const auto at = [&](double split) {
    Sides r;
    const double a1 = std::max(split + payout, 1e-9), a2 = std::max(l0 - split, 1e-9);
    r.split = split;
    r.d1 = (l1 - a1) / a1 * l0;
    r.d2 = (l2 - a2) / a2 * l0;
    r.t1 = webbing_tension(w, s.webbing[0], r.d1, 0.0);
    r.t2 = webbing_tension(w, s.webbing[1], r.d2, 0.0);
    return r;
  };
  Sides t = at(s.split);
  *slipped = 0;
  const double held = 1e-12 * std::max(t.t1, t.t2);
  if (x >= 0.0 && t.t1 >= 0.0 && t.t2 >= 0.0) {
    const double lb = capstan_ratio_lower_bound(x);
    if (t.t1 - lb * t.t2 <= held && t.t2 - lb * t.t1 <= held) return t;
  }
  const double e = std::exp(x);
  if (t.t1 - e * t.t2 > held) {
    *slipped = 1;
    auto h = [&](double sp) { const Sides r = at(sp); return r.t1 - e * r.t2; };
    const double hi = std::max(s.split, l1 - payout);
    t = at(find_bracketed_root(h, s.split, hi, t.t1 - e * t.t2, h(hi), 1e-12, 60));
  } else if (t.t2 - e * t.t1 > held) {
    *slipped = 2;
    auto h = [&](double sp) { const Sides r = at(sp); return r.t2 - e * r.t1; };
    const double lo = std::min(s.split, l0 - l2);
    t = at(find_bracketed_root(h, lo, s.split, h(lo), t.t2 - e * t.t1, 1e-12, 60));
  }
  return t;
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(CapstanSplit, SearchMatchesTheSearchBeforeItKeptItsLastEvaluation) {
  std::mt19937_64 g(88);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<int, 3> branch{};
  int compared = 0;
  for (int k = 0; k < 4000; ++k) {
    BeltEllipsoid e;
    e.semi_axes = Vec3(0.1 + 0.13 * u(g), 0.1 + 0.13 * u(g), 0.1 + 0.13 * u(g));
    RestraintBodyMotion body;  // at rest (zero rates), turned
    body.position = 0.05 * Vec3(u(g) - 0.5, u(g) - 0.5, u(g) - 0.5);
    body.rotation = Eigen::Quaterniond(Eigen::Vector4d(u(g) - 0.5, u(g) - 0.5, u(g) - 0.5, u(g) - 0.5).normalized())
                        .toRotationMatrix();
    // Ends either side of the body, the belt over its front.
    const Vec3 p = body.position + Vec3(-0.1 * u(g), 0.3 + 0.2 * u(g), 0.2 * (u(g) - 0.5));
    const Vec3 q = body.position + Vec3(-0.1 * u(g), -0.3 - 0.2 * u(g), 0.2 * (u(g) - 0.5));
    BeltSectionModel m;
    const double x0 = 0.005 + 0.02 * u(g);
    m.webbing.curve = ForceDeflectionCurve{{x0, 2.0 * x0, 4.0 * x0}, {3000.0 * u(g), 6000.0, 6000.0 + 8000.0 * u(g)}, 0.0};
    m.webbing.curve.force[0] = std::min(m.webbing.curve.force[0], 6000.0);
    m.webbing.friction = 0.6 * u(g);
    BeltSectionState s;
    s.contact = body.rotation.transpose() * (Vec3(0.3, 0.0, 0.05 * (u(g) - 0.5)));
    const Vec3 contact = body.position + body.rotation * s.contact;
    const BeltPath path = wrap_belt(e, body, p, q, contact, false);
    if (!path.wrapped) continue;
    m.webbing.free_length = path.length * (1.0 - 0.06 * u(g));  // up to 6 % stretched
    const double l0 = m.webbing.free_length;
    // A split off the stuck one by up to +-1 cm, and now and then a hysteresis state on a side.
    s.split = l0 * path.length_p / path.length + 0.02 * (u(g) - 0.5);
    for (int side = 0; side < 2; ++side)
      if (u(g) < 0.3) {
        commit_deflection(m.webbing.curve, s.webbing[side], 3.0 * x0 * u(g) + 2.0 * x0);
        commit_deflection(m.webbing.curve, s.webbing[side], 2.0 * x0 * u(g));
      }
    BeltSectionForces f;
    compute_section_forces(m, s, e, body, p, Vec3::Zero(), q, Vec3::Zero(), f);
    int slipped = 0;
    const Sides want = reference_capstan(m.webbing, s, path.length, path.length_p, m.webbing.friction * f.wrap_angle,
                                         &slipped);
    ++branch[slipped];
    ++compared;
    EXPECT_EQ(f.length, path.length);
    ASSERT_TRUE(same(f.split, want.split)) << k << ": " << f.split << " vs " << want.split;
    ASSERT_TRUE(same(f.tension_anchor, want.t1)) << k;
    ASSERT_TRUE(same(f.tension_buckle, want.t2)) << k;
    ASSERT_TRUE(same(f.deflection_anchor, want.d1)) << k;
    ASSERT_TRUE(same(f.deflection_buckle, want.d2)) << k;
  }
  // Held and slipping both ways, many times each.
  EXPECT_GT(compared, 2000);
  for (int n : branch) EXPECT_GT(n, 200) << branch[0] << " " << branch[1] << " " << branch[2];
}

}  // namespace capstan_split_test
}  // namespace seatsim
