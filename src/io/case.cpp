#include "io/case.hpp"

#include "io/validate_text.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

namespace seatsim {

CaseError::CaseError(const std::string& file, SourceMark mark, const std::string& path,
                     const std::string& msg)
    : std::runtime_error(mark.line > 0
                             ? fmt::format("{}:{}:{}: {}{}{}", file, mark.line, mark.column, path,
                                           path.empty() ? "" : ": ", msg)
                             : fmt::format("{}: {}{}{}", file, path, path.empty() ? "" : ": ", msg)),
      path_(path),
      mark_(mark) {}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  // Levenshtein distance; a suggestion must be within a third of the word's length (at least 2).
  auto distance = [](std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
      }
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

bool is_plain_yaml_scalar(std::string_view text) {
  // A conservative subset of YAML 1.2 plain scalars (§7.3.3): no indicator starts it ('-' only
  // before a digit or '.', as in "-5 deg"), no ':', '#', quote, bracket, brace, comma, tab or line
  // end inside, no space at either end, and not a word the reader takes for null.
  if (text.empty() || text.front() == ' ' || text.back() == ' ') return false;
  if (text == "~" || text == "null" || text == "Null" || text == "NULL") return false;
  const char first = text.front();
  const bool first_ok = (first >= '0' && first <= '9') || (first >= 'a' && first <= 'z') ||
                        (first >= 'A' && first <= 'Z') || first == '.' || first == '+' ||
                        (first == '-' && text.size() > 1 && ((text[1] >= '0' && text[1] <= '9') || text[1] == '.'));
  if (!first_ok) return false;
  for (char ch : text) {
    const bool ok = (ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == ' ' ||
                    ch == '.' || ch == '_' || ch == '+' || ch == '-' || ch == '/' || ch == '^' || ch == '*';
    if (!ok) return false;
  }
  return true;
}

namespace {

SourceMark to_mark(const YAML::Mark& m) {
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

std::string kind_name(const Field& f) {
  switch (f.kind) {
    case FieldKind::section: return "a map of keys";
    case FieldKind::list: return "a list";
    case FieldKind::quantity:
      return f.dimension == dim::kNone ? "a number"
                                       : fmt::format("{} (e.g. {})", dimension_name(f.dimension),
                                                     unit_examples(f.dimension));
    case FieldKind::vector3:
      return fmt::format("a vector {{x, y, z}} of {}", dimension_name(f.dimension));
    case FieldKind::integer: return "a whole number";
    case FieldKind::boolean: return "true or false";
    case FieldKind::text: return "text";
    case FieldKind::choice: return "one of: " + fmt::format("{}", fmt::join(f.choices, ", "));
    case FieldKind::table: return "a table of pairs";
  }
  return "";
}

struct Parser {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& msg) const {
    throw CaseError(file, to_mark(at.Mark()), path, msg);
  }

  static std::string join(const std::string& base, const std::string& key) {
    return base.empty() ? key : base + "." + key;
  }

  std::string scalar_of(const YAML::Node& n, const Field& f, const std::string& path) const {
    if (n.IsNull()) fail(n, path, fmt::format("no value given; expected {}", kind_name(f)));
    if (!n.IsScalar())
      fail(n, path, fmt::format("expected {}, got a {}", kind_name(f), n.IsMap() ? "map" : "list"));
    return n.Scalar();
  }

  double quantity_of(const YAML::Node& n, Dimension d, const Field& f, const std::string& path) const {
    const std::string s = scalar_of(n, f, path);
    try {
      return parse_si(s, d);
    } catch (const UnitError& e) {
      fail(n, path, e.what());
    }
  }

  void check_range(const YAML::Node& n, const Field& f, const std::string& path, double v) const {
    const std::string unit = si_unit(f.dimension);
    auto show = [&](double x) { return unit.empty() ? fmt::format("{}", x) : fmt::format("{} {}", x, unit); };
    if (f.positive && !(v > 0.0)) fail(n, path, fmt::format("must be greater than zero, got {}", show(v)));
    if (f.min && v < *f.min) fail(n, path, fmt::format("must be at least {}, got {}", show(*f.min), show(v)));
    if (f.max && v > *f.max) fail(n, path, fmt::format("must be at most {}, got {}", show(*f.max), show(v)));
  }

  void parse_value(const YAML::Node& n, const Field& f, CaseNode& out) const {
    const std::string& path = out.path;
    switch (f.kind) {
      case FieldKind::section: parse_section(n, f, out); return;
      case FieldKind::list: {
        if (n.IsNull()) return;  // an empty list
        if (!n.IsSequence()) fail(n, path, "expected a list (- item)");
        for (std::size_t i = 0; i < n.size(); ++i) {
          CaseNode item;
          item.field = &f;
          item.path = fmt::format("{}[{}]", path, i);
          item.mark = to_mark(n[i].Mark());
          item.given = item.present = true;
          parse_section(n[i], f, item);
          out.children.push_back(std::move(item));
        }
        return;
      }
      case FieldKind::quantity:
        out.number = quantity_of(n, f.dimension, f, path);
        check_range(n, f, path, out.number);
        return;
      case FieldKind::vector3: {
        static const char* names[3] = {"x", "y", "z"};
        if (n.IsSequence()) {
          if (n.size() != 3) fail(n, path, fmt::format("expected 3 components [x, y, z], got {}", n.size()));
          for (int i = 0; i < 3; ++i)
            out.vector[static_cast<std::size_t>(i)] = quantity_of(n[i], f.dimension, f, join(path, names[i]));
        } else if (n.IsMap()) {
          std::set<std::string> seen;
          for (auto it = n.begin(); it != n.end(); ++it) {
            const std::string k = it->first.Scalar();
            const auto* p = std::find(std::begin(names), std::end(names), k);
            if (p == std::end(names)) fail(it->first, join(path, k), "unknown component; expected x, y or z");
            if (!seen.insert(k).second) fail(it->first, join(path, k), "duplicate key");
            out.vector[static_cast<std::size_t>(p - names)] = quantity_of(it->second, f.dimension, f, join(path, k));
          }
          for (const char* c : names)
            if (!seen.count(c)) fail(n, join(path, c), "missing component (give x, y and z)");
        } else {
          fail(n, path, fmt::format("expected {} as {{x: .., y: .., z: ..}} or [x, y, z]", kind_name(f)));
        }
        return;
      }
      case FieldKind::integer: {
        const std::string s = scalar_of(n, f, path);
        long long v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || p != s.data() + s.size())
          fail(n, path, fmt::format("expected a whole number, got '{}'", s));
        check_range(n, f, path, static_cast<double>(v));
        out.integer = v;
        return;
      }
      case FieldKind::boolean: {
        const std::string s = scalar_of(n, f, path);
        if (s == "true" || s == "yes" || s == "on") out.flag = true;
        else if (s == "false" || s == "no" || s == "off") out.flag = false;
        else fail(n, path, fmt::format("expected true or false, got '{}'", s));
        return;
      }
      case FieldKind::text: out.text = scalar_of(n, f, path); return;
      case FieldKind::choice: {
        const std::string s = scalar_of(n, f, path);
        if (std::find(f.choices.begin(), f.choices.end(), s) == f.choices.end()) {
          const std::string near = closest_match(s, f.choices);
          fail(n, path, fmt::format("'{}' is not {}{}", s, kind_name(f),
                                    near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
        }
        out.text = s;
        return;
      }
      case FieldKind::table: parse_table(n, f, out); return;
    }
  }

  // A table is either {units: [u1, u2], points: [[x, y], ...]} or a list of pairs whose entries
  // may carry their own units ("0.05 s"); bare numbers are in `units` (or SI without it).
  void parse_table(const YAML::Node& n, const Field& f, CaseNode& out) const {
    const std::string& path = out.path;
    std::array<std::string, 2> unit_text;  // column units, when given
    if (n.IsMap()) {
      std::set<std::string> seen;
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string k = it->first.Scalar();
        if (k != "units" && k != "points")
          fail(it->first, join(path, k), "unknown key; a table has 'units' and 'points'");
        if (!seen.insert(k).second) fail(it->first, join(path, k), "duplicate key");
      }
      if (!n["points"]) fail(n, join(path, "points"), "missing required key 'points'");
      if (const YAML::Node u = n["units"]) {
        if (!u.IsSequence() || u.size() != 2)
          fail(u, join(path, "units"), "expected two units, one per column, e.g. [s, g]");
        for (std::size_t c = 0; c < 2; ++c) {
          try {
            const Quantity q = parse_unit(u[c].Scalar());
            if (!(q.dimension == f.columns[c]))
              throw UnitError(fmt::format("'{}': expected {} (e.g. {}) for column '{}', got {}", u[c].Scalar(),
                                          dimension_name(f.columns[c]), unit_examples(f.columns[c]),
                                          f.column_names[c], dimension_name(q.dimension)));
            unit_text[c] = u[c].Scalar();
          } catch (const UnitError& e) {
            fail(u[c], join(path, "units"), e.what());
          }
        }
      }
    }
    // Copy-construct (yaml-cpp's assignment would write through to the case's node).
    const YAML::Node points = n.IsMap() ? n["points"] : n;
    if (!points.IsSequence())
      fail(points, path, fmt::format("expected a table: a list of [{}, {}] pairs", f.column_names[0], f.column_names[1]));
    if (points.size() < 2) fail(points, path, "a table needs at least two points");
    for (std::size_t i = 0; i < points.size(); ++i) {
      const YAML::Node row = points[i];
      const std::string rpath = fmt::format("{}[{}]", path, i);
      if (!row.IsSequence() || row.size() != 2)
        fail(row, rpath, fmt::format("expected a pair [{}, {}]", f.column_names[0], f.column_names[1]));
      double v[2];
      for (std::size_t c = 0; c < 2; ++c) {
        const std::string s = row[c].IsScalar() ? row[c].Scalar() : std::string();
        if (!row[c].IsScalar()) fail(row[c], rpath, "expected a number");
        try {
          const Quantity q = parse_quantity(s);
          if (q.dimension == dim::kNone)
            v[c] = unit_text[c].empty() ? q.si : parse_si(s + " " + unit_text[c], f.columns[c]);
          else if (q.dimension == f.columns[c]) v[c] = q.si;
          else
            throw UnitError(fmt::format("'{}': expected {} for column '{}', got {}", s, dimension_name(f.columns[c]),
                                        f.column_names[c], dimension_name(q.dimension)));
        } catch (const UnitError& e) {
          fail(row[c], rpath, e.what());
        }
      }
      if (!out.table.x.empty() && !(v[0] > out.table.x.back()))
        fail(row, rpath, fmt::format("'{}' must increase strictly from row to row", f.column_names[0]));
      out.table.x.push_back(v[0]);
      out.table.y.push_back(v[1]);
    }
  }

  void parse_section(const YAML::Node& n, const Field& f, CaseNode& out) const {
    const std::string& path = out.path;
    if (!n.IsNull() && !n.IsMap())
      fail(n, path.empty() ? std::string() : path,
           path.empty() ? "a case file must be a map of sections (simulation:, crash:, ...)"
                        : fmt::format("expected a map of keys, got {}", n.IsSequence() ? "a list" : "'" + n.Scalar() + "'"));
    std::vector<std::string> names;
    for (const auto& c : f.children) names.push_back(c.key);
    std::set<std::string> seen;
    if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) {
        if (!it->first.IsScalar()) fail(it->first, path, "a key must be a plain name");
        const std::string k = it->first.Scalar();
        if (!seen.insert(k).second) fail(it->first, join(path, k), "duplicate key");
        if (std::find(names.begin(), names.end(), k) == names.end()) {
          const std::string near = closest_match(k, names);
          fail(it->first, join(path, k),
               fmt::format("unknown key{}; expected one of: {}",
                           near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near), fmt::join(names, ", ")));
        }
      }
    }
    for (const Field& c : f.children) {
      CaseNode child;
      child.field = &c;
      child.path = join(path, c.key);
      const YAML::Node v = n.IsMap() ? n[c.key] : YAML::Node();
      if (n.IsMap() && v.IsDefined()) {
        child.mark = to_mark(v.Mark());
        child.given = child.present = true;
        parse_value(v, c, child);
      } else if (c.default_text) {
        child.present = true;
        if (c.kind == FieldKind::text) child.text = *c.default_text;
        else parse_value(is_plain_yaml_scalar(*c.default_text) ? YAML::Node(*c.default_text) : YAML::Load(*c.default_text), c, child);
      } else if (c.kind == FieldKind::section) {
        child.present = true;  // a section without keys: its own defaults
        parse_section(YAML::Node(), c, child);
      } else if (c.kind == FieldKind::list) {
        child.present = true;  // an empty list
      } else if (c.required) {
        fail(n, child.path, fmt::format("missing required key '{}' ({})", c.key, kind_name(c)));
      }
      out.children.push_back(std::move(child));
    }
  }
};

