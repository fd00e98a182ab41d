# stack: the robot's software composed from perception and nav, driving the
# driver interfaces. Robot code: never includes or links sim.
add_library(nodsim_stack src/reactive_stack.cpp src/viewpoint_stack.cpp src/compute_model.cpp src/costmap_observations.cpp src/stack_report.cpp)
target_include_directories(nodsim_stack PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_stack PUBLIC nodsim_nav nodsim_perception nodsim_drivers nodsim_config)
nodsim_target_settings(nodsim_stack)
