#include "sim/stereo_camera.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sim {
namespace {

// Optical frame (z forward, x right, y down) in a camera link frame (x forward, y left, z up).
Eigen::Isometry3d optical_in_link() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1,  //
      -1, 0, 0,           //
      0, -1, 0;
  return t;
}

std::uint8_t channel(double c) { return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c, 0.0, 1.0))); }

}  // namespace

StereoCamera::StereoCamera(const StereoConfig& config, const World& world, RandomStream noise)
    : config_(config), noise_(noise) {
  if (config.width < 2 || config.height < 2 || !(config.hfov_deg > 0 && config.hfov_deg < 170)) {
    throw std::invalid_argument("StereoCamera: bad image size or field of view");
  }
  left_optical_in_base_ = world.robot_link_in_base(config.left_link) * optical_in_link();
  right_optical_in_base_ = world.robot_link_in_base(config.right_link) * optical_in_link();
  const Eigen::Vector3d offset = left_optical_in_base_.inverse() * right_optical_in_base_.translation();
  baseline_ = offset.norm();
  // A rectified pair: the right camera sits on the left one's +x axis, same orientation.
  if (baseline_ < 1e-3 || std::fabs(offset.x() - baseline_) > 1e-6 ||
      !left_optical_in_base_.linear().isApprox(right_optical_in_base_.linear(), 1e-9)) {
    throw std::invalid_argument("StereoCamera: '" + config.right_link + "' is not to the right of '" + config.left_link +
                                "' with the same orientation (expected a rectified pair)");
  }
  fx_ = (config.width / 2.0) / std::tan(config.hfov_deg * std::numbers::pi / 360.0);
  cx_ = (config.width - 1) / 2.0;
  cy_ = (config.height - 1) / 2.0;
  const auto w = static_cast<std::size_t>(config.width), h = static_cast<std::size_t>(config.height);
  directions_.resize(w * h);
  for (std::size_t v = 0; v < h; ++v) {
    for (std::size_t u = 0; u < w; ++u) {
      const Eigen::Vector3d d_opt((static_cast<double>(u) - cx_) / fx_, (static_cast<double>(v) - cy_) / fx_, 1.0);
      directions_[v * w + u] = d_opt.normalized();
    }
  }
}

drivers::StereoFrame StereoCamera::capture(const World& world, RayCaster& caster, int threads) {
  const Eigen::Isometry3d base = world.robot_state().pose;
  const Eigen::Isometry3d left = base * left_optical_in_base_;
  const Eigen::Isometry3d right = base * right_optical_in_base_;
  cast_left_pixels(left, caster, threads);
  cast_back_from_right(right, left_hits_, caster, threads);
  drivers::StereoFrame frame = empty_frame(world.time_ns());
  match(right.inverse() * left, left_hits_, &frame);
  return frame;
}

void StereoCamera::cast_left_pixels(const Eigen::Isometry3d& left, RayCaster& caster, int threads) {
  const auto w = static_cast<std::size_t>(config_.width), h = static_cast<std::size_t>(config_.height);
  const float max_range = static_cast<float>(fx_ * baseline_ / config_.min_disparity_px) * 1.5f;
  rays_.resize(w * h);
  left_hits_.resize(w * h);
  hits_.resize(w * h);
  const Eigen::Vector3f origin = left.translation().cast<float>();
  for (std::size_t i = 0; i < w * h; ++i) rays_[i] = {origin, (left.linear() * directions_[i]).cast<float>(), max_range};
  caster.cast(rays_, left_hits_, threads);
}

// Visibility from the right camera: cast back toward each point the left
// camera hit (rays_ still holds the left rays).
void StereoCamera::cast_back_from_right(const Eigen::Isometry3d& right, const std::vector<RayHit>& left_hits,
                                        RayCaster& caster, int threads) {
  const Eigen::Vector3f right_origin = right.translation().cast<float>();
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    const RayHit& hit = left_hits[i];
    if (!hit.hit()) {
      rays_[i] = {right_origin, Eigen::Vector3f::UnitZ(), 0.0f};
      continue;
    }
    const Eigen::Vector3f p = rays_[i].origin + rays_[i].direction * hit.range_m;
    const Eigen::Vector3f to_p = p - right_origin;
    const float distance = to_p.norm();
    rays_[i] = {right_origin, to_p / distance, std::max(0.0f, distance - static_cast<float>(config_.occlusion_tolerance_m))};
  }
  caster.cast(rays_, hits_, threads);
}

