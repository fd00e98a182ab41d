#pragma once
// The conversions between nodsim's message structs (drivers/) and the
// standard ROS 1 messages that carry them. The only header of nodsim's with
// ROS types in its interface; everything the wire imposes happens here, so
// that the in-process "wire" mode (wire_drivers.h) and a run over real
// topics apply the same arithmetic:
//  - sensor_msgs/LaserScan holds angles, ranges, time_increment and
//    scan_time as float32 (seconds for the times: rounded back to ns);
//  - stereo_msgs/DisparityImage holds f and T (the baseline) as float32;
//  - a yaw travels as a quaternion (nav_msgs/Odometry, PoseStamped);
//  - geometry_msgs/Twist (cmd_vel) has no stamp: a command is stamped on
//    arrival, as a base controller sees it.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/Int64MultiArray.h>
#include <std_msgs/String.h>
#include <stdexcept>
#include <stereo_msgs/DisparityImage.h>
#include <string>
#include <vector>
#include <visualization_msgs/MarkerArray.h>

#include "drivers/laser_scan.h"
#include "drivers/odometry.h"
#include "drivers/stack_report.h"
#include "drivers/stereo_frame.h"
#include "drivers/velocity_command.h"
#include "rosio/ros_error.h"

namespace rosio {

ros::Time to_ros_time(drivers::TimeNs ns);          // exact for ns >= 0
drivers::TimeNs from_ros_time(const ros::Time& t);  // exact

// The scan, and the tilt joint's position stamped at its centre beam
// (scan_middle_ns): the pitch the scan is projected with (paper 1, eq. 3).
sensor_msgs::LaserScan to_msg(const drivers::LaserScan& scan);
sensor_msgs::JointState pitch_msg(const drivers::LaserScan& scan, const std::string& joint);
// pitch_rad is left 0: the caller pairs the scan with the joint's position.
drivers::LaserScan from_msg(const sensor_msgs::LaserScan& msg, const std::string& topic);

// A stereo frame as its three standard messages, all with its stamp: the
// disparity (32FC1), the left camera's intrinsics, the organized cloud
// (x, y, z float32 and rgb packed as PCL does).
struct StereoMessages {
  stereo_msgs::DisparityImage disparity;
  sensor_msgs::CameraInfo info;
  sensor_msgs::PointCloud2 cloud;
};
StereoMessages to_msgs(const drivers::StereoFrame& frame);
struct StereoTopics {
  std::string disparity, info, cloud;
};
drivers::StereoFrame from_msgs(const StereoMessages& msgs, const StereoTopics& topics);

nav_msgs::Odometry to_msg(const drivers::Odometry& odom);
drivers::Odometry from_msg(const nav_msgs::Odometry& msg);

geometry_msgs::Twist to_twist(const drivers::VelocityCommand& command);
drivers::VelocityCommand from_twist(const geometry_msgs::Twist& msg, drivers::TimeNs arrival_ns, const std::string& topic);
geometry_msgs::TwistStamped to_msg(const drivers::VelocityCommand& desired);
drivers::VelocityCommand from_msg(const geometry_msgs::TwistStamped& msg, const std::string& topic);

// The servo's sweep as std_msgs/Float64MultiArray [pitch_min, pitch_max,
// rate per scan] (rad), its dimension labelled so rostopic echo says so.
std_msgs::Float64MultiArray to_msg(const drivers::ServoCommand& command);
drivers::ServoCommand from_msg(const std_msgs::Float64MultiArray& msg, drivers::TimeNs arrival_ns, const std::string& topic);

geometry_msgs::PoseStamped pose_msg(const drivers::Pose2D& pose, drivers::TimeNs stamp_ns, const std::string& frame);
drivers::Pose2D from_msg(const geometry_msgs::PoseStamped& msg, const std::string& topic);
double yaw_through_quaternion(double yaw_rad);  // what a yaw is after a trip through a quaternion

// The lockstep handshake: labelled int64 counters (std_msgs/Int64MultiArray).
std_msgs::Int64MultiArray counters_msg(const std::vector<std::string>& labels, const std::vector<std::int64_t>& values);
std::vector<std::int64_t> counters_of(const std_msgs::Int64MultiArray& msg, const std::vector<std::string>& labels, const std::string& topic);

// The stack's reports: status (std_msgs/String), the obstacle map
// (PointCloud2 in base_link) and objects with the committed target
// (visualization_msgs/MarkerArray in odom: namespace "objects", one sphere
// each; "target", a cube at its centre; "selected_at", an arrow at the pose
// it was chosen from).
sensor_msgs::PointCloud2 points_msg(const std::vector<drivers::Point3>& points, drivers::TimeNs stamp_ns, const std::string& frame);
std::vector<drivers::Point3> points_of(const sensor_msgs::PointCloud2& msg, const std::string& topic);
visualization_msgs::MarkerArray objects_msg(const drivers::StackReport& report, const std::string& frame);
void read_objects(const visualization_msgs::MarkerArray& msg, drivers::StackReport* report);

}  // namespace rosio
