# Unit tests: one gtest per core class, no ROS master needed.
find_package(GTest REQUIRED)
set(AMS_UNIT_TESTS
  test_machine_description test_tractor_implement_model test_joint_integrator
  test_enu_converter test_cycloid test_blade_kinematics test_blade_calculator
  test_trochoid_trail test_csv_table test_model_terms test_regression test_designs
  test_desirability test_categorical_anova test_fitted_model test_sweep_runner test_scenario
  test_operating_point_advisor test_seed_meter test_seed_spacing test_seedbed_indices
  test_row_unit_simulator test_seeding_monitor test_dem_contacts test_jkr_cohesion test_urdf_tool test_active_region test_dem_checkpoint test_tool_pose_follower test_knife_force test_plough_body test_neighbor_list test_seed_placement test_seeding_pass test_bin_rotor
  test_parallel_bond test_pair_batch test_clump test_tool_mesh test_soil_bin test_bed_builder test_bed_cache
  test_angle_of_repose test_soil_tests test_soil_tension test_seedbed_monitor test_trial_report
  test_aog_frame test_aog_session test_nmea test_isobus test_pass_tracker
  test_slurm_sweep test_message_ledger test_bond_step test_soil_pass test_strip_soil
  test_particles)
# The module of each test that is not a DEM test (test_blade_kinematics checks blades against
# the kinematics model; test_row_unit_simulator checks the planter with the quality indices).
set(AMS_TESTS_machine test_machine_description)
set(AMS_TESTS_blades test_cycloid test_blade_calculator test_trochoid_trail test_knife_force)
set(AMS_TESTS_kinematics test_tractor_implement_model test_joint_integrator test_enu_converter
    test_blade_kinematics)
set(AMS_TESTS_io test_csv_table)
set(AMS_TESTS_doe test_model_terms test_regression test_designs test_desirability
    test_categorical_anova test_fitted_model test_sweep_runner test_scenario
    test_operating_point_advisor test_slurm_sweep)
set(AMS_TESTS_quality test_message_ledger test_seed_spacing test_seedbed_indices
    test_seeding_monitor
    test_seedbed_monitor test_trial_report test_row_unit_simulator)
set(AMS_TESTS_planter test_seed_meter)
set(AMS_TESTS_guidance test_aog_frame test_aog_session test_nmea test_isobus)
foreach(t ${AMS_UNIT_TESTS})
  catkin_add_gtest(${t} test/unit/${t}.cpp)
  # Each test links the one module it tests (and what that module links).
  set(_lib ams_dem)
  foreach(m machine blades kinematics io doe quality planter guidance)
    if(t IN_LIST AMS_TESTS_${m})
      set(_lib ams_${m})
    endif()
  endforeach()
  target_link_libraries(${t} ${_lib} GTest::gtest_main)
  # The time a test takes is spent in the libraries (-O3); its own code compiles at -O1, in
  # about a quarter less time (measured on test_soil_pass and test_dem_contacts).
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${t} PRIVATE -O1)
  endif()
  target_compile_definitions(${t} PRIVATE AMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # scripts/test --sanitize runs the tests labelled unit and cli.
  set_tests_properties(_ctest_${PROJECT_NAME}_gtest_${t} PROPERTIES LABELS unit)
endforeach()
target_link_libraries(test_row_unit_simulator ams_planter)

include(test/rostests.cmake)
include(test/fuzz/fuzz.cmake)

# The agri command line end to end: each script under test/cli with the built agri.
# A sanitizer build (AMS_SANITIZE) runs several times slower: its limits are AMS_TIMEOUT_SCALE
# times longer.
set(AMS_TIMEOUT_SCALE 1 CACHE STRING "factor on the CLI tests' time limits")
function(ams_cli_test name script timeout)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/cli/${script})
  math(EXPR limit "${timeout} * ${AMS_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${limit} LABELS cli ENVIRONMENT
    "AMS_TIMEOUT_SCALE=${AMS_TIMEOUT_SCALE};AGRI=${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}/agri;AMS_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONPATH=${CATKIN_DEVEL_PREFIX}/lib/python3/dist-packages:/usr/lib/python3/dist-packages")
endfunction()
# JSON outputs and failure messages.
ams_cli_test(agri_cli test_agri_cli.py 300)
# `agri dem run` with seeding.row: the seeds in the opener's furrow, their report, bad rows.
ams_cli_test(agri_seeding_cli test_agri_seeding.py 300)
# bench/vrt_bbd.py: the study's design, and its own results giving back eqs (9)-(11).
ams_cli_test(vrt_bbd_cli test_vrt_bbd.py 120)
# bench/machine_scenarios' refusals (--resume without a checkpoint, unknown options).
ams_cli_test(machine_scenarios_cli test_machine_scenarios.py 120)
# scripts/scenario_report.py on hand-made summaries: figures, warnings, refused summaries.
ams_cli_test(scenario_report_cli test_scenario_report.py 120)
# `agri dem run` interrupted (SIGTERM, SIGINT) and resumed: the same files byte for byte.
ams_cli_test(agri_resume_cli test_agri_resume.py 300)
# The guidance debugging commands and `agri isobus replay`.
ams_cli_test(agri_guidance_cli test_agri_guidance.py 120)
# Bad input that used to hang or run on: refused by name, before any expensive work.
ams_cli_test(agri_bad_input_cli test_agri_bad_input.py 600)
# `agri doe sweep --backend slurm` against a single-node Slurm cluster it starts and stops.
ams_cli_test(agri_slurm_sweep test_slurm_sweep.py 900)
# `agri dem calibrate` (the soil tests' JSON, PNG, a bond strength fit, bad input).
ams_cli_test(agri_calibrate_cli test_agri_calibrate.py 900)

# ctest starts the costliest tests first when it knows their costs. A fresh clone (CI) has no
# timing history and would start them in the order above, the longest last: their costs are
# set here (seconds with one thread per test beside another on 2 cores, 2026-12-21).
set_tests_properties(dem_soil_bin PROPERTIES COST 490)
set_tests_properties(agri_calibrate_cli PROPERTIES COST 250)
set_tests_properties(_ctest_${PROJECT_NAME}_gtest_test_soil_tests PROPERTIES COST 250)
set_tests_properties(replay_field_trial PROPERTIES COST 100)
set_tests_properties(agri_slurm_sweep PROPERTIES COST 90)
set_tests_properties(agri_cli PROPERTIES COST 85)
set_tests_properties(agri_seeding_cli PROPERTIES COST 65)
