#include "injury/channel_set.hpp"

namespace seatsim {

const std::array<ChannelInfo, kChannelCount>& channel_table() {
  using C = Channel;
  using Q = ChannelQuantity;
  using G = ChannelGroup;
  static const std::array<ChannelInfo, kChannelCount> table{{
      {C::kHeadAx, "head_ax", Q::kAcceleration, G::kHead},
      {C::kHeadAy, "head_ay", Q::kAcceleration, G::kHead},
      {C::kHeadAz, "head_az", Q::kAcceleration, G::kHead},
      {C::kHeadAr, "head_ar", Q::kAcceleration, G::kHead},
      {C::kChestAx, "chest_ax", Q::kAcceleration, G::kChest},
      {C::kChestAy, "chest_ay", Q::kAcceleration, G::kChest},
      {C::kChestAz, "chest_az", Q::kAcceleration, G::kChest},
      {C::kChestAr, "chest_ar", Q::kAcceleration, G::kChest},
      {C::kPelvisAx, "pelvis_ax", Q::kAcceleration, G::kPelvis},
      {C::kPelvisAy, "pelvis_ay", Q::kAcceleration, G::kPelvis},
      {C::kPelvisAz, "pelvis_az", Q::kAcceleration, G::kPelvis},
      {C::kNeckUpperFx, "neck_upper_fx", Q::kForce, G::kNeck},
      {C::kNeckUpperFy, "neck_upper_fy", Q::kForce, G::kNeck},
      {C::kNeckUpperFz, "neck_upper_fz", Q::kForce, G::kNeck},
      {C::kNeckUpperMx, "neck_upper_mx", Q::kMoment, G::kNeck},
      {C::kNeckUpperMy, "neck_upper_my", Q::kMoment, G::kNeck},
      {C::kNeckUpperMz, "neck_upper_mz", Q::kMoment, G::kNeck},
      {C::kLumbarFx, "lumbar_fx", Q::kForce, G::kLumbar},
      {C::kLumbarFy, "lumbar_fy", Q::kForce, G::kLumbar},
      {C::kLumbarFz, "lumbar_fz", Q::kForce, G::kLumbar},
      {C::kFemurLeftFz, "femur_l_fz", Q::kForce, G::kFemur},
      {C::kFemurRightFz, "femur_r_fz", Q::kForce, G::kFemur},
      {C::kShoulderTension, "shoulder_tension", Q::kForce, G::kBelt},
      {C::kShoulderLeftTension, "shoulder_left_tension", Q::kForce, G::kBelt},
      {C::kShoulderRightTension, "shoulder_right_tension", Q::kForce, G::kBelt},
      {C::kLapLeftTension, "lap_left_tension", Q::kForce, G::kBelt},
      {C::kLapRightTension, "lap_right_tension", Q::kForce, G::kBelt},
  }};
  return table;
}

const ChannelInfo& channel_info(Channel c) { return channel_table()[static_cast<std::size_t>(c)]; }

std::optional<Channel> find_channel(std::string_view base_name) {
  for (const ChannelInfo& info : channel_table())
    if (info.name == base_name) return info.id;
  return std::nullopt;
}

std::string_view group_name(ChannelGroup g) {
  static constexpr std::array<std::string_view, kChannelGroupCount> names{
      "head", "chest", "pelvis", "neck", "lumbar", "femur", "belt"};
  return names[static_cast<std::size_t>(g)];
}

}  // namespace seatsim