// A frame of this camera's size with no depth anywhere yet.
drivers::StereoFrame StereoCamera::empty_frame(drivers::TimeNs stamp_ns) const {
  const auto w = static_cast<std::size_t>(config_.width), h = static_cast<std::size_t>(config_.height);
  drivers::StereoFrame frame;
  frame.stamp_ns = stamp_ns;
  frame.width = static_cast<std::uint32_t>(w);
  frame.height = static_cast<std::uint32_t>(h);
  frame.fx = frame.fy = fx_;
  frame.cx = cx_;
  frame.cy = cy_;
  frame.baseline_m = baseline_;
  frame.disparity_px.assign(w * h, std::numeric_limits<float>::quiet_NaN());
  frame.cloud.stamp_ns = frame.stamp_ns;
  frame.cloud.frame = frame.frame;
  frame.cloud.width = frame.width;
  frame.cloud.height = frame.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  frame.cloud.points.assign(w * h, drivers::PointXYZRGB{nan, nan, nan, 0, 0, 0});
  return frame;
}

// Block matching's result per pixel: a disparity with noise, quantized to
// sub-pixel steps, where both cameras see the same textured point within
// the search range (hits_ holds the right camera's visibility casts).
void StereoCamera::match(const Eigen::Isometry3d& right_from_left, const std::vector<RayHit>& left_hits,
                         drivers::StereoFrame* frame) {
  const auto w = static_cast<std::size_t>(config_.width), h = static_cast<std::size_t>(config_.height);
  const double fb = fx_ * baseline_;
  const double step = 1.0 / config_.subpixel_steps;
  // Noise in pixel order, a fixed number of draws per pixel, after the
  // (parallel) casting: the same frame for any thread count.
  for (std::size_t v = 0; v < h; ++v) {
    for (std::size_t u = 0; u < w; ++u) {
      const std::size_t i = v * w + u;
      const RandomStream::NormalDraw gauss_draw = noise_.normal_draw();
      const double u_speckle = noise_.uniform();
      const double u_value = noise_.uniform();
      const RayHit& hit = left_hits[i];
      if (!hit.hit() || hit.material->textureless) continue;
      if (hits_[i].hit()) continue;  // the right camera sees something else first
      const Eigen::Vector3d d_opt((static_cast<double>(u) - cx_) / fx_, (static_cast<double>(v) - cy_) / fx_, 1.0);
      const double z = static_cast<double>(hit.range_m) / d_opt.norm();
      const Eigen::Vector3d p_left = d_opt * z;
      const Eigen::Vector3d p_right = right_from_left * p_left;
      const double u_right = fx_ * p_right.x() / p_right.z() + cx_;
      if (p_right.z() <= 0 || u_right < 0 || u_right > static_cast<double>(w - 1)) continue;  // outside the right image
      double d = fb / z + config_.disparity_sigma_px * RandomStream::box_muller(gauss_draw);
      if (u_speckle < config_.speckle_rate) {
        d = config_.min_disparity_px + u_value * (config_.max_disparity_px - config_.min_disparity_px);
      }
      d = std::round(d / step) * step;
      if (d < config_.min_disparity_px || d > config_.max_disparity_px) continue;
      const double z_measured = fb / d;
      frame->disparity_px[i] = static_cast<float>(d);
      const Eigen::Vector3d p = d_opt * z_measured;
      const auto& rgba = hit.material->rgba;
      frame->cloud.points[i] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                                channel(rgba[0]), channel(rgba[1]), channel(rgba[2])};
    }
  }
}

}  // namespace sim
