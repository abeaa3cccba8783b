// The planter monitor's bookkeeping: seed-sensor drops and ground speed in, per-row
// spacings and indices (rolling window and cumulative) and alarms out. ROS-free.
//
// Drops are held for `reorder_window` seconds so that drops arriving out of order are put
// back in time order; a drop older than the last one processed on its row is rejected, as is
// a drop within `debounce` of the previous one on the row (sensor bounce) and a drop for a
// row that is not configured. Each rejection is counted and described. A spacing is the
// distance travelled between two consecutive seeds of a row (ground speed integrated); a
// spacing across a stop is excluded (see seed_spacing.hpp), and so is a spacing across a time
// its row was switched off (a guidance system's section control): a row that is off drops no
// seed and that is no miss, and it is never reported blocked. Drops wait while no ground
// speed has arrived: nothing is lost.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "agri_machine_stack/quality/seed_spacing.hpp"

namespace agri_machine_stack {
namespace quality {

struct MonitorRowConfig {
  int row = 1;
  std::string crop;
  double nominal_spacing = 0.1;  ///< Xr (m)
};

struct MonitorConfig {
  std::vector<MonitorRowConfig> rows;
  double debounce = 0.003;      ///< s
  double reorder_window = 0.5;  ///< s
  size_t window_spacings = 100;
  double stop_speed = 0.05;       ///< m/s
  double blocked_distance = 2.0;  ///< m travelled without a seed: blocked row
  /// s: a ground speed silent for longer than this no longer holds the drops back (process())
  double input_timeout = 5.0;
};

struct MeasuredSpacing {
  int row = 0;
  double time = 0.0;     ///< sensor time of the later seed
  double spacing = 0.0;  ///< m
};

struct RowStatus {
  MonitorRowConfig config;
  size_t seeds = 0;
  SpacingIndices window;
  SpacingIndices cumulative;
  bool blocked = false;
  bool active = true;                ///< the row's section is on
  double distance_since_seed = 0.0;  ///< since the later of the last seed and the switch-on
};

class SeedingMonitor {
 public:
  /// Throws QualityError for no rows, duplicate row ids or Xr <= 0.
  explicit SeedingMonitor(const MonitorConfig& cfg);

  /// A ground-speed sample; false (with `why`) for NaN/Inf or a stamp older than the last.
  bool addSpeed(double t, double v, std::string& why);
  /// A seed drop; false (with `why`) for an unknown row. Other checks happen in process().
  bool addDrop(int row, double sensor_time, std::string& why);

  /// The row's section switched on or off at time t (rows start on); false (with `why`) for
  /// an unknown row or a time before the row's last switch.
  bool setRowActive(int row, double t, bool active, std::string& why);
  /// Processes the drops older than now - reorder_window (all of them when flush is true),
  /// in time order. Returns the new spacings; `rejected` gets a line per rejected drop.
  /// Event time bounds it too: a drop waits until a ground speed at or after it has arrived, so
  /// that a speed delivered late (a fast replay) changes no spacing. A ground speed silent for
  /// longer than input_timeout no longer holds drops back (the last speed is held).
  std::vector<MeasuredSpacing> process(double now, bool flush, std::vector<std::string>& rejected);

  std::vector<RowStatus> status(double now) const;
  SpacingIndices windowAll() const;
  SpacingIndices cumulativeAll() const;
  size_t rejectedCount() const { return rejected_; }
  size_t pendingCount() const { return pending_.size(); }
  bool hasSpeed() const { return !speed_.empty(); }
  double latestSpeed() const { return speed_.empty() ? 0.0 : speed_.back().v; }
  /// Clears everything (time went backwards).
  void reset();

 private:
  struct Row {
    MonitorRowConfig cfg;
    bool has_last = false;
    double last_time = 0.0;
    size_t seeds = 0;
    size_t excluded = 0;
    std::vector<double> all;
    std::deque<double> window;
    std::vector<std::pair<double, bool>> switches;  ///< (time, on), in time order
    bool activeAt(double t) const;
    /// True when the row was off at any time in [t0, t1].
    bool offBetween(double t0, double t1) const;
  };
  struct Drop {
    int row;
    double t;
  };
  double distanceSince(double t0, double t1, bool& stopped) const;

  MonitorConfig cfg_;
  std::map<int, Row> rows_;
  std::vector<Drop> pending_;
  std::vector<SpeedSample> speed_;
  size_t rejected_ = 0;
};

}  // namespace quality
}  // namespace agri_machine_stack
