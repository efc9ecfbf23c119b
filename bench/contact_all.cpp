// Contact detection and forces for 23 body surfaces against 14 planes (322 pairs), one
// right-hand-side evaluation, on a warmed-up seated-occupant state: pelvis and thighs in the pan
// cushion, back in the back cushion, feet on the floor, head near a deployed bag, 10 cabin planes.
// Target: median <= 1 us per evaluation (issue 4).
#include <benchmark/benchmark.h>

#include <array>

#include "contact/contact_forces.hpp"
#include "contact/cushion_defaults.hpp"

namespace seatsim {
namespace {

struct Scene {
  ContactModel model;
  ContactState state;
  std::array<RigidMotion, 12> segments{};
  std::array<RigidMotion, 23> surfaces{};
  std::array<RigidMotion, 2> frames{};   // 0 aircraft, 1 seat
  std::array<Vec3, 1> refs{};
  std::array<SegmentWrench, 12> wrenches{};
};

Plane plane_at(const Vec3& point, const Vec3& normal) {
  Plane p;
  p.point = point;
  p.normal = normal.normalized();
  return p;
}

// all_planes = false: only the sled case's planes (pan, back, floor; 69 pairs).
Scene make_scene(bool all_planes = true) {
  Scene s;
  ContactModel& m = s.model;
  m.segment_count = 12;
  // Segments (CoM, world, m): 0 pelvis, 1 upper torso, 2 neck, 3 head, 4/5 upper arms,
  // 6/7 forearms, 8/9 thighs, 10/11 lower legs. Rough seated 50th-male layout.
  const std::array<Vec3, 12> com = {Vec3(0.00, 0, 0.10), Vec3(-0.02, 0, 0.40), Vec3(-0.01, 0, 0.62), Vec3(0.00, 0, 0.75),
                                    Vec3(-0.02, 0.20, 0.45), Vec3(-0.02, -0.20, 0.45), Vec3(0.15, 0.20, 0.25),
                                    Vec3(0.15, -0.20, 0.25), Vec3(0.22, 0.09, 0.07), Vec3(0.22, -0.09, 0.07),
                                    Vec3(0.45, 0.09, -0.20), Vec3(0.45, -0.09, -0.20)};
  for (int i = 0; i < 12; ++i) {
    s.segments[i].position = com[i];
    s.segments[i].velocity = Vec3(1.0, 0.0, -0.5);
    s.segments[i].angular_velocity = Vec3(0.0, 2.0, 0.0);
  }
  // 23 surfaces (data.md §4 sizes).
  auto surf = [&](const char* n, const SurfaceShape& sh, int seg, const Vec3& off) { add_surface(m, n, sh, seg, off); };
  surf("buttocks", make_ellipsoid(0.12, 0.185, 0.11), 0, Vec3(0, 0, 0));
  surf("abdomen", make_ellipsoid(0.11, 0.16, 0.10), 0, Vec3(0.05, 0, 0.12));
  surf("chest", make_ellipsoid(0.125, 0.17, 0.23), 1, Vec3(0, 0, 0));
  surf("shoulders", make_ellipsoid(0.07, 0.23, 0.07), 1, Vec3(0, 0, 0.15));
  surf("upper back", make_ellipsoid(0.10, 0.16, 0.15), 1, Vec3(-0.04, 0, -0.05));
  surf("neck", make_cylinder(0.055, 0.06), 2, Vec3(0, 0, 0));
  surf("head", make_ellipsoid(0.10, 0.078, 0.115), 3, Vec3(0, 0, 0));
  for (int side = 0; side < 2; ++side) {
    surf("upper arm", make_ellipsoid(0.05, 0.05, 0.15), 4 + side, Vec3(0, 0, 0));
    surf("elbow", make_sphere(0.045), 4 + side, Vec3(0, 0, -0.14));
    surf("forearm", make_ellipsoid(0.042, 0.042, 0.18), 6 + side, Vec3(0, 0, 0));
    surf("hand", make_sphere(0.045), 6 + side, Vec3(0.15, 0, 0));
    surf("thigh", make_ellipsoid(0.24, 0.08, 0.08), 8 + side, Vec3(0, 0, 0));
    surf("knee", make_sphere(0.055), 8 + side, Vec3(0.2, 0, 0));
    surf("lower leg", make_ellipsoid(0.055, 0.055, 0.225), 10 + side, Vec3(0, 0, 0));
  }
  surf("left foot", make_ellipsoid(0.13, 0.05, 0.04), 10, Vec3(0.05, 0, -0.22));
  surf("right foot", make_ellipsoid(0.13, 0.05, 0.04), 11, Vec3(0.05, 0, -0.22));
  // 14 planes: pan and back cushions on the seat frame, floor, inflatable restraint, 10 cabin.
  Plane pan = plane_at(Vec3(0.1, 0, 0), Vec3::UnitZ());
  pan.bounded = true;
  pan.half_u = 0.25;
  pan.half_v = 0.25;
  const int p_pan = add_plane(m, "pan cushion", pan, 1);
  const int p_back = add_plane(m, "back cushion", plane_at(Vec3(-0.14, 0, 0), Vec3(1, 0, 0)), 1);
  const int p_floor = add_plane(m, "floor", plane_at(Vec3(0, 0, -0.45), Vec3::UnitZ()), 0);
  Plane bag = plane_at(Vec3(0.16, 0, 0.75), Vec3(-1, 0, 0));
  bag.bounded = true;
  bag.axis_u = Vec3::UnitY();
  bag.axis_v = Vec3::UnitZ();
  bag.half_u = 0.25;
  bag.half_v = 0.2;
  const int p_bag = all_planes ? add_plane(m, "airbag", bag, 0, 0.0) : -1;
  // Cabin: bulkhead, side walls, ceiling, seat ahead (back and lower part), rear wall, consoles,
  // overhead bin edge; all clear of the occupant at this instant (most pairs are far apart).
  const std::array<std::pair<Vec3, Vec3>, 10> cabin = {
      std::pair{Vec3(0.95, 0, 0), Vec3(-1, 0, 0)},     std::pair{Vec3(0, 0.6, 0), Vec3(0, -1, 0)},
      std::pair{Vec3(0, -0.6, 0), Vec3(0, 1, 0)},      std::pair{Vec3(0, 0, 1.2), Vec3(0, 0, -1)},
      std::pair{Vec3(0.75, 0, 0.4), Vec3(-1, 0, -0.2)}, std::pair{Vec3(0.66, 0, -0.1), Vec3(-1, 0, 0.0)},
      std::pair{Vec3(-0.7, 0, 0), Vec3(1, 0, 0)},      std::pair{Vec3(0.8, 0.45, 0), Vec3(-1, -1, 0)},
      std::pair{Vec3(0.8, -0.45, 0), Vec3(-1, 1, 0)},  std::pair{Vec3(0.6, 0, 1.1), Vec3(-1, 0, -1)}};
  std::array<int, 10> p_cabin{};
  for (int i = 0; i < 10 && all_planes; ++i) p_cabin[i] = add_plane(m, "cabin", plane_at(cabin[i].first, cabin[i].second), 0);
  // All 322 pairs: cushions/floor/bag with force, cabin planes record-only.
  const ForceDeflectionCurve pad{{0.01, 0.03, 0.05}, {500.0, 2000.0, 8000.0}, 0.1};
  for (int sf = 0; sf < 23; ++sf) {
    for (int pl : {p_pan, p_back, p_floor, p_bag}) {
      if (pl < 0) continue;  // no bag plane (all_planes = false)
      ContactPair p;
      p.surface = sf;
      p.plane = pl;
      p.curve = pl == p_pan ? kDefaultBottomCushion : pad;
      p.friction.coefficient = 0.4;
      if (pl == p_pan && sf == 0) {
        p.application = ForceApplication::reference_point;  // the paper's hip-joint midpoint
        p.reference_point = 0;
      }
      add_pair(m, p);
    }
    for (int pl : p_cabin) {
      if (!all_planes) break;
      ContactPair p;
      p.surface = sf;
      p.plane = pl;
      p.record_only = true;
      add_pair(m, p);
    }
  }
  check_contact_model(m);
  s.state = make_contact_state(m);
  s.frames[1].velocity = Vec3(-2.0, 0.0, 0.0);
  s.refs[0] = Vec3(0.05, 0, 0.05);
  compute_surface_motions(m, s.segments, s.surfaces);
  // Warm up: commit a few steps so the elements are in realistic (loaded) states.
  for (int i = 0; i < 10; ++i) commit_contacts(m, s.state, 1e-4 * i, {s.segments, s.surfaces, s.frames, s.refs});
  return s;
}

void BM_ContactAllPairs(benchmark::State& st) {
  Scene s = make_scene();
  const ContactInputs in{s.segments, s.surfaces, s.frames, s.refs};
  int contacts = 0;
  for (auto _ : st) {
    evaluate_contacts(s.model, s.state, 0.01, in, s.wrenches);
    benchmark::DoNotOptimize(s.wrenches.data());
    benchmark::ClobberMemory();
  }
  for (const auto& r : s.state.results) contacts += r.in_contact ? 1 : 0;
  st.counters["pairs"] = static_cast<double>(s.model.pairs.size());
  st.counters["in_contact"] = contacts;
}
BENCHMARK(BM_ContactAllPairs);

void BM_ContactAllPairsWithSurfaceMotions(benchmark::State& st) {
  Scene s = make_scene();
  const ContactInputs in{s.segments, s.surfaces, s.frames, s.refs};
  for (auto _ : st) {
    compute_surface_motions(s.model, s.segments, s.surfaces);
    evaluate_contacts(s.model, s.state, 0.01, in, s.wrenches);
    benchmark::DoNotOptimize(s.wrenches.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ContactAllPairsWithSurfaceMotions);

void BM_ContactCommit(benchmark::State& st) {
  Scene s = make_scene();
  const ContactInputs in{s.segments, s.surfaces, s.frames, s.refs};
  for (auto _ : st) {
    commit_contacts(s.model, s.state, 0.01, in);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ContactCommit);

// The sled case's share: surface motions and all pairs against its three planes only.
void BM_ContactSledPlanesWithSurfaceMotions(benchmark::State& st) {
  Scene s = make_scene(false);
  const ContactInputs in{s.segments, s.surfaces, s.frames, s.refs};
  for (auto _ : st) {
    compute_surface_motions(s.model, s.segments, s.surfaces);
    evaluate_contacts(s.model, s.state, 0.01, in, s.wrenches);
    benchmark::DoNotOptimize(s.wrenches.data());
    benchmark::ClobberMemory();
  }
  st.counters["pairs"] = static_cast<double>(s.model.pairs.size());
}
BENCHMARK(BM_ContactSledPlanesWithSurfaceMotions);

// One Eq. (3) force of an element on a reloading line (the belts' webbing calls it so, several
// times per evaluation): loaded past point 2, unloaded, reloaded part way.
void BM_ContactForceReloading(benchmark::State& st) {
  // A softening curve (slopes 100, 50, 25 kN/m): its reload line stays below it.
  const ForceDeflectionCurve c{{0.01, 0.02, 0.04}, {1000.0, 1500.0, 2000.0}, 0.1};
  ForceDeflectionState e;
  for (double d : {0.01, 0.03, 0.035, 0.025, 0.028}) commit_deflection(c, e, d);
  double d = 0.029;
  for (auto _ : st) {
    benchmark::DoNotOptimize(d);
    double f = contact_force(c, e, d, 0.3);
    benchmark::DoNotOptimize(f);
  }
  st.counters["reloading"] = e.branch == FdBranch::reloading ? 1 : 0;
}
BENCHMARK(BM_ContactForceReloading);

}  // namespace
}  // namespace seatsim
