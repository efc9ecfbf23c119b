// The crash's step loop with the Recorder's way of sampling allocates nothing: the integrator's
// evaluations and commits in one SimData, and the samples in a second one given the committed
// state by copy_committed_state (step.hpp) before each step's samples. Counted with a replaced
// malloc (test-only; it replaces the allocator of this whole test program, and only counts:
// every call goes on to glibc's own).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <string>
#include <vector>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/kinematics.hpp"
#include "integrate/integrate.hpp"
#include "io/case.hpp"
#include "io/channels.hpp"
#include "sim/compile_case.hpp"
#include "sim/record.hpp"
#include "sim/run.hpp"
#include "sim/step.hpp"

namespace recorder_allocation_test {
std::atomic<long> g_allocations{0};
}  // namespace recorder_allocation_test

// glibc's documented way of replacing malloc ("Replacing malloc", glibc manual 3.2.5), as
// tests/integrate/counting_allocator.cpp does: operator new and Eigen both come here.
// Not under AddressSanitizer, whose allocator takes malloc whatever the program defines: GCC
// says so by __SANITIZE_ADDRESS__, clang 14 only by __has_feature(address_sanitizer).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RECORDER_ALLOCATION_UNDER_ASAN 1
#endif
#endif
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(RECORDER_ALLOCATION_UNDER_ASAN)
#define RECORDER_ALLOCATION_COUNTED 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
  recorder_allocation_test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
  recorder_allocation_test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
  recorder_allocation_test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#else
#define RECORDER_ALLOCATION_COUNTED 0
#endif

namespace seatsim {
namespace recorder_allocation_test {

// Samples at 20 kHz as the Recorder takes them (before_accept, own SimData), rows reserved.
struct Sampler {
  const Model& m;
  SimData& d;
  SimData& out;
  ChannelTable table;
  ChannelSet injury;
  std::size_t next = 0;
  long at_first_step = -1, at_last_step = -1;
  long steps = 0;
  template <class View>
  void before_accept(const View& v) {
    SimState y, scratch;
    bool synced = false;
    while (static_cast<double>(next) * injury.dt_s <= v.t()) {
      const double t = static_cast<double>(next) * injury.dt_s;
      if (!synced) copy_committed_state(d, out);
      synced = true;
      v.interpolate(t, y);
      evaluate_step(m, out, t, y, scratch, EvaluationUse::forces_only);
      compute_accelerations_and_reactions(m.occupant, out.occupant, Vec3(0.0, 0.0, -m.crash.gravity));
      append_channel_row(m, out, t, table);
      store_injury_sample(m, out, next, injury);
      ++next;
    }
  }
  template <class View>
  bool on_step(const View&) {
    const long n = ::recorder_allocation_test::g_allocations.load();
    if (at_first_step < 0) at_first_step = n;
    at_last_step = n;
    ++steps;
    return true;
  }
};

TEST(RecorderAllocation, CrashStepLoopWithSamplesInTheirOwnSimDataAllocatesNothing) {
  if (!RECORDER_ALLOCATION_COUNTED) GTEST_SKIP() << "malloc is not counted here (not glibc, or AddressSanitizer)";
  Model m = compile_model(load_case(std::string(SEATSIM_SOURCE_DIR) + "/cases/cami-sled.yaml"));
  auto build = [&](SimData& x) {
    x.contact = make_contact_state(m.contact);
    x.seat = make_seat_coupling_data(m);
  };
  SimData d, out;
  build(d);
  build(out);
  place_seated(m.occupant, m.posture, d.occupant);
  set_uniform_velocity(d.occupant, m.crash.initial_attitude * m.crash.initial_velocity);
  compute_kinematics(m.occupant, d.occupant);
  const SimState y0 = pack_state(d.occupant);
  d.crash_active = false;
  SimState scratch;
  evaluate_step(m, d, 0.0, y0, scratch, EvaluationUse::forces_only);
  fit_belts(m, d);
  d.crash_active = true;
  IntegratorSettings s = integrator_settings(m);  // the run's own tolerances and counted states
  s.method = IntegrationMethod::dormand_prince;
  constexpr double kEnd = 0.08;  // through the belts' loading and the peak of the pulse
  Sampler rec{m, d, out, {}, {}};
  rec.table.names = channel_names(m);
  const std::size_t n = static_cast<std::size_t>(kEnd / rec.injury.dt_s) + 2;
  rec.table.values.reserve(n * rec.table.names.size());
  prepare_injury_record(m, n, rec.injury);
  SimSystem sys{m, d};
  SimState y_end;
  const IntegrationResult r = integrate(sys, s, 0.0, y0, kEnd, rec, y_end);
  ASSERT_EQ(r.status, IntegrationStatus::completed);
  ASSERT_GT(rec.steps, 100);
  EXPECT_GT(rec.next, 1500u);                      // the samples were taken
  EXPECT_FALSE(d.contact.events.empty());          // contacts began (events copied each step)
  EXPECT_EQ(rec.at_last_step - rec.at_first_step, 0);
  // The counter works: a vector allocates.
  const long mark = ::recorder_allocation_test::g_allocations.load();
  std::vector<double> probe(10);
  // Stored to a volatile object, so the allocation cannot be elided (clang drops an unused one).
  double* volatile escape = probe.data();
  (void)escape;
  EXPECT_GT(::recorder_allocation_test::g_allocations.load() - mark, 0);
}

}  // namespace recorder_allocation_test
}  // namespace seatsim
