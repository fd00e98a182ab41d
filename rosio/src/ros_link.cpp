// The stack's drivers over ROS topics, in lockstep with `nodsim run --ros`
// or free-running on /clock.
#include <rosgraph_msgs/Clock.h>

#include <deque>
#include <tuple>

#include "lockstep.h"
#include "ros_runtime.h"
#include "rosio/stack_link.h"
#include "stack_inputs.h"

namespace rosio {

void StackLink::count_command(drivers::TimeNs t, const drivers::VelocityCommand& c) {
  // FNV-1a over the bytes, as sim::StateHasher adds them.
  const auto add = [this](const auto& v) {
    unsigned char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) {
      command_hash_ ^= b;
      command_hash_ *= 0x100000001b3ULL;
    }
  };
  add(t);
  add(c.linear_mps);
  add(c.angular_radps);
  ++commands_;
}

namespace {

bool same(const drivers::Point3& a, const drivers::Point3& b) { return a.x_m == b.x_m && a.y_m == b.y_m && a.z_m == b.z_m; }
bool same(const drivers::Pose2D& a, const drivers::Pose2D& b) { return a.x_m == b.x_m && a.y_m == b.y_m && a.yaw_rad == b.yaw_rad; }
template <class T>
bool same(const std::optional<T>& a, const std::optional<T>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}
bool same(const std::vector<drivers::Point3>& a, const std::vector<drivers::Point3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same(a[i], b[i])) return false;
  }
  return true;
}

class RosLink : public StackLink {
 public:
  RosLink(const RosConfig& config, Needs needs)
      : config_(config), needs_(needs), inputs_(config, {[this](const drivers::VelocityCommand& c) { send_velocity(c); },
                                                         [this](const drivers::ServoCommand& c) { send_servo(c); }}) {
    detail::init_ros("nodsim_stack");
    nh_ = std::make_unique<ros::NodeHandle>();
    nh_->setCallbackQueue(&queue_);
    advertise();
    subscribe();
  }

  drivers::LaserDriver& laser() override { return inputs_; }
  drivers::StereoDriver& stereo() override { return inputs_; }
  drivers::BaseDriver& base() override { return inputs_; }

  std::optional<Instant> next() override {
    if (!hello_sent_) say_hello();
    return config_.lockstep ? next_lockstep() : next_clock();
  }

  // Each report only when it changed: most instants change nothing the
  // simulator reads of the stack, and a report is a message per instant.
  void done(drivers::TimeNs now, drivers::TimeNs next_deadline, const drivers::StackReport& r) override {
    if (!reported_ || r.status != last_.status) {
      std_msgs::String status;
      status.data = r.status;
      status_pub_.publish(status);
      ++out_.status;
    }
    if (r.has_obstacles && (!reported_ || !same(r.obstacles, last_.obstacles))) {
      obstacles_pub_.publish(points_msg(r.obstacles, now, config_.base_frame));
      ++out_.obstacles;
    }
    if (r.has_objects && (!reported_ || !same(r.objects, last_.objects) || !same(r.target, last_.target) ||
                          !same(r.target_selected_at, last_.target_selected_at))) {
      objects_pub_.publish(objects_msg(r, config_.odom_frame));
      ++out_.objects;
    }
    last_ = r;
    reported_ = true;
    if (config_.lockstep) {
      ack_pub_.publish(counters_msg(detail::kAckLabels, {now, next_deadline, out_.cmd_vel, out_.servo, out_.status, out_.obstacles, out_.objects}));
    }
  }

 private:
  void advertise() {
    const RosTopics& t = config_.topics;
    cmd_pub_ = nh_->advertise<geometry_msgs::Twist>(t.cmd_vel, 1000);
    servo_pub_ = nh_->advertise<std_msgs::Float64MultiArray>(t.servo, 1000);
    ack_pub_ = nh_->advertise<std_msgs::Int64MultiArray>(t.ack, 1000);
    status_pub_ = nh_->advertise<std_msgs::String>(t.status, 1000);
    obstacles_pub_ = nh_->advertise<sensor_msgs::PointCloud2>(t.obstacles, 1000);
    objects_pub_ = nh_->advertise<visualization_msgs::MarkerArray>(t.objects, 1000);
  }

