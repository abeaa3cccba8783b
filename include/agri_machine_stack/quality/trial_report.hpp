// The field-trial test report (GB/T 6973-2005 seed spacing, GB/T 5668-2017 seedbed): what
// the monitors measured over a trial, written as report.json, plot_data.json, report.md and
// PNG plots (scripts/trial_plots.py). ROS-free: field_trial_report_node fills it from the
// monitors' topics during a replay, `agri bag report` straight from the bag.
//
// An index over no data is undefined: null in JSON and "—" in Markdown, never 0; a report
// without seed spacings or profile lines says so in its first lines.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace agri_machine_stack {
namespace quality {

struct TrialRow {
  std::string crop;
  double nominal = 0.0;          ///< Xr (m)
  std::vector<double> spacings;  ///< m, in the order measured
};

/// The seedbed monitor's last figures; counts of 0 (or under 2 depth readings) mean the
/// figure is not available.
struct SeedbedFigures {
  double flatness_mm = 0.0;
  unsigned profile_lines = 0;
  double straw_cleaning_rate_percent = 0.0;
  unsigned straw_bins = 0;
  double tillage_depth_mean = 0.0, tillage_depth_sd = 0.0;  ///< m
  double depth_stability_percent = 0.0;
  unsigned depth_readings = 0;
};

/// The window indices at one moment of the pass (the pass plot).
struct AlongPoint {
  double t = 0.0;  ///< s
  double qualified = 0.0, multiple = 0.0, miss = 0.0;
  unsigned count = 0;
};

/// Messages of one topic: in the bag, and received by the report (live replay).
struct TopicCount {
  size_t in_bag = 0, received = 0;
};

class TrialReport {
 public:
  std::string bag = "(live)";
  std::map<int, TrialRow> rows;
  std::vector<AlongPoint> along;
  std::optional<SeedbedFigures> seedbed;
  std::set<std::string> warnings;
  std::map<std::string, TopicCount> messages;  ///< empty: not counted

  /// report.json: bag, standard, rows (indices per row), planter (pooled in units of Xr),
  /// seedbed, messages, warnings.
  nlohmann::json reportJson() const;
  /// plot_data.json: per row the spacing histogram in units of Xr (kHistogramBins bins of
  /// kHistogramBin from 0, and the count outside them) and the window indices along the pass.
  nlohmann::json plotData() const;
  static constexpr size_t kHistogramBins = 40;
  static constexpr double kHistogramBin = 0.1;  ///< Xr
  std::string markdown() const;
  /// Writes report.json, plot_data.json, report.md, spacings.csv (row, spacing_m, spacing_xr:
  /// every spacing) and the PNGs into dir (created); returns false (with a line on
  /// stderr) when the plots could not be made, the files are written anyway. Throws
  /// QualityError when dir cannot be written.
  bool write(const std::string& dir) const;
};

}  // namespace quality
}  // namespace agri_machine_stack
