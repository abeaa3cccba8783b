// operating_point_advisor_node: thin main around agri_machine_stack::ros_io::OperatingPointAdvisorNode.
#include <ros/ros.h>

#include "agri_machine_stack/ros/operating_point_advisor_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "operating_point_advisor");
  ros::NodeHandle nh, pnh("~");
  try {
    agri_machine_stack::ros_io::OperatingPointAdvisorNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("operating_point_advisor_node: %s", e.what());
    return 1;
  }
  return 0;
}
