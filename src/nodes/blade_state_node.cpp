// blade_state_node: thin main around agri_machine_stack::ros_io::BladeStatePublisher.
#include <ros/ros.h>

#include "agri_machine_stack/ros/blade_state_publisher.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "blade_state");
  ros::NodeHandle nh, pnh("~");
  try {
    agri_machine_stack::ros_io::BladeStatePublisher node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("blade_state: %s", e.what());
    return 1;
  }
  return 0;
}
