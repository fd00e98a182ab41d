# nav: the robot's navigation (first paper, section 5; second paper,
# sections 4-5). Robot code: drivers/ messages and perception's outputs in,
# velocity and servo commands out; never includes or links sim.
add_library(nodsim_nav
  src/reactive_avoidance.cpp
  src/reactive_config.cpp
  src/freespace.cpp
  src/braking.cpp
  src/footprint_sweep.cpp
  src/area_of_interest.cpp
  src/local_costmap.cpp
  src/local_costmap_update.cpp
  src/sensor_view.cpp
  src/grid_planner.cpp
  src/dwa_planner.cpp
  src/viewpoint.cpp
  src/target_tracker.cpp
  src/scan_localizer.cpp)
target_include_directories(nodsim_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_nav PUBLIC nodsim_drivers nodsim_config nodsim_perception Eigen3::Eigen)
nodsim_target_settings(nodsim_nav)

nodsim_gtest(nav_test
  SOURCES
    test/reactive_avoidance_test.cpp
    test/freespace_test.cpp
    test/braking_test.cpp
    test/footprint_sweep_test.cpp
    test/reactive_config_test.cpp
    test/area_of_interest_test.cpp
    test/local_costmap_test.cpp
    test/local_costmap_views_test.cpp
    test/grid_planner_test.cpp
    test/dwa_planner_test.cpp
    test/viewpoint_test.cpp
    test/target_tracker_test.cpp
    test/scan_localizer_test.cpp
  LIBS nodsim_nav
  LABELS unit)
