#include "sim/lms_scanner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sim {
namespace {

constexpr drivers::TimeNs kRevolutionNs = 13'320'000;  // one mirror revolution at 75 Hz

int interlace(double resolution_deg) { return static_cast<int>(std::lround(1.0 / resolution_deg)); }

// The pose a fraction f of the way from a to b; qa and qb are their
// rotations, converted once for all the beams between two steps.
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Eigen::Quaterniond& qa,
                              const Eigen::Quaterniond& qb, double f) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = a.translation() + f * (b.translation() - a.translation());
  out.linear() = qa.slerp(f, qb).toRotationMatrix();
  return out;
}

}  // namespace

int LmsConfig::beams() const { return static_cast<int>(std::lround(180.0 / angular_resolution_deg)) + 1; }

drivers::TimeNs LmsConfig::scan_period_ns() const { return interlace(angular_resolution_deg) * kRevolutionNs; }

drivers::TimeNs LmsConfig::beam_time_ns(int beam) const {
  // The mirror sweeps the 180 deg in half a revolution; finer modes
  // interlace: revolution k measures the beams with index = k (mod n).
  const int n = interlace(angular_resolution_deg);
  return (beam % n) * kRevolutionNs + (beam / n) * (kRevolutionNs / 360);
}

double lms_return_probability(const LmsConfig& c, const Material& m, double cos_incidence) {
  const double k = m.round_metal ? c.round_metal_exponent : 1.0;
  const double signal = m.reflectivity * std::pow(std::clamp(cos_incidence, 0.0, 1.0), k);
  if (c.signal_full <= c.signal_none) return signal >= c.signal_full ? 1.0 : 0.0;
  return std::clamp((signal - c.signal_none) / (c.signal_full - c.signal_none), 0.0, 1.0);
}

LmsScanner::LmsScanner(const LmsConfig& config, const World& world, RandomStream noise)
    : config_(config), servo_(config.servo), noise_(noise) {
  const RobotModel& robot = world.robot_model();
  const Articulation& a = *robot.articulation;
  const int j = a.joint_index(config.tilt_joint);
  if (j < 0 || a.joints[static_cast<std::size_t>(j)].type != JointType::kRevolute) {
    throw std::invalid_argument("LmsScanner: robot '" + robot.name + "' has no revolute joint '" + config.tilt_joint + "'");
  }
  joint_ = &a.joints[static_cast<std::size_t>(j)];
  if (a.links[static_cast<std::size_t>(joint_->child)].name != config.link) {
    throw std::invalid_argument("LmsScanner: joint '" + config.tilt_joint + "' does not carry link '" + config.link + "'");
  }
  joint_in_base_ = world.robot_link_in_base(a.links[static_cast<std::size_t>(joint_->parent)].name) * joint_->origin;
  config_.servo.scan_period_ns = config.scan_period_ns();
  servo_ = NoddingServo(config_.servo);
  // Each beam's yaw as start_scan lays the scan out, its cosine and sine
  // once (they were two of a beam's few transcendental calls).
  start_scan(0);
  for (int beam = 0; beam < config_.beams(); ++beam) {
    const double yaw = scan_.angle_min_rad + beam * scan_.angle_increment_rad;
    beam_directions_.emplace_back(std::cos(yaw), std::sin(yaw), 0.0);
  }
  scan_ = drivers::LaserScan{};
}

void LmsScanner::start_scan(drivers::TimeNs start_ns) {
  scan_ = drivers::LaserScan{};
  scan_.stamp_ns = start_ns;
  scan_.frame = config_.link;
  scan_.angle_min_rad = -std::numbers::pi / 2;
  scan_.angle_increment_rad = config_.angular_resolution_deg * std::numbers::pi / 180.0;
  scan_.time_increment_ns = kRevolutionNs / 360 / interlace(config_.angular_resolution_deg);
  scan_.scan_time_ns = config_.scan_period_ns();
  scan_.range_min_m = config_.min_range_m;
  scan_.range_max_m = config_.max_range_m;
  scan_.ranges_m.assign(static_cast<std::size_t>(config_.beams()), static_cast<float>(config_.max_range_m));
  next_beam_ = 0;
}

void LmsScanner::update(const World& world, RayCaster& caster) {
  const drivers::TimeNs now = world.time_ns();
  const Eigen::Isometry3d base = world.robot_state().pose;
  if (last_ns_ < 0) {  // first call: the first scan starts now
    last_ns_ = now;
    last_base_ = base;
    start_scan(now);
  }
  const drivers::TimeNs period = config_.scan_period_ns();
  const Eigen::Quaterniond q_last(last_base_.linear()), q_now(base.linear());
  while (true) {
    const drivers::TimeNs t = scan_.stamp_ns + config_.beam_time_ns(next_beam_);
    if (t > now) break;
    const double f = now > last_ns_ ? static_cast<double>(t - last_ns_) / static_cast<double>(now - last_ns_) : 1.0;
    cast_beam(next_beam_, t, interpolate(last_base_, base, q_last, q_now, std::clamp(f, 0.0, 1.0)), caster);
    if (++next_beam_ == config_.beams()) {
      done_.push_back(std::move(scan_));
      start_scan(done_.back().stamp_ns + period);
    }
  }
  servo_.advance_to(now);
  last_ns_ = now;
  last_base_ = base;
}

void LmsScanner::cast_beam(int beam, drivers::TimeNs t_ns, const Eigen::Isometry3d& base, RayCaster& caster) {
  servo_.advance_to(t_ns);
  // The encoder reading of the scan is taken with the centre beam.
  if (beam == config_.beams() / 2) scan_.pitch_rad = servo_.encoder_rad();
  const Eigen::Isometry3d laser = base * joint_in_base_ * joint_motion(*joint_, servo_.pitch_rad());
  const Eigen::Vector3d dir = laser.linear() * beam_directions_[static_cast<std::size_t>(beam)];
  // Fixed draws per beam: one beam's outcome never shifts another's noise
  // (the Gaussian's transform only where a return uses it).
  const double u_return = noise_.uniform();
  const RandomStream::NormalDraw gauss = noise_.normal_draw();
  const RayHit hit = caster.cast({laser.translation().cast<float>(), dir.cast<float>(), static_cast<float>(config_.max_range_m)});
  float& range = scan_.ranges_m[static_cast<std::size_t>(beam)];
  range = static_cast<float>(config_.max_range_m);
  if (!hit.hit()) return;
  const double cos_incidence = -static_cast<double>(hit.normal.dot(dir.cast<float>()));
  if (u_return >= lms_return_probability(config_, *hit.material, cos_incidence)) return;
  double r = static_cast<double>(hit.range_m) + config_.range_bias_m + config_.range_sigma_m * RandomStream::box_muller(gauss);
  r = std::round(r / config_.range_resolution_m) * config_.range_resolution_m;
  if (r >= config_.max_range_m) return;
  range = static_cast<float>(std::max(r, config_.min_range_m));
}

bool LmsScanner::next_scan(drivers::LaserScan* out) {
  if (done_.empty()) return false;
  *out = std::move(done_.front());
  done_.pop_front();
  return true;
}

}  // namespace sim
