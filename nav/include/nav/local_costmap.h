#pragma once
// Rolling-window local costmap: the "short-term memory local map" of the
// second paper ("A Viewpoint Planning and Navigation Algorithm for Mobile
// Robots using Depth Images", section 4 and Table 1), built the way ROS
// costmap_2d builds it (obstacle layer + inflation layer), with one grid per
// height layer of the robot.
//
// Section 4: "the 3D objects are projected on the ground plane only if a part
// of the robot collides with the obstacle" and "different rules may be
// defined by identifying different layers and footprints for the robot
// height". So each FootprintLayer is a height band [min, max) of base_link z
// with the robot's outline in that band; a point marks only the grid of the
// layer its height falls in, and a pose collides only where a layer's
// footprint covers a lethal cell of that same layer. The base of the robot
// may thus pass under a shelf that only its upper parts would hit.
//
// Per update (costmap_2d's order): re-centre the window on the robot
// (whole-cell shifts, the data kept: the grid is fixed in odom), forget the
// cells older than the observation persistence that some sensor observes now,
// clear by 2D ray tracing (Bresenham, costmap_2d's raytraceFreespace) from
// each sensor's origin to every point of its observation, cutting rays at
// raytrace_range and at the window, mark the cells of the points within
// obstacle_range with the stamp, clear the cells under the robot's own
// footprint (costmap_2d's footprint_clearing_enabled), inflate.
//
// An update takes one observation per sensor: its points in base_link, its
// origin (where the rays start) and its view model (nav/sensor_view.h: a
// planar laser, a camera frustum, or "everything"). The single-cloud update()
// is one observation that sees everything: the behaviour before views existed.
//
// Differences from costmap_2d, on purpose:
// - Persistence is per cell (the time it was last marked), not per stored
//   observation: a ray through a cell clears it at once, an unobserved cell
//   is forgotten observation_persistence after it was last seen.
// - ... and only where some sensor of the update observes the cell now, at
//   the heights that marked it (each cell of each layer stores the height
//   range of its marking points). A cell outside every sensor's current view
//   keeps its mark for as long as it stays in the window: a box below the
//   laser plane that has left the camera's view is not forgotten after 5 s
//   (issue 13, item 3). Paper 2's Table 1 gives the 5 s for what the sensors
//   see; it says nothing of what they cannot.
// - Rays clear in 3D: a ray clears a cell of a layer only where it passes at
//   a height within that cell's marked range (its heights over the cell,
//   +- clearing_height_tolerance, default 0, and 1 mm for rounding): a level
//   laser ray under a table top leaves the top, a camera ray through the
//   space where a box was clears it, and a ray grazing over a box's top
//   leaves the box. As in the planar case only points in a band have rays,
//   and a ray clears only its point's band (and a laser point's the bands
//   below, which it marked): the height test only takes clearing away, so
//   the map keeps at least what the planar costmap kept. (Tried: rays to the
//   floor and the ceiling, and rays clearing every layer they pass; with
//   the accumulated cloud's points from past poses and rays grazing box
//   corners, they opened a closed ring of boxes.) Rays are deduplicated by
//   end cell and 64 height bins of one resolution. The "everything" view keeps the planar clearing: a ray of a
//   point in a band clears that band's cells at any height.
// - A planar laser's point marks its band and every band below it (the laser
//   sees one height; what is under its return is not observed, so the base
//   must not drive under it on the laser's word alone): a laser-only obstacle
//   is checked against the chassis outline, not only the mast's. Those lower
//   marks store the range [band min, point height], so the laser's own plane
//   observes and clears them again.
// - Inflation is per layer, with that layer's inscribed radius (Nav2's
//   InflationLayer formula); the combined cost is the maximum over layers.
// - Unknown space is free (costmap_2d's track_unknown_space: false); a query
//   outside the window returns kCostNoInformation, but a footprint there
//   covers nothing lethal.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "nav/sensor_view.h"

