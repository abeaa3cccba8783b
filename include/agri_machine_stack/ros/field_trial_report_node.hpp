// Collects what the monitors publish during a replay (spacings, uniformity, seedbed
// quality, their diagnostics) and writes the test report: report.json, report.md (GB/T 6973 /
// GB/T 5668 style tables) and PNG plots. Given the bag, it reads the bag's index first, sets
// the monitors' received counts (replay/received) against it while the replay runs (lost
// messages on its diagnostics), and ends the replay itself once the monitors have taken the
// whole bag; without one, it writes the report when the node shuts down.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agri_machine_stack/ReceivedCounts.h"
#include "agri_machine_stack/SeedbedQuality.h"
#include "agri_machine_stack/SeedingUniformity.h"
#include "agri_machine_stack/quality/message_ledger.hpp"
#include "agri_machine_stack/ros/trial_bag.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

class FieldTrialReportNode {
 public:
  FieldTrialReportNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~FieldTrialReportNode();  ///< writes the report

  void write();

 private:
  void onCheck(const ros::WallTimerEvent& e);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  std::string lostSoFar() const;  ///< "" when nothing is known lost

  ros::NodeHandle nh_;
  std::optional<TrialBagIndex> index_;  ///< the bag's, when it was given
  quality::MessageLedger ledger_;
  double end_margin_ = 3.0, end_timeout_ = 20.0;
  std::map<std::string, ros::Time> monitor_stamps_;  ///< node -> stamp of its newest counts
  std::optional<ros::WallTime> past_end_, caught_up_;
  double last_clock_ = 0.0;
  ros::WallTime last_clock_change_;
  std::string output_dir_, bag_;
  struct RowData {
    double nominal = 0.0;
    std::string crop;
    std::vector<double> spacings;
  };
  std::map<int, RowData> rows_;
  std::vector<std::pair<double, SeedingUniformity>> along_;  ///< (t, message) for the pass plot
  std::optional<SeedingUniformity> last_uniformity_;
  std::optional<SeedbedQuality> last_seedbed_;
  std::set<std::string> warnings_;                       ///< our own findings
  std::map<std::string, std::string> monitor_warnings_;  ///< last non-OK message per status
  std::map<std::string, int> monitor_warning_counts_;
  bool written_ = false;
  std::vector<ros::Subscriber> subs_;
  diagnostic_updater::Updater diag_;
  ros::WallTimer check_;
};

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
