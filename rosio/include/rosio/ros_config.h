#pragma once
#include <string>

#include "config/yaml_node.h"

namespace rosio {

// Topic names; the defaults follow the common ROS 1 drivers (REP 103/105
// frames: odom -> base_link -> laser). docs/ros.md has the table.
struct RosTopics {
  std::string clock = "/clock";                            // rosgraph_msgs/Clock
  std::string scan = "/scan";                              // sensor_msgs/LaserScan
  std::string joint_states = "/joint_states";              // sensor_msgs/JointState: the tilt joint's pitch
  std::string disparity = "/stereo/disparity";             // stereo_msgs/DisparityImage
  std::string camera_info = "/stereo/left/camera_info";    // sensor_msgs/CameraInfo
  std::string points = "/stereo/points2";                  // sensor_msgs/PointCloud2, organized
  std::string odom = "/odom";                              // nav_msgs/Odometry
  std::string tf = "/tf";                                  // tf2_msgs/TFMessage: odom -> base_link
  std::string truth = "/nodsim/ground_truth";              // nav_msgs/Odometry in the world frame: evaluation only
  std::string cmd_vel = "/cmd_vel";                        // geometry_msgs/Twist
  std::string servo = "/nodsim/servo_command";             // std_msgs/Float64MultiArray [pitch_min, pitch_max, rate]
  std::string desired = "/nodsim/desired_velocity";        // geometry_msgs/TwistStamped: the velocity task
  std::string goal = "/move_base_simple/goal";             // geometry_msgs/PoseStamped (odom), latched
  std::string status = "/nodsim/stack/status";             // std_msgs/String
  std::string obstacles = "/nodsim/stack/obstacles";       // sensor_msgs/PointCloud2 (base_link)
  std::string objects = "/nodsim/stack/objects";           // visualization_msgs/MarkerArray (odom)
  std::string lockstep = "/nodsim/lockstep";               // std_msgs/Int64MultiArray: an instant for the stack
  std::string ack = "/nodsim/lockstep_ack";                // std_msgs/Int64MultiArray: the stack is done with it
};

struct RosConfig {
  RosTopics topics;
  std::string tilt_joint = "laser_tilt_joint";  // the JointState name carrying the laser's pitch
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string world_frame = "world";            // the ground truth's frame
  bool lockstep = true;    // wait for the stack at every instant something reaches it (deterministic); false: free-running on /clock
  double timeout_s = 10.0; // wall time the other side may stay silent before the run fails (s)
  double connect_timeout_s = 30.0;  // wall time to wait for the other side to connect (s)
  double pace = 1.0;       // without lockstep: the simulator keeps to this many times real time (0: as fast as it can)
};

// From a YAML mapping {topics: {...}, tilt_joint, frames: {odom, base,
// world}, lockstep, timeout_s, connect_timeout_s, pace}, every key optional.
RosConfig load_ros_config(const config::YamlNode& node);

}  // namespace rosio
