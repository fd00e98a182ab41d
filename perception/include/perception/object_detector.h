#pragma once
// Object detection on the fused cloud: Algorithm 2 of the second paper
// ("A Viewpoint Planning and Navigation Algorithm for Mobile Robots using
// Depth Images", section 3.3). Objects are clusters of points standing on
// the floor whose bounding box fits the configured size range.
//
// Steps: (1) remove the floor, either the known plane z = floor_height
// (points at or below floor_height + floor_tolerance go) or the dominant
// horizontal plane found by SAC segmentation; (2) Euclidean cluster
// extraction (PCL's), linking the mean points of voxel_leaf voxels rather
// than the points themselves: k accumulated clouds repeat each surface k
// times, a stereo surface has a point every few millimetres, and the
// extraction's cost is its radius queries; (3) per cluster, on all of its
// points: the point count (within [min_cluster_points, max_cluster_points]),
// the centroid, the axis-aligned bounding box (pcl::getMinMax3D) and the
// closest point's horizontal distance to the base origin; (4) keep the
// clusters whose box fits [min_size, max_size].
//
// Completions, for the parts of an object the sensors cannot see:
// - A cluster whose lowest point is within floor_tolerance + cluster_tolerance
//   of the floor stands on it (section 3.3: "point clusters lying on the
//   ground plane"); its box is extended down to the floor that step (1) cut
//   away (extend_to_floor).
// - Upright cylinders (cans, bottles, table legs) are seen from one side
//   only, so their points cover the near half of the mantle: the centroid of
//   those points lies about 2r/pi in front of the axis and the box is half
//   as deep as the object. With complete_upright_cylinders, a circle is
//   fitted to the cluster's x, y, leaving out the points of a flat top
//   (within circle_top_band of the highest point: they lie inside the
//   circle, not on it). When a circle explains the cluster (see below), with
//   a radius in [circle_min_radius, circle_max_radius] and its centre behind
//   the visible points as seen from the robot, the object becomes that
//   cylinder: centroid x, y = the circle's centre, centroid z = the box's
//   middle, box x, y = centre -+ radius, cylinder_fit = true.
//   Which circle: the free fit is PCL's SACMODEL_CIRCLE2D with RANSAC, then
//   least squares on its inliers, and it explains the cluster when at least
//   circle_min_inlier_fraction of the points lie within circle_inlier of it.
//   That needs the mantle's curvature to stand out of the noise across the
//   points' lateral spacing. It does for stereo points (pixels a millimetre
//   apart), not for a laser's: at 1.3 m the LMS's 1 degree beams are 2.1 cm
//   apart, so a 6.6 cm can gets three columns of points, and between
//   neighbouring columns its mantle bends by 7.5 mm, about the range noise:
//   in the simulated runs a free radius came out anywhere from 2 to 7 cm.
//   So when the cluster's
//   lateral sampling step g (the median gap between its columns of points
//   across the line of sight; points closer than circle_inlier are one
//   column) exceeds circle_inlier, the silhouette bounds the circle instead:
//   the true edges lie within one step beyond the outermost columns, so the
//   radius is in [extent / 2, extent / 2 + g]. Over that uniform prior, each
//   hypothesis of edges (radius, lateral centre; the axis's depth then in
//   closed form) is weighed by the Gaussian likelihood of the points' depth
//   residuals along the line of sight, where a range sensor's noise is; the
//   circle is the posterior mean: the silhouette's middle when the depths say
//   nothing, their fit when they do. It must have circle_min_inlier_fraction
//   of the points within circle_silhouette_tolerance in depth (the range
//   noise, not the fit's precision); radius_from_silhouette marks it. Its
//   limit: a small box seen face-on through coarse samples looks much the
//   same, and is completed as a cylinder about as deep as it is wide.
//
// With a SensorView (camera_view.h; issue 13, "geometry from visible
// fragments"), the detector also knows where the view ends, and tells an
// object's end from the view's (the overload below; without a view it is the
// paper's detector above, unchanged):
// - Walls go first (remove_walls; src/wall_removal.h): a vertical plane on
//   which the level laser's points run at least wall_min_length, gaps that
//   nearer objects hide all along bridged, loses its points within wall_band +
//   wall_band_growth * r^2, so that an object against a wall is a cluster of
//   its own (a deviation from section 3.3, which removes the floor only).
// - The fusion clears stereo points within laser_priority_radius of the
//   laser's points, so an object the laser hits shows a gap of that size
//   around the laser's line, and the clustering may cut it there: a
//   laser-only cluster and the camera clusters that overlap it in x, y
//   (+ cluster_tolerance) across at most laser_priority_radius +
//   cluster_tolerance in z are merged first.
// - Each cluster counts its laser points (is_laser_point) and camera points.
//   cut_bottom: one of its camera points lies within view_edge_tolerance of
//   the lowest height the camera sees at that point's (x, y) (for a cluster
//   with laser points, of the laser band's top when that lowest height lies
//   in the band: the camera's points cannot start lower); cut_top: of
//   the highest; cut_side: within view_edge_tolerance of a side edge of the
//   view, or beyond it (a point of an accumulated past cloud outside today's
//   view). visible_min_z / visible_max_z are the seen heights, before any
//   completion.
// - Completion to the floor: a cut_bottom cluster extends to the floor where
//   the part below its lowest points is out of the camera's view, unless the
//   laser's plane lies below the camera's lower edge there (nearer than
//   ~1.2 m for the Pioneer) and no laser point lies under the cluster: the
//   laser would have hit an object standing on the floor, so it is an
//   overhang (a bar, a table's edge) and keeps its seen bottom (its height
//   is then a lower bound). A laser-only cluster under a cut_bottom camera
//   cluster (within its x, y box + cluster_tolerance, below its camera
//   points) is that object's lower part: the two are merged, and the laser's
//   outline joins the box.
// - laser_only: no camera point (outside the camera's view, or textureless
//   to the block matcher); it needs only min_laser_only_points points. With
//   a level laser (SensorView::laser_plane_z_m) its height is unknown: seen
//   at the laser's plane and nothing below it, its box spans floor .. its
//   highest laser point, and height_is_lower_bound is set. Without one (a
//   nodding laser measures heights) its box is measured like any other.
//   Such objects are directions worth looking at, not targets by height: the
//   tracker must not select them on this box's height.
// - Size filtering (step 4) on the completed box: every side no larger
//   than max_size (a cluster larger in any seen dimension is rejected before
//   any completion: furniture, walls); no smaller than min_size except where
//   that side is a lower bound: z when height_is_lower_bound (cut_top, an
//   uncompleted cut_bottom, laser_only), x (the depth along the robot's
//   heading, as section 5's d_c) when depth_is_lower_bound, y (the width)
//   when cut_side. depth_is_lower_bound: only a front is seen, i.e. not a
//   completed cylinder and either laser_only, cut_top, or its top not at
//   least view_edge_tolerance below the camera (no top face seen from above).
//   A cut_side cluster is kept and flagged: its width is a lower bound and
//   it may be a corner of something larger (a table); the tracker selects
//   only objects that are not cut_side.
// Deviation from the paper (section 3.3 filters the visible cluster): the
// size filter judges the completed estimate and spares lower-bound sides.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "config/yaml_node.h"
#include "perception/camera_view.h"

