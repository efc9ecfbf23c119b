// fit_belts (step.hpp) stops its passes once a pass leaves the belt state unchanged: the fit is
// then at a fixed point, so the stop must give the bits of the full count of passes. Checked on
// the settled occupant, as run_simulation fits, for cases that reach a fixed point and for
// cases whose fit ends in a round-off cycle (those run every pass).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "../same_bits.hpp"
#include "contact/contact_model.hpp"
#include "dynamics/kinematics.hpp"
#include "occupant/builtin_occupants.hpp"
#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/seat_coupling.hpp"
#include "sim/settle.hpp"
#include "sim/step.hpp"

namespace seatsim {
namespace belt_fit_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace belt_fit_test;
namespace belt_fit_test {

// A case's model and SimData just before run_simulation fits the belts (settled, at rest).
struct Settled {
  Model m;
  SimData d;

  explicit Settled(const std::string& case_name)
      : m(compile_model(load_case(std::string(SEATSIM_SOURCE_DIR) + "/cases/" + case_name))) {
    d.contact = make_contact_state(m.contact);
    d.seat = make_seat_coupling_data(m);
    place_seated(m.occupant, m.posture, d.occupant);
    turn_with_initial_attitude(m, d.occupant);
    compute_kinematics(m.occupant, d.occupant);
    SimState y = pack_state(d.occupant);
    const SettleOutcome settled = settle_occupant(m, d, y, nullptr);
    EXPECT_TRUE(settled.completed) << settled.failure;
    invalidate_evaluation(d);
    d.occupant.q = settled.y.head<kNq>();
    set_uniform_velocity(d.occupant, m.crash.initial_attitude * m.crash.initial_velocity);
    compute_kinematics(m.occupant, d.occupant);
    y = pack_state(d.occupant);
    y(kSeatStateOffset) = settled.y(kSeatStateOffset);
    d.crash_active = false;
    SimState scratch;
    evaluate_step(m, d, 0.0, y, scratch, EvaluationUse::forces_only);
  }
};

using seatsim::test::same_bits;

// What the fit hands the crash: free lengths, contact points, splits, buckle, and the forces.
void expect_same_fit(const Model& ma, const SimData& da, const Model& mb, const SimData& db, const std::string& what) {
  for (int s = 0; s < kBeltSectionCount; ++s) {
    if (!section_active(ma.restraint.configuration, s)) continue;
    const auto i = static_cast<std::size_t>(s);
    EXPECT_TRUE(same_bits(ma.restraint.sections[i].webbing.free_length, mb.restraint.sections[i].webbing.free_length))
        << what << " section " << s;
    EXPECT_TRUE(same_bits(da.restraint.sections[i].contact, db.restraint.sections[i].contact)) << what << " section " << s;
    EXPECT_TRUE(same_bits(da.restraint.sections[i].split, db.restraint.sections[i].split)) << what << " section " << s;
    EXPECT_TRUE(same_bits(da.restraint_forces.sections[i].tension_anchor, db.restraint_forces.sections[i].tension_anchor))
        << what << " section " << s;
  }
  EXPECT_TRUE(same_bits(da.restraint.buckle_position, db.restraint.buckle_position)) << what;
  EXPECT_TRUE(same_bits(da.restraint.buckle_on_pelvis_at, db.restraint.buckle_on_pelvis_at)) << what;
  EXPECT_TRUE(same_bits(da.restraint_forces.pelvis.force, db.restraint_forces.pelvis.force)) << what;
  EXPECT_TRUE(same_bits(da.restraint_forces.upper_torso.force, db.restraint_forces.upper_torso.force)) << what;
}

TEST(BeltFit, StopAtAFixedPointGivesTheBitsOfTheFullCount) {
  // cami-sled reaches its fixed point in 5 passes; fe-seat-example's contact points cycle
  // (by ~1e-5 m) and part23-test1's by round-off (~5e-10 m): those two run all passes.
  struct Expect {
    const char* name;
    bool fixed_point;
  };
  for (const Expect e : {Expect{"cami-sled.yaml", true}, Expect{"bell222-ea-seat.yaml", true},
                         Expect{"part25-test2-head-strike.yaml", true}, Expect{"fe-seat-example.yaml", false},
                         Expect{"part23-test1.yaml", false}}) {
    Settled a(e.name);
    Model mb = a.m;
    SimData db = a.d;
    const BeltFit stop = fit_belts(a.m, a.d, BeltFitStop::fixed_point);
    const BeltFit full = fit_belts(mb, db, BeltFitStop::full_count);
    EXPECT_EQ(stop.fixed_point, e.fixed_point) << e.name;
    EXPECT_EQ(full.passes, kBeltFitPasses) << e.name;
    EXPECT_EQ(full.relaxations, kBeltFitPasses * kBeltFitRelaxations) << e.name;
    if (e.fixed_point) {
      EXPECT_LT(stop.passes, kBeltFitPasses) << e.name;
      EXPECT_LT(stop.relaxations, full.relaxations) << e.name;
    }
    expect_same_fit(a.m, a.d, mb, db, e.name);
  }
}

}  // namespace belt_fit_test
}  // namespace seatsim
