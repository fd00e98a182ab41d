#include "stack/reactive_stack.h"

#include <algorithm>

#include "nav/braking.h"

namespace stack {
namespace {

// The behaviours' reaction time: an obstacle is measured within one scan, seen
// by the next control step and its command takes effect after the latency.
nav::ReactiveConfig with_reaction_time(nav::ReactiveConfig reactive, const ReactiveStackConfig& c) {
  reactive.reaction_s = c.aoi.scan_period_s + drivers::ns_to_seconds(c.control_period_ns + c.latency_ns);
  return reactive;
}

}  // namespace

ReactiveStackConfig load_reactive_stack_config(const config::YamlNode& n) {
  n.allow_only({"perception", "virtual_maps", "reactive", "area_of_interest", "control_rate_hz", "latency"});
  ReactiveStackConfig c;
  if (const auto p = n.optional("perception")) {
    const std::string mode = p->string();
    if (mode != "3d" && mode != "2d") p->fail("3d (the nodding scanner) or 2d (held level), got '" + mode + "'");
    c.three_d = mode == "3d";
  }
  if (const auto m = n.optional("virtual_maps")) c.maps = perception::load_virtual_maps_config(*m);
  if (const auto r = n.optional("reactive")) c.reactive = nav::load_reactive_config(*r);
  if (const auto a = n.optional("area_of_interest")) c.aoi = nav::load_aoi_config(*a);
  if (const auto r = n.optional("control_rate_hz")) c.control_period_ns = drivers::seconds_to_ns(1.0 / r->number(1.0, 1000.0, "Hz"));
  if (const auto l = n.optional("latency")) c.latency_ns = drivers::seconds_to_ns(l->number(0.0, 5.0, "s"));
  return c;
}

ReactiveStack::ReactiveStack(const ReactiveStackConfig& config, drivers::LaserDriver* laser, drivers::BaseDriver* base)
    : config_(config), laser_(laser), base_(base), maps_(config.maps), reactive_(with_reaction_time(config.reactive, config)) {}

double ReactiveStack::speed_limit_mps(double desired_mps) const {
  if (!config_.three_d) return desired_mps;
  return std::min(desired_mps, nav::look_ahead_speed_cap(reactive_.config(), config_.aoi, desired_mps));
}

drivers::TimeNs ReactiveStack::next_deadline_ns() const {
  drivers::TimeNs t = std::min(next_control_ns_, next_aoi_ns_);
  if (!pending_.empty()) t = std::min(t, pending_.front().first);
  return t;
}

void ReactiveStack::tick(drivers::TimeNs now) {
  drivers::LaserScan scan;
  // Each scan with the odometry pose at its centre beam, interpolated in the
  // base's recent readings: the latest reading would repeat for a third of
  // the 75 Hz scans (odometry comes at 50 Hz) and give them no pose shift.
  while (laser_->next_scan(&scan)) {
    maps_.update(scan, drivers::pose_at(base_->odometry_history(), drivers::scan_middle_ns(scan)));
  }
  if (now >= next_aoi_ns_) {
    laser_->send(config_.three_d ? nav::area_of_interest(config_.aoi, base_->odometry().linear_mps) : nav::horizontal_scanner());
    next_aoi_ns_ = now + config_.aoi_period_ns;
  }
  if (now >= next_control_ns_) {
    drivers::VelocityCommand desired = desired_;
    desired.linear_mps = speed_limit_mps(desired.linear_mps);
    drivers::VelocityCommand cmd = reactive_.step(maps_.obstacles(), desired, base_->odometry(), now);
    cmd.stamp_ns = now;
    pending_.emplace_back(now + config_.latency_ns, cmd);
    next_control_ns_ = now + config_.control_period_ns;
  }
  // A slow stack's commands reach the base late, as on the robot.
  while (!pending_.empty() && pending_.front().first <= now) {
    last_ = pending_.front().second;
    base_->send(last_);
    pending_.pop_front();
  }
}

}  // namespace stack
