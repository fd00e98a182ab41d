#include "rosio/sim_node.h"

#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>

#include <chrono>
#include <deque>
#include <thread>

#include "bag_writer.h"
#include "lockstep.h"
#include "ros_runtime.h"
#include "rosio/messages.h"

namespace rosio {

class SimNode::Impl {
 public:
  Impl(const RosConfig& config, Drivers drivers, Needs needs, std::function<drivers::Pose2D()> truth, const std::string& bag)
      : config_(config), drivers_(drivers), needs_(needs), truth_(std::move(truth)), bag_(bag) {
    detail::init_ros("nodsim_sim");
    nh_ = std::make_unique<ros::NodeHandle>();
    nh_->setCallbackQueue(&queue_);
    advertise();
    subscribe();
  }

  void set_goal(const drivers::Pose2D& g) { goal_ = g; }
  void set_desired(const drivers::VelocityCommand& d) { desired_.push_back(d); }

  void tick(drivers::TimeNs now) {
    if (!started_) start(now);
    const bool sent = publish_inputs(now);
    if (!config_.lockstep) {
      keep_pace(now);
      publish_clock(now);
      queue_.callAvailable();
      apply_commands(now);
      return;
    }
    if (!sent && now < next_deadline_ns_ && instants_ > 0) return;
    exchange(now);
  }

  void finish(drivers::TimeNs now) {
    if (started_) {
      // The stack is not waited for: it may be gone already (that is why we finish).
      const auto msg = counters_msg(detail::kLockstepLabels, lockstep_counts(now, true));
      lockstep_pub_.publish(msg);
      bag_.write(config_.topics.lockstep, now, msg);
    }
    bag_.close();
  }

  const drivers::StackReport& report() const { return report_; }

 private:
  template <class M>
  ros::Publisher advertise_one(const std::string& topic, bool latch = false) {
    return nh_->advertise<M>(topic, 1000, latch);
  }

  void advertise() {
    const RosTopics& t = config_.topics;
    clock_pub_ = advertise_one<rosgraph_msgs::Clock>(t.clock);
    scan_pub_ = advertise_one<sensor_msgs::LaserScan>(t.scan);
    joint_pub_ = advertise_one<sensor_msgs::JointState>(t.joint_states);
    disparity_pub_ = advertise_one<stereo_msgs::DisparityImage>(t.disparity);
    info_pub_ = advertise_one<sensor_msgs::CameraInfo>(t.camera_info);
    points_pub_ = advertise_one<sensor_msgs::PointCloud2>(t.points);
    odom_pub_ = advertise_one<nav_msgs::Odometry>(t.odom);
    tf_pub_ = advertise_one<tf2_msgs::TFMessage>(t.tf);
    truth_pub_ = advertise_one<nav_msgs::Odometry>(t.truth);
    // Latched, as a teleoperation node's last word: a subscriber that comes
    // late still gets the motion asked for.
    desired_pub_ = advertise_one<geometry_msgs::TwistStamped>(t.desired, true);
    goal_pub_ = advertise_one<geometry_msgs::PoseStamped>(t.goal, true);
    lockstep_pub_ = advertise_one<std_msgs::Int64MultiArray>(t.lockstep);
  }

