#include "report/plot_specs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <regex>

#include "report/joint_rotation.hpp"
#include "report/rule_checks.hpp"

namespace seatsim {
namespace {

using Picker = std::function<std::vector<std::string>(const std::vector<std::string>&)>;

Picker listed(std::vector<std::string> wanted) {
  return [wanted](const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const auto& w : wanted) {
      if (std::find(names.begin(), names.end(), w) != names.end()) out.push_back(w);
    }
    return out;
  };
}

Picker matching(const std::string& pattern, std::vector<std::string> exclude = {}) {
  const std::regex re(pattern);
  return [re, exclude](const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const auto& n : names) {
      if (n == "time_s" || !std::regex_match(n, re)) continue;
      if (std::find(exclude.begin(), exclude.end(), n) != exclude.end()) continue;
      out.push_back(n);
    }
    return out;
  };
}

Picker accel(const std::string& seg) { return listed({seg + "_ax_g", seg + "_ay_g", seg + "_az_g", seg + "_ar_g"}); }

const std::vector<std::string> kCushions = {"pan_normal_N",  "pan_friction_N",  "back_normal_N",
                                            "back_friction_N", "floor_normal_N", "floor_friction_N"};

enum class Extra { none, hic_band, lumbar_limit, joints };

struct Group {
  std::string id, title;
  Picker pick;  // empty for computed groups
  Extra extra = Extra::none;
};

// Same ids, titles and channel patterns as web/src/plots.js (docs/report.md).
std::vector<Group> groups() {
  return {
      {"pulse", "Crash pulse (aircraft acceleration)",
       listed({"aircraft_ax_g", "aircraft_ay_g", "aircraft_az_g", "aircraft_pulse_g"})},
      {"head_accel", "Head acceleration (segment axes, SAE J211)", accel("head"), Extra::hic_band},
      {"chest_accel", "Chest acceleration (segment axes, SAE J211)", accel("chest")},
      {"pelvis_accel", "Pelvis acceleration (segment axes, SAE J211)", accel("pelvis")},
      {"belts", "Belt tensions", matching(".*_tension_N")},
      {"cushions", "Cushion and floor loads", listed(kCushions)},
      {"lumbar", "Lumbar load", matching("lumbar_[fm][xyz]_(N|N_m)"), Extra::lumbar_limit},
      {"joint_angles", "Joint rotation from the initial posture", {}, Extra::joints},
      {"seat_ea", "Seat energy absorber", matching("(seat_)?ea_.+")},
      {"seat_deflection", "Seat deflections", matching("seat_.+_m", {"seat_ea_stroke_m"})},
      {"floor_reactions", "Floor reactions", matching("floor_.+_(N|N_m)", kCushions)},
  };
}

std::string suffix_of(const std::string& name) { return std::string(channel_unit_suffix(name)); }

std::string quantity(const std::string& suffix) {
  static const std::map<std::string, std::string> q = {
      {"_g", "acceleration"}, {"_m_s2", "acceleration"}, {"_N", "force"},  {"_N_m", "moment"},
      {"_m", "displacement"}, {"_m_s", "velocity"},      {"_deg", "angle"}, {"_rad", "angle"},
      {"_rad_s", "angular velocity"}, {"_J", "energy"},  {"_s", "time"},   {"_1", "value"}};
  const auto it = q.find(suffix);
  return it == q.end() ? "value" : it->second;
}

const std::vector<double>& column(const ChannelColumns& ch, const std::string& name) {
  const auto it = std::find(ch.names.begin(), ch.names.end(), name);
  return ch.columns[static_cast<std::size_t>(it - ch.names.begin())];
}

}  // namespace

std::vector<std::string> plot_group_ids() {
  std::vector<std::string> ids;
  for (const Group& g : groups()) ids.push_back(g.id);
  return ids;
}

std::string display_unit(const std::string& suffix) {
  static const std::map<std::string, std::string> u = {
      {"_m_s2", "m/s²"}, {"_rad_s", "rad/s"}, {"_m_s", "m/s"}, {"_N_m", "N·m"}, {"_deg", "deg"}, {"_rad", "rad"},
      {"_g", "g"},       {"_N", "N"},         {"_m", "m"},     {"_s", "s"},     {"_J", "J"},     {"_1", "1"}};
  const auto it = u.find(suffix);
  return it == u.end() ? "" : it->second;
}

PlotSet main_plot_specs(const ReportInputs& in) {
  PlotSet set;
  const ChannelColumns& ch = in.channels;
  set.time = ch.columns.front();
  const auto& injury = in.summary.contains("injury") ? in.summary.at("injury") : nlohmann::ordered_json::object();
  for (const Group& g : groups()) {
    // (suffix, series) in first-seen unit order: one plot per unit, so each y axis has one unit.
    std::vector<std::pair<std::string, std::vector<PlotSeries>>> by_unit;
    auto add = [&](const std::string& suffix, PlotSeries s) {
      auto it = std::find_if(by_unit.begin(), by_unit.end(), [&](const auto& p) { return p.first == suffix; });
      if (it == by_unit.end()) it = by_unit.insert(by_unit.end(), {suffix, {}});
      it->second.push_back(std::move(s));
    };
    if (g.extra == Extra::joints) {
      std::vector<JointLink> links;
      if (in.model.contains("joints")) {
        for (const auto& j : in.model.at("joints")) {
          links.push_back({j.at("name").get<std::string>(), j.at("parent").get<std::string>(), j.at("child").get<std::string>()});
        }
      }
      for (auto& r : joint_rotations(ch, links)) add("_deg", {r.joint, std::move(r.angle)});
    } else {
      for (const auto& n : g.pick(ch.names)) {
        const std::string sfx = suffix_of(n);
        add(sfx, {n.substr(0, n.size() - sfx.size()), column(ch, n)});
      }
    }
    if (by_unit.empty()) {
      set.not_in_run.push_back(g.title);
      continue;
    }
    for (auto& [sfx, series] : by_unit) {
      PlotSpec p;
      const bool split = by_unit.size() > 1;
      p.id = split ? g.id + "_" + (sfx.empty() ? std::string("1") : sfx.substr(1)) : g.id;
      p.unit = display_unit(sfx);
      p.title = split ? fmt::format("{} ({})", g.title, p.unit) : g.title;
      p.y_label = p.unit.empty() ? quantity(sfx) : fmt::format("{} ({})", quantity(sfx), p.unit);
      p.series = std::move(series);
      if (g.extra == Extra::hic_band && injury.contains("hic_t1_s") && injury.contains("hic_t2_s") &&
          injury.at("hic_t1_s").is_number() && injury.at("hic_t2_s").is_number()) {
        TimeBand b{injury.at("hic_t1_s").get<double>(), injury.at("hic_t2_s").get<double>(), ""};
        b.label = fmt::format("HIC window {:.4g}–{:.4g} s", b.t1, b.t2);
        if (injury.contains("hic") && injury.at("hic").is_number()) b.label += fmt::format(", HIC {:.0f}", injury.at("hic").get<double>());
        p.band = b;
      }
      if (g.extra == Extra::lumbar_limit && sfx == "_N") {
        // Compression is negative Fz (SAE J211: tension positive), so the line sits at -limit.
        const LimitLine l = lumbar_limit(in.summary);
        p.level = LevelLine{-l.value, fmt::format("compression limit {:.0f} N, {}{}", l.value, l.paragraph,
                                                  l.from_checks ? "" : " (reference; run not checked)")};
      }
      set.plots.push_back(std::move(p));
    }
  }
  return set;
}

}  // namespace seatsim
