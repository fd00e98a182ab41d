#include "sim/sensors_config.h"

#include <cmath>
#include <numbers>

namespace sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

drivers::TimeNs period_from_rate(const config::YamlNode& node, const std::string& key, drivers::TimeNs fallback) {
  const auto rate = node.optional(key);
  return rate ? drivers::seconds_to_ns(1.0 / rate->number(0.1, 1000.0, "Hz")) : fallback;
}

void load_laser(const config::YamlNode& n, SensorsConfig* out) {
  n.allow_only({"enabled", "link", "tilt_joint", "angular_resolution_deg", "max_range", "range_resolution", "min_range",
                "range_sigma", "range_bias", "dropout", "servo"});
  LmsConfig& c = out->laser;
  out->laser_enabled = n.boolean_or("enabled", true);
  c.link = n.string_or("link", c.link);
  c.tilt_joint = n.string_or("tilt_joint", c.tilt_joint);
  if (const auto r = n.optional("angular_resolution_deg")) {
    c.angular_resolution_deg = r->number(0.25, 1.0, "deg");
    if (c.angular_resolution_deg != 1.0 && c.angular_resolution_deg != 0.5 && c.angular_resolution_deg != 0.25) {
      r->fail("1, 0.5 or 0.25 (the LMS 2xx modes), got " + std::to_string(c.angular_resolution_deg));
    }
  }
  if (const auto r = n.optional("max_range")) {
    c.max_range_m = r->number(8.0, 80.0, "m");
    if (c.max_range_m != 8.0 && c.max_range_m != 32.0 && c.max_range_m != 80.0) r->fail("8, 32 or 80 m (the LMS 2xx modes)");
  }
  if (const auto r = n.optional("range_resolution")) {
    const std::string unit = r->string();
    if (unit != "mm" && unit != "cm") r->fail("mm or cm, got '" + unit + "'");
    c.range_resolution_m = unit == "mm" ? 0.001 : 0.01;
  }
  if (c.range_resolution_m == 0.001 && c.max_range_m == 80.0) {
    n.fail("range_resolution cm with max_range 80 (the LMS 2xx reports at most 32 m in mm mode)");
  }
  c.min_range_m = n.number_or("min_range", c.min_range_m, 0.0, 1.0, "m");
  c.range_sigma_m = n.number_or("range_sigma", c.range_sigma_m, 0.0, 1.0, "m");
  c.range_bias_m = n.number_or("range_bias", c.range_bias_m, -1.0, 1.0, "m");
  if (const auto d = n.optional("dropout")) {
    d->allow_only({"signal_full", "signal_none", "round_metal_exponent"});
    c.signal_full = d->number_or("signal_full", c.signal_full, 0.0, 1.0, "");
    c.signal_none = d->number_or("signal_none", c.signal_none, 0.0, 1.0, "");
    if (c.signal_none > c.signal_full) (*d)["signal_none"].fail("a value no larger than signal_full");
    c.round_metal_exponent = d->number_or("round_metal_exponent", c.round_metal_exponent, 0.0, 100.0, "");
  }
  if (const auto s = n.optional("servo")) {
    s->allow_only({"pitch_min_deg", "pitch_max_deg", "rate_deg_per_scan", "encoder_resolution_deg"});
    ServoConfig& v = c.servo;
    v.pitch_min_rad = s->number_or("pitch_min_deg", v.pitch_min_rad / kDeg, -60.0, 60.0, "deg") * kDeg;
    v.pitch_max_rad = s->number_or("pitch_max_deg", v.pitch_max_rad / kDeg, -60.0, 60.0, "deg") * kDeg;
    if (v.pitch_max_rad < v.pitch_min_rad) (*s)["pitch_max_deg"].fail("pitch_max_deg >= pitch_min_deg");
    v.rate_rad_per_scan = s->number_or("rate_deg_per_scan", v.rate_rad_per_scan / kDeg, 0.0, 30.0, "deg") * kDeg;
    v.encoder_resolution_rad = s->number_or("encoder_resolution_deg", v.encoder_resolution_rad / kDeg, 0.0, 5.0, "deg") * kDeg;
  }
}

void load_stereo(const config::YamlNode& n, SensorsConfig* out) {
  n.allow_only({"enabled", "left_link", "right_link", "width", "height", "hfov_deg", "rate_hz", "disparity_sigma_px",
                "subpixel_steps", "min_disparity_px", "max_disparity_px", "speckle_rate", "occlusion_tolerance"});
  StereoConfig& c = out->stereo;
  out->stereo_enabled = n.boolean_or("enabled", true);
  c.left_link = n.string_or("left_link", c.left_link);
  c.right_link = n.string_or("right_link", c.right_link);
  if (const auto w = n.optional("width")) c.width = static_cast<int>(w->integer(8, 4096));
  if (const auto h = n.optional("height")) c.height = static_cast<int>(h->integer(8, 4096));
  c.hfov_deg = n.number_or("hfov_deg", c.hfov_deg, 1.0, 160.0, "deg");
  c.period_ns = period_from_rate(n, "rate_hz", c.period_ns);
  c.disparity_sigma_px = n.number_or("disparity_sigma_px", c.disparity_sigma_px, 0.0, 20.0, "px");
  if (const auto s = n.optional("subpixel_steps")) c.subpixel_steps = static_cast<int>(s->integer(1, 256));
  c.min_disparity_px = n.number_or("min_disparity_px", c.min_disparity_px, 0.1, 1000.0, "px");
  c.max_disparity_px = n.number_or("max_disparity_px", c.max_disparity_px, 0.1, 1000.0, "px");
  if (c.max_disparity_px <= c.min_disparity_px) n["max_disparity_px"].fail("a value above min_disparity_px");
  c.speckle_rate = n.number_or("speckle_rate", c.speckle_rate, 0.0, 1.0, "");
  c.occlusion_tolerance_m = n.number_or("occlusion_tolerance", c.occlusion_tolerance_m, 0.0, 1.0, "m");
}

void load_odometry(const config::YamlNode& n, SensorsConfig* out) {
  n.allow_only({"slip_sigma", "slip_per_accel", "left_scale_error", "right_scale_error", "rate_hz"});
  OdometryConfig& c = out->odometry;
  c.slip_sigma = n.number_or("slip_sigma", c.slip_sigma, 0.0, 1.0, "");
  c.slip_per_accel = n.number_or("slip_per_accel", c.slip_per_accel, 0.0, 10.0, "per m/s^2");
  c.left_scale_error = n.number_or("left_scale_error", c.left_scale_error, -0.5, 0.5, "");
  c.right_scale_error = n.number_or("right_scale_error", c.right_scale_error, -0.5, 0.5, "");
  c.period_ns = period_from_rate(n, "rate_hz", c.period_ns);
}

}  // namespace

SensorsConfig load_sensors(const config::YamlNode& node) {
  node.allow_only({"laser", "stereo", "odometry"});
  SensorsConfig out;
  if (const auto n = node.optional("laser")) load_laser(*n, &out);
  if (const auto n = node.optional("stereo")) load_stereo(*n, &out);
  if (const auto n = node.optional("odometry")) load_odometry(*n, &out);
  return out;
}

}  // namespace sim
