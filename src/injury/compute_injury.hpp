#pragma once
// Every injury criterion the channels allow, computed the same way for a seatsim run and for a
// measured test: J211 filtering per channel, then HIC/HIC15/HIC36 (+ head-contact HIC), Gadd SI,
// DRI, Brinkley, Nij, neck/lumbar/femur peaks and strap loads. Post-processing, not per step.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "injury/channel_set.hpp"
#include "injury/dynamic_response_index.hpp"
#include "injury/head_injury_criterion.hpp"
#include "injury/neck_injury.hpp"

namespace seatsim {

// Default channel frequency class per group (Hz; 0 = unfiltered): head 1000 [V Oasys], chest 180
// [R], pelvis 1000 [R], neck 600 (Nij, [V] Oasys), lumbar 600 [R], femur 600 [R], belts 60 [R]
// (criteria.md §6.1).
inline constexpr std::array<int, kChannelGroupCount> kDefaultCfc{1000, 180, 1000, 600, 600, 600, 60};

// DRI/Brinkley input class: the pelvis channel is re-filtered from raw at CFC 60. Reason: the
// spine model (52.9 rad/s = 8.4 Hz) is itself a strong low-pass, so any class whose -3 dB point
// (100 Hz for CFC 60) is an order above 8.4 Hz changes DRI by < 0.1 % (tested); CFC 60 is the
// class of seat-pan/sled channels from which DRI is traditionally computed [R].
inline constexpr int kDefaultDriCfc = 60;

// Part 23/27/29.562 HIC: t2 - t1 "not to exceed 0.05 seconds" [R] (criteria.md §1.2).
inline constexpr double kRotorcraftHicWindow = 0.05;  // s

struct InjuryOptions {
  bool filter = true;                        // false: every channel used as given (--cfc none)
  std::array<int, kChannelGroupCount> cfc = kDefaultCfc;  // per ChannelGroup, Hz; 0 = off
  int dri_cfc = kDefaultDriCfc;              // pelvis class for DRI and Brinkley, Hz; 0 = off
  std::vector<std::pair<double, double>> head_contact_intervals;  // [t_a, t_b] strikes, s
  std::optional<double> si_until_s;          // SI integrated up to this time, s (else whole run)
  NijIntercepts nij;                         // Hybrid III 50th by default
  std::optional<bool> lap_belt_on_pelvis;    // from the run/test; echoed into the results
};

struct InjuryResults {
  std::optional<HicResult> hic, hic15, hic36;  // whole record: unlimited, 15 ms, 36 ms windows
  std::optional<HicResult> hic_contact;        // head-contact intervals, no window (25.562)
  std::optional<HicResult> hic_contact_50ms;   // head-contact intervals, 0.05 s (23/27/29.562)
  std::optional<HicResult> hic_50ms;           // whole record, 0.05 s window
  std::optional<double> head_peak_g, chest_peak_g;  // resultant peaks, g
  std::optional<double> si_head, si_chest;     // Gadd SI
  std::optional<double> si_until_s;
  std::optional<DriResult> dri;
  int dri_cfc = kDefaultDriCfc;
  std::optional<BrinkleyResult> brinkley;
  std::optional<NijResult> nij;
  std::optional<double> neck_tension_N, neck_compression_N;      // upper-neck Fz peaks
  std::optional<double> lumbar_compression_N, lumbar_tension_N;  // lumbar Fz peaks
  std::optional<double> femur_compression_l_N, femur_compression_r_N;
  std::optional<double> shoulder_strap_N;         // largest single upper-torso strap peak
  std::optional<double> shoulder_straps_total_N;  // peak of left + right (dual straps)
  std::optional<bool> shoulder_straps_dual;       // left + right channels (true) or one (false)
  std::optional<double> lap_belt_left_N, lap_belt_right_N;
  std::optional<bool> lap_belt_on_pelvis;
  std::array<int, kChannelGroupCount> cfc{};      // classes applied (0 = unfiltered)
  std::vector<std::pair<std::string, std::string>> not_computed;  // (criterion, why)
  std::vector<std::string> notes;                 // warnings about the input
};

// Throws std::invalid_argument if present channels differ in length or dt_s <= 0.
InjuryResults compute_injury(const ChannelSet& channels, const InjuryOptions& options);

// The channels compute_injury worked from, by Channel: each J211-filtered at its group's class
// (InjuryResults::cfc), or as given where that class is 0; empty where the channel is absent,
// and for the channels no criterion reads when filtered (upper-neck Fy, Mx, Mz; lumbar Fx, Fy).
using FilteredChannels = std::array<std::vector<double>, kChannelCount>;

// As above, and hands over the filtered channels (so that a caller wanting the same filtered
// series, such as the run summary's peaks, does not filter them a second time).
InjuryResults compute_injury(const ChannelSet& channels, const InjuryOptions& options, FilteredChannels& filtered);

// The object stored as summary.json `injury` (keys listed in docs/injury.md).
nlohmann::json to_json(const InjuryResults& results);

}  // namespace seatsim
