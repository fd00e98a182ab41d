#include "rosio/messages.h"

#include <cmath>
#include <cstring>
#include <sensor_msgs/image_encodings.h>

namespace rosio {
namespace {

constexpr char kF32[] = "float32";

std::int64_t float_seconds_to_ns(float seconds) { return std::llround(static_cast<double>(seconds) * 1e9); }

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
  return q;
}

double yaw_of(const geometry_msgs::Quaternion& q) {
  // The general form, so that a quaternion from another source (a full 3D
  // orientation) gives its heading too.
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

sensor_msgs::PointField field(const std::string& name, std::uint32_t offset) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  return f;
}

// The offset of a float32 field (or -1 when absent and optional).
int offset_of(const sensor_msgs::PointCloud2& msg, const std::string& name, bool required, const std::string& topic) {
  for (const auto& f : msg.fields) {
    if (f.name != name) continue;
    const bool ok = f.datatype == sensor_msgs::PointField::FLOAT32 || (name == "rgb" && f.datatype == sensor_msgs::PointField::UINT32);
    if (!ok || f.offset + 4 > msg.point_step) throw MessageError(topic, "field '" + name + "' must be " + kF32 + " within point_step");
    return static_cast<int>(f.offset);
  }
  if (required) throw MessageError(topic, "sensor_msgs/PointCloud2 without a '" + name + "' field (expected x, y, z as float32)");
  return -1;
}

void check_cloud_size(const sensor_msgs::PointCloud2& msg, const std::string& topic) {
  if (msg.is_bigendian) throw MessageError(topic, "big-endian PointCloud2 is not supported");
  const std::size_t expected = static_cast<std::size_t>(msg.row_step) * msg.height;
  if (msg.row_step < static_cast<std::size_t>(msg.point_step) * msg.width || msg.data.size() < expected) {
    throw MessageError(topic, "PointCloud2 data of " + std::to_string(msg.data.size()) + " bytes for " + std::to_string(msg.width) + " x " +
                                  std::to_string(msg.height) + " points of " + std::to_string(msg.point_step) + " bytes");
  }
}

float read_float(const std::uint8_t* p) {
  float v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

ros::Time to_ros_time(drivers::TimeNs ns) {
  if (ns < 0) throw std::out_of_range("a ROS time cannot be negative (" + std::to_string(ns) + " ns)");
  return ros::Time(static_cast<std::uint32_t>(ns / drivers::kNsPerSecond), static_cast<std::uint32_t>(ns % drivers::kNsPerSecond));
}

drivers::TimeNs from_ros_time(const ros::Time& t) {
  return static_cast<drivers::TimeNs>(t.sec) * drivers::kNsPerSecond + static_cast<drivers::TimeNs>(t.nsec);
}

sensor_msgs::LaserScan to_msg(const drivers::LaserScan& scan) {
  sensor_msgs::LaserScan m;
  m.header.stamp = to_ros_time(scan.stamp_ns);
  m.header.frame_id = scan.frame;
  m.angle_min = static_cast<float>(scan.angle_min_rad);
  m.angle_increment = static_cast<float>(scan.angle_increment_rad);
  const double beams = scan.ranges_m.empty() ? 0.0 : static_cast<double>(scan.ranges_m.size() - 1);
  m.angle_max = static_cast<float>(scan.angle_min_rad + beams * scan.angle_increment_rad);
  m.time_increment = static_cast<float>(drivers::ns_to_seconds(scan.time_increment_ns));
  m.scan_time = static_cast<float>(drivers::ns_to_seconds(scan.scan_time_ns));
  m.range_min = static_cast<float>(scan.range_min_m);
  m.range_max = static_cast<float>(scan.range_max_m);
  m.ranges = scan.ranges_m;
  return m;
}

sensor_msgs::JointState pitch_msg(const drivers::LaserScan& scan, const std::string& joint) {
  sensor_msgs::JointState m;
  m.header.stamp = to_ros_time(drivers::scan_middle_ns(scan));
  m.name = {joint};
  m.position = {scan.pitch_rad};
  return m;
}

drivers::LaserScan from_msg(const sensor_msgs::LaserScan& m, const std::string& topic) {
  if (m.angle_increment == 0.0f && m.ranges.size() > 1) throw MessageError(topic, "LaserScan with angle_increment 0 and several beams");
  if (!(m.range_max > m.range_min)) throw MessageError(topic, "LaserScan with range_max <= range_min");
  drivers::LaserScan s;
  s.stamp_ns = from_ros_time(m.header.stamp);
  s.frame = m.header.frame_id;
  s.angle_min_rad = m.angle_min;
  s.angle_increment_rad = m.angle_increment;
  s.time_increment_ns = float_seconds_to_ns(m.time_increment);
  s.scan_time_ns = float_seconds_to_ns(m.scan_time);
  s.range_min_m = m.range_min;
  s.range_max_m = m.range_max;
  s.ranges_m = m.ranges;
  return s;
}

StereoMessages to_msgs(const drivers::StereoFrame& frame) {
  StereoMessages out;
  const ros::Time stamp = to_ros_time(frame.stamp_ns);
  auto& d = out.disparity;
  d.header.stamp = stamp;
  d.header.frame_id = frame.frame;
  d.image.header = d.header;
  d.image.width = frame.width;
  d.image.height = frame.height;
  d.image.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  d.image.step = frame.width * 4;
  d.image.data.resize(frame.disparity_px.size() * 4);
  std::memcpy(d.image.data.data(), frame.disparity_px.data(), d.image.data.size());
  d.f = static_cast<float>(frame.fx);
  d.T = static_cast<float>(frame.baseline_m);
  d.valid_window.width = frame.width;
  d.valid_window.height = frame.height;
  d.delta_d = 1.0f / 16;  // a block matcher's sub-pixel step
  auto& i = out.info;
  i.header = d.header;
  i.width = frame.width;
  i.height = frame.height;
  i.distortion_model = "plumb_bob";
  i.D = {0, 0, 0, 0, 0};
  i.K = {frame.fx, 0, frame.cx, 0, frame.fy, frame.cy, 0, 0, 1};
  i.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  i.P = {frame.fx, 0, frame.cx, 0, 0, frame.fy, frame.cy, 0, 0, 0, 1, 0};
  auto& c = out.cloud;
  c.header.stamp = to_ros_time(frame.cloud.stamp_ns);
  c.header.frame_id = frame.cloud.frame;
  c.width = frame.cloud.width;
  c.height = frame.cloud.height;
  c.fields = {field("x", 0), field("y", 4), field("z", 8), field("rgb", 12)};
  c.point_step = 16;
  c.row_step = c.point_step * c.width;
  c.is_dense = false;
  c.data.resize(frame.cloud.points.size() * 16);
  std::uint8_t* p = c.data.data();
  for (const auto& q : frame.cloud.points) {
    const std::uint32_t rgb = (std::uint32_t{q.r} << 16) | (std::uint32_t{q.g} << 8) | q.b;
    std::memcpy(p, &q.x, 4);
    std::memcpy(p + 4, &q.y, 4);
    std::memcpy(p + 8, &q.z, 4);
    std::memcpy(p + 12, &rgb, 4);
    p += 16;
  }
  return out;
}

drivers::StereoFrame from_msgs(const StereoMessages& m, const StereoTopics& topics) {
  const auto& img = m.disparity.image;
  if (img.encoding != sensor_msgs::image_encodings::TYPE_32FC1) {
    throw MessageError(topics.disparity, "disparity image encoded '" + img.encoding + "', expected 32FC1");
  }
  if (img.step != img.width * 4 || img.data.size() != static_cast<std::size_t>(img.step) * img.height) {
    throw MessageError(topics.disparity, "disparity image data does not match its width, height and step");
  }
  if (m.info.width != img.width || m.info.height != img.height) {
    throw MessageError(topics.info, "CameraInfo of " + std::to_string(m.info.width) + " x " + std::to_string(m.info.height) + " for a " +
                                        std::to_string(img.width) + " x " + std::to_string(img.height) + " disparity image");
  }
  check_cloud_size(m.cloud, topics.cloud);
  drivers::StereoFrame f;
  f.stamp_ns = from_ros_time(m.disparity.header.stamp);
  f.frame = m.disparity.header.frame_id;
  f.width = img.width;
  f.height = img.height;
  f.fx = m.info.K[0];
  f.fy = m.info.K[4];
  f.cx = m.info.K[2];
  f.cy = m.info.K[5];
  f.baseline_m = m.disparity.T;
  f.disparity_px.resize(static_cast<std::size_t>(img.width) * img.height);
  std::memcpy(f.disparity_px.data(), img.data.data(), f.disparity_px.size() * 4);
  const auto& c = m.cloud;
  const int ox = offset_of(c, "x", true, topics.cloud), oy = offset_of(c, "y", true, topics.cloud), oz = offset_of(c, "z", true, topics.cloud);
  const int orgb = offset_of(c, "rgb", false, topics.cloud);
  f.cloud.stamp_ns = from_ros_time(c.header.stamp);
  f.cloud.frame = c.header.frame_id;
  f.cloud.width = c.width;
  f.cloud.height = c.height;
  f.cloud.points.resize(static_cast<std::size_t>(c.width) * c.height);
  for (std::uint32_t row = 0; row < c.height; ++row) {
    for (std::uint32_t col = 0; col < c.width; ++col) {
      const std::uint8_t* p = c.data.data() + static_cast<std::size_t>(row) * c.row_step + static_cast<std::size_t>(col) * c.point_step;
      auto& q = f.cloud.points[static_cast<std::size_t>(row) * c.width + col];
      q.x = read_float(p + ox);
      q.y = read_float(p + oy);
      q.z = read_float(p + oz);
      if (orgb >= 0) {
        std::uint32_t rgb;
        std::memcpy(&rgb, p + orgb, 4);
        q.r = static_cast<std::uint8_t>(rgb >> 16);
        q.g = static_cast<std::uint8_t>(rgb >> 8);
        q.b = static_cast<std::uint8_t>(rgb);
      }
    }
  }
  return f;
}

nav_msgs::Odometry to_msg(const drivers::Odometry& o) {
  nav_msgs::Odometry m;
  m.header.stamp = to_ros_time(o.stamp_ns);
  m.header.frame_id = o.frame;
  m.child_frame_id = o.child_frame;
  m.pose.pose.position.x = o.pose.x_m;
  m.pose.pose.position.y = o.pose.y_m;
  m.pose.pose.orientation = yaw_quaternion(o.pose.yaw_rad);
  m.twist.twist.linear.x = o.linear_mps;
  m.twist.twist.angular.z = o.angular_radps;
  return m;
}

drivers::Odometry from_msg(const nav_msgs::Odometry& m) {
  drivers::Odometry o;
  o.stamp_ns = from_ros_time(m.header.stamp);
  o.frame = m.header.frame_id;
  o.child_frame = m.child_frame_id;
  o.pose = {m.pose.pose.position.x, m.pose.pose.position.y, yaw_of(m.pose.pose.orientation)};
  o.linear_mps = m.twist.twist.linear.x;
  o.angular_radps = m.twist.twist.angular.z;
  return o;
}

geometry_msgs::Twist to_twist(const drivers::VelocityCommand& c) {
  geometry_msgs::Twist m;
  m.linear.x = c.linear_mps;
  m.angular.z = c.angular_radps;
  return m;
}

drivers::VelocityCommand from_twist(const geometry_msgs::Twist& m, drivers::TimeNs arrival_ns, const std::string& topic) {
  if (!std::isfinite(m.linear.x) || !std::isfinite(m.angular.z)) throw MessageError(topic, "a Twist with a non-finite speed");
  return {arrival_ns, "base_link", m.linear.x, m.angular.z};
}

geometry_msgs::TwistStamped to_msg(const drivers::VelocityCommand& c) {
  geometry_msgs::TwistStamped m;
  m.header.stamp = to_ros_time(c.stamp_ns);
  m.header.frame_id = c.frame;
  m.twist = to_twist(c);
  return m;
}

drivers::VelocityCommand from_msg(const geometry_msgs::TwistStamped& m, const std::string& topic) {
  drivers::VelocityCommand c = from_twist(m.twist, from_ros_time(m.header.stamp), topic);
  c.frame = m.header.frame_id;
  return c;
}

std_msgs::Float64MultiArray to_msg(const drivers::ServoCommand& c) {
  std_msgs::Float64MultiArray m;
  m.layout.dim.resize(1);
  m.layout.dim[0].label = "pitch_min_rad,pitch_max_rad,rate_rad_per_scan";
  m.layout.dim[0].size = 3;
  m.layout.dim[0].stride = 3;
  m.data = {c.pitch_min_rad, c.pitch_max_rad, c.rate_rad_per_scan};
  return m;
}

drivers::ServoCommand from_msg(const std_msgs::Float64MultiArray& m, drivers::TimeNs arrival_ns, const std::string& topic) {
  if (m.data.size() != 3) throw MessageError(topic, "a servo command of " + std::to_string(m.data.size()) + " values, expected [pitch_min, pitch_max, rate]");
  drivers::ServoCommand c;
  c.stamp_ns = arrival_ns;
  c.pitch_min_rad = m.data[0];
  c.pitch_max_rad = m.data[1];
  c.rate_rad_per_scan = m.data[2];
  return c;
}

geometry_msgs::PoseStamped pose_msg(const drivers::Pose2D& p, drivers::TimeNs stamp_ns, const std::string& frame) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = to_ros_time(stamp_ns);
  m.header.frame_id = frame;
  m.pose.position.x = p.x_m;
  m.pose.position.y = p.y_m;
  m.pose.orientation = yaw_quaternion(p.yaw_rad);
  return m;
}

drivers::Pose2D from_msg(const geometry_msgs::PoseStamped& m, const std::string& topic) {
  const auto& q = m.pose.orientation;
  const double norm = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(std::fabs(norm - 1.0) < 1e-3)) throw MessageError(topic, "a pose whose orientation is not a unit quaternion");
  return {m.pose.position.x, m.pose.position.y, yaw_of(q)};
}

