#pragma once
// The main plots of a run as data, independent of how they are drawn: which channels each plot
// shows, its unit, the HIC window to shade and the limit line to draw. The groups and their
// channel names are those of report.html (web/src/plots.js, docs/report.md), kept to the plots an
// engineer puts in a report: crash pulse; head, chest, pelvis accelerations (HIC window on the
// head); belt tensions; cushion and floor loads; lumbar load (compression limit); joint rotation;
// and, when the run writes them, seat deflections, energy absorber and floor reactions.
#include <optional>
#include <string>
#include <vector>

#include "report/report_html.hpp"

namespace seatsim {

struct PlotSeries {
  std::string label;           // channel name without its unit suffix ("head_ax")
  std::vector<double> values;  // per output row, SI of the plot's unit; NaN is a gap
};

struct TimeBand {  // shaded time window
  double t1 = 0.0, t2 = 0.0;  // s
  std::string label;
};

struct LevelLine {  // horizontal line at a limit
  double value = 0.0;
  std::string label;
};

struct PlotSpec {
  std::string id;       // file stem: group id, plus _<unit suffix> when a group spans units
  std::string title;
  std::string unit;     // display unit of the y axis ("g", "N·m", "deg")
  std::string y_label;  // "acceleration (g)"
  std::vector<PlotSeries> series;
  std::optional<TimeBand> band;
  std::optional<LevelLine> level;
};

struct PlotSet {
  std::vector<double> time;             // time_s, s
  std::vector<PlotSpec> plots;          // in page order
  std::vector<std::string> not_in_run;  // titles of the groups with no channel
};

// The plots for a run's inputs (channels.csv, summary.json, model.json).
PlotSet main_plot_specs(const ReportInputs& in);

// The group ids, in page order (file stems of the PNG plots).
std::vector<std::string> plot_group_ids();

// "m/s²" for "_m_s2", "N·m" for "_N_m", ... (the channels.csv unit suffixes); "" when unknown.
std::string display_unit(const std::string& suffix);

}  // namespace seatsim
