#include "sweep/sweep_spec.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "injury/certification_limits.hpp"

namespace seatsim {
namespace {

SourceMark mark_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

struct Reader {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& msg) const {
    throw SweepError(file, mark_of(at), path, msg);
  }
  std::string scalar(const YAML::Node& n, const std::string& path, const std::string& expected) const {
    if (!n.IsDefined() || n.IsNull()) fail(n, path, "no value given; expected " + expected);
    if (!n.IsScalar()) fail(n, path, "expected " + expected);
    return n.Scalar();
  }
  double quantity(const YAML::Node& n, const std::string& path, Dimension d) const {
    const std::string s = scalar(n, path, "a " + dimension_name(d) + " (e.g. " + unit_examples(d) + ")");
    try {
      return parse_si(s, d);
    } catch (const UnitError& e) {
      fail(n, path, e.what());
    }
  }
  long long whole(const YAML::Node& n, const std::string& path, long long min) const {
    const std::string s = scalar(n, path, "a whole number");
    long long v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) fail(n, path, fmt::format("expected a whole number, got '{}'", s));
    if (v < min) fail(n, path, fmt::format("must be at least {}, got {}", min, v));
    return v;
  }
  // Only the listed keys are allowed in a map.
  void only_keys(const YAML::Node& n, const std::string& path, const std::vector<std::string>& keys) const {
    if (!n.IsMap()) fail(n, path, fmt::format("expected a map with keys {}", fmt::join(keys, ", ")));
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      const std::string at = path.empty() ? k : path + "." + k;
      if (!seen.insert(k).second) fail(it->first, at, "duplicate key");
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
        const std::string near = closest_match(k, keys);
        fail(it->first, at, fmt::format("unknown key{}; expected one of: {}",
                                        near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near), fmt::join(keys, ", ")));
      }
    }
  }
};

