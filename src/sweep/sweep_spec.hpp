#pragma once
// SWEEP.yaml: a base case and the parameters varied over it (docs/sweep.md). Parsing checks
// every key path against the case schema and every value against its unit, so a mistake is a
// located error (SweepError: "file:line:col: key.path: message") before any run starts.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/case.hpp"
#include "sweep/sampling.hpp"

namespace seatsim {

// A bad sweep file; what() as CaseError's.
using SweepError = CaseError;

// Where a parameter lands in the case: a schema field reached by a dotted key path whose parts
// may carry a list index (`cabin.planes[1].padding`); a vector3 field may be followed by one
// component (`restraint.anchors.A1.x`).
struct KeyPathPart {
  std::string key;
  std::optional<std::size_t> index;  // list item
};

struct CaseTarget {
  std::string path;                // as written in the sweep file
  std::vector<KeyPathPart> parts;  // up to and including the field (not the component)
  const Field* field = nullptr;
  int component = -1;              // 0, 1, 2 for .x .y .z of a vector3; -1 for the whole field
  std::array<double, 3> base_vector{};  // the base case's vector (SI), to write a component into
  bool numeric() const;            // a quantity or one vector component: ranges and sampling allowed
  Dimension dimension() const;     // of the number when numeric()
};

// Resolves a key path against the case schema; throws SweepError located at `at` in `file`
// (naming the nearest key when one is close) when the path is not a key of the schema.
CaseTarget resolve_key_path(const std::string& path, const std::string& file, const YAML::Node& at);

// The value a parameter takes in one run: YAML text written into the case at the target (text,
// not a node, so that threads share nothing of yaml-cpp), and the cell of sweep.csv (an SI
// number, or the text of a non-numeric value).
struct ParameterValue {
  std::string yaml;
  std::optional<double> si;
  std::string text;
};

enum class SweepDesign { grid, list, monte_carlo, latin_hypercube };

struct SweepParameter {
  CaseTarget target;
  SourceMark mark;                      // of the parameter in the sweep file
  std::vector<ParameterValue> values;   // `values:` or `range:` (grid and list designs)
  std::optional<Distribution> distribution;  // uniform / normal / lognormal (sampled designs)
  std::string column;                   // sweep.csv column: "param.<path>_<SI unit>"
};

struct SweepSpec {
  std::string file;                // the sweep file, as given
  std::string name;
  std::string description;
  std::filesystem::path base_file; // resolved against the sweep file's folder
  std::string base_text;           // the base case's YAML text
  Case base;                       // the base case parsed (with `set:` applied)
  std::vector<std::pair<CaseTarget, std::string>> set;  // YAML text  // fixed changes applied to every run
  SweepDesign design = SweepDesign::grid;
  std::size_t runs = 0;            // number of variants
  std::uint64_t seed = 0;
  std::string rule;                // certification rule for pass/fail, or empty
  std::vector<SweepParameter> parameters;
  std::string source_text;         // the sweep file's text (for the resume fingerprint)
};

// One variant: run `index` with its seed and one value per parameter (in parameter order).
struct SweepVariant {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<ParameterValue> values;
};

SweepSpec load_sweep_spec(const std::filesystem::path& file);
SweepSpec parse_sweep_spec(const std::string& text, const std::string& file_label,
                           const std::filesystem::path& folder);

// Variant `index` of the design (0 <= index < spec.runs); the same for any caller.
std::vector<SweepVariant> expand_design(const SweepSpec& spec);

// The case text of one run: the base case with `set:` and the variant's values written in.
std::string variant_case_yaml(const SweepSpec& spec, const SweepVariant& v);

// "param.crash.pulse.peak_m_s2": the unit suffix of an SI unit as in channel names.
std::string unit_suffix(const std::string& si_unit_text);

}  // namespace seatsim
