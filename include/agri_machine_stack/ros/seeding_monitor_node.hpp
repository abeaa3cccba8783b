// ROS wrapper of quality::SeedingMonitor: seed_drops and ground speed in, per-row
// seeding/uniformity and seeding/spacings out, planter-monitor alarms on diagnostics.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agri_machine_stack/SectionStates.h"
#include "agri_machine_stack/quality/seeding_monitor.hpp"
#include "agri_machine_stack/ros/receive_counter.hpp"
#include "agri_machine_stack/ros/timer_health.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

/// Rows (id, crop, Xr) from the implement URDF's row units and a crop -> spacing map.
std::vector<quality::MonitorRowConfig> planterRows(const ros::NodeHandle& nh,
                                                   const ros::NodeHandle& pnh);

class SeedingMonitorNode {
 public:
  SeedingMonitorNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onTimer(const ros::TimerEvent& e);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void note(const std::string& what);

  ros::NodeHandle nh_;
  std::unique_ptr<quality::SeedingMonitor> monitor_;
  double singulation_alarm_ = 85.0;
  size_t alarm_min_spacings_ = 20;
  struct StoredDrop {
    int row;
    double t;
  };
  std::vector<StoredDrop> drops_;                  ///< stored by the callback
  std::vector<std::pair<double, double>> speeds_;  ///< (t, v) stored by the callbacks
  std::vector<SectionStates> sections_;            ///< stored by the callback
  std::map<int, int> row_sections_;                ///< row -> guidance section
  double last_now_ = -1.0;
  std::vector<std::string> type_problems_;
  std::vector<std::string> alarms_;
  ProblemWindow problems_;
  TimerHealth health_;
  long missed_seen_ = 0;
  ros::Time last_type_check_;

  ReceiveCounter received_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher uniformity_pub_, spacing_pub_;
  diagnostic_updater::Updater diag_;
  ros::Timer timer_;
};

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