namespace nav {

// Cell costs, with costmap_2d's values.
inline constexpr std::uint8_t kCostFree = 0;
inline constexpr std::uint8_t kCostInscribed = 253;  // the layer's inscribed circle overlaps an obstacle
inline constexpr std::uint8_t kCostLethal = 254;     // an obstacle in the cell
inline constexpr std::uint8_t kCostNoInformation = 255;

// One height band of the robot and its outline in that band.
struct FootprintLayer {
  double min_height_m = 0.0;               // points with base_link z >= this belong to the band (m)
  double max_height_m = 0.0;               // ... and z < this (m)
  std::vector<Eigen::Vector2d> footprint;  // outline polygon in base_link, either winding, containing the origin (m)
};

// The Pioneer 3-DX of this project: the base (0.03-0.26 m, the deck and
// wheels) and the upper part (0.26-0.60 m: laser head, mast, stereo bar).
std::vector<FootprintLayer> pioneer_footprint_layers();

struct LocalCostmapConfig {
  double width_m = 6.0;                    // window size along odom x (m), Table 1
  double height_m = 6.0;                   // window size along odom y (m), Table 1
  double resolution_m = 0.05;              // cell side (m), Table 1
  double obstacle_range_m = 5.0;           // points farther (3D) from the sensor origin do not mark (m), Table 1
  double raytrace_range_m = 5.0;           // clearing rays are cut at this planar length (m), Table 1
  double observation_persistence_s = 5.0;  // a cell not re-marked for longer is forgotten (s), Table 1
  double update_period_s = 0.2;            // the caller updates at this period, 5 Hz (s), Table 1; see update_due()
  double inflation_radius_m = 0.24;        // costs fall to 0 beyond this distance from an obstacle (m), Table 1
  double cost_scaling_factor = 10.0;       // exponential decay rate beyond the inscribed radius (1/m), costmap_2d default
  bool footprint_clearing = true;          // clear the cells under the robot's footprint at each update
  double clearing_height_tolerance_m = 0.0;  // a ray clears a mark where its heights over the cell come within this of
                                             // the mark's heights (m); 0: only through them (a ray grazing a top keeps it)
  double view_height_tolerance_m = 0.05;     // a view observes a mark within this of the mark's heights (m), one resolution
  std::vector<FootprintLayer> layers = pioneer_footprint_layers();  // height bands, at least one
};

// Reads a `local_costmap:` mapping; every field optional, unknown keys and
// values out of range rejected with file:line. Keys are the field names
// without the unit suffix (width, resolution, observation_persistence, ...);
// `layers` is a sequence of {min_height, max_height, footprint: [[x, y], ...]}
// and replaces the default layers as a whole.
LocalCostmapConfig load_local_costmap_config(const config::YamlNode& node);

// One sensor's contribution to an update.
struct CostmapObservation {
  std::vector<Eigen::Vector3f> points_base;                  // the sensor's points in base_link (m)
  Eigen::Vector3f origin_base = Eigen::Vector3f::Zero();     // where its rays start, base_link (m)
  SensorView view;                                           // what it observes now; default: everything
};

class LocalCostmap {
 public:
  // Throws std::invalid_argument on an inconsistent config (no layers, an
  // empty or inverted band, a footprint with < 3 vertices or not containing
  // the base_link origin, non-positive sizes).
  explicit LocalCostmap(LocalCostmapConfig config = {});

  // One update from the observations of all sensors at one time: every
  // observation's rays clear before any marks (costmap_2d's order), each
  // view decides what its sensor observes for the persistence. No
  // observations: nothing is observed, nothing forgotten.
  void update(const std::vector<CostmapObservation>& observations, const drivers::Pose2D& odom_pose,
              drivers::TimeNs stamp_ns);
  // One cloud that sees everything (the behaviour before views): the cloud in
  // base_link, the sensor origin in base_link, the robot's odometry pose and
  // the time of the cloud.
  void update(const std::vector<Eigen::Vector3f>& points_base, const Eigen::Vector3f& sensor_origin_base,
              const drivers::Pose2D& odom_pose, drivers::TimeNs stamp_ns);
  // True when update_period has passed since the last update (or there was none).
  bool update_due(drivers::TimeNs now_ns) const;
  // Moves the window so that the robot is in its centre cell, keeping the
  // cells that stay inside; update() does this itself.
  void recenter(const drivers::Pose2D& odom_pose);
  void clear();  // forgets every obstacle

  // Costs at an odom-frame point; kCostNoInformation outside the window.
  std::uint8_t cost_at(double x_m, double y_m) const;  // maximum over layers
  std::uint8_t layer_cost_at(std::size_t layer, double x_m, double y_m) const;

