# nodsim_testing: what the tests and fixtures share (never linked by a
# library): repository paths and scratch folders, small scenes for the sensors.
add_library(nodsim_testing
  src/test_paths.cpp)
target_include_directories(nodsim_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_testing PUBLIC nodsim_sim_world GTest::gtest)
target_compile_definitions(nodsim_testing PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(nodsim_testing)
