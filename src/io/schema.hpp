#pragma once
// The case-file schema: one table of every key, its kind, unit, default and meaning. The parser,
// `seatsim show`, and docs/case-format.md are all generated from this one table, so they agree.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "units/units.hpp"

namespace seatsim {

enum class FieldKind {
  section,   // a map of named fields
  list,      // a list of sections (item fields in `children`)
  quantity,  // a number with an optional unit of `dimension`
  vector3,   // {x, y, z} or [x, y, z], each a quantity of `dimension`
  integer,
  boolean,
  text,      // free text
  choice,    // one of `choices`
  table,     // pairs (x, y) with column dimensions `columns`
};

struct Field {
  std::string key;
  FieldKind kind = FieldKind::quantity;
  std::string doc;
  Dimension dimension{};                  // quantity, vector3
  std::array<Dimension, 2> columns{};     // table
  std::array<std::string, 2> column_names{};
  std::vector<std::string> choices;       // choice
  std::optional<std::string> default_text;  // parsed exactly like user input
  bool required = false;
  std::optional<double> min, max;         // SI bounds for quantity / integer (inclusive)
  bool positive = false;                  // quantity must be > 0
  std::vector<Field> children;            // section / list item
  // A section of named sections with the same keys (occupant.segments.<segment>): the reference
  // table shows the keys once, under this placeholder (e.g. "<segment>").
  std::string name_placeholder;
};

// The root schema of a case file (sections simulation, cabin, restraint, cushions, crash, seat,
// occupant, plus name and description).
const Field& case_schema();

// Markdown reference of the schema (docs/case-format.md is this text).
std::string schema_markdown();

}  // namespace seatsim