  void subscribe() {
    const RosTopics& t = config_.topics;
    const auto hints = ros::TransportHints().tcpNoDelay();
    cmd_sub_ = nh_->subscribe<geometry_msgs::Twist>(t.cmd_vel, 10000, [this](const geometry_msgs::Twist::ConstPtr& m) {
      cmd_in_.push_back(*m);
      ++counts_in_.cmd_vel;
    }, ros::VoidConstPtr(), hints);
    subs_.push_back(nh_->subscribe<std_msgs::Float64MultiArray>(t.servo, 10000, [this](const std_msgs::Float64MultiArray::ConstPtr& m) {
      servo_in_.push_back(*m);
      ++counts_in_.servo;
    }, ros::VoidConstPtr(), hints));
    subs_.push_back(nh_->subscribe<std_msgs::Int64MultiArray>(t.ack, 10000, [this](const std_msgs::Int64MultiArray::ConstPtr& m) {
      acks_.push_back(counters_of(*m, detail::kAckLabels, config_.topics.ack));
      bag_.write(config_.topics.ack, last_now_, *m);
    }, ros::VoidConstPtr(), hints));
    subs_.push_back(nh_->subscribe<std_msgs::String>(t.status, 10000, [this](const std_msgs::String::ConstPtr& m) {
      report_.status = m->data;
      ++counts_in_.status;
      bag_.write(config_.topics.status, last_now_, *m);
    }, ros::VoidConstPtr(), hints));
    subs_.push_back(nh_->subscribe<sensor_msgs::PointCloud2>(t.obstacles, 10000, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      report_.has_obstacles = true;
      report_.obstacles = points_of(*m, config_.topics.obstacles);
      ++counts_in_.obstacles;
      bag_.write(config_.topics.obstacles, last_now_, *m);
    }, ros::VoidConstPtr(), hints));
    subs_.push_back(nh_->subscribe<visualization_msgs::MarkerArray>(t.objects, 10000, [this](const visualization_msgs::MarkerArray::ConstPtr& m) {
      report_.has_objects = true;
      read_objects(*m, &report_);
      ++counts_in_.objects;
      bag_.write(config_.topics.objects, last_now_, *m);
    }, ros::VoidConstPtr(), hints));
  }

  // The stack's subscriptions must be in place before anything is sent (ROS
  // drops what is published to nobody), and it says hello (an ack stamped
  // -1) once its own publishers are connected.
  void start(drivers::TimeNs now) {
    started_ = true;
    last_now_ = now;
    if (goal_) {
      const auto msg = pose_msg(*goal_, now, config_.odom_frame);
      goal_pub_.publish(msg);
      bag_.write(config_.topics.goal, now, msg);
      ++counts_out_.goal;
    }
    std::vector<std::pair<const ros::Publisher*, std::string>> needed = {
        {&lockstep_pub_, config_.topics.lockstep}, {&odom_pub_, config_.topics.odom}};
    if (drivers_.laser) {
      needed.push_back({&scan_pub_, config_.topics.scan});
      needed.push_back({&joint_pub_, config_.topics.joint_states});
    }
    if (needs_.stereo) {
      needed.push_back({&disparity_pub_, config_.topics.disparity});
      needed.push_back({&info_pub_, config_.topics.camera_info});
      needed.push_back({&points_pub_, config_.topics.points});
    }
    if (needs_.desired) needed.push_back({&desired_pub_, config_.topics.desired});
    if (goal_) needed.push_back({&goal_pub_, config_.topics.goal});
    for (const auto& [pub, topic] : needed) {
      try {
        detail::spin_until(&queue_, [p = pub] { return p->getNumSubscribers() > 0; }, config_.connect_timeout_s,
                           "a stack subscribing to " + topic + " (is `nodsim-stack` running, with the same topics?)");
      } catch (const RosError& e) {
        const std::string types = detail::type_mismatches(outputs_of_the_stack());
        throw RosError(std::string(e.what()) + (types.empty() ? "" : " (" + types + ")"));
      }
    }
    const std::string types = detail::type_mismatches(outputs_of_the_stack());
    if (!types.empty()) throw MessageError(types.substr(0, types.find(' ')), types.substr(types.find(' ') + 1));
    wall_start_ = std::chrono::steady_clock::now();
    if (!config_.lockstep) {
      // A stack on use_sim_time: there once it publishes commands; then the
      // simulator runs at its pace and takes commands as they come.
      detail::spin_until(&queue_, [this] { return cmd_sub_.getNumPublishers() > 0; }, config_.connect_timeout_s,
                         "a stack publishing on " + config_.topics.cmd_vel);
      wall_start_ = std::chrono::steady_clock::now();
      return;
    }
    detail::spin_until(&queue_, [this] { return !acks_.empty(); }, config_.connect_timeout_s, "the stack's hello on " + config_.topics.ack);
    if (acks_.front()[0] != -1) throw RosError(config_.topics.ack + ": expected the stack's hello (stamp -1) first");
    acks_.pop_front();
  }

