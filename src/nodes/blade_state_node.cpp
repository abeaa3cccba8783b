// blade_state_node: thin main around agri_machine_stack::ros_io::BladeStatePublisher.
#include "agri_machine_stack/ros/blade_state_publisher.hpp"
#include "agri_machine_stack/ros/run_node.hpp"

int main(int argc, char** argv) {
  return agri_machine_stack::ros_io::runNode<agri_machine_stack::ros_io::BladeStatePublisher>(argc, argv, "blade_state");
}
