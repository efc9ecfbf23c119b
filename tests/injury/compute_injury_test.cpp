// compute_injury: one code path for simulated and measured channels; sign conventions; what it
// reports when channels are missing.
#include "injury/compute_injury.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>

#include "injury/channel_csv.hpp"
#include "injury/head_injury_criterion.hpp"
#include "injury/j211_filter.hpp"
#include "injury/severity_index.hpp"
#include "math/types.hpp"
#include "pulses.hpp"

namespace seatsim {
namespace compute_injury_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace compute_injury_test;
namespace compute_injury_test {

constexpr double kG = kStandardGravity;

// A 0.3 s record at 20 kHz: head half-sine along x, pelvis eyeballs-down pulse (J211 z down ->
// negative a_z), compressive lumbar load, dual straps out of phase.
ChannelSet synthetic_run() {
  ChannelSet s;
  s.t0_s = 0.0;
  s.dt_s = kInjuryDt;
  const std::size_t n = 6000;
  auto pulse = [&](double A, double start, double T) {
    std::vector<double> v(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * s.dt_s - start;
      if (t >= 0 && t <= T) v[k] = A * std::sin(kPi * t / T);
    }
    return v;
  };
  s[Channel::kHeadAx] = pulse(80.0 * kG, 0.100, 0.012);
  s[Channel::kHeadAy] = std::vector<double>(n, 0.0);
  s[Channel::kHeadAz] = pulse(20.0 * kG, 0.095, 0.030);
  s[Channel::kPelvisAx] = pulse(5.0 * kG, 0.02, 0.1);
  s[Channel::kPelvisAy] = std::vector<double>(n, 0.0);
  s[Channel::kPelvisAz] = pulse(-14.0 * kG, 0.02, 0.1);
  s[Channel::kLumbarFz] = pulse(-5000.0, 0.05, 0.06);
  s[Channel::kShoulderLeftTension] = pulse(6000.0, 0.08, 0.05);
  s[Channel::kShoulderRightTension] = pulse(4000.0, 0.10, 0.05);
  return s;
}

// The `injury` command reads a CSV, the `run` command passes its ChannelSet: same numbers.
TEST(ComputeInjury, SameResultsForSimulatedAndMeasuredChannels) {
  const ChannelSet s = synthetic_run();
  std::string csv = "time_s";
  std::vector<const ChannelInfo*> present;
  for (const ChannelInfo& c : channel_table()) {
    if (!s.has(c.id)) continue;
    present.push_back(&c);
    csv.append(",").append(c.name).append(c.quantity == ChannelQuantity::kAcceleration ? "_m_s2" : "_N");
  }
  csv += "\n";
  for (std::size_t k = 0; k < s[Channel::kHeadAx].size(); ++k) {
    csv += fmt::format("{:.17g}", s.t0_s + static_cast<double>(k) * s.dt_s);
    for (const ChannelInfo* c : present) csv += fmt::format(",{:.17g}", s[c->id][k]);
    csv += "\n";
  }
  std::istringstream in(csv);
  const MeasuredChannels m = parse_channel_csv(in, "run.csv");
  const nlohmann::json a = to_json(compute_injury(s, {}));
  const nlohmann::json b = to_json(compute_injury(m.channels, {}));
  for (const char* key : {"hic", "hic15", "hic36", "si_head", "dri", "lumbar_compression_N",
                          "shoulder_strap_N", "shoulder_straps_total_N"}) {
    ASSERT_TRUE(a.contains(key)) << key;
    EXPECT_NEAR(a[key].get<double>(), b[key].get<double>(), 1e-6 * a[key].get<double>()) << key;
  }
}

// Criteria follow the J211 signs: pelvis a_z < 0 (upward) is eyeballs-down spinal loading;
// lumbar Fz < 0 is compression; dual-strap total is the peak of the sum, not the sum of peaks.
// The channels no criterion reads (upper-neck Fy, Mx, Mz; lumbar Fx, Fy) are left unfiltered:
// the criteria with them present are those without them, and every other channel handed back is
// filter_j211 of its input at its group's class.
TEST(ComputeInjury, UnreadChannelsChangeNothingAndAreNotFiltered) {
  ChannelSet full = synthetic_run();
  const std::size_t n = full[Channel::kHeadAx].size();
  auto wave = [&](double a, double f) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = a * std::sin(f * static_cast<double>(k) * full.dt_s);
    return v;
  };
  full[Channel::kNeckUpperFx] = wave(300.0, 40.0);
  full[Channel::kNeckUpperFz] = wave(900.0, 30.0);
  full[Channel::kNeckUpperMy] = wave(20.0, 50.0);
  full[Channel::kFemurLeftFz] = wave(-800.0, 20.0);
  ChannelSet reduced = full;
  const Channel unread[] = {Channel::kNeckUpperFy, Channel::kNeckUpperMx, Channel::kNeckUpperMz, Channel::kLumbarFx,
                            Channel::kLumbarFy};
  for (Channel c : unread) full[c] = wave(1000.0, 70.0 + static_cast<double>(static_cast<int>(c)));
  FilteredChannels f_full, f_reduced;
  const InjuryResults a = compute_injury(full, {}, f_full);
  const InjuryResults b = compute_injury(reduced, {}, f_reduced);
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());
  for (Channel c : unread) EXPECT_TRUE(f_full[static_cast<std::size_t>(c)].empty());
  for (const ChannelInfo& info : channel_table()) {
    if (!reduced.has(info.id)) continue;
    const int cfc = a.cfc[static_cast<std::size_t>(info.group)];
    EXPECT_EQ(f_full[static_cast<std::size_t>(info.id)], filter_j211(full[info.id], full.dt_s, cfc)) << info.name;
  }
}

