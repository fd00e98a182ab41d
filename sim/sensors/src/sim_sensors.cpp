#include "sim/sim_sensors.h"

#include <stdexcept>

#include "drivers/message_queue.h"

namespace sim {
namespace {

constexpr std::size_t kScanQueue = 75;   // one second of 1-degree scans
constexpr std::size_t kFrameQueue = 4;

template <class T>
void push_bounded(std::deque<T>* queue, T item, std::size_t capacity, std::int64_t* dropped) {
  if (queue->size() == capacity) {
    queue->pop_front();
    ++*dropped;
  }
  queue->push_back(std::move(item));
}

}  // namespace

class SimSensors::Laser : public drivers::LaserDriver {
 public:
  explicit Laser(SimSensors* owner) : owner_(owner) {}
  bool next_scan(drivers::LaserScan* out) override { return drivers::pop_oldest(&owner_->scans_out_, out); }
  void send(const drivers::ServoCommand& command) override { owner_->lms_->command(command); }

 private:
  SimSensors* owner_;
};

class SimSensors::Stereo : public drivers::StereoDriver {
 public:
  explicit Stereo(SimSensors* owner) : owner_(owner) {}
  bool next_frame(drivers::StereoFrame* out) override { return drivers::pop_oldest(&owner_->frames_out_, out); }

 private:
  SimSensors* owner_;
};

class SimSensors::Base : public drivers::BaseDriver {
 public:
  explicit Base(SimSensors* owner) : owner_(owner) {}
  void send(const drivers::VelocityCommand& command) override {
    owner_->world_->set_velocity_command(command);
    // When it reached the base and what it asked, not its stamp: a command
    // that came over ROS is stamped on arrival (geometry_msgs/Twist has no stamp).
    owner_->command_hasher_.add(owner_->world_->time_ns());
    owner_->command_hasher_.add(command.linear_mps);
    owner_->command_hasher_.add(command.angular_radps);
    ++owner_->commands_;
  }
  drivers::Odometry odometry() const override { return owner_->published_; }
  const drivers::OdometryHistory& odometry_history() const override { return owner_->history_; }

 private:
  SimSensors* owner_;
};

SimSensors::SimSensors(World* world, const SensorsConfig& config, std::uint64_t run_seed, int threads)
    : world_(world), config_(config), threads_(std::max(1, threads)) {
  caster_ = std::make_unique<RayCaster>(*world, std::vector<std::string>{world->robot_body_name()});
  if (config.laser_enabled) {
    lms_ = std::make_unique<LmsScanner>(config.laser, *world, RandomStream(stream_seed(run_seed, "laser")));
    laser_driver_ = std::make_unique<Laser>(this);
  }
  if (config.stereo_enabled) {
    stereo_camera_ = std::make_unique<StereoCamera>(config.stereo, *world, RandomStream(stream_seed(run_seed, "stereo")));
    stereo_driver_ = std::make_unique<Stereo>(this);
  }
  odometry_ = std::make_unique<WheelOdometry>(config.odometry, *world, RandomStream(stream_seed(run_seed, "odometry")));
  published_ = odometry_->reading();
  history_.push(published_);
  base_driver_ = std::make_unique<Base>(this);
}

SimSensors::~SimSensors() = default;

void SimSensors::register_clients(Scheduler* scheduler, drivers::TimeNs physics_step_ns) {
  scheduler->add_periodic("sensors", physics_step_ns, world_->time_ns(), [this](const Tick&) { on_step(); });
  if (stereo_camera_) scheduler->add_periodic("stereo", config_.stereo.period_ns, world_->time_ns(), [this](const Tick&) { on_stereo(); });
  scheduler->add_periodic("odometry", config_.odometry.period_ns, world_->time_ns(), [this](const Tick&) { on_odometry(); });
}

drivers::LaserDriver& SimSensors::laser() {
  if (!laser_driver_) throw std::logic_error("SimSensors: the laser is disabled in this scenario");
  return *laser_driver_;
}

drivers::StereoDriver& SimSensors::stereo() {
  if (!stereo_driver_) throw std::logic_error("SimSensors: the stereo pair is disabled in this scenario");
  return *stereo_driver_;
}

drivers::BaseDriver& SimSensors::base() { return *base_driver_; }

void SimSensors::on_step() {
  if (synced_ns_ != world_->time_ns()) {
    caster_->sync(*world_);
    synced_ns_ = world_->time_ns();
  }
  odometry_->update(*world_);
  if (!lms_) return;
  lms_->update(*world_, *caster_);
  world_->set_robot_joint_position(config_.laser.tilt_joint, lms_->servo().pitch_rad());
  drivers::LaserScan scan;
  while (lms_->next_scan(&scan)) {
    hasher_.add(scan.stamp_ns);
    hasher_.add(scan.pitch_rad);
    for (float r : scan.ranges_m) hasher_.add(r);
    ++scans_;
    push_bounded(&scans_out_, std::move(scan), kScanQueue, &dropped_);
  }
}

void SimSensors::on_stereo() {
  if (synced_ns_ != world_->time_ns()) {
    caster_->sync(*world_);
    synced_ns_ = world_->time_ns();
  }
  drivers::StereoFrame frame = stereo_camera_->capture(*world_, *caster_, threads_);
  hasher_.add(frame.stamp_ns);
  for (float d : frame.disparity_px) hasher_.add(d);
  ++frames_;
  push_bounded(&frames_out_, std::move(frame), kFrameQueue, &dropped_);
}

void SimSensors::on_odometry() {
  published_ = odometry_->reading();
  history_.push(published_);  // what a hardware driver buffers from the serial link
  hasher_.add(published_.pose.x_m);
  hasher_.add(published_.pose.y_m);
  hasher_.add(published_.pose.yaw_rad);
}

}  // namespace sim
