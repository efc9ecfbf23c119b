#include "injury/compute_injury.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "injury/j211_filter.hpp"
#include "injury/severity_index.hpp"
#include "math/types.hpp"

namespace seatsim {

namespace {

using C = Channel;

struct Prepared {
  const ChannelSet& raw;
  std::array<std::vector<double>, kChannelCount> filtered;
  const std::vector<double>& operator[](Channel c) const {
    return filtered[static_cast<std::size_t>(c)];
  }
};

double peak(const std::vector<double>& v, double sign = 1.0) {
  double m = 0.0;
  for (double x : v) m = std::max(m, sign * x);
  return m;
}

std::string missing_list(const ChannelSet& s, std::initializer_list<Channel> needed) {
  std::string out;
  for (Channel c : needed) {
    if (s.has(c)) continue;
    if (!out.empty()) out += ", ";
    out += channel_info(c).name;
  }
  return out;
}

bool need(InjuryResults& r, const ChannelSet& s, std::initializer_list<Channel> channels,
          std::initializer_list<const char*> criteria) {
  const std::string missing = missing_list(s, channels);
  if (missing.empty()) return true;
  for (const char* c : criteria) r.not_computed.emplace_back(c, "missing channel(s): " + missing);
  return false;
}

// Resultant in g of three filtered components (J211: filter before forming resultants), or of
// a given resultant channel.
std::optional<std::vector<double>> resultant_g(const ChannelSet& s, const Prepared& p, Channel x,
                                               Channel y, Channel z, Channel r) {
  if (s.has(x) && s.has(y) && s.has(z)) {
    const auto& ax = p[x];
    const auto& ay = p[y];
    const auto& az = p[z];
    std::vector<double> out(ax.size());
    for (std::size_t k = 0; k < out.size(); ++k)
      out[k] = std::sqrt(ax[k] * ax[k] + ay[k] * ay[k] + az[k] * az[k]) / kStandardGravity;
    return out;
  }
  if (s.has(r)) {
    std::vector<double> out(p[r]);
    for (double& v : out) v = std::abs(v) / kStandardGravity;
    return out;
  }
  return std::nullopt;
}

// Channels no criterion below reads: the upper-neck shear, bending about x and twist, and the
// lumbar shears (Nij takes Fx, Fz, My; the lumbar criteria Fz). Filtering them (~0.25 M
// instructions each over a 0.2 s record) went unused.
bool criteria_read(Channel c) {
  return c != C::kNeckUpperFy && c != C::kNeckUpperMx && c != C::kNeckUpperMz && c != C::kLumbarFx &&
         c != C::kLumbarFy;
}

void check_filterable(int cfc, double dt_s, std::string_view what) {
  // Bilinear design needs omega_d T / 2 < pi / 2, i.e. 2.0775 CFC < fs / 2.
  if (2.0 * kJ211DesignConstant * cfc * dt_s >= 1.0)
    throw std::invalid_argument(fmt::format(
        "CFC {} for {} needs a sample rate above {:.0f} Hz; the channels are sampled at {:.0f} Hz",
        cfc, what, 2.0 * kJ211DesignConstant * cfc, 1.0 / dt_s));
}

}  // namespace

InjuryResults compute_injury(const ChannelSet& s, const InjuryOptions& opt) {
  FilteredChannels filtered;
  return compute_injury(s, opt, filtered);
}

InjuryResults compute_injury(const ChannelSet& s, const InjuryOptions& opt, FilteredChannels& filtered) {
  if (!(s.dt_s > 0.0)) throw std::invalid_argument("channel set: dt_s must be > 0");
  std::size_t n = 0;
  for (const ChannelInfo& info : channel_table()) {
    if (!s.has(info.id)) continue;
    const std::size_t m = s[info.id].size();
    if (n == 0) n = m;
    if (m != n)
      throw std::invalid_argument(fmt::format("channel set: channel {} has {} samples, others {}",
                                              info.name, m, n));
  }

  InjuryResults r;
  r.lap_belt_on_pelvis = opt.lap_belt_on_pelvis;
  r.dri_cfc = opt.filter ? opt.dri_cfc : 0;
  for (std::size_t g = 0; g < kChannelGroupCount; ++g) r.cfc[g] = opt.filter ? opt.cfc[g] : 0;

  // 1. J211 filtering of every present channel with its group's class (criteria.md §6).
  Prepared p{s, {}};
  const double fs = 1.0 / s.dt_s;
  std::vector<std::pair<int, Channel>> to_filter;  // (class, channel)
  for (const ChannelInfo& info : channel_table()) {
    if (!s.has(info.id)) continue;
    const int cfc = r.cfc[static_cast<std::size_t>(info.group)];
    if (cfc > 0) {
      check_filterable(cfc, s.dt_s, info.name);
      if (!criteria_read(info.id)) continue;  // checked as before, not filtered (FilteredChannels)
      to_filter.emplace_back(cfc, info.id);
    } else {
      p.filtered[static_cast<std::size_t>(info.id)] = s[info.id];
    }
  }
  // Four channels of a class at a time (filter_j211_x4 gives each filter_j211's bits); a short
  // last group repeats its first channel in the spare lanes.
  std::stable_sort(to_filter.begin(), to_filter.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t k = 0; k < to_filter.size();) {
    const int cfc = to_filter[k].first;
    std::size_t e = k + 1;
    while (e < to_filter.size() && e - k < 4 && to_filter[e].first == cfc) ++e;
    std::array<std::span<const double>, 4> in;
    for (std::size_t l = 0; l < 4; ++l) in[l] = s[to_filter[k + std::min(l, e - k - 1)].second];
    auto out = filter_j211_x4(in, s.dt_s, cfc);
    for (std::size_t l = 0; l < e - k; ++l)
      p.filtered[static_cast<std::size_t>(to_filter[k + l].second)] = std::move(out[l]);
    k = e;
  }
  for (std::size_t g = 0; g < kChannelGroupCount; ++g) {
    if (r.cfc[g] > 0 && fs < 10.0 * r.cfc[g])
      r.notes.push_back(fmt::format("{} channels: sample rate {:.0f} Hz is below J211's 10 x CFC",
                                    group_name(static_cast<ChannelGroup>(g)), fs));
  }

  // 2. Head: HIC (unlimited = historic FMVSS 208, 15 ms, 36 ms, 50 ms), head-contact HIC, SI.
  const auto head = resultant_g(s, p, C::kHeadAx, C::kHeadAy, C::kHeadAz, C::kHeadAr);
  if (head) {
    const auto& a = *head;
    r.head_peak_g = peak(a);
    r.hic = compute_hic(a, s.dt_s, s.t0_s, kUnlimitedWindow);
    r.hic15 = compute_hic(a, s.dt_s, s.t0_s, 0.015);
    r.hic36 = compute_hic(a, s.dt_s, s.t0_s, 0.036);
    r.hic_50ms = compute_hic(a, s.dt_s, s.t0_s, kRotorcraftHicWindow);
    if (!opt.head_contact_intervals.empty()) {
      HicResult unlimited, limited;
      for (const auto& [ta, tb] : opt.head_contact_intervals) {
        const HicResult u = compute_hic_in_interval(a, s.dt_s, s.t0_s, kUnlimitedWindow, ta, tb);
        const HicResult l =
            compute_hic_in_interval(a, s.dt_s, s.t0_s, kRotorcraftHicWindow, ta, tb);
        if (u.value >= unlimited.value) unlimited = u;
        if (l.value >= limited.value) limited = l;
      }
      r.hic_contact = unlimited;
      r.hic_contact_50ms = limited;
    } else {
      r.not_computed.emplace_back("hic_contact", "no head-contact interval given");
    }
    const double until = opt.si_until_s.value_or(kUnlimitedWindow);
    r.si_head = compute_severity_index(a, s.dt_s, s.t0_s, until);
    if (opt.si_until_s) r.si_until_s = opt.si_until_s;
  } else {
    for (const char* c : {"hic", "hic15", "hic36", "hic_contact", "si_head"})
      r.not_computed.emplace_back(c, "missing channel(s): head_ax, head_ay, head_az (or head_ar)");
  }

  // 3. Chest SI (CFC 180 resultant).
  const auto chest = resultant_g(s, p, C::kChestAx, C::kChestAy, C::kChestAz, C::kChestAr);
  if (chest) {
    r.chest_peak_g = peak(*chest);
    r.si_chest =
        compute_severity_index(*chest, s.dt_s, s.t0_s, opt.si_until_s.value_or(kUnlimitedWindow));
  } else {
    r.not_computed.emplace_back("si_chest",
                                "missing channel(s): chest_ax, chest_ay, chest_az (or chest_ar)");
  }

  // 4. DRI from the pelvis z channel re-filtered at dri_cfc; J211 z is down, so the spinal
  //    (eyeballs-down) input is A = -a_z. Brinkley from all three pelvis axes.
  auto pelvis = [&](Channel c) {
    if (r.dri_cfc > 0) {
      check_filterable(r.dri_cfc, s.dt_s, "DRI/Brinkley pelvis input");
      return filter_j211(s[c], s.dt_s, r.dri_cfc);
    }
    return s[c];
  };
  if (need(r, s, {C::kPelvisAz}, {"dri"})) {
    std::vector<double> spinal, ax, ay;
    const bool together = s.has(C::kPelvisAx) && s.has(C::kPelvisAy) && r.dri_cfc > 0;
    if (together) {  // the three re-filtered together (bits as one by one)
      check_filterable(r.dri_cfc, s.dt_s, "DRI/Brinkley pelvis input");
      auto f = filter_j211_x4({s[C::kPelvisAz], s[C::kPelvisAx], s[C::kPelvisAy], s[C::kPelvisAy]},
                              s.dt_s, r.dri_cfc);
      spinal = std::move(f[0]);
      ax = std::move(f[1]);
      ay = std::move(f[2]);
    } else {
      spinal = pelvis(C::kPelvisAz);
    }
    for (double& v : spinal) v = -v;
    r.dri = compute_dri(spinal, s.dt_s, s.t0_s);
    if (need(r, s, {C::kPelvisAx, C::kPelvisAy}, {"brinkley"})) {
      if (!together) {
        ax = pelvis(C::kPelvisAx);
        ay = pelvis(C::kPelvisAy);
      }
      r.brinkley = compute_brinkley(ax, ay, spinal, s.dt_s, s.t0_s);
    }
  } else {
    r.not_computed.emplace_back("brinkley", "missing channel(s): pelvis_az");
  }

  // 5. Neck: Nij (CFC 600 Fx, Fz, My) and upper-neck axial peaks.
  if (need(r, s, {C::kNeckUpperFx, C::kNeckUpperFz, C::kNeckUpperMy}, {"nij"}))
    r.nij = compute_nij(p[C::kNeckUpperFx], p[C::kNeckUpperFz], p[C::kNeckUpperMy], s.dt_s,
                        s.t0_s, opt.nij);
  if (need(r, s, {C::kNeckUpperFz}, {"neck_tension_N", "neck_compression_N"})) {
    r.neck_tension_N = peak(p[C::kNeckUpperFz]);
    r.neck_compression_N = peak(p[C::kNeckUpperFz], -1.0);
  }

  // 6. Lumbar axial load (Fz > 0 tension) and femur axial compression (Fz < 0).
  if (need(r, s, {C::kLumbarFz}, {"lumbar_compression_N", "lumbar_tension_N"})) {
    r.lumbar_compression_N = peak(p[C::kLumbarFz], -1.0);
    r.lumbar_tension_N = peak(p[C::kLumbarFz]);
  }
  if (need(r, s, {C::kFemurLeftFz}, {"femur_compression_l_N"}))
    r.femur_compression_l_N = peak(p[C::kFemurLeftFz], -1.0);
  if (need(r, s, {C::kFemurRightFz}, {"femur_compression_r_N"}))
    r.femur_compression_r_N = peak(p[C::kFemurRightFz], -1.0);

  // 7. Straps: largest single-strap peak; peak of the sum for dual straps.
  std::optional<double> single;
  for (Channel c : {C::kShoulderTension, C::kShoulderLeftTension, C::kShoulderRightTension})
    if (s.has(c)) single = std::max(single.value_or(0.0), peak(p[c]));
  r.shoulder_strap_N = single;
  if (!single)
    r.not_computed.emplace_back(
        "shoulder_strap_N",
        "missing channel(s): shoulder_tension (or shoulder_left_tension/shoulder_right_tension)");
  if (s.has(C::kShoulderLeftTension) && s.has(C::kShoulderRightTension)) {
    const auto& l = p[C::kShoulderLeftTension];
    const auto& rt = p[C::kShoulderRightTension];
    double m = 0.0;
    for (std::size_t k = 0; k < l.size(); ++k) m = std::max(m, l[k] + rt[k]);
    r.shoulder_straps_total_N = m;
    r.shoulder_straps_dual = true;
  } else {
    if (single) r.shoulder_straps_dual = false;
    r.not_computed.emplace_back("shoulder_straps_total_N",
                                "needs both shoulder_left_tension and shoulder_right_tension "
                                "(dual straps)");
  }
  if (need(r, s, {C::kLapLeftTension}, {"lap_belt_left_N"}))
    r.lap_belt_left_N = peak(p[C::kLapLeftTension]);
  if (need(r, s, {C::kLapRightTension}, {"lap_belt_right_N"}))
    r.lap_belt_right_N = peak(p[C::kLapRightTension]);
  filtered = std::move(p.filtered);
  return r;
}

nlohmann::json to_json(const InjuryResults& r) {
  using nlohmann::json;
  json j = json::object();
  auto put_hic = [&](const char* key, const std::optional<HicResult>& h) {
    if (!h) return;
    j[key] = h->value;
    j[std::string(key) + "_t1_s"] = h->t1_s;
    j[std::string(key) + "_t2_s"] = h->t2_s;
  };
  auto put = [&](const char* key, const std::optional<double>& v) {
    if (v) j[key] = *v;
  };
  put_hic("hic", r.hic);
  put_hic("hic15", r.hic15);
  put_hic("hic36", r.hic36);
  put_hic("hic_50ms", r.hic_50ms);
  put_hic("hic_contact", r.hic_contact);
  put_hic("hic_contact_50ms", r.hic_contact_50ms);
  put("head_peak_g", r.head_peak_g);
  put("chest_peak_g", r.chest_peak_g);
  put("si_head", r.si_head);
  put("si_chest", r.si_chest);
  put("si_until_s", r.si_until_s);
  if (r.dri) {
    j["dri"] = r.dri->dri;
    j["dri_t_s"] = r.dri->t_s;
    j["dri_compression_m"] = r.dri->max_compression_m;
    j["dri_cfc"] = r.dri_cfc;
  }
  if (r.brinkley) {
    const BrinkleyResult& b = *r.brinkley;
    json bj;
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      bj[std::string("dr_") + axes[a] + "_max"] = b.dr_max[a];
      bj[std::string("dr_") + axes[a] + "_min"] = b.dr_min[a];
    }
    const char* levels[3] = {"low", "medium", "high"};
    for (int l = 0; l < 3; ++l) {
      bj[std::string("beta_") + levels[l]] = b.beta[l];
      bj[std::string("beta_") + levels[l] + "_t_s"] = b.beta_t_s[l];
    }
    bj["cfc"] = r.dri_cfc;
    bj["verified"] = b.verified;
    bj["source"] = std::string(b.source);
    j["brinkley"] = bj;
  }
  if (r.nij) {
    j["nij"] = r.nij->nij;
    j["nij_case"] = std::string(r.nij->load_case);
    j["nij_t_s"] = r.nij->t_s;
    j["nij_nte"] = r.nij->nte;
    j["nij_ntf"] = r.nij->ntf;
    j["nij_nce"] = r.nij->nce;
    j["nij_ncf"] = r.nij->ncf;
  }
  put("neck_tension_N", r.neck_tension_N);
  put("neck_compression_N", r.neck_compression_N);
  put("lumbar_compression_N", r.lumbar_compression_N);
  put("lumbar_tension_N", r.lumbar_tension_N);
  put("femur_compression_l_N", r.femur_compression_l_N);
  put("femur_compression_r_N", r.femur_compression_r_N);
  put("shoulder_strap_N", r.shoulder_strap_N);
  put("shoulder_straps_total_N", r.shoulder_straps_total_N);
  if (r.shoulder_straps_dual) j["shoulder_straps_dual"] = *r.shoulder_straps_dual;
  put("lap_belt_left_N", r.lap_belt_left_N);
  put("lap_belt_right_N", r.lap_belt_right_N);
  if (r.lap_belt_on_pelvis) j["lap_belt_on_pelvis"] = *r.lap_belt_on_pelvis;
  json cfc = json::object();
  for (std::size_t g = 0; g < kChannelGroupCount; ++g)
    cfc[std::string(group_name(static_cast<ChannelGroup>(g)))] = r.cfc[g];
  j["cfc"] = cfc;
  json nc = json::object();
  for (const auto& [k, why] : r.not_computed) nc[k] = why;
  j["not_computed"] = nc;
  j["notes"] = r.notes;
  return j;
}

}  // namespace seatsim