  template <class M, class F>
  void sub(const std::string& topic, F on) {
    subs_.push_back(nh_->subscribe<M>(topic, 100000, [this, on](const typename M::ConstPtr& m) {
      on(*m);
    }, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }

  void subscribe() {
    const RosTopics& t = config_.topics;
    sub<sensor_msgs::LaserScan>(t.scan, [this](const sensor_msgs::LaserScan& m) { inputs_.on_scan(m); ++in_.scans; });
    sub<sensor_msgs::JointState>(t.joint_states, [this](const sensor_msgs::JointState& m) { inputs_.on_joints(m); ++in_.joints; });
    if (needs_.stereo) {
      sub<stereo_msgs::DisparityImage>(t.disparity, [this](const stereo_msgs::DisparityImage& m) { inputs_.on_disparity(m); ++frame_parts_; });
      sub<sensor_msgs::CameraInfo>(t.camera_info, [this](const sensor_msgs::CameraInfo& m) { inputs_.on_info(m); ++frame_parts_; });
      sub<sensor_msgs::PointCloud2>(t.points, [this](const sensor_msgs::PointCloud2& m) { inputs_.on_cloud(m); ++frame_parts_; });
    }
    sub<nav_msgs::Odometry>(t.odom, [this](const nav_msgs::Odometry& m) { inputs_.on_odometry(m); ++in_.odometry; });
    if (needs_.desired) {
      sub<geometry_msgs::TwistStamped>(t.desired, [this](const geometry_msgs::TwistStamped& m) {
        desired_.push_back(from_msg(m, config_.topics.desired));
        ++in_.desired;
      });
    }
    sub<geometry_msgs::PoseStamped>(t.goal, [this](const geometry_msgs::PoseStamped& m) {
      goal_ = from_msg(m, config_.topics.goal);
      ++in_.goal;
    });
    // Without lockstep only the run's final message is read from it (end=1).
    sub<std_msgs::Int64MultiArray>(t.lockstep, [this](const std_msgs::Int64MultiArray& m) {
      lockstep_.push_back(counters_of(m, detail::kLockstepLabels, config_.topics.lockstep));
    });
    if (!config_.lockstep) {
      sub<rosgraph_msgs::Clock>(t.clock, [this](const rosgraph_msgs::Clock& m) { clocks_.push_back(from_ros_time(m.clock)); });
    }
  }

  // Our publishers must reach the simulator's subscriptions before the
  // first command (ROS drops what is published to nobody), and the simulator
  // waits for this hello before its first instant.
  // What this side reads, with the types it expects.
  std::vector<std::pair<std::string, std::string>> inputs() const {
    const RosTopics& t = config_.topics;
    std::vector<std::pair<std::string, std::string>> v = {
        detail::typed<sensor_msgs::LaserScan>(t.scan), detail::typed<sensor_msgs::JointState>(t.joint_states),
        detail::typed<nav_msgs::Odometry>(t.odom), detail::typed<geometry_msgs::PoseStamped>(t.goal),
        detail::typed<std_msgs::Int64MultiArray>(t.lockstep)};
    if (needs_.stereo) {
      v.push_back(detail::typed<stereo_msgs::DisparityImage>(t.disparity));
      v.push_back(detail::typed<sensor_msgs::CameraInfo>(t.camera_info));
      v.push_back(detail::typed<sensor_msgs::PointCloud2>(t.points));
    }
    if (needs_.desired) v.push_back(detail::typed<geometry_msgs::TwistStamped>(t.desired));
    if (!config_.lockstep) v.push_back(detail::typed<rosgraph_msgs::Clock>(t.clock));
    return v;
  }

  void check_types() const {
    const std::string bad = detail::type_mismatches(inputs());
    if (!bad.empty()) throw MessageError(bad.substr(0, bad.find(' ')), bad.substr(bad.find(' ') + 1));
  }

  void say_hello() {
    hello_sent_ = true;
    check_types();
    if (!config_.lockstep) return;
    const std::vector<std::pair<const ros::Publisher*, std::string>> needed = {
        {&ack_pub_, config_.topics.ack}, {&cmd_pub_, config_.topics.cmd_vel}, {&servo_pub_, config_.topics.servo},
        {&status_pub_, config_.topics.status}};
    for (const auto& [pub, topic] : needed) {
      detail::spin_until(&queue_, [p = pub] { return p->getNumSubscribers() > 0; }, config_.connect_timeout_s,
                         "the simulator subscribing to " + topic + " (is `nodsim run --ros` running, with the same topics?)");
    }
    ack_pub_.publish(counters_msg(detail::kAckLabels, {-1, 0, 0, 0, 0, 0, 0}));
  }

  std::optional<Instant> next_lockstep() {
    wait_or_stop([this] { return !lockstep_.empty(); }, "the simulator's next instant on " + config_.topics.lockstep);
    const std::vector<std::int64_t> l = lockstep_.front();
    if (l[7] != 0) return std::nullopt;  // the run is over
    const detail::InputCounts want{l[1], l[2], l[3], l[4], l[5], l[6]};
    wait_or_stop([&] { return counts().covers(want); },
                 "the sensor messages the simulator counted for t=" + std::to_string(drivers::ns_to_seconds(l[0])) + " s");
    lockstep_.pop_front();  // kept until here, for behind() to say what is missing
    return take_instant(l[0]);
  }

  std::optional<Instant> next_clock() {
    wait_or_stop([this] { return !clocks_.empty() || !lockstep_.empty(); }, "/clock from the simulator");
    for (const auto& l : lockstep_) {
      if (l[7] != 0) return std::nullopt;
    }
    lockstep_.clear();
    if (clocks_.empty()) return next_clock();
    const drivers::TimeNs t = clocks_.back();
    clocks_.clear();
    return take_instant(t);
  }

  Instant take_instant(drivers::TimeNs now) {
    Instant i;
    i.now_ns = now;
    i.goal = goal_;
    goal_.reset();
    i.desired = std::move(desired_);
    desired_.clear();
    now_ = now;
    return i;
  }

  // Which topics are behind the instant waited for, as " (SCAN: 10 of 11, ...)".
  std::string behind() const {
    if (lockstep_.empty()) return "";
    const auto& l = lockstep_.front();
    const detail::InputCounts c = counts();
    const RosTopics& t = config_.topics;
    const std::vector<std::tuple<std::string, std::int64_t, std::int64_t>> rows = {
        {t.scan, c.scans, l[1]}, {t.joint_states, c.joints, l[2]}, {t.disparity, c.frames, l[3]}, {t.odom, c.odometry, l[4]},
        {t.desired, c.desired, l[5]}, {t.goal, c.goal, l[6]}};
    std::string out;
    for (const auto& [topic, have, want] : rows) {
      if (have < want) out += (out.empty() ? "" : ", ") + topic + ": " + std::to_string(have) + " of " + std::to_string(want);
    }
    return out.empty() ? "" : " (behind: " + out + ")";
  }

  detail::InputCounts counts() const {
    detail::InputCounts c = in_;
    c.frames = frame_parts_ / 3;
    return c;
  }

  // A silent simulator (the driver's edge: wall time) stops the base, as a
  // robot's driver does when its host goes quiet, and says why.
  void wait_or_stop(const std::function<bool()>& ready, const std::string& what) {
    try {
      detail::spin_until(&queue_, ready, config_.timeout_s, what);
    } catch (const RosError& e) {
      cmd_pub_.publish(geometry_msgs::Twist());
      const std::string types = detail::type_mismatches(inputs());
      throw RosError(std::string(e.what()) + behind() + (types.empty() ? "" : " (" + types + ")") +
                     "; the base was commanded to stop (zero velocity on " + config_.topics.cmd_vel + ")");
    }
  }

  void send_velocity(const drivers::VelocityCommand& c) {
    cmd_pub_.publish(to_twist(c));
    ++out_.cmd_vel;
    count_command(now_, c);
  }
  void send_servo(const drivers::ServoCommand& c) {
    servo_pub_.publish(to_msg(c));
    ++out_.servo;
  }

  RosConfig config_;
  Needs needs_;
  detail::StackInputs inputs_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  ros::Publisher cmd_pub_, servo_pub_, ack_pub_, status_pub_, obstacles_pub_, objects_pub_;
  std::vector<ros::Subscriber> subs_;
  std::deque<std::vector<std::int64_t>> lockstep_;
  std::vector<drivers::TimeNs> clocks_;
  std::optional<drivers::Pose2D> goal_;
  std::vector<drivers::VelocityCommand> desired_;
  detail::InputCounts in_;
  std::int64_t frame_parts_ = 0;
  detail::AckCounts out_;
  drivers::TimeNs now_ = 0;
  bool hello_sent_ = false;
  drivers::StackReport last_;  // the last one published
  bool reported_ = false;
};

}  // namespace

std::unique_ptr<StackLink> make_ros_link(const RosConfig& config, StackLink::Needs needs) { return std::make_unique<RosLink>(config, needs); }

}  // namespace rosio