  // What the simulator reads from the stack, with the types it expects.
  std::vector<std::pair<std::string, std::string>> outputs_of_the_stack() const {
    const RosTopics& t = config_.topics;
    return {detail::typed<geometry_msgs::Twist>(t.cmd_vel), detail::typed<std_msgs::Float64MultiArray>(t.servo),
            detail::typed<std_msgs::Int64MultiArray>(t.ack), detail::typed<std_msgs::String>(t.status),
            detail::typed<sensor_msgs::PointCloud2>(t.obstacles), detail::typed<visualization_msgs::MarkerArray>(t.objects)};
  }

  bool publish_inputs(drivers::TimeNs now) {
    last_now_ = now;
    bool sent = false;
    drivers::LaserScan scan;
    while (drivers_.laser && drivers_.laser->next_scan(&scan)) {
      const auto m = to_msg(scan);
      const auto j = pitch_msg(scan, config_.tilt_joint);
      scan_pub_.publish(m);
      joint_pub_.publish(j);
      bag_.write(config_.topics.scan, now, m);
      bag_.write(config_.topics.joint_states, now, j);
      ++counts_out_.scans;
      ++counts_out_.joints;
      sent = true;
    }
    drivers::StereoFrame frame;
    while (drivers_.stereo && drivers_.stereo->next_frame(&frame)) {
      const StereoMessages m = to_msgs(frame);
      disparity_pub_.publish(m.disparity);
      info_pub_.publish(m.info);
      points_pub_.publish(m.cloud);
      bag_.write(config_.topics.disparity, now, m.disparity);
      bag_.write(config_.topics.camera_info, now, m.info);
      bag_.write(config_.topics.points, now, m.cloud);
      ++counts_out_.frames;
      sent = true;
    }
    // Odometry and desired velocities are only stored by the stack until
    // its next control step (a deadline) or scan: they make no instant of
    // their own, and the counts of the next instant bring them along.
    publish_odometry(now);
    for (const auto& d : desired_) {
      const auto m = to_msg(d);
      desired_pub_.publish(m);
      bag_.write(config_.topics.desired, now, m);
      ++counts_out_.desired;
    }
    desired_.clear();
    return sent;
  }

