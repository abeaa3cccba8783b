// The common main of every node: init, construct the wrapper (which reads and validates its
// parameters), spin; a configuration error stops the node with exit status 1. SIGTERM stops
// it as SIGINT does (ros::shutdown, destructors run: a node's final checkpoint is written). A
// callback that must end the node calls stopNode: never std::exit, which skips the
// destructors.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <exception>
#include <string>

namespace agri_machine_stack {
namespace ros_wrappers {

/// The status runNode returns once spin() is over.
inline std::atomic<int>& nodeExitStatus() {
  static std::atomic<int> status{0};
  return status;
}

/// Ends the node from a callback: logs why, and runNode returns `status` after the node's
/// destructor has run.
inline void stopNode(const std::string& why, int status = 1) {
  ROS_FATAL("%s", why.c_str());
  nodeExitStatus() = status;
  ros::shutdown();
}

inline void onTerminate(int) { ros::requestShutdown(); }

template <class Node>
int runNode(int argc, char** argv, const char* name) {
  ros::init(argc, argv, name);
  std::signal(SIGTERM, onTerminate);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return 1;
  }
  return nodeExitStatus().load();
}

}  // namespace ros_wrappers
}  // namespace agri_machine_stack
