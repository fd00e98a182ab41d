#include "stack/compute_model.h"

namespace stack {

ComputeModelConfig load_compute_model_config(const config::YamlNode& n) {
  n.allow_only({"enabled", "frame", "sor_per_kpoint", "icp_per_cloud", "detect", "control", "distributed", "workstation_speed", "network"});
  ComputeModelConfig c;
  c.enabled = n.boolean_or("enabled", true);
  c.frame_s = n.number_or("frame", c.frame_s, 0.0, 60.0, "s");
  c.sor_s_per_kpoint = n.number_or("sor_per_kpoint", c.sor_s_per_kpoint, 0.0, 10.0, "s");
  c.icp_s_per_cloud = n.number_or("icp_per_cloud", c.icp_s_per_cloud, 0.0, 60.0, "s");
  c.detect_s = n.number_or("detect", c.detect_s, 0.0, 60.0, "s");
  c.control_s = n.number_or("control", c.control_s, 0.0, 10.0, "s");
  c.distributed = n.boolean_or("distributed", false);
  c.workstation_speed = n.number_or("workstation_speed", c.workstation_speed, 0.01, 1000.0, "times the laptop");
  c.network_s = n.number_or("network", c.network_s, 0.0, 10.0, "s");
  return c;
}

drivers::TimeNs frame_job_ns(const ComputeModelConfig& c, std::size_t stereo_points, std::size_t past_clouds, bool sor) {
  double s = c.frame_s + c.icp_s_per_cloud * static_cast<double>(past_clouds) + c.detect_s;
  if (sor) s += c.sor_s_per_kpoint * static_cast<double>(stereo_points) / 1000.0;
  if (c.distributed) s = s / c.workstation_speed + c.network_s;
  return drivers::seconds_to_ns(s);
}

drivers::TimeNs control_job_ns(const ComputeModelConfig& c) { return drivers::seconds_to_ns(c.control_s); }

}  // namespace stack
