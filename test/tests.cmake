# Unit tests: one gtest per core class, no ROS master needed.
find_package(GTest REQUIRED)
set(AMS_UNIT_TESTS
  test_machine_description test_tractor_implement_model test_joint_integrator
  test_enu_converter test_cycloid test_blade_kinematics test_blade_calculator
  test_trochoid_trail test_csv_table test_model_terms test_regression test_designs
  test_desirability test_categorical_anova test_fitted_model)
foreach(t ${AMS_UNIT_TESTS})
  catkin_add_gtest(${t} test/unit/${t}.cpp)
  target_link_libraries(${t} ams_core GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE AMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

include(test/rostests.cmake)
