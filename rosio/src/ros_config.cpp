#include "rosio/ros_config.h"

#include <utility>
#include <vector>

namespace rosio {
namespace {

// A topic name is a ROS graph resource name: a slash-separated path of
// letters, digits and underscores.
std::string topic_name(const config::YamlNode& n) {
  const std::string s = n.string();
  bool ok = !s.empty() && s.back() != '/';
  for (char c : s) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '~');
  if (!ok) n.fail("a ROS topic name (letters, digits, '_' and '/', e.g. /scan), got '" + s + "'");
  return s;
}

}  // namespace

RosConfig load_ros_config(const config::YamlNode& n) {
  n.allow_only({"topics", "tilt_joint", "frames", "lockstep", "timeout_s", "connect_timeout_s", "pace"});
  RosConfig c;
  if (const auto t = n.optional("topics")) {
    RosTopics& o = c.topics;
    const std::vector<std::pair<std::string_view, std::string*>> fields = {
        {"clock", &o.clock}, {"scan", &o.scan}, {"joint_states", &o.joint_states}, {"disparity", &o.disparity},
        {"camera_info", &o.camera_info}, {"points", &o.points}, {"odom", &o.odom}, {"tf", &o.tf}, {"truth", &o.truth},
        {"cmd_vel", &o.cmd_vel}, {"servo", &o.servo}, {"desired", &o.desired}, {"goal", &o.goal}, {"status", &o.status},
        {"obstacles", &o.obstacles}, {"objects", &o.objects}, {"lockstep", &o.lockstep}, {"ack", &o.ack}};
    t->allow_only({"clock", "scan", "joint_states", "disparity", "camera_info", "points", "odom", "tf", "truth", "cmd_vel", "servo",
                   "desired", "goal", "status", "obstacles", "objects", "lockstep", "ack"});
    for (const auto& [key, field] : fields) {
      if (const auto v = t->optional(std::string(key))) *field = topic_name(*v);
    }
  }
  if (const auto j = n.optional("tilt_joint")) c.tilt_joint = j->string();
  if (const auto f = n.optional("frames")) {
    f->allow_only({"odom", "base", "world"});
    c.odom_frame = f->string_or("odom", c.odom_frame);
    c.base_frame = f->string_or("base", c.base_frame);
    c.world_frame = f->string_or("world", c.world_frame);
  }
  if (const auto l = n.optional("lockstep")) c.lockstep = l->boolean();
  if (const auto t = n.optional("timeout_s")) c.timeout_s = t->number(0.1, 3600.0, "s");
  if (const auto t = n.optional("connect_timeout_s")) c.connect_timeout_s = t->number(0.1, 3600.0, "s");
  if (const auto p = n.optional("pace")) c.pace = p->number(0.0, 1000.0, "x real time");
  return c;
}

}  // namespace rosio
