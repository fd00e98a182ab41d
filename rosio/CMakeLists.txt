# rosio: the ROS 1 drivers. The only library that includes ROS headers: the
# stack (perception, nav, stack) and the simulator never do (layering.*).
#  - messages: nodsim's structs to and from the standard messages;
#  - wire_drivers: in-process drivers through exactly those conversions;
#  - sim_node: the simulator's side of a run over topics, in lockstep;
#  - stack_link: the stack's side, over topics or from a recorded bag.
add_library(nodsim_rosio src/messages.cpp src/wire_drivers.cpp src/ros_config.cpp src/ros_runtime.cpp src/sim_node.cpp
                         src/stack_inputs.cpp src/ros_link.cpp src/replay_link.cpp)
target_include_directories(nodsim_rosio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_rosio PUBLIC nodsim_drivers nodsim_config nodsim_ros)
nodsim_target_settings(nodsim_rosio)

nodsim_gtest(rosio_test SOURCES test/messages_test.cpp test/stack_inputs_test.cpp LIBS nodsim_rosio LABELS unit)
target_include_directories(rosio_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# ROS 1's generated message headers use std::allocator<void>::rebind, which
# C++20 removed: whatever includes them builds as C++17 (the public headers
# of rosio but messages.h are ROS-free, so its users stay on C++20).
set_target_properties(nodsim_rosio rosio_test PROPERTIES CXX_STANDARD 17)
