// The right-hand side allocates nothing: a counting global operator new (test-only; it replaces
// the allocator of this whole test program).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <vector>
#include <new>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/segment_outputs.hpp"
#include "occupant/builtin_occupants.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace seatsim {
namespace {

TEST(RightHandSide, AllocatesNoHeapMemory) {
  const OccupantModel m = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy);
  OccupantModel locked = m;
  locked.locked[27] = true;
  auto d = std::make_unique<OccupantData>();
  SeatedPosture p;
  p.chest_pitch = 0.1;
  place_seated(m, p, *d);
  d->v.setConstant(0.3);
  const Vec3 g(0, 0, -kStandardGravity);
  const long before = g_allocations.load();
  for (int rep = 0; rep < 3; ++rep) {
    compute_kinematics(m, *d);
    clear_external_wrenches(*d);
    add_force_at_point(*d, 0, d->position[0] + Vec3(0, 0, -0.1), Vec3(0, 0, 800));
    compute_forward_dynamics(m, *d, g);
    compute_accelerations_and_reactions(m, *d, g);
    compute_forward_dynamics(locked, *d, g);
    VecQ qdot;
    compute_position_derivative(m, d->q, d->v, qdot);
    normalize_positions(m, d->q);
    (void)segment_euler_angles(*d, 3, Mat3::Identity());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  // The counter works: a vector allocates.
  const long mark = g_allocations.load();
  std::vector<double> probe(10);
  // Stored to a volatile object, so the allocation cannot be elided (clang drops an unused one).
  double* volatile escape = probe.data();
  (void)escape;
  EXPECT_GT(g_allocations.load() - mark, 0);
  EXPECT_TRUE(d->vdot.allFinite());
}

}  // namespace
}  // namespace seatsim
