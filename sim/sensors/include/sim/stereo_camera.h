#pragma once
#include <Eigen/Geometry>
#include <string>

#include "drivers/stereo_frame.h"
#include "sim/random_stream.h"
#include "sim/ray_caster.h"
#include "sim/stereo_geometry.h"
#include "sim/world.h"

namespace sim {

// A rectified stereo pair with block matching (second paper, section 3:
// two webcams 12 cm apart, a narrow field of view, sparse and noisy depth).
// The geometry (links, image size, field of view) is StereoGeometry's.
struct StereoConfig : StereoGeometry {
  drivers::TimeNs period_ns = 200'000'000;  // 5 Hz
  double disparity_sigma_px = 0.3;          // matching noise (pixels)
  int subpixel_steps = 16;                  // disparities come in 1/16 px steps
  double min_disparity_px = 2.0;            // matcher's search range (pixels)
  double max_disparity_px = 128.0;
  double speckle_rate = 0.005;              // fraction of pixels with a random wrong disparity
  double occlusion_tolerance_m = 0.01;      // a right-camera hit this much short of the point occludes it
};

// Depth by ray casting each left pixel, with a visibility check from the right
// camera (block matching fails where the right camera cannot see the point),
// noise in the disparity domain so depth error grows as z^2 / (f b), no depth
// on textureless materials or outside the disparity range, and speckles.
class StereoCamera {
 public:
  StereoCamera(const StereoConfig& config, const World& world, RandomStream noise);

  // Renders a frame of `world` as it is now; `caster` must be synced to it.
  drivers::StereoFrame capture(const World& world, RayCaster& caster, int threads);

  double fx() const { return fx_; }
  double baseline_m() const { return baseline_; }
  const StereoConfig& config() const { return config_; }

 private:
  void cast_left_pixels(const Eigen::Isometry3d& left, RayCaster& caster, int threads);  // into left_hits_
  void cast_back_from_right(const Eigen::Isometry3d& right, const std::vector<RayHit>& left_hits, RayCaster& caster,
                            int threads);
  drivers::StereoFrame empty_frame(drivers::TimeNs stamp_ns) const;
  void match(const Eigen::Isometry3d& right_from_left, const std::vector<RayHit>& left_hits, drivers::StereoFrame* frame);

  StereoConfig config_;
  RandomStream noise_;
  double fx_ = 0, cx_ = 0, cy_ = 0, baseline_ = 0;
  Eigen::Isometry3d left_optical_in_base_;   // optical frame: z forward, x right, y down
  Eigen::Isometry3d right_optical_in_base_;
  std::vector<Eigen::Vector3d> directions_;  // per pixel, unit, in the optical frame (fixed by the intrinsics)
  std::vector<Ray> rays_;                    // scratch, reused between frames
  std::vector<RayHit> left_hits_;            // what each left pixel sees
  std::vector<RayHit> hits_;                 // the right camera's visibility casts
};

}  // namespace sim