std::string format_number(double v) { return fmt::format("{}", v); }

void emit(const CaseNode& n, int indent, std::ostringstream& os);

void emit_value(const CaseNode& n, int indent, std::ostringstream& os) {
  const Field& f = *n.field;
  const std::string unit = si_unit(f.dimension);
  auto q = [&](double v) { return unit.empty() ? format_number(v) : format_number(v) + " " + unit; };
  switch (f.kind) {
    case FieldKind::section:
      os << "\n";
      for (const auto& c : n.children) emit(c, indent + 2, os);
      return;
    case FieldKind::list:
      if (n.children.empty()) {
        os << " []\n";
        return;
      }
      os << "\n";
      for (const auto& item : n.children) {
        os << std::string(static_cast<std::size_t>(indent + 2), ' ') << "-";
        std::ostringstream inner;
        for (const auto& c : item.children) emit(c, indent + 4, inner);
        std::string s = inner.str();
        // Put the first key on the dash line.
        s.erase(0, static_cast<std::size_t>(indent + 3));
        os << s;
      }
      return;
    case FieldKind::quantity: os << " " << q(n.number) << "\n"; return;
    case FieldKind::vector3:
      os << " {x: " << q(n.vector[0]) << ", y: " << q(n.vector[1]) << ", z: " << q(n.vector[2]) << "}\n";
      return;
    case FieldKind::integer: os << " " << n.integer << "\n"; return;
    case FieldKind::boolean: os << (n.flag ? " true\n" : " false\n"); return;
    case FieldKind::text: {
      YAML::Emitter e;
      e << YAML::DoubleQuoted << n.text;
      os << " " << e.c_str() << "\n";
      return;
    }
    case FieldKind::choice: os << " " << n.text << "\n"; return;
    case FieldKind::table: {
      const std::string u0 = si_unit(f.columns[0]), u1 = si_unit(f.columns[1]);
      os << "\n" << std::string(static_cast<std::size_t>(indent + 2), ' ') << "units: ["
         << (u0.empty() ? "1" : u0) << ", " << (u1.empty() ? "1" : u1) << "]\n"
         << std::string(static_cast<std::size_t>(indent + 2), ' ') << "points: [";
      for (std::size_t i = 0; i < n.table.x.size(); ++i)
        os << (i ? ", " : "") << "[" << format_number(n.table.x[i]) << ", " << format_number(n.table.y[i]) << "]";
      os << "]\n";
      return;
    }
  }
}

