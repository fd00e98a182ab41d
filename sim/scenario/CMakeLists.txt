# nodsim_sim_scenario: scenarios as data (loader, assertions), the
# AssertionMonitor that judges them, the ScenarioRunner that runs the world,
# the sensors and a stack in lockstep, and the StackProbe it reads the
# stack's reports through.
# An assertion kind is one file in src/judges/ (its loader and its judge)
# and one row of the table in src/assertion_kinds.cpp.
add_library(nodsim_sim_scenario
  src/scenario_loader.cpp
  src/assertion_fields.cpp
  src/assertion_kinds.cpp
  src/assertion_loader.cpp
  src/assertion_monitor.cpp
  src/verdict.cpp
  src/planar_geometry.cpp
  src/out_of_world.cpp
  src/end_pose.cpp
  src/body_extent.cpp
  src/nearest_body.cpp
  src/camera_loader.cpp
  src/judges/no_contact.cpp
  src/judges/matches_golden.cpp
  src/judges/touches.cpp
  src/judges/min_clearance.cpp
  src/judges/never_falls.cpp
  src/judges/stops_before_edge.cpp
  src/judges/passes_under.cpp
  src/judges/reaches_goal.cpp
  src/judges/detects.cpp
  src/judges/obstacle_at.cpp
  src/judges/visible.cpp
  src/judges/final_pose_in.cpp
  src/judges/never_enters.cpp
  src/judges/moved.cpp
  src/judges/progress.cpp
  src/judges/never_crosses.cpp
  src/judges/stack_status.cpp
  src/judges/reaches.cpp
  src/judges/ends_at.cpp
  src/judges/ends_at_viewpoint.cpp
  src/judges/targets.cpp
  src/runner.cpp)
target_include_directories(nodsim_sim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_sim_scenario
  PUBLIC nodsim_sim_world nodsim_sim_sensors nodsim_drivers nodsim_config Eigen3::Eigen)
nodsim_target_settings(nodsim_sim_scenario)
file(GLOB judge_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS src/judges/*.cpp)
nodsim_unity(nodsim_sim_scenario judges ${judge_files})

nodsim_gtest(sim_scenario_test
  SOURCES
    test/bad_input_test.cpp
    test/determinism_test.cpp
    test/assertions_test.cpp
    test/assertion_kinds_test.cpp
    test/motion_assertions_test.cpp
    test/planar_geometry_test.cpp
    test/region_assertions_test.cpp
    test/edge_assertions_test.cpp
    test/world_exit_test.cpp
    test/viewpoint_assertions_test.cpp
  LIBS nodsim_sim_scenario nodsim_testing
  LABELS unit)
