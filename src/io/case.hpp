#pragma once
// A parsed case file: every schema key present (given by the user or filled from its default),
// converted to SI, with the file position of what the user wrote for error messages.
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/schema.hpp"
#include "math/table.hpp"

namespace seatsim {

struct SourceMark {
  int line = 0, column = 0;  // 1-based; 0 when the value is a default
};

struct CaseNode {
  const Field* field = nullptr;
  std::string path;     // "crash.pulse.peak", "cabin.planes[2].normal"
  SourceMark mark;
  bool given = false;    // written by the user
  bool present = false;  // has a value (given, or a default); optional keys may be absent
  double number = 0.0;                 // quantity (SI)
  std::array<double, 3> vector{};      // vector3 (SI)
  long long integer = 0;
  bool flag = false;
  std::string text;                    // text, choice
  Table table;                         // table (SI columns)
  std::vector<CaseNode> children;      // section: one per schema field, in schema order; list: items
};

// An error in a case file. what() is "file:line:column: key.path: message".
class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, SourceMark mark, const std::string& path, const std::string& msg);
  const std::string& key_path() const { return path_; }
  SourceMark mark() const { return mark_; }

 private:
  std::string path_;
  SourceMark mark_;
};

struct Case {
  std::string file;  // as given on the command line (used in messages)
  CaseNode root;

  // Lookups by dotted path; a path outside the schema is a programming error (std::logic_error).
  const CaseNode& node(std::string_view path) const;
  CaseNode& node(std::string_view path) { return const_cast<CaseNode&>(std::as_const(*this).node(path)); }
  bool present(std::string_view path) const { return node(path).present; }
  double number(std::string_view path) const;
  std::array<double, 3> vector(std::string_view path) const;
  const std::string& text(std::string_view path) const;
  bool flag(std::string_view path) const;
  long long integer(std::string_view path) const;
  const Table& table(std::string_view path) const;
  // Throws a CaseError located at this node (at its parent section when it is a default).
  [[noreturn]] void fail(const CaseNode& at, const std::string& message) const;
  [[noreturn]] void fail(std::string_view path, const std::string& message) const {
    fail(node(path), message);
  }
};

// Reads and checks a case file. Throws CaseError for every problem, with file, line and key path.
Case load_case(const std::filesystem::path& file);
Case parse_case(const std::string& yaml_text, const std::string& file_label);
// The case with every key filled in, in SI, as YAML that parses back to the same case.
std::string expanded_yaml(const Case& c);

// True when YAML would read `text` as a plain scalar equal to itself (a number with its unit, a
// word): such a default is made a scalar node directly, without running the YAML reader on it
// (some 30,000 instructions for each of a case's ~50 defaults). False for anything else, which
// goes through YAML::Load.
bool is_plain_yaml_scalar(std::string_view text);

// Closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace seatsim
