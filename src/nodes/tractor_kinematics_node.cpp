// tractor_kinematics_node: thin main around agri_machine_stack::ros_io::TractorKinematics.
#include <ros/ros.h>

#include "agri_machine_stack/ros/tractor_kinematics.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "tractor_kinematics");
  ros::NodeHandle nh, pnh("~");
  try {
    agri_machine_stack::ros_io::TractorKinematics node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("tractor_kinematics: %s", e.what());
    return 1;
  }
  return 0;
}
