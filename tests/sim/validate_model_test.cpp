// Physical validation after parsing (sim/validate_model.cpp): each check rejects a case that
// breaks it, located at the key to change, and passes the example case.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/validate_model.hpp"

namespace seatsim {
namespace validate_model_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace validate_model_test;
namespace validate_model_test {

const char* kBelted = R"(
name: belted
simulation: {duration: 0.01 s, output_interval: 1 ms}
restraint:
  type: lap
  anchors:
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
)";

std::string error_of(const std::string& yaml) {
  try {
    compile_model(parse_case(yaml, "v.yaml"));
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

// Principal inertias of a solid box a x b x c of mass m (closed form, I_x = m (b^2 + c^2) / 12)
// and of a thin rod (I_axial -> 0) meet the triangle inequality; a set no body has fails it.
TEST(InertiaTriangle, BoxAndPlateAreRigidBodiesAnImpossibleSetIsNot) {
  const double m = 2.0, a = 0.1, b = 0.2, c = 0.4;
  EXPECT_TRUE(inertia_is_physical(Vec3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)));
  // Thin plate in the x-y plane: I_z = I_x + I_y exactly (perpendicular-axis theorem).
  EXPECT_TRUE(inertia_is_physical(Vec3(m * b * b / 12, m * a * a / 12, m * (a * a + b * b) / 12)));
  EXPECT_FALSE(inertia_is_physical(Vec3(0.1, 0.1, 0.3)));
  EXPECT_FALSE(inertia_is_physical(Vec3(0.1, 0.0, 0.1)));
  EXPECT_FALSE(inertia_is_physical(Vec3(0.1, -0.1, 0.1)));
  EXPECT_FALSE(inertia_is_physical(Vec3(0.1, std::nan(""), 0.1)));
}

TEST(ValidateModel, ExampleCaseAndBeltedCasePass) {
  EXPECT_NO_THROW(compile_model(load_case(std::filesystem::path(SEATSIM_SOURCE_DIR) / "cases/cami-sled.yaml")));
  EXPECT_EQ(error_of(kBelted), "");
}

TEST(ValidateModel, ImpossibleSegmentInertiaIsRejectedAtTheOccupantKey) {
  const Case c = parse_case("occupant: {mass: 90 kg}\n", "v.yaml");
  Model m = compile_model(c);
  m.occupant.segments[3].inertia = Vec3(0.01, 0.01, 0.05);  // head: I_z > I_x + I_y
  try {
    validate_model(c, m);
    FAIL() << "accepted an impossible inertia";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key_path(), "occupant.mass");
    EXPECT_NE(std::string(e.what()).find("segment head"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangle inequality"), std::string::npos) << e.what();
  }
  m.occupant.segments[3].inertia = Vec3(0.01, 0.01, 0.015);
  m.occupant.segments[5].mass = 0.0;
  EXPECT_THROW(validate_model(c, m), CaseError);
}

TEST(ValidateModel, AnchorInsideTheBodyIsRejected) {
  // The pelvis mass centre is about 0.1 m in front of the back and 0.1 m above the pan.
  const std::string e = error_of(std::string(kBelted) + "    A3: [0, 0, 0]\n" );
  EXPECT_EQ(e, "") << "A3 is unused by a lap belt";
  const std::string inside = error_of(R"(
simulation: {duration: 0.01 s, output_interval: 1 ms}
restraint:
  type: lap
  anchors:
    A1: [0.12 m, 0.0 m, 0.12 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
)");
  EXPECT_NE(inside.find("restraint.anchors.A1: the anchor"), std::string::npos) << inside;
  EXPECT_NE(inside.find("lies inside the occupant's"), std::string::npos) << inside;
}

TEST(ValidateModel, WebbingForcesMustNotDecrease) {
  const std::string e = error_of(std::string(kBelted) +
                                 "  webbing: {force_strain: {units: ['%', N], points: [[2, 5000], [4, 4000], [8, 11000]]}}\n");
  EXPECT_NE(e.find("restraint.webbing.force_strain: forces must be >= 0 and must not decrease"), std::string::npos) << e;
  const std::string z = error_of(std::string(kBelted) +
                                 "  webbing: {force_strain: {units: ['%', N], points: [[0, 0], [4, 4000], [8, 11000]]}}\n");
  EXPECT_NE(z.find("strains must be > 0"), std::string::npos) << z;
}

TEST(ValidateModel, LimitsStopLongOrLargeCasesUntilRaised) {
  const std::string long_run = "simulation: {duration: 12 s}\n";
  EXPECT_NE(error_of(long_run).find("simulation.duration: 12 s is longer than simulation.limits.max_duration = 10 s"),
            std::string::npos)
      << error_of(long_run);
  const std::string many = "simulation: {duration: 1 s, output_interval: 10 us}\n";
  EXPECT_NE(error_of(many).find("more than simulation.limits.max_samples"), std::string::npos) << error_of(many);
  // Raised limits let the same cases through.
  EXPECT_EQ(error_of("simulation: {duration: 1 s, output_interval: 10 us, limits: {max_samples: 100000000}}\n"), "");
  const Case c = parse_case("simulation: {duration: 12 s, limits: {max_duration: 20 s}}\n", "v.yaml");
  SimulationSettings s;
  s.duration = 12.0;
  EXPECT_NO_THROW(validate_simulation(c, s));
}

TEST(ValidateModel, StepBoundsAreOrderedAndUsableByTheIntegrator) {
  EXPECT_NE(error_of("simulation: {time_step: {initial: 1 ns, min: 1 us}}\n")
                .find("simulation.time_step.initial: must not be smaller than time_step.min"),
            std::string::npos);
  EXPECT_NE(error_of("simulation: {time_step: {initial: 1 ms, min: 1 ms, max: 1 ms}}\n")
                .find("simulation.time_step.max: must be at least twice time_step.min"),
            std::string::npos);
  EXPECT_NE(error_of("simulation: {duration: 1 ms, output_interval: 1 ms, time_step: {min: 2 ms, initial: 2 ms, max: 5 ms}}\n")
                .find("simulation.time_step.min: must be shorter than simulation.duration"),
            std::string::npos);
}

}  // namespace
}  // namespace seatsim