void emit(const CaseNode& n, int indent, std::ostringstream& os) {
  if (!n.present) return;
  if (n.field->kind == FieldKind::section &&
      std::none_of(n.children.begin(), n.children.end(), [](const CaseNode& c) { return c.present; }))
    return;
  os << std::string(static_cast<std::size_t>(indent), ' ') << n.field->key << ":";
  emit_value(n, indent, os);
}

}  // namespace

const CaseNode& Case::node(std::string_view path) const {
  const CaseNode* cur = &root;
  std::size_t start = 0;
  while (start < path.size()) {
    std::size_t end = path.find('.', start);
    if (end == std::string_view::npos) end = path.size();
    std::string_view part = path.substr(start, end - start);
    std::size_t index = std::string_view::npos;
    if (auto b = part.find('['); b != std::string_view::npos) {
      index = static_cast<std::size_t>(std::stoul(std::string(part.substr(b + 1))));
      part = part.substr(0, b);
    }
    const CaseNode* next = nullptr;
    for (const auto& c : cur->children)
      if (c.field && c.field->key == part) next = &c;
    if (!next) throw std::logic_error(fmt::format("case key '{}' is not in the schema", path));
    if (index != std::string_view::npos) {
      if (index >= next->children.size()) throw std::logic_error(fmt::format("'{}': no such list item", path));
      next = &next->children[index];
    }
    cur = next;
    start = end + 1;
  }
  return *cur;
}

