# robot: nodsim-stack, the stack as a program of its own whose drivers are
# configuration (ROS topics, or a recorded bag): the code that drives the
# real robot. It links the stack and rosio, never the simulator
# (layering.robot_program_never_links_sim).
add_executable(nodsim-stack src/main.cpp src/stack_program.cpp)
target_link_libraries(nodsim-stack PRIVATE nodsim_stack nodsim_rosio CLI11::CLI11)
nodsim_target_settings(nodsim-stack)
