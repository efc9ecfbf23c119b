// Unit parser: every unit the case format documents, round trips and dimension errors.
// Conversion factors: NIST SP 811 (2008), Appendix B (exact values for in, ft, lb, lbf, kn).
#include <gtest/gtest.h>

#include "units/units.hpp"

namespace seatsim {
namespace units_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace units_test;
namespace units_test {

TEST(Units, BriefExamplesConvertToSI) {
  EXPECT_DOUBLE_EQ(parse_si("13.4 m/s", dim::kVelocity), 13.4);
  EXPECT_DOUBLE_EQ(parse_si("44 ft/s", dim::kVelocity), 44 * 0.3048);
  EXPECT_DOUBLE_EQ(parse_si("21 g", dim::kAcceleration), 21 * 9.80665);
  EXPECT_DOUBLE_EQ(parse_si("9.81 m/s^2", dim::kAcceleration), 9.81);
  EXPECT_DOUBLE_EQ(parse_si("1500 lbf", dim::kForce), 1500 * 0.45359237 * 9.80665);
  EXPECT_DOUBLE_EQ(parse_si("6.7 kN", dim::kForce), 6700);
  EXPECT_DOUBLE_EQ(parse_si("15 in", dim::kLength), 15 * 0.0254);
  EXPECT_DOUBLE_EQ(parse_si("381 mm", dim::kLength), 0.381);
  EXPECT_DOUBLE_EQ(parse_si("30 deg", dim::kAngle), 30 * 3.14159265358979323846 / 180);
  EXPECT_DOUBLE_EQ(parse_si("0.5 rad", dim::kAngle), 0.5);
  EXPECT_DOUBLE_EQ(parse_si("77 kg", dim::kMass), 77);
  EXPECT_DOUBLE_EQ(parse_si("170 lb", dim::kMass), 170 * 0.45359237);
  EXPECT_DOUBLE_EQ(parse_si("100 ms", dim::kTime), 0.1);
}

TEST(Units, DecimalSubunitsAreExact) {
  EXPECT_EQ(parse_si("10 us", dim::kTime), 1e-5);
  EXPECT_EQ(parse_si("0.5 ms", dim::kTime), 5e-4);
  EXPECT_EQ(parse_si("381 mm", dim::kLength), 0.381);
}

TEST(Units, CompoundUnits) {
  EXPECT_DOUBLE_EQ(parse_si("100 N*m", dim::kMoment), 100);
  EXPECT_DOUBLE_EQ(parse_si("100 N.m", dim::kMoment), 100);
  EXPECT_DOUBLE_EQ(parse_si("100 Nm", dim::kMoment), 100);
  EXPECT_DOUBLE_EQ(parse_si("100 lbf*in", dim::kMoment), 100 * 4.4482216152605 * 0.0254);
  EXPECT_DOUBLE_EQ(parse_si("1000 lbf/in", dim::kStiffness), 1000 * 4.4482216152605 / 0.0254);
  EXPECT_DOUBLE_EQ(parse_si("50 kN/m", dim::kStiffness), 5e4);
  EXPECT_DOUBLE_EQ(parse_si("2 N*s/m", dim::kDamping), 2);
  EXPECT_DOUBLE_EQ(parse_si("3 N*m/deg", dim::kRotationalStiffness), 3 * 180 / 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(parse_si("0.2 kg*m^2", dim::kInertia), 0.2);
  EXPECT_DOUBLE_EQ(parse_si("32.174 ft/s^2", dim::kAcceleration), 32.174 * 0.3048);
  EXPECT_DOUBLE_EQ(parse_si("32.174 ft/s2", dim::kAcceleration), 32.174 * 0.3048);
  EXPECT_DOUBLE_EQ(parse_si("70 GPa", dim::kPressure), 70e9);
  EXPECT_DOUBLE_EQ(parse_si("40 ksi", dim::kPressure), 40e3 * 4.4482216152605 / (0.0254 * 0.0254));
  EXPECT_DOUBLE_EQ(parse_si("2700 kg/m^3", dim::kDensity), 2700);
  EXPECT_DOUBLE_EQ(parse_si("180 deg/s", dim::kAngularVelocity), 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(parse_si("0.1 s/m", dim::kInverseVelocity), 0.1);
  EXPECT_DOUBLE_EQ(parse_si("36 km/h", dim::kVelocity), 10);
  EXPECT_DOUBLE_EQ(parse_si("1 kn", dim::kVelocity), 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(parse_si("1 kg*m/s^2", dim::kForce), 1.0);
  EXPECT_DOUBLE_EQ(parse_si("1 s^-1", dim::kFrequency), 1.0);
  EXPECT_DOUBLE_EQ(parse_si("20 %", dim::kNone), 0.2);
  EXPECT_DOUBLE_EQ(parse_si("0.02 1", dim::kNone), 0.02);  // `show` writes dimensionless columns so
}

TEST(Units, BareNumberIsSI) {
  EXPECT_DOUBLE_EQ(parse_si("13.4", dim::kVelocity), 13.4);
  EXPECT_DOUBLE_EQ(parse_si("-2.5e-3", dim::kLength), -2.5e-3);
  EXPECT_DOUBLE_EQ(parse_si("  7  ", dim::kForce), 7);
}

TEST(Units, WrongDimensionIsAnError) {
  EXPECT_THROW(parse_si("21 g", dim::kLength), UnitError);
  EXPECT_THROW(parse_si("170 lb", dim::kForce), UnitError);  // lb is a mass; force is lbf
  EXPECT_THROW(parse_si("30 deg", dim::kLength), UnitError);
  EXPECT_THROW(parse_si("15 in", dim::kAngle), UnitError);
  EXPECT_THROW(parse_si("5 %", dim::kLength), UnitError);
  try {
    parse_si("21 g", dim::kTime);
    FAIL();
  } catch (const UnitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("expected time"), std::string::npos) << m;
    EXPECT_NE(m.find("got acceleration"), std::string::npos) << m;
  }
}

TEST(Units, MalformedTextIsAnError) {
  for (const char* bad : {"", "abc", "13.4 furlongs", "1.2.3 m", "m/s", "5 m//s", "5 m/s/s", "5 m*", "5 m^x",
                          "nan", "inf m", "1e999 m"})
    EXPECT_THROW(parse_si(bad, dim::kLength), UnitError) << bad;
}

TEST(Units, RoundTripThroughSIUnitString) {
  // Printing a value in its SI unit and parsing it back gives the same number (used by `show`).
  for (Dimension d : {dim::kLength, dim::kMass, dim::kTime, dim::kAngle, dim::kVelocity, dim::kAcceleration,
                      dim::kForce, dim::kMoment, dim::kStiffness, dim::kDamping, dim::kRotationalStiffness,
                      dim::kRotationalDamping, dim::kInertia, dim::kPressure, dim::kDensity, dim::kInverseVelocity,
                      dim::kAngularVelocity, dim::kAngularAcceleration}) {
    const double v = 1234.5678;
    const std::string text = std::to_string(v) + " " + si_unit(d);
    EXPECT_DOUBLE_EQ(parse_si(text, d), v) << text;
  }
  // English and back: 44 ft/s is 13.4112 m/s exactly.
  EXPECT_DOUBLE_EQ(parse_si("13.4112 m/s", dim::kVelocity), parse_si("44 ft/s", dim::kVelocity));
}

}  // namespace
}  // namespace seatsim