double Case::number(std::string_view p) const { return node(p).number; }
std::array<double, 3> Case::vector(std::string_view p) const { return node(p).vector; }
const std::string& Case::text(std::string_view p) const { return node(p).text; }
bool Case::flag(std::string_view p) const { return node(p).flag; }
long long Case::integer(std::string_view p) const { return node(p).integer; }
const Table& Case::table(std::string_view p) const { return node(p).table; }

void Case::fail(const CaseNode& at, const std::string& message) const {
  throw CaseError(file, at.mark, at.path, message);
}

Case parse_case(const std::string& text, const std::string& label) {
  Parser parser{label};
  check_case_text(text, label);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw CaseError(label, to_mark(e.mark), "", fmt::format("nested more than {} levels deep (the YAML reader's limit)", e.depth()));
  } catch (const YAML::ParserException& e) {
    throw CaseError(label, to_mark(e.mark), "", fmt::format("YAML syntax error: {}", e.msg));
  }
  if (!doc || doc.IsNull()) throw CaseError(label, {}, "", "the case file is empty");
  if (!doc.IsMap()) throw CaseError(label, to_mark(doc.Mark()), "", "a case file must be a map of sections (simulation:, crash:, ...)");
  Case c;
  c.file = label;
  c.root.field = &case_schema();
  c.root.present = c.root.given = true;
  parser.parse_section(doc, case_schema(), c.root);
  return c;
}

