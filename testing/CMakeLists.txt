# nodsim_testing: what the tests and fixtures share (never linked by a
# library): repository paths and scratch folders, small scenes for the
# sensors, and the one closed loop of simulator and robot software.
add_library(nodsim_testing
  src/test_paths.cpp src/closed_loop.cpp)
target_include_directories(nodsim_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_testing PUBLIC nodsim_sim_world nodsim_sim_sensors GTest::gtest)
target_compile_definitions(nodsim_testing PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(nodsim_testing)

nodsim_gtest(testing_test SOURCES test/closed_loop_test.cpp LIBS nodsim_testing LABELS unit)
