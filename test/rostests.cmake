# rostests: wiring only (launch files, topics, bags, bad configuration).
set(AMS_ROS_ENV ROS_HOME=${CMAKE_BINARY_DIR}/ros_home ROS_HOSTNAME=localhost
    AMS_DEVEL_LIB=${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/ros_home)
foreach(t sim_vrt sim_plow sim_cult sim_plant sim_plant_loaded bad_config bad_input fix_input advisor seeding_monitor
          agopengps_bridge gnss_gpsd)
  add_rostest(test/ros/${t}.test
              DEPENDENCIES tractor_kinematics_node blade_state_node operating_point_advisor_node
                           seeding_monitor_node planter_sim_node seedbed_quality_node field_trial_report_node
                           dem_soil_node agopengps_bridge_node gnss_gpsd_node)
endforeach()
add_test(NAME bag_roundtrip
         COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh ${PROJECT_SOURCE_DIR}/test/ros/bag_roundtrip.sh
                 ${CMAKE_BINARY_DIR}/ros_home/roundtrip.bag)
set_tests_properties(bag_roundtrip PROPERTIES ENVIRONMENT "${AMS_ROS_ENV}" TIMEOUT 200)
add_test(NAME replay_field_trial
         COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh ${PROJECT_SOURCE_DIR}/test/ros/replay_roundtrip.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/ros_home/replay
                 ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/agri)
set_tests_properties(replay_field_trial PROPERTIES ENVIRONMENT "${AMS_ROS_ENV}" TIMEOUT 400)
add_test(NAME dem_soil_bin
         COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh ${PROJECT_SOURCE_DIR}/test/ros/dem_soil_bin.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/ros_home/dem_soil_bin)
set_tests_properties(dem_soil_bin PROPERTIES ENVIRONMENT "${AMS_ROS_ENV}" TIMEOUT 1500)
# The install space on its own (catkin install rules, no source path in the binaries).
add_test(NAME install_space
         COMMAND ${PROJECT_SOURCE_DIR}/test/ros/install_space.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/ros_home/install_space)
set_tests_properties(install_space PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