Case load_case(const std::filesystem::path& file) {
  const std::string label = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw CaseError(label, {}, "", "no such file");
  if (std::filesystem::is_directory(file, ec)) throw CaseError(label, {}, "", "is a directory, not a case file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(label, {}, "", "cannot be opened for reading");
  // Read at most one byte past the limit, so /dev/zero or a huge file is refused, not read. In
  // 64 KiB pieces: a case file is a few kB, and a zero-filled buffer of the whole limit (8 MiB)
  // cost more than the rest of loading (its page faults).
  std::string text;
  constexpr std::size_t kPiece = 64u << 10;
  while (in && text.size() <= kMaxCaseFileBytes) {
    const std::size_t old = text.size();
    text.resize(std::min(old + kPiece, kMaxCaseFileBytes + 1));
    in.read(text.data() + old, static_cast<std::streamsize>(text.size() - old));
    text.resize(old + static_cast<std::size_t>(in.gcount()));
  }
  if (text.find('\0') != std::string::npos) throw CaseError(label, {}, "", "is not a text file (it holds NUL bytes)");
  return parse_case(text, label);
}

std::string expanded_yaml(const Case& c) {
  std::ostringstream os;
  os << "# " << c.file << ", expanded: every key with its value, in SI units\n";
  for (const auto& n : c.root.children) emit(n, 0, os);
  return os.str();
}

}  // namespace seatsim
