// tractor_kinematics_node: thin main around agri_machine_stack::ros_io::TractorKinematics.
#include "agri_machine_stack/ros/tractor_kinematics.hpp"
#include "agri_machine_stack/ros/run_node.hpp"

int main(int argc, char** argv) {
  return agri_machine_stack::ros_io::runNode<agri_machine_stack::ros_io::TractorKinematics>(argc, argv, "tractor_kinematics");
}