double yaw_through_quaternion(double yaw) { return yaw_of(yaw_quaternion(yaw)); }

std_msgs::Int64MultiArray counters_msg(const std::vector<std::string>& labels, const std::vector<std::int64_t>& values) {
  std_msgs::Int64MultiArray m;
  m.layout.dim.resize(1);
  std::string joined;
  for (const auto& l : labels) joined += (joined.empty() ? "" : ",") + l;
  m.layout.dim[0].label = joined;
  m.layout.dim[0].size = static_cast<std::uint32_t>(values.size());
  m.layout.dim[0].stride = static_cast<std::uint32_t>(values.size());
  m.data = values;
  return m;
}

std::vector<std::int64_t> counters_of(const std_msgs::Int64MultiArray& m, const std::vector<std::string>& labels, const std::string& topic) {
  const auto expected = counters_msg(labels, std::vector<std::int64_t>(labels.size(), 0)).layout.dim[0].label;
  if (m.layout.dim.size() != 1 || m.layout.dim[0].label != expected || m.data.size() != labels.size()) {
    throw MessageError(topic, "expected Int64MultiArray [" + expected + "] (the other side runs another nodsim version?)");
  }
  return m.data;
}

sensor_msgs::PointCloud2 points_msg(const std::vector<drivers::Point3>& points, drivers::TimeNs stamp_ns, const std::string& frame) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = to_ros_time(stamp_ns);
  m.header.frame_id = frame;
  m.height = 1;
  m.width = static_cast<std::uint32_t>(points.size());
  // float64 would be exact, but few tools draw it; the map's points are
  // in centimetres' precision anyway.
  m.fields = {field("x", 0), field("y", 4), field("z", 8)};
  m.point_step = 12;
  m.row_step = 12 * m.width;
  m.is_dense = true;
  m.data.resize(points.size() * 12);
  std::uint8_t* p = m.data.data();
  for (const auto& q : points) {
    const float xyz[3] = {static_cast<float>(q.x_m), static_cast<float>(q.y_m), static_cast<float>(q.z_m)};
    std::memcpy(p, xyz, 12);
    p += 12;
  }
  return m;
}

