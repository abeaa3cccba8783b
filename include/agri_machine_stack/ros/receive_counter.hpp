// Counts what a node's callbacks receive, per topic, for agri_machine_stack/ReceivedCounts on
// replay/received: a live replay compares these counts with the bag (field_trial_report_node).
#pragma once

#include <ros/ros.h>

#include <string>
#include <vector>

#include "agri_machine_stack/ReceivedCounts.h"

namespace agri_machine_stack {
namespace ros_wrappers {

class ReceiveCounter {
 public:
  /// Registers the resolved topic; returns the index to pass to count().
  size_t add(const std::string& resolved_topic) {
    msg_.topics.push_back(resolved_topic);
    msg_.received.push_back(0);
    msg_.last_stamp.emplace_back();
    return msg_.topics.size() - 1;
  }
  /// In a callback: one more message on topic i, with its header stamp.
  void count(size_t i, const ros::Time& stamp) {
    ++msg_.received[i];
    msg_.last_stamp[i] = stamp;
  }
  void advertise(ros::NodeHandle& nh) {
    pub_ = nh.advertise<ReceivedCounts>("replay/received", 10);
  }
  /// In the timer: the counts so far.
  void publish() {
    msg_.header.stamp = ros::Time::now();
    msg_.node = ros::this_node::getName();
    pub_.publish(msg_);
  }

 private:
  ReceivedCounts msg_;
  ros::Publisher pub_;
};

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