TEST(ComputeInjury, SignConventionsAndStrapSum) {
  const ChannelSet s = synthetic_run();
  const InjuryResults r = compute_injury(s, {});
  ASSERT_TRUE(r.dri);
  EXPECT_GT(r.dri->dri, 10.0);
  ASSERT_TRUE(r.lumbar_compression_N && r.lumbar_tension_N);
  EXPECT_NEAR(*r.lumbar_compression_N, 5000.0, 5.0);
  EXPECT_LT(*r.lumbar_tension_N, 50.0);
  EXPECT_NEAR(*r.shoulder_strap_N, 6000.0, 6.0);
  double expected = 0.0;  // peak of the (unfiltered, smooth) sum
  for (std::size_t k = 0; k < s[Channel::kShoulderLeftTension].size(); ++k)
    expected = std::max(expected,
                        s[Channel::kShoulderLeftTension][k] + s[Channel::kShoulderRightTension][k]);
  EXPECT_NEAR(*r.shoulder_straps_total_N, expected, 1e-3 * expected);
  EXPECT_LT(*r.shoulder_straps_total_N, 10000.0 - 100.0);
}

// HIC on the resultant of the CFC-1000-filtered components equals compute_hic applied by hand;
// filtering off reproduces the raw-channel HIC.
TEST(ComputeInjury, HeadCriteriaUseFilteredResultant) {
  const ChannelSet s = synthetic_run();
  InjuryOptions off;
  off.filter = false;
  const InjuryResults r = compute_injury(s, off);
  std::vector<double> res(s[Channel::kHeadAx].size());
  for (std::size_t k = 0; k < res.size(); ++k)
    res[k] = std::hypot(s[Channel::kHeadAx][k], s[Channel::kHeadAz][k]) / kG;
  EXPECT_NEAR(r.hic15->value, compute_hic(res, s.dt_s, s.t0_s, 0.015).value, 1e-9);
  EXPECT_NEAR(*r.si_head, compute_severity_index(res, s.dt_s, s.t0_s), 1e-9);
  // CFC 1000 barely changes a smooth 12 ms pulse (its content is far below 1.65 kHz).
  const InjuryResults f = compute_injury(s, {});
  EXPECT_NEAR(f.hic15->value, r.hic15->value, 0.005 * r.hic15->value);
}

// DRI's spine model is an 8.4 Hz low-pass: the pelvis class (60 vs 1000) changes DRI < 0.1 %,
// which is why CFC 60 is an acceptable default (docs/injury.md).
TEST(ComputeInjury, DriInsensitiveToPelvisFilterClass) {
  const ChannelSet s = synthetic_run();
  InjuryOptions a, b;
  a.dri_cfc = 60;
  b.dri_cfc = 1000;
  const double d60 = compute_injury(s, a).dri->dri, d1000 = compute_injury(s, b).dri->dri;
  EXPECT_NEAR(d60, d1000, 1e-3 * d1000);
}

TEST(ComputeInjury, ReportsWhatItCouldNotComputeAndWhy) {
  ChannelSet s;
  s[Channel::kHeadAx] = std::vector<double>(100, 0.0);
  s[Channel::kHeadAy] = std::vector<double>(100, 0.0);
  const InjuryResults r = compute_injury(s, {});
  const nlohmann::json j = to_json(r);
  EXPECT_FALSE(j.contains("hic"));
  ASSERT_TRUE(j["not_computed"].contains("hic"));
  EXPECT_NE(j["not_computed"]["hic"].get<std::string>().find("head_az"), std::string::npos);
  ASSERT_TRUE(j["not_computed"].contains("nij"));
  EXPECT_NE(j["not_computed"]["nij"].get<std::string>().find("neck_upper_fx"), std::string::npos);
  EXPECT_TRUE(j["not_computed"].contains("dri"));
}

TEST(ComputeInjury, HeadContactIntervalsGiveContactHic) {
  const ChannelSet s = synthetic_run();
  InjuryOptions o;
  o.head_contact_intervals = {{0.0, 0.05}, {0.09, 0.13}};
  const InjuryResults r = compute_injury(s, o);
  ASSERT_TRUE(r.hic_contact && r.hic_contact_50ms);
  EXPECT_NEAR(r.hic_contact->value, r.hic->value, 1e-9 * r.hic->value);  // strike is inside
  EXPECT_GE(r.hic_contact->t1_s, 0.09);
  o.head_contact_intervals = {{0.0, 0.05}};
  EXPECT_LT(compute_injury(s, o).hic_contact->value, 1.0);
}

TEST(ComputeInjury, RejectsChannelsOfDifferentLength) {
  ChannelSet s;
  s[Channel::kHeadAx] = std::vector<double>(100, 0.0);
  s[Channel::kLumbarFz] = std::vector<double>(99, 0.0);
  EXPECT_THROW(compute_injury(s, {}), std::invalid_argument);
}

}  // namespace
}  // namespace seatsim
