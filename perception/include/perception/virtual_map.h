#pragma once
#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/laser_scan.h"
#include "drivers/pose2d.h"

namespace perception {

// The two kinds of virtual 2D map (first paper, sections 4.2 and 4.3).
enum class MapType {
  kObstacle,   // per direction the nearest point: what the robot may hit
  kStructure,  // per direction the farthest point: walls and large static structure
};

struct MapConfig {
  double aperture_rad = 6.283185307179586;   // Theta, up to 360 deg (rad)
  double resolution_rad = 0.017453292519943; // Delta theta_yaw, 1 deg (rad)
  double max_range_m = 8.0;                  // the obstacle map's dummy distance (m)
  int max_transformations = 500;             // section 4.4.2: a point older than this many may be forgotten (about 6.7 s at 75 Hz)
};

// One entry of a virtual map, kept in Cartesian and polar form (section 4.1).
struct MapPoint {
  double x_m = 0, y_m = 0, z_m = 0;  // in base_link; z keeps the height (2.5D)
  double d_m = 0;                    // horizontal distance from the base origin (m)
  double theta_rad = 0;              // direction (rad)
  int transformations = 0;           // pose shifts applied since it was measured
  bool dummy = true;                 // no measurement in this direction
};

// The pose shift between two map updates as equation (4) applies it: old
// base-frame coordinates map to new ones as x' = R(dtheta) x + (dx, dy).
struct PoseShift {
  double dx_m = 0, dy_m = 0, dtheta_rad = 0;
  bool is_zero() const { return dx_m == 0 && dy_m == 0 && dtheta_rad == 0; }
};
PoseShift pose_shift(const drivers::Pose2D& previous, const drivers::Pose2D& current);

// Equation (4) for many points, cos and sin of dtheta computed once. The
// rotation comes first and the shift is added last (c x - s y + dx): not
// drivers::apply's order (x + c x - s y), and the maps' bits depend on it.
class ShiftTransform {
 public:
  explicit ShiftTransform(const PoseShift& shift)
      : dx_m_(shift.dx_m), dy_m_(shift.dy_m), c_(std::cos(shift.dtheta_rad)), s_(std::sin(shift.dtheta_rad)) {}
  // An old base-frame point (x, y) in the new base frame (m).
  Eigen::Vector2d apply(double x_m, double y_m) const { return {c_ * x_m - s_ * y_m + dx_m_, s_ * x_m + c_ * y_m + dy_m_}; }

 private:
  double dx_m_, dy_m_;
  double c_, s_;  // std::cos and std::sin of dtheta
};

// An egocentric virtual map laid out like a laser scan: N = Theta / Delta
// theta directions, bin 0 at -Theta/2, each holding one point (section 4.1).
class VirtualMap {
 public:
  VirtualMap(MapType type, const MapConfig& config);

  // Section 4.4.1: moves every point by the pose shift (equation 4), counts
  // the transformation, and re-bins it (the more relevant point wins a
  // shared bin: nearer in an obstacle map, farther in a structure map).
  // Points that end farther than max_range_m are dropped: no scan of the
  // map's range could see them again. Emptied bins become dummies.
  void transform(const PoseShift& shift);
  // Section 4.4.2, as deviated (see ScanVisibility): a point transformed
  // more than max_transformations times becomes a dummy only if
  // `observed(point)` says the current scan could have re-observed it;
  // the others stay, however old, until a scan sees their place. Runs at
  // every scan, standing still too: a robot that stops to look must be
  // able to see a place free.
  template <class Observed>
  void expire(const Observed& observed) {
    for (std::size_t b = 0; b < points_.size(); ++b) {
      const MapPoint& p = points_[b];
      if (!p.dummy && p.transformations > config_.max_transformations && observed(p)) points_[b] = dummies_[b];
    }
  }
  // Section 4.4.3: the point (base_link) replaces its bin's point when it is
  // at most as far (obstacle map) or at least as far (structure map).
  void insert(const Eigen::Vector3d& p);
  // The same with the point's horizontal distance and direction already known
  // (both maps of one scan share them).
  void insert(const Eigen::Vector3d& p, double d_m, double theta_rad);
  void clear();  // every bin a dummy

  int bin_of(double theta_rad) const {  // -1 outside the aperture
    // atan2's results need no wrapping; std::remainder is a tenth of an update.
    return theta_rad >= -std::numbers::pi && theta_rad < std::numbers::pi ? bin_of_wrapped(theta_rad)
                                                                          : bin_of_wrapped(std::remainder(theta_rad, 2 * std::numbers::pi));
  }
  double bin_angle(int bin) const;     // centre direction of a bin (rad)
  const MapPoint& at(int bin) const { return points_[static_cast<std::size_t>(bin)]; }
  int size() const { return static_cast<int>(points_.size()); }
  int measured() const;  // bins holding a real point
  MapType type() const { return type_; }
  const MapConfig& config() const { return config_; }

  // The map as a laser scan (dummies read as max range or 0 as the paper's
  // dummies do), so that any 2D scan algorithm can consume it.
  drivers::LaserScan as_scan(drivers::TimeNs stamp_ns) const;

 private:
  MapPoint dummy(int bin) const;
  bool better(double d_new, double d_old) const {
    return type_ == MapType::kObstacle ? d_new <= d_old : d_new >= d_old;
  }
  int bin_of_wrapped(double t) const {  // t in [-pi, pi]
    if (!full_circle_ && (t < -half_aperture_rad_ || t >= half_aperture_rad_)) return -1;  // a narrower aperture ends
    // floor() by hand: without SSE4.1 std::floor is a library call, a
    // tenth of a transformation.
    const double v = (t + half_aperture_rad_) / config_.resolution_rad;
    int b = static_cast<int>(v);
    b -= v < b;
    const int n = size();
    if (full_circle_) {  // a full circle wraps
      if (b < 0) b += n;
      else if (b >= n) b -= n;
    }
    return b >= 0 && b < n ? b : -1;
  }

  MapType type_;
  MapConfig config_;
  double half_aperture_rad_;  // Theta / 2 (rad)
  bool full_circle_;          // Theta is 360 deg: directions wrap around
  std::vector<MapPoint> points_;
  std::vector<MapPoint> dummies_;  // per bin, computed once: transform() refills from it
  std::vector<MapPoint> scratch_;  // transform() re-bins into this, then swaps
};

}  // namespace perception
