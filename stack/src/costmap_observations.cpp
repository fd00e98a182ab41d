#include "costmap_observations.h"

#include "nav/sensor_view.h"

namespace stack {

std::vector<nav::CostmapObservation> costmap_observations(const perception::Cloud& cloud,
                                                          const drivers::StereoFrame& frame,
                                                          const std::vector<perception::TimedScan>& scans,
                                                          const ViewpointStackConfig& config) {
  const Eigen::Vector3d laser_origin = config.laser.translation;
  nav::PlanarLaserView fan;
  fan.origin_base = laser_origin;
  if (scans.empty()) {
    fan.range_m = 0.0;  // no scan this cycle: the laser observed nothing
  } else {
    fan = nav::planar_laser_view(scans.back().scan, laser_origin);  // the stack holds the laser level
  }
  const Eigen::Isometry3d& optical = config.camera.optical_in_base;
  const nav::CameraView frustum = nav::camera_view(frame, optical, config.fusion.near_cut_m, config.fusion.far_cut_m);
  std::vector<nav::CostmapObservation> out(2);
  out[0].origin_base = laser_origin.cast<float>();
  out[0].view = nav::SensorView::planar_laser(fan);
  out[1].origin_base = optical.translation().cast<float>();
  out[1].view = nav::SensorView::camera(frustum);
  for (const auto& p : cloud) {
    out[perception::is_laser_point(p) ? 0 : 1].points_base.emplace_back(p.x, p.y, p.z);
  }
  return out;
}

}  // namespace stack