// Splits "cabin.planes[1].padding" into parts; a malformed index is reported by the caller.
std::vector<KeyPathPart> split_path(const std::string& path, bool& ok) {
  std::vector<KeyPathPart> parts;
  ok = true;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    std::string seg = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    KeyPathPart p;
    if (const auto open = seg.find('['); open != std::string::npos) {
      if (seg.back() != ']') ok = false;
      std::size_t idx = 0;
      const char* b = seg.data() + open + 1;
      const char* e = seg.data() + seg.size() - 1;
      auto [q, ec] = std::from_chars(b, e, idx);
      if (ec != std::errc() || q != e || b == e) ok = false;
      p.index = idx;
      seg.resize(open);
    }
    if (seg.empty()) ok = false;
    p.key = seg;
    parts.push_back(p);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string path_text(const std::vector<KeyPathPart>& parts) {
  std::string s;
  for (const auto& p : parts) {
    if (!s.empty()) s += '.';
    s += p.key;
    if (p.index) s += fmt::format("[{}]", *p.index);
  }
  return s;
}

// SI value as case-file text: shortest round-trip digits and the SI unit, so parse_si gives
// back exactly the same double.
std::string si_text(double v, Dimension d) {
  const std::string u = si_unit(d);
  return u.empty() ? fmt::format("{}", v) : fmt::format("{} {}", v, u);
}

std::string flow_yaml(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

ParameterValue value_from_node(const Reader& r, const CaseTarget& t, const YAML::Node& n, const std::string& path) {
  ParameterValue v;
  if (t.numeric()) {
    const double si = r.quantity(n, path, t.dimension());
    v.si = si;
    v.yaml = si_text(si, t.dimension());
    v.text = fmt::format("{}", si);
  } else {
    v.yaml = flow_yaml(n);
    v.text = n.IsScalar() ? n.Scalar() : v.yaml;
  }
  return v;
}

ParameterValue value_from_si(const CaseTarget& t, double si) {
  ParameterValue v;
  v.si = si;
  v.yaml = si_text(si, t.dimension());
  v.text = fmt::format("{}", si);
  return v;
}

// Writes `value` at parts[i..] below `node` (creating maps as needed); a list item must exist.
void set_at(YAML::Node node, const std::vector<KeyPathPart>& parts, std::size_t i, int component,
            const std::array<double, 3>& base_vector, Dimension d, const YAML::Node& value) {
  const KeyPathPart& p = parts[i];
  const bool last = i + 1 == parts.size();
  if (p.index) {
    YAML::Node list = node[p.key];
    if (!list.IsSequence() || *p.index >= list.size())
      throw std::invalid_argument(fmt::format("the base case has no item [{}] in {}", *p.index, path_text({parts.begin(), parts.begin() + long(i) + 1})));
    YAML::Node item = list[*p.index];
    if (last) {
      list[*p.index] = value;  // a whole item replaced
      return;
    }
    set_at(item, parts, i + 1, component, base_vector, d, value);
    return;
  }
  if (!last) {
    if (!node[p.key].IsDefined() || node[p.key].IsNull()) node[p.key] = YAML::Node(YAML::NodeType::Map);
    set_at(node[p.key], parts, i + 1, component, base_vector, d, value);
    return;
  }
  if (component < 0) {
    node[p.key] = value;
    return;
  }
  static const char* names[3] = {"x", "y", "z"};
  YAML::Node vec = node[p.key];
  if (vec.IsSequence() && vec.size() == 3) {
    vec[static_cast<std::size_t>(component)] = value;
  } else if (vec.IsMap()) {
    vec[names[component]] = value;
  } else {
    // Not written in the base case: its default (SI) for the other two components.
    YAML::Node full(YAML::NodeType::Map);
    for (int c = 0; c < 3; ++c)
      full[names[c]] = c == component ? value : YAML::Node(si_text(base_vector[static_cast<std::size_t>(c)], d));
    node[p.key] = full;
  }
}

void apply(YAML::Node& doc, const CaseTarget& t, const std::string& yaml_text) {
  set_at(doc, t.parts, 0, t.component, t.base_vector, t.dimension(), YAML::Load(yaml_text));
}

}  // namespace

bool CaseTarget::numeric() const {
  return field && (field->kind == FieldKind::quantity || (field->kind == FieldKind::vector3 && component >= 0));
}
Dimension CaseTarget::dimension() const { return field ? field->dimension : Dimension{}; }

std::string unit_suffix(const std::string& u) {
  if (u.empty()) return "1";
  std::string s;
  for (char c : u) {
    if (c == '/' || c == '*') s += '_';
    else if (c != '^') s += c;
  }
  return s;
}

CaseTarget resolve_key_path(const std::string& path, const std::string& file, const YAML::Node& at) {
  Reader r{file};
  bool ok = true;
  CaseTarget t;
  t.path = path;
  const auto parts = split_path(path, ok);
  if (!ok) r.fail(at, path, "malformed key path; expected dotted keys like crash.pulse.peak or cabin.planes[0].padding");
  const Field* f = &case_schema();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const std::string so_far = path_text({parts.begin(), parts.begin() + long(i) + 1});
    if (f->kind == FieldKind::vector3 && !p.index && i + 1 == parts.size() &&
        (p.key == "x" || p.key == "y" || p.key == "z")) {
      t.component = p.key == "x" ? 0 : p.key == "y" ? 1 : 2;
      break;
    }
    if (f->kind != FieldKind::section && f->kind != FieldKind::list)
      r.fail(at, path, fmt::format("'{}' is not a key: {} is a value{}", p.key, path_text(t.parts),
                                   f->kind == FieldKind::vector3 ? " (a vector: add .x, .y or .z)" : ""));
    std::vector<std::string> names;
    const Field* next = nullptr;
    for (const auto& c : f->children) {
      names.push_back(c.key);
      if (c.key == p.key) next = &c;
    }
    if (!next) {
      const std::string near = closest_match(p.key, names);
      r.fail(at, path, fmt::format("'{}' is not a key of the case schema{}; expected one of: {}", so_far,
                                   near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near), fmt::join(names, ", ")));
    }
    if (next->kind == FieldKind::list && !p.index && i + 1 < parts.size())
      r.fail(at, path, fmt::format("{} is a list: address an item as {}[0]", so_far, so_far));
    if (next->kind != FieldKind::list && p.index) r.fail(at, path, fmt::format("{} is not a list", p.key));
    t.parts.push_back(p);
    f = next;
  }
  t.field = f;
  if (f->kind == FieldKind::section && t.component < 0)
    r.fail(at, path, fmt::format("{} is a section; vary one of its keys", path));
  return t;
}

