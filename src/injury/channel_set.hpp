#pragma once
// The channels injury criteria are computed from, on one uniform time base, in SI units and the
// SAE J211 sign convention (x forward, y right, z down; neck/lumbar Fz > 0 = tension; femur
// Fz > 0 = tension). Filled by the simulation driver from its dense output or by
// read_channel_csv from a measured test.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "injury/resample.hpp"

namespace seatsim {

enum class Channel {
  kHeadAx, kHeadAy, kHeadAz, kHeadAr,        // head CG acceleration, m/s^2 (ar: resultant)
  kChestAx, kChestAy, kChestAz, kChestAr,    // chest (thoracic spine) acceleration, m/s^2
  kPelvisAx, kPelvisAy, kPelvisAz,           // pelvis acceleration, m/s^2
  kNeckUpperFx, kNeckUpperFy, kNeckUpperFz,  // upper-neck load cell force, N
  kNeckUpperMx, kNeckUpperMy, kNeckUpperMz,  // upper-neck load cell moment, N m
  kLumbarFx, kLumbarFy, kLumbarFz,           // lumbar load cell force, N
  kFemurLeftFz, kFemurRightFz,               // femur axial force, N
  kShoulderTension,                          // single (diagonal) upper-torso strap, N
  kShoulderLeftTension, kShoulderRightTension,  // dual straps, N
  kLapLeftTension, kLapRightTension,         // lap belt halves, N
  kCount
};
inline constexpr std::size_t kChannelCount = static_cast<std::size_t>(Channel::kCount);

// Channel families sharing one default CFC (SAE J211-1 usage, criteria.md §6.1).
enum class ChannelGroup { kHead, kChest, kPelvis, kNeck, kLumbar, kFemur, kBelt, kCount };
inline constexpr std::size_t kChannelGroupCount = static_cast<std::size_t>(ChannelGroup::kCount);

enum class ChannelQuantity { kAcceleration, kForce, kMoment };

struct ChannelInfo {
  Channel id;
  std::string_view name;  // seatsim's base name, e.g. "head_ax" (CSV header adds a unit suffix)
  ChannelQuantity quantity;
  ChannelGroup group;
};

// One row per Channel, in enum order.
const std::array<ChannelInfo, kChannelCount>& channel_table();
const ChannelInfo& channel_info(Channel c);
std::optional<Channel> find_channel(std::string_view base_name);
std::string_view group_name(ChannelGroup g);  // "head", "chest", ...

struct ChannelSet {
  double t0_s = 0.0;          // time of sample 0, s
  double dt_s = kInjuryDt;    // uniform sample period, s
  std::array<std::vector<double>, kChannelCount> values;  // SI; empty vector = channel absent

  bool has(Channel c) const { return !values[static_cast<std::size_t>(c)].empty(); }
  std::vector<double>& operator[](Channel c) { return values[static_cast<std::size_t>(c)]; }
  const std::vector<double>& operator[](Channel c) const {
    return values[static_cast<std::size_t>(c)];
  }
};

}  // namespace seatsim
