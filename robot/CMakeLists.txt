# robot: the stack as a program of its own whose drivers are configuration
# (ROS topics, or a recorded bag): the code that drives the real robot.
# nodsim_robot holds it, nodsim-stack runs it; both link the stack and rosio,
# never the simulator (layering.robot_program_never_links_sim). `nodsim
# stack` (apps/) runs it too, and adds the simulator's in-process drivers.
add_library(nodsim_robot src/stack_program.cpp)
target_include_directories(nodsim_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_robot PUBLIC nodsim_stack nodsim_rosio)
nodsim_target_settings(nodsim_robot)

add_executable(nodsim-stack src/main.cpp)
target_link_libraries(nodsim-stack PRIVATE nodsim_robot CLI11::CLI11)
nodsim_target_settings(nodsim-stack)