  // Every reading the base published since the last tick, once.
  void publish_odometry(drivers::TimeNs now) {
    const drivers::OdometryHistory& h = drivers_.base->odometry_history();
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (h[i].stamp_ns <= last_odom_ns_) continue;
      const auto m = to_msg(h[i]);
      odom_pub_.publish(m);
      bag_.write(config_.topics.odom, now, m);
      last_odom_ns_ = h[i].stamp_ns;
      ++counts_out_.odometry;
      publish_tf_and_truth(m, now);
    }
  }

  void publish_tf_and_truth(const nav_msgs::Odometry& odom, drivers::TimeNs now) {
    tf2_msgs::TFMessage tf;
    tf.transforms.resize(1);
    auto& t = tf.transforms[0];
    t.header = odom.header;
    t.child_frame_id = odom.child_frame_id;
    t.transform.translation.x = odom.pose.pose.position.x;
    t.transform.translation.y = odom.pose.pose.position.y;
    t.transform.rotation = odom.pose.pose.orientation;
    tf_pub_.publish(tf);
    bag_.write(config_.topics.tf, now, tf);
    if (!truth_) return;
    drivers::Odometry truth;
    truth.stamp_ns = now;
    truth.frame = config_.world_frame;
    truth.child_frame = config_.base_frame;
    truth.pose = truth_();
    const auto m = to_msg(truth);
    truth_pub_.publish(m);
    bag_.write(config_.topics.truth, now, m);
  }

  // The wall clock at this edge only, to keep a free-running simulation
  // near real time for a stack that cannot wait for it.
  void keep_pace(drivers::TimeNs now) {
    if (config_.pace <= 0) return;
    const auto due = wall_start_ + std::chrono::duration<double>(drivers::ns_to_seconds(now) / config_.pace);
    std::this_thread::sleep_until(due);
  }

  void publish_clock(drivers::TimeNs now) {
    rosgraph_msgs::Clock c;
    c.clock = to_ros_time(now);
    clock_pub_.publish(c);
  }

  std::vector<std::int64_t> lockstep_counts(drivers::TimeNs now, bool end) const {
    const auto& c = counts_out_;
    return {now, c.scans, c.joints, c.frames, c.odometry, c.desired, c.goal, end ? 1 : 0};
  }

  // One lockstep instant: announce it, wait for the acknowledgement and
  // everything it counts, apply the commands.
  void exchange(drivers::TimeNs now) {
    publish_clock(now);
    const auto msg = counters_msg(detail::kLockstepLabels, lockstep_counts(now, false));
    lockstep_pub_.publish(msg);
    bag_.write(config_.topics.lockstep, now, msg);
    ++instants_;
    const std::string at = " for the instant t=" + std::to_string(drivers::ns_to_seconds(now)) + " s";
    detail::spin_until(&queue_, [this] { return !acks_.empty(); }, config_.timeout_s,
                       "the stack's acknowledgement on " + config_.topics.ack + at + " (has the stack process died?)");
    const std::vector<std::int64_t> ack = acks_.front();
    acks_.pop_front();
    if (ack[0] != now) throw RosError(config_.topics.ack + ": acknowledged t=" + std::to_string(ack[0]) + " ns, expected " + std::to_string(now));
    next_deadline_ns_ = ack[1];
    const detail::AckCounts want{ack[2], ack[3], ack[4], ack[5], ack[6]};
    detail::spin_until(&queue_, [&] { return counts_in_.covers(want); }, config_.timeout_s,
                       "the commands and reports the stack counted" + at);
    apply_commands(now);
  }

  void apply_commands(drivers::TimeNs now) {
    for (const auto& m : cmd_in_) {
      bag_.write(config_.topics.cmd_vel, now, m);
      drivers_.base->send(from_twist(m, now, config_.topics.cmd_vel));
    }
    cmd_in_.clear();
    for (const auto& m : servo_in_) {
      bag_.write(config_.topics.servo, now, m);
      if (drivers_.laser) drivers_.laser->send(from_msg(m, now, config_.topics.servo));
    }
    servo_in_.clear();
  }

  RosConfig config_;
  Drivers drivers_;
  Needs needs_;
  std::function<drivers::Pose2D()> truth_;
  detail::BagWriter bag_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  ros::Publisher clock_pub_, scan_pub_, joint_pub_, disparity_pub_, info_pub_, points_pub_, odom_pub_, tf_pub_, truth_pub_,
      desired_pub_, goal_pub_, lockstep_pub_;
  ros::Subscriber cmd_sub_;  // the stack's commands: free-running waits for its publisher
  std::vector<ros::Subscriber> subs_;
  std::optional<drivers::Pose2D> goal_;
  std::vector<drivers::VelocityCommand> desired_;
  detail::InputCounts counts_out_;
  detail::AckCounts counts_in_;
  std::deque<std::vector<std::int64_t>> acks_;
  std::vector<geometry_msgs::Twist> cmd_in_;
  std::vector<std_msgs::Float64MultiArray> servo_in_;
  drivers::StackReport report_;
  drivers::TimeNs last_odom_ns_ = -1;
  drivers::TimeNs next_deadline_ns_ = 0;
  drivers::TimeNs last_now_ = 0;
  std::int64_t instants_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point wall_start_;
};

SimNode::SimNode(const RosConfig& config, Drivers drivers, Needs needs, std::function<drivers::Pose2D()> truth, const std::string& bag)
    : impl_(std::make_unique<Impl>(config, drivers, needs, std::move(truth), bag)) {}
SimNode::~SimNode() = default;
void SimNode::set_goal(const drivers::Pose2D& goal_odom) { impl_->set_goal(goal_odom); }
void SimNode::set_desired(const drivers::VelocityCommand& desired) { impl_->set_desired(desired); }
void SimNode::tick(drivers::TimeNs now_ns) { impl_->tick(now_ns); }
void SimNode::finish(drivers::TimeNs now_ns) { impl_->finish(now_ns); }
const drivers::StackReport& SimNode::report() const { return impl_->report(); }

}  // namespace rosio
