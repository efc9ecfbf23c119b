#pragma once
// channels.csv of a run, read back and checked for the report (column-major; the run itself
// writes it from io/channels.hpp ChannelTable): first column time_s, then one column
// per channel whose name ends in its unit (_s _m _m_s _m_s2 _g _N _N_m _deg _rad _rad_s _J _1).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/channels.hpp"

namespace seatsim {

struct ChannelColumns {
  std::vector<std::string> names;            // column names, names[0] == "time_s"
  std::vector<std::vector<double>> columns;  // columns[c][row], SI units of the name's suffix
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// The unit suffix a channel name ends in ("_m_s2" for "head_ax_m_s2"), longest match first;
// empty when the name ends in none of the channels.csv units.
std::string_view channel_unit_suffix(std::string_view name);

// Parses CSV text (source names the file in error messages). Throws ReportError naming
// source:line:column when the header is not `time_s,...`, a name is empty, repeated or not
// [a-z0-9_], a row has the wrong number of fields, a field is not a number (nan and inf are
// accepted), time decreases, or there is no data row. Accepts \n and \r\n line ends.
ChannelColumns parse_channels_csv(std::string_view csv, const std::string& source);

// The columns a run's table gives when written as channels.csv and read back with
// parse_channels_csv, without the text: the same doubles (the CSV holds each number in shortest
// round-trip form; a NaN reads back as the quiet NaN of its sign), the same checks and messages.
ChannelColumns channel_columns(const ChannelTable& table, const std::string& source);

// The checks of channel_columns alone (the same messages), for a page packed from the table itself.
void check_channel_table(const ChannelTable& table, const std::string& source);

// Reads and parses a channels.csv file; throws ReportError when it cannot be read.
ChannelColumns read_channels_csv(const std::filesystem::path& path);

}  // namespace seatsim