SweepSpec parse_sweep_spec(const std::string& text, const std::string& label, const std::filesystem::path& folder) {
  Reader r{label};
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SweepError(label, {e.mark.line + 1, e.mark.column + 1}, "", fmt::format("YAML syntax error: {}", e.msg));
  }
  if (!doc.IsMap()) throw SweepError(label, {}, "", "a sweep file must be a map (base:, parameters:, ...)");
  r.only_keys(doc, "", {"name", "description", "base", "set", "design", "runs", "seed", "rule", "parameters"});
  SweepSpec s;
  s.file = label;
  s.source_text = text;
  if (doc["description"]) s.description = r.scalar(doc["description"], "description", "text");
  s.name = doc["name"] ? r.scalar(doc["name"], "name", "text") : std::filesystem::path(label).stem().string();

  // The base case, resolved against the sweep file's folder.
  const std::string base = r.scalar(doc["base"], "base", "the base case file (relative to this file)");
  s.base_file = std::filesystem::path(base).is_absolute() ? std::filesystem::path(base) : folder / base;
  {
    std::ifstream in(s.base_file, std::ios::binary);
    if (!in) r.fail(doc["base"], "base", fmt::format("cannot read the base case {}", s.base_file.string()));
    std::ostringstream ss;
    ss << in.rdbuf();
    s.base_text = ss.str();
  }
  Case plain = parse_case(s.base_text, s.base_file.string());  // the base case's own errors first

  if (const YAML::Node set = doc["set"]) {
    if (!set.IsMap()) r.fail(set, "set", "expected a map of key path: value");
    for (auto it = set.begin(); it != set.end(); ++it) {
      const std::string key = it->first.Scalar();
      CaseTarget t = resolve_key_path(key, label, it->first);
      if (t.component >= 0) t.base_vector = plain.vector(path_text(t.parts));
      const ParameterValue v = value_from_node(r, t, it->second, "set." + key);
      s.set.emplace_back(std::move(t), v.yaml);
    }
  }

  const std::string design = doc["design"] ? r.scalar(doc["design"], "design", "grid, list, monte_carlo or latin_hypercube") : "grid";
  const std::vector<std::string> designs = {"grid", "list", "monte_carlo", "latin_hypercube"};
  const auto di = std::find(designs.begin(), designs.end(), design);
  if (di == designs.end()) r.fail(doc["design"], "design", fmt::format("'{}' is not one of: {}", design, fmt::join(designs, ", ")));
  s.design = static_cast<SweepDesign>(di - designs.begin());
  const bool sampled = s.design == SweepDesign::monte_carlo || s.design == SweepDesign::latin_hypercube;
  if (doc["seed"]) s.seed = static_cast<std::uint64_t>(r.whole(doc["seed"], "seed", 0));
  if (sampled) {
    if (!doc["runs"]) r.fail(doc, "runs", fmt::format("missing: design {} needs the number of runs", design));
    s.runs = static_cast<std::size_t>(r.whole(doc["runs"], "runs", 1));
  } else if (doc["runs"]) {
    r.fail(doc["runs"], "runs", fmt::format("design {} takes its runs from the parameter values; remove runs:", design));
  }
  if (doc["rule"]) {
    s.rule = r.scalar(doc["rule"], "rule", "a certification rule");
    const auto rules = certification_rules();
    if (std::find(rules.begin(), rules.end(), std::string_view(s.rule)) == rules.end())
      r.fail(doc["rule"], "rule", fmt::format("'{}' is not one of: {}", s.rule, fmt::join(rules, ", ")));
  }

  const YAML::Node params = doc["parameters"];
  if (!params || !params.IsSequence() || params.size() == 0)
    r.fail(params ? params : doc, "parameters", "expected a list of parameters (- key: crash.pulse.peak ...)");
  std::set<std::string> keys;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const YAML::Node p = params[i];
    const std::string at = fmt::format("parameters[{}]", i);
    r.only_keys(p, at, {"key", "values", "range", "uniform", "normal", "lognormal"});
    SweepParameter sp;
    sp.mark = mark_of(p);
    const std::string key = r.scalar(p["key"], at + ".key", "a key path of the case (e.g. crash.pulse.peak)");
    sp.target = resolve_key_path(key, label, p["key"]);
    if (!keys.insert(key).second) r.fail(p["key"], at + ".key", fmt::format("{} is varied twice", key));
    if (sp.target.component >= 0) sp.target.base_vector = plain.vector(path_text(sp.target.parts));
    sp.column = "param." + key + (sp.target.numeric() ? "_" + unit_suffix(si_unit(sp.target.dimension())) : "");
    int given = 0;
    for (const char* k : {"values", "range", "uniform", "normal", "lognormal"}) given += p[k] ? 1 : 0;
    if (given != 1) r.fail(p, at, "give exactly one of values, range, uniform, normal, lognormal");
    const Dimension d = sp.target.dimension();
    auto need_numeric = [&](const char* what) {
      if (!sp.target.numeric()) r.fail(p[what], at + "." + what, fmt::format("{} needs a number; {} is not one (use values:)", what, key));
    };
    if (const YAML::Node v = p["values"]) {
      if (!v.IsSequence() || v.size() == 0) r.fail(v, at + ".values", "expected a list of values");
      for (std::size_t j = 0; j < v.size(); ++j) sp.values.push_back(value_from_node(r, sp.target, v[j], fmt::format("{}.values[{}]", at, j)));
    } else if (const YAML::Node g = p["range"]) {
      need_numeric("range");
      r.only_keys(g, at + ".range", {"from", "to", "steps"});
      const double a = r.quantity(g["from"], at + ".range.from", d);
      const double b = r.quantity(g["to"], at + ".range.to", d);
      const auto n = static_cast<std::size_t>(r.whole(g["steps"], at + ".range.steps", 2));
      // Evenly spaced, ends exact: a + (b - a) j / (n - 1).
      for (std::size_t j = 0; j < n; ++j)
        sp.values.push_back(value_from_si(sp.target, j + 1 == n ? b : a + (b - a) * double(j) / double(n - 1)));
    } else if (const YAML::Node u = p["uniform"]) {
      need_numeric("uniform");
      r.only_keys(u, at + ".uniform", {"min", "max"});
      Distribution dist{DistributionKind::uniform, r.quantity(u["min"], at + ".uniform.min", d), r.quantity(u["max"], at + ".uniform.max", d)};
      if (!(dist.b > dist.a)) r.fail(u, at + ".uniform", "max must be greater than min");
      sp.distribution = dist;
    } else if (const YAML::Node nn = p["normal"]) {
      need_numeric("normal");
      r.only_keys(nn, at + ".normal", {"mean", "sd"});
      Distribution dist{DistributionKind::normal, r.quantity(nn["mean"], at + ".normal.mean", d), r.quantity(nn["sd"], at + ".normal.sd", d)};
      if (!(dist.b > 0)) r.fail(nn["sd"], at + ".normal.sd", "must be greater than zero");
      sp.distribution = dist;
    } else if (const YAML::Node ln = p["lognormal"]) {
      need_numeric("lognormal");
      r.only_keys(ln, at + ".lognormal", {"median", "sigma"});
      Distribution dist{DistributionKind::lognormal, r.quantity(ln["median"], at + ".lognormal.median", d),
                        r.quantity(ln["sigma"], at + ".lognormal.sigma", dim::kNone)};
      if (!(dist.a > 0)) r.fail(ln["median"], at + ".lognormal.median", "must be greater than zero");
      if (!(dist.b > 0)) r.fail(ln["sigma"], at + ".lognormal.sigma", "must be greater than zero (the standard deviation of ln X)");
      sp.distribution = dist;
    }
    if (sampled && !sp.distribution)
      r.fail(p, at, fmt::format("design {} samples every parameter: give uniform, normal or lognormal", design));
    if (!sampled && sp.distribution)
      r.fail(p, at, fmt::format("design {} takes values or a range; sampling needs design monte_carlo or latin_hypercube", design));
    s.parameters.push_back(std::move(sp));
  }
  if (s.design == SweepDesign::grid) {
    s.runs = 1;
    for (const auto& p : s.parameters) s.runs *= p.values.size();
  } else if (s.design == SweepDesign::list) {
    s.runs = s.parameters.front().values.size();
    for (std::size_t i = 0; i < s.parameters.size(); ++i)
      if (s.parameters[i].values.size() != s.runs)
        r.fail(params[i], fmt::format("parameters[{}]", i),
               fmt::format("design list pairs the i-th values of every parameter: {} values here, {} in parameters[0]",
                           s.parameters[i].values.size(), s.runs));
  }

  // The base as every run sees it (set: applied), checked now so its errors stop the sweep.
  YAML::Node based = YAML::Load(s.base_text);
  for (const auto& [t, v] : s.set) {
    try {
      apply(based, t, v);
    } catch (const std::invalid_argument& e) {
      r.fail(doc["set"], "set." + t.path, e.what());
    }
  }
  YAML::Emitter e;
  e << based;
  try {
    s.base = parse_case(e.c_str(), s.base_file.string() + " (with set:)");
  } catch (const CaseError& err) {
    r.fail(doc["set"], "set", fmt::format("the base case with these changes is not valid: {}", err.what()));
  }
  return s;
}

