# drivers: message structs and the abstract driver interfaces that the stack
# (perception, nav) talks through. Depends on nothing of nodsim's; sim drivers
# and hardware drivers both implement these interfaces.
add_library(nodsim_drivers INTERFACE)
target_include_directories(nodsim_drivers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_drivers INTERFACE Eigen3::Eigen)

nodsim_gtest(drivers_test SOURCES test/sim_time_test.cpp test/pose2d_test.cpp test/odometry_history_test.cpp LIBS nodsim_drivers LABELS unit)
