#include "sweep/sweep_result.hpp"

#include <fmt/format.h>

#include <optional>
#include <set>

#include "injury/certification_limits.hpp"
#include "io/atomic_file.hpp"
#include "report/report_html.hpp"
#include "sweep/rank_correlation.hpp"
#include "sweep/sweep_bundle.hpp"
#include "sweep/sweep_table.hpp"

namespace seatsim {

std::uint64_t sweep_fingerprint(const SweepSpec& spec) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis and prime (Fowler, Noll, Vo)
  auto add = [&](const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 0x100000001b3ULL;
    }
    h ^= 0xff;  // separator
    h *= 0x100000001b3ULL;
  };
  add(spec.source_text);
  add(spec.base_text);
  return h;
}

namespace {
bool ends_with(const std::string& s, const std::string& tail) { return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0; }
bool starts_with(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

std::optional<double> number_at(const std::map<std::string, nlohmann::json>& m, const std::string& key) {
  const auto it = m.find(key);
  if (it == m.end() || !it->second.is_number()) return std::nullopt;
  return it->second.get<double>();
}
}  // namespace

std::vector<std::string> sweep_criteria(const std::vector<SweepRow>& rows) {
  std::set<std::string> keys;
  for (const auto& r : rows) {
    if (r.status != "completed") continue;
    for (const auto& [k, v] : r.results) {
      if (!v.is_number()) continue;
      const bool injury = starts_with(k, "injury.") && !ends_with(k, "_s") && !ends_with(k, "_cfc");
      if (injury || starts_with(k, "restraint.peak_tension_N.")) keys.insert(k);
    }
  }
  return {keys.begin(), keys.end()};
}

nlohmann::ordered_json sweep_analysis(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  nlohmann::ordered_json a;
  a["name"] = spec.name;
  a["rule"] = spec.rule;
  a["runs"] = spec.runs;
  std::map<std::string, std::size_t> counts{{"completed", 0}, {"failed", 0}, {"error", 0}};
  for (const auto& r : rows) ++counts[r.status];
  a["counts"] = counts;
  a["counts"]["not_run"] = spec.runs > rows.size() ? spec.runs - rows.size() : 0;
  a["parameters"] = nlohmann::ordered_json::array();
  for (const auto& p : spec.parameters)
    a["parameters"].push_back({{"key", p.target.path}, {"column", p.column},
                               {"unit", p.target.numeric() ? si_unit(p.target.dimension()) : ""},
                               {"numeric", p.target.numeric()}});

  // Limits of the rule by summary key (kAtMost rows; the fallback key carries the same limit).
  std::map<std::string, const CertificationLimit*> limits;
  if (!spec.rule.empty())
    for (const auto& l : certification_limits())
      if (l.rule == spec.rule && l.kind == LimitKind::kAtMost) {
        limits.emplace(std::string(l.key), &l);
        if (!l.fallback.empty()) limits.emplace(std::string(l.fallback), &l);
      }

  const auto criteria = sweep_criteria(rows);
  std::vector<const SweepRow*> done;
  for (const auto& r : rows)
    if (r.status == "completed") done.push_back(&r);
  a["criteria"] = nlohmann::ordered_json::array();
  for (const auto& c : criteria) {
    nlohmann::ordered_json cj{{"key", c}};
    if (const auto it = limits.find(c); it != limits.end()) {
      cj["limit"] = it->second->limit;
      cj["criterion"] = std::string(it->second->criterion);
      cj["paragraph"] = std::string(it->second->paragraph);
    }
    // Spearman's rho against each numeric parameter over the runs that have both.
    nlohmann::ordered_json rho = nlohmann::ordered_json::array();
    for (const auto& p : spec.parameters) {
      std::vector<double> x, y;
      for (const SweepRow* r : done) {
        const auto px = number_at(r->parameters, p.column);
        const auto cy = number_at(r->results, c);
        if (px && cy) {
          x.push_back(*px);
          y.push_back(*cy);
        }
      }
      const auto v = spearman_rho(x, y);
      rho.push_back(v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr));
    }
    cj["spearman_rho"] = rho;
    a["criteria"].push_back(cj);
  }

  // The points, column-wise, all finished runs with their status (the page plots the completed ones).
  nlohmann::ordered_json pts;
  pts["index"] = nlohmann::ordered_json::array();
  pts["status"] = nlohmann::ordered_json::array();
  pts["overall"] = nlohmann::ordered_json::array();
  pts["parameters"] = nlohmann::ordered_json::array();
  pts["criteria"] = nlohmann::ordered_json::array();
  for (const auto& r : rows) {
    pts["index"].push_back(r.index);
    pts["status"].push_back(r.status);
    const auto ov = r.results.find("check.overall");
    pts["overall"].push_back(ov == r.results.end() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(ov->second));
  }
  for (const auto& p : spec.parameters) {
    nlohmann::ordered_json col = nlohmann::ordered_json::array();
    for (const auto& r : rows) {
      const auto it = r.parameters.find(p.column);
      col.push_back(it == r.parameters.end() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(it->second));
    }
    pts["parameters"].push_back(col);
  }
  for (const auto& c : criteria) {
    nlohmann::ordered_json col = nlohmann::ordered_json::array();
    for (const auto& r : rows) {
      const auto v = number_at(r.results, c);
      col.push_back(v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr));
    }
    pts["criteria"].push_back(col);
  }
  a["points"] = pts;
  return a;
}

void write_sweep_outputs(const SweepSpec& spec, const std::filesystem::path& dir, const std::string& status) {
  const auto rows = read_rows(dir, spec.runs);
  std::vector<std::string> columns;
  for (const auto& p : spec.parameters) columns.push_back(p.column);
  write_file_atomic(dir / "sweep.csv", sweep_csv(columns, rows, spec.runs));
  nlohmann::ordered_json analysis = sweep_analysis(spec, rows);
  nlohmann::ordered_json meta;
  meta["sweep"] = spec.name;
  meta["status"] = rows.size() == spec.runs ? "completed" : status;
  meta["fingerprint"] = fmt::format("{:016x}", sweep_fingerprint(spec));
  meta["design"] = std::array{"grid", "list", "monte_carlo", "latin_hypercube"}[static_cast<std::size_t>(spec.design)];
  meta["runs"] = spec.runs;
  meta["seed"] = spec.seed;
  meta["rule"] = spec.rule;
  meta["counts"] = analysis["counts"];
  meta["parameters"] = analysis["parameters"];
  meta["influence"] = nlohmann::ordered_json::array();
  for (const auto& c : analysis["criteria"]) meta["influence"].push_back({{"criterion", c["key"]}, {"spearman_rho", c["spearman_rho"]}});
  write_file_atomic(dir / "sweep.json", meta.dump(2) + "\n");
  analysis["status"] = meta["status"];
  write_file_atomic(dir / "sweep_report.html", assemble_sweep_report_html(analysis));
}

std::string assemble_sweep_report_html(const nlohmann::ordered_json& analysis) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"seatsim sweep\">\n<title>seatsim sweep</title>\n";
  html += "<style>\n" + sweep_bundle_css() + "\n</style>\n</head>\n<body>\n";
  html += "<div id=\"app\"><p>Loading the seatsim sweep report&#8230;</p><noscript><p>This report draws its plots "
          "with JavaScript; please allow scripts for this file.</p></noscript></div>\n";
  html += "<script type=\"application/json\" id=\"seatsim-sweep\">" + json_for_script(analysis) + "</script>\n";
  html += "<script>\n" + sweep_bundle_js() + "\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace seatsim
