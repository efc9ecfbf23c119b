#pragma once
// Measured (or exported) test channels from CSV: first column time (`time_s` or `time_ms`), then
// one column per channel whose header ends in its unit: accelerations `_g` / `_m_s2`, forces
// `_N` / `_kN` / `_lbf`, moments `_N_m` / `_lbf_ft` / `_lbf_in`. seatsim's own base names
// (channel_table(): head_ax, ..., lap_right_tension) are recognised directly; other columns can be
// mapped (`head_ax=11HEAD0000H3ACXA:g`). Values are converted to SI and resampled linearly to
// the 20 kHz criteria grid. J211 sign convention is assumed (the file's responsibility).
#include <filesystem>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "injury/channel_set.hpp"

namespace seatsim {

// Bad input: the message names the file, the line and/or the column, and what was expected.
class ChannelCsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ColumnMapping {
  Channel channel;
  std::string column;               // header text of the CSV column
  std::optional<std::string> unit;  // unit token (g, m_s2, N, kN, lbf, N_m, lbf_ft, lbf_in);
                                    // absent: taken from the column's suffix
};

// Parses "head_ax=COLUMN" or "head_ax=COLUMN:unit". Throws ChannelCsvError.
ColumnMapping parse_column_mapping(std::string_view text);

struct MeasuredChannels {
  ChannelSet channels;                  // on the 20 kHz grid, SI
  double source_rate_hz = 0.0;          // 1 / median sample interval of the file
  std::vector<std::string> ignored_columns;  // headers that named no channel
  std::vector<std::string> notes;
};

// `source` names the input in messages (the file path).
MeasuredChannels parse_channel_csv(std::istream& in, std::string_view source,
                                   const std::vector<ColumnMapping>& mappings = {});
MeasuredChannels read_channel_csv(const std::filesystem::path& path,
                                  const std::vector<ColumnMapping>& mappings = {});

}  // namespace seatsim
