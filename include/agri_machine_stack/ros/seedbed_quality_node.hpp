// Seedbed quality from profilometer scans or profile clouds, straw counts and tillage depth
// readings, published as seedbed/quality.
#pragma once

#include <ros/ros.h>

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "agri_machine_stack/StrawCounts.h"
#include "agri_machine_stack/quality/seedbed_monitor.hpp"
#include "agri_machine_stack/ros/receive_counter.hpp"
#include "agri_machine_stack/ros/timer_health.hpp"

namespace agri_machine_stack {
namespace ros_wrappers {

class SeedbedQualityNode {
 public:
  SeedbedQualityNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onTimer(const ros::TimerEvent& e);

  ros::NodeHandle nh_;
  quality::SeedbedMonitor monitor_;
  std::optional<StrawCounts> straw_;  ///< the latest counts, until the timer takes them
  std::vector<std::vector<double>> pending_lines_;  ///< stored by callbacks
  std::vector<double> pending_depths_;
  std::vector<std::string> pending_problems_;
  ReceiveCounter received_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher pub_;
  ros::Timer timer_;
};

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
