# nodsim_sim_sensors: the simulated sensors behind the driver interfaces:
# the Embree RayCaster mirroring the World, one RandomStream per sensor, the
# nodding LMS and its servo, the stereo pair, wheel odometry, SimSensors.
add_library(nodsim_sim_sensors
  src/ray_caster.cpp
  src/random_stream.cpp
  src/nodding_servo.cpp
  src/lms_scanner.cpp
  src/stereo_camera.cpp
  src/wheel_odometry.cpp
  src/sensors_config.cpp
  src/sim_sensors.cpp)
target_include_directories(nodsim_sim_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_sim_sensors
  PUBLIC nodsim_sim_world nodsim_drivers nodsim_config Eigen3::Eigen
  PRIVATE embree TBB::tbb)
nodsim_target_settings(nodsim_sim_sensors)

nodsim_gtest(sim_sensors_test
  SOURCES
    test/ray_caster_test.cpp
    test/lms_scanner_test.cpp
    test/stereo_camera_test.cpp
    test/sim_sensors_test.cpp
  LIBS nodsim_sim_sensors nodsim_bullet_reference nodsim_testing TBB::tbb
  LABELS unit)