  // True when any layer's footprint, placed at `pose` (odom), overlaps a
  // lethal cell of that layer. "Overlaps" is exact for the cell squares: the
  // cell's centre is inside the polygon or an edge of the polygon crosses the
  // cell. Poses far from (or deep inside) obstacles are decided from the
  // distance transform without touching the polygon.
  bool footprint_in_collision(const drivers::Pose2D& pose) const { return footprint_in_collision(pose, 0.0); }
  bool layer_footprint_in_collision(std::size_t layer, const drivers::Pose2D& pose) const {
    return layer_footprint_in_collision(layer, pose, 0.0);
  }
  // The same with every footprint grown outward by padding_m (mitred
  // corners), for a safety margin (costmap_2d's footprint_padding).
  bool footprint_in_collision(const drivers::Pose2D& pose, double padding_m) const;
  bool layer_footprint_in_collision(std::size_t layer, const drivers::Pose2D& pose, double padding_m) const;

  // Geometry. Cell (ix, iy) covers [origin_x + ix res, origin_x + (ix+1) res)
  // x [origin_y + iy res, ...); grids are row-major, index = iy * size_x + ix.
  int size_x() const { return size_x_; }
  int size_y() const { return size_y_; }
  double resolution_m() const { return config_.resolution_m; }
  double origin_x_m() const;  // odom x of the window's lower-left corner (m)
  double origin_y_m() const;  // odom y of the window's lower-left corner (m)
  bool world_to_cell(double x_m, double y_m, int* ix, int* iy) const {  // false outside the window; inline: per point
    const double gx = std::floor(x_m / config_.resolution_m) - static_cast<double>(origin_cx_);
    const double gy = std::floor(y_m / config_.resolution_m) - static_cast<double>(origin_cy_);
    if (!(gx >= 0.0 && gy >= 0.0 && gx < size_x_ && gy < size_y_)) return false;
    *ix = static_cast<int>(gx);
    *iy = static_cast<int>(gy);
    return true;
  }
  Eigen::Vector2d cell_center(int ix, int iy) const;                   // odom (m)
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(size_x_) + static_cast<std::size_t>(ix);
  }

  // Layers and rendering.
  std::size_t layer_count() const { return layers_.size(); }
  const FootprintLayer& layer(std::size_t layer) const { return config_.layers.at(layer); }
  double inscribed_radius_m(std::size_t layer) const { return layers_.at(layer).inscribed_m; }
  double circumscribed_radius_m(std::size_t layer) const { return layers_.at(layer).circumscribed_m; }
  std::uint8_t cost(std::size_t layer, int ix, int iy) const { return layers_.at(layer).cost[index(ix, iy)]; }
  std::uint8_t combined_cost(int ix, int iy) const { return combined_[index(ix, iy)]; }
  const std::vector<std::uint8_t>& layer_costs(std::size_t layer) const { return layers_.at(layer).cost; }
  const std::vector<std::uint8_t>& combined_costs() const { return combined_; }
  // Distance from the cell's centre to the nearest lethal cell centre of the
  // layer (m); 1e6 when the layer has none.
  double obstacle_distance_m(std::size_t layer, int ix, int iy) const;
  // When the cell was last marked; kNever when it is not an obstacle.
  drivers::TimeNs last_seen_ns(std::size_t layer, int ix, int iy) const { return layers_.at(layer).last_seen[index(ix, iy)]; }
  // The base_link heights of the points that marked the cell at its last
  // update of marks (m); meaningless where the cell is not an obstacle.
  std::pair<float, float> marked_heights_m(std::size_t layer, int ix, int iy) const {
    const Layer& l = layers_.at(layer);
    return {l.z_lo[index(ix, iy)], l.z_hi[index(ix, iy)]};
  }
  drivers::TimeNs last_update_ns() const { return last_update_ns_; }
  const LocalCostmapConfig& config() const { return config_; }

  static constexpr drivers::TimeNs kNever = std::numeric_limits<drivers::TimeNs>::min();
  static constexpr int kRayHeightBins = 64;         // per end cell, one resolution each
  static constexpr double kRayHeightBinsFrom_m = -0.4;  // the lowest bin's lower edge (m, base_link)

 private:
  struct Layer {
    std::vector<drivers::TimeNs> last_seen;  // mark stamp per cell; kNever = free
    std::vector<float> z_lo, z_hi;           // heights of the marking points per cell (m, base_link)
    std::vector<std::uint8_t> cost;          // inflated cost per cell
    std::vector<float> dist2_cells;          // squared distance to the nearest lethal cell centre (cells^2)
    std::vector<std::uint8_t> cost_by_dist2; // inflation cost by integer squared cell distance
    std::vector<std::uint8_t> ray_end;       // scratch: 1 where a ray of this update ends
    std::vector<std::int32_t> ray_ends;      // scratch: the ray end cells, in first-seen order
    double inscribed_m = 0.0;
    double circumscribed_m = 0.0;
    double miter_factor = 1.0;  // a padded vertex moves at most this times the padding
    std::vector<Eigen::Vector2d> miter;  // per footprint vertex: its offset for a padding of 1 m
  };

