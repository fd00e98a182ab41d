# sim: the Bullet world, the model loaders (URDF, worlds, robots, scenarios),
# the lockstep scheduler and the scenario runner.
add_library(nodsim_sim
  src/package_resolver.cpp
  src/triangle_mesh.cpp
  src/geometry.cpp
  src/mass_properties.cpp
  src/urdf_loader.cpp
  src/world_loader.cpp
  src/robot_loader.cpp
  src/world.cpp
  src/scheduler.cpp
  src/scenario_loader.cpp
  src/assertion_loader.cpp
  src/assertion_monitor.cpp
  src/runner.cpp
  src/ray_caster.cpp
  src/tessellation.cpp
  src/bullet_triangle_reference.cpp
  src/random_stream.cpp
  src/nodding_servo.cpp
  src/lms_scanner.cpp
  src/stereo_camera.cpp
  src/wheel_odometry.cpp
  src/sensors_config.cpp
  src/sim_sensors.cpp)
target_include_directories(nodsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_sim
  PUBLIC nodsim_drivers nodsim_config Eigen3::Eigen yaml-cpp
  PRIVATE nodsim_bullet nodsim_urdfdom assimp::assimp embree TBB::tbb)
nodsim_target_settings(nodsim_sim)

nodsim_gtest(sim_test
  SOURCES
    test/package_resolver_test.cpp
    test/urdf_loader_test.cpp
    test/world_loader_test.cpp
    test/bad_input_test.cpp
    test/scheduler_test.cpp
    test/world_test.cpp
    test/determinism_test.cpp
    test/assertions_test.cpp
    test/ray_caster_test.cpp
    test/tessellation_test.cpp
    test/lms_scanner_test.cpp
    test/stereo_camera_test.cpp
    test/sim_sensors_test.cpp
    test/test_paths.cpp
  LIBS nodsim_sim TBB::tbb
  LABELS unit)