SweepSpec load_sweep_spec(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SweepError(file.string(), {}, "", "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_sweep_spec(ss.str(), file.string(), file.parent_path());
}

std::vector<SweepVariant> expand_design(const SweepSpec& s) {
  std::vector<SweepVariant> out(s.runs);
  const std::size_t dims = s.parameters.size();
  std::vector<std::vector<double>> u;
  if (s.design == SweepDesign::monte_carlo) u = monte_carlo(s.runs, dims, s.seed);
  if (s.design == SweepDesign::latin_hypercube) u = latin_hypercube(s.runs, dims, s.seed);
  for (std::size_t i = 0; i < s.runs; ++i) {
    SweepVariant& v = out[i];
    v.index = i;
    v.seed = run_seed(s.seed, i);
    std::size_t rest = i;  // grid: mixed-radix digits of i, the last parameter fastest
    std::vector<std::size_t> digit(dims);
    for (std::size_t k = dims; k-- > 0;) {
      const std::size_t n = s.parameters[k].values.empty() ? 1 : s.parameters[k].values.size();
      digit[k] = rest % n;
      rest /= n;
    }
    for (std::size_t k = 0; k < dims; ++k) {
      const auto& p = s.parameters[k];
      switch (s.design) {
        case SweepDesign::grid: v.values.push_back(p.values[digit[k]]); break;
        case SweepDesign::list: v.values.push_back(p.values[i]); break;
        case SweepDesign::monte_carlo:
        case SweepDesign::latin_hypercube:
          v.values.push_back(value_from_si(p.target, distribution_quantile(*p.distribution, u[i][k])));
          break;
      }
    }
  }
  return out;
}

std::string variant_case_yaml(const SweepSpec& s, const SweepVariant& v) {
  YAML::Node doc = YAML::Load(s.base_text);
  for (const auto& [t, text] : s.set) apply(doc, t, text);
  for (std::size_t k = 0; k < s.parameters.size(); ++k) apply(doc, s.parameters[k].target, v.values[k].yaml);
  YAML::Emitter e;
  e << doc;
  return e.c_str();
}

}  // namespace seatsim