namespace perception {

struct DetectorConfig {
  // Step 1 (Algorithm 2, lines 2-4).
  bool use_known_floor = true;     // a-priori plane (fast) instead of SAC segmentation
  double floor_height_m = 0.0;     // the known floor in base_link (m)
  double floor_tolerance_m = 0.02; // points at or below floor_height + this are floor (m)
  double sac_distance_m = 0.02;    // SAC plane inlier distance (m)
  int sac_max_iterations = 200;    // SAC iterations (iterations)
  double sac_max_tilt_deg = 10.0;  // the SAC plane is the floor: at most this far from horizontal (deg)
  double voxel_leaf_m = 0.02;      // the clustering links voxel means, not points; 0 = points (m)
  // Step 2 (line 5).
  double cluster_tolerance_m = 0.05;  // neighbours closer than this join a cluster (m)
  int min_cluster_points = 15;        // smaller clusters are noise (points)
  int max_cluster_points = 200000;    // larger ones are not objects (points)
  // Step 4 (line 21: "cluster satisfies user settings").
  Eigen::Vector3d min_size_m{0.02, 0.02, 0.03};  // bounding box, x y z (m)
  Eigen::Vector3d max_size_m{1.0, 1.0, 1.2};     // (m)
  // Completions (see above).
  bool extend_to_floor = true;
  bool complete_upright_cylinders = true;
  double circle_inlier_m = 0.005;            // a point within this of the circle fits it (m)
  double circle_min_inlier_fraction = 0.7;   // "most points" (1)
  double circle_min_radius_m = 0.01;         // (m)
  double circle_max_radius_m = 0.3;          // (m)
  double circle_top_band_m = 0.01;           // points this close below the top are its flat face (m)
  int circle_max_iterations = 200;           // RANSAC iterations (iterations)
  // A point within this (in depth) of a silhouette circle fits it: about 2 sigma of a laser's range noise (m).
  double circle_silhouette_tolerance_m = 0.02;
  // With a SensorView only (see above).
  // A point this close to an edge of the view is at it: the voxel means the
  // stack detects on lie up to half a 3 cm voxel inside it, plus noise (m).
  double view_edge_tolerance_m = 0.04;
  // A laser-only cluster needs this many points: the laser puts one row of
  // 1 degree samples on an object, a few voxels at 3 cm (points).
  int min_laser_only_points = 5;
  // Walls (above; the level laser's plane must be known). On by default: a
  // box against a wall is otherwise part of the wall's cluster and never a
  // target (docs/viewpoint.md, the family's rates with and without).
  bool remove_walls = true;
  double wall_min_length_m = 1.2;      // a shorter straight laser run is no wall: above max_size (m)
  double wall_inlier_m = 0.03;         // a laser point within this of the wall's line is on it (m)
  double wall_max_gap_m = 0.2;         // a gap the laser sees through, longer than this, ends the wall (m)
  double wall_band_m = 0.03;           // points this close to the wall's plane are the wall's (m) ...
  double wall_band_growth = 0.011;     // ... plus this times the squared range: ~4 sigma of stereo depth (1/m)
  int max_walls = 4;                   // walls sought per cycle (walls)
  double coverage_bin_deg = 1.0;       // laser_coverage's bins: the LMS's 1 deg resolution (deg)
};

// Reads a `detector:` mapping; every field optional, unknown keys and values
// out of range rejected with file:line. Keys are the field names without the
// unit suffix (floor_height, min_size: [x, y, z], ...).
DetectorConfig load_detector_config(const config::YamlNode& node);

// One object, in the cloud's frame (base_link).
struct DetectedObject {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // (m)
  Eigen::Vector3d min = Eigen::Vector3d::Zero();       // bounding box corner (m)
  Eigen::Vector3d max = Eigen::Vector3d::Zero();       // (m)
  double closest_distance_m = 0.0;  // nearest point's horizontal distance to the origin (m)
  std::size_t points = 0;           // cluster size (points)
  bool cylinder_fit = false;        // completed as an upright cylinder
  double radius_m = 0.0;            // the cylinder's radius when cylinder_fit (m)
  bool radius_from_silhouette = false;  // the radius is the silhouette's, not a free circle's
  // The footprint's outline: the cluster's extreme points along
  // kOutlineDirections directions (or, when cylinder_fit, the circle's points
  // there), in base_link (m). Its box in another frame's axes is the
  // footprint's box there to within 1 - cos(pi / kOutlineDirections) (2 %),
  // where min/max's box turned into that frame grows by up to 41 %: views
  // from several headings are merged through it (nav::TargetTracker). Empty
  // for an object not measured from a cluster (made by hand): its box's
  // corners stand in.
  static constexpr int kOutlineDirections = 8;
  std::vector<Eigen::Vector2d> outline;
  // Filled by the SensorView overload only (header comment); the old one leaves them as here.
  std::size_t laser_points = 0;       // points of the laser (is_laser_point) (points)
  std::size_t camera_points = 0;      // the others: the stereo pair's (points)
  // Of the object's bearing span seen from the laser, the fraction (in bins
  // of coverage_bin_deg) holding one of its laser points: about 1 for a box
  // the level laser crosses, small for a table's side, through which the
  // laser passes between the legs. -1 when the visible object does not
  // cross the laser's plane (1; SensorView overload only).
  double laser_coverage = -1.0;
  double visible_min_z = 0.0;         // lowest seen point, before completion (m)
  double visible_max_z = 0.0;         // highest (m)
  bool cut_bottom = false;            // its lowest camera points lie at the view's lower edge
  bool cut_top = false;               // its highest at the upper edge
  bool cut_side = false;              // it touches (or crosses) a side edge: its width is a lower bound
  bool completed_to_floor = false;    // cut_bottom, and min.z moved to the floor by the view geometry
  bool laser_only = false;            // no camera point: height unknown, z spans floor .. laser hits
  bool height_is_lower_bound = false; // cut_top, or cut_bottom not completed, or laser_only
  bool depth_is_lower_bound = false;  // only a front is seen: max.x - min.x is at least the depth
};

// Algorithm 2 on `cloud`; the objects sorted by closest_distance_m, nearest
// first. Deterministic (PCL's RANSAC runs with its fixed seed).
std::vector<DetectedObject> detect_objects(const pcl::PointCloud<pcl::PointXYZRGB>& cloud, const DetectorConfig& config);

// The same knowing what the sensors see (`view`, in the cloud's frame):
// the cut flags, completions and size filter of the header comment.
std::vector<DetectedObject> detect_objects(const pcl::PointCloud<pcl::PointXYZRGB>& cloud, const DetectorConfig& config,
                                           const SensorView& view);

}  // namespace perception