  // One observation, borrowed: the wrapper's cloud is not copied.
  struct ObservationRef {
    const Eigen::Vector3f* points = nullptr;
    std::size_t count = 0;
    Eigen::Vector3f origin_base = Eigen::Vector3f::Zero();
    const SensorView* view = nullptr;
  };
  // A clearing ray of a viewed observation: its end cell and height there.
  struct HeightRay {
    std::int32_t end_cell = 0;
    float end_z = 0.0f;  // (m, base_link)
    Eigen::Vector2d end_xy = Eigen::Vector2d::Zero();  // odom, after the cuts (m)
    std::uint32_t layers = 0;  // bit per layer it may clear (the first 32)
  };
  // A deferred mark: the cell of a layer and the heights of its point.
  struct Mark {
    std::uint32_t layer = 0;
    std::int32_t cell = 0;
    float z_lo = 0.0f;
    float z_hi = 0.0f;
  };

  void update_from(const ObservationRef* observations, std::size_t count, const drivers::Pose2D& odom_pose,
                   drivers::TimeNs stamp_ns);
  void shift_to(std::int64_t origin_cx, std::int64_t origin_cy);
  // Forgets the marks older than keep_after that some view observes now.
  void forget_observed(const ObservationRef* observations, std::size_t count, const drivers::Pose2D& odom_pose,
                       drivers::TimeNs keep_after);
  void recompute_costs();
  void inflate(Layer* layer);
  // An "everything" cloud's marks (into marks_) and its rays' end cells
  // (into each layer's ray_ends), then its planar clearing; the sensor's cell
  // into origin_ix, origin_iy when it is inside the window (else no rays).
  struct RayStart;  // local_costmap_update.cpp
  RayStart ray_start(const ObservationRef& obs, const drivers::CachedPose2D& base_in_odom) const;
  void mark_and_clear_planar(const ObservationRef& obs, const drivers::Pose2D& odom_pose);
  // A viewed observation's marks (into marks_; a laser's also into the
  // bands below) and its height-aware clearing.
  void mark_and_clear_viewed(const ObservationRef& obs, const drivers::Pose2D& odom_pose);
  // The marks of a point at height z in `cell`: its band, and for a laser
  // point the bands below it too.
  void mark_point(std::int32_t cell, float z, bool laser);
  // Bresenham from the sensor's cell (x0, y0) to the ray's end cell, clearing
  // the marks of every layer the ray passes within their heights.
  void clear_height_ray(const Eigen::Vector2d& origin, float origin_z, int x0, int y0, const HeightRay& ray);
  void clear_ray(Layer* layer, int x0, int y0, int x1, int y1);
  bool polygon_hits_lethal(const Layer& layer, const Eigen::Vector2d* polygon, std::size_t n) const;
  int quick_collision_test(const Layer& layer, std::ptrdiff_t cell, double padding_m) const;
  bool exact_collision_test(std::size_t layer, const drivers::Pose2D& pose, double padding_m) const;
  std::ptrdiff_t cell_of(double x_m, double y_m) const;  // index, or -1 outside
  static constexpr double kEdgeEps = 1e-9;  // a footprint edge on a cell border does not cover the cell (m)
  void clear_footprint(Layer* layer, const FootprintLayer& band, const drivers::Pose2D& pose);

  LocalCostmapConfig config_;
  int size_x_ = 0;
  int size_y_ = 0;
  std::int64_t origin_cx_ = 0;  // global cell index (floor(x / res)) of column 0
  std::int64_t origin_cy_ = 0;  // ... of row 0
  drivers::TimeNs last_update_ns_ = kNever;
  std::vector<Layer> layers_;
  std::vector<std::uint8_t> combined_;
  // Scratch, kept to avoid allocations per update.
  std::vector<Mark> marks_;
  std::vector<std::uint64_t> ray_bins_;  // per cell: the height bins of this observation's rays ending there
  std::vector<HeightRay> height_rays_;
  std::vector<std::uint8_t> marked_any_;  // per cell: 1 where some layer held a mark when this update's clearing began
  std::vector<double> edt_f_, edt_d_, edt_z_, edt_col_;
  std::vector<float> reach_;  // per observation and bearing bin: the farthest return (m), -1 none
  std::vector<int> edt_v_;
};

}  // namespace nav