std::vector<drivers::Point3> points_of(const sensor_msgs::PointCloud2& m, const std::string& topic) {
  check_cloud_size(m, topic);
  const int ox = offset_of(m, "x", true, topic), oy = offset_of(m, "y", true, topic), oz = offset_of(m, "z", true, topic);
  std::vector<drivers::Point3> out;
  for (std::uint32_t row = 0; row < m.height; ++row) {
    for (std::uint32_t col = 0; col < m.width; ++col) {
      const std::uint8_t* p = m.data.data() + static_cast<std::size_t>(row) * m.row_step + static_cast<std::size_t>(col) * m.point_step;
      out.push_back({read_float(p + ox), read_float(p + oy), read_float(p + oz)});
    }
  }
  return out;
}

visualization_msgs::MarkerArray objects_msg(const drivers::StackReport& r, const std::string& frame) {
  visualization_msgs::MarkerArray out;
  const auto marker = [&](const std::string& ns, int id, int type, double x, double y, double z, double yaw) {
    visualization_msgs::Marker k;
    k.header.stamp = to_ros_time(r.stamp_ns);
    k.header.frame_id = frame;
    k.ns = ns;
    k.id = id;
    k.type = type;
    k.action = visualization_msgs::Marker::ADD;
    k.pose.position.x = x;
    k.pose.position.y = y;
    k.pose.position.z = z;
    k.pose.orientation = yaw_quaternion(yaw);
    k.scale.x = k.scale.y = k.scale.z = 0.1;
    k.color.a = 1.0f;
    k.color.g = ns == "objects" ? 1.0f : 0.0f;
    k.color.r = ns == "objects" ? 0.0f : 1.0f;
    out.markers.push_back(k);
  };
  // DELETEALL first: a viewer shows this array only, not what the last one had more.
  visualization_msgs::Marker clear;
  clear.header.stamp = to_ros_time(r.stamp_ns);
  clear.header.frame_id = frame;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    marker("objects", static_cast<int>(i), visualization_msgs::Marker::SPHERE, r.objects[i].x_m, r.objects[i].y_m, r.objects[i].z_m, 0.0);
  }
  if (r.target) marker("target", 0, visualization_msgs::Marker::CUBE, r.target->x_m, r.target->y_m, r.target->z_m, 0.0);
  if (r.target_selected_at) {
    const auto& s = *r.target_selected_at;
    marker("selected_at", 0, visualization_msgs::Marker::ARROW, s.x_m, s.y_m, 0.0, s.yaw_rad);
  }
  return out;
}

void read_objects(const visualization_msgs::MarkerArray& m, drivers::StackReport* r) {
  r->objects.clear();
  r->target.reset();
  r->target_selected_at.reset();
  for (const auto& k : m.markers) {
    if (k.action != visualization_msgs::Marker::ADD) continue;
    const auto& p = k.pose.position;
    if (k.ns == "objects") r->objects.push_back({p.x, p.y, p.z});
    else if (k.ns == "target") r->target = drivers::Point3{p.x, p.y, p.z};
    else if (k.ns == "selected_at") r->target_selected_at = drivers::Pose2D{p.x, p.y, yaw_of(k.pose.orientation)};
  }
}

}  // namespace rosio
