#include "perception/object_detector.h"

#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/filters/passthrough.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_circle.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "neighbour_search.h"
#include "wall_removal.h"

namespace perception {
namespace {

using Point = pcl::PointXYZRGB;
using PointCloud = pcl::PointCloud<Point>;

PointCloud::ConstPtr borrow(const PointCloud& cloud) { return PointCloud::ConstPtr(&cloud, [](const PointCloud*) {}); }

struct Floor {
  bool known = false;
  Eigen::Vector4d plane = Eigen::Vector4d(0, 0, 1, 0);  // a x + b y + c z + d = 0, c > 0
  double height_at(double x, double y) const { return -(plane[0] * x + plane[1] * y + plane[3]) / plane[2]; }
};

// Step 1 (Algorithm 2, lines 2-4). Returns the cloud without its floor.
PointCloud::Ptr remove_floor(const PointCloud::ConstPtr& cloud, const DetectorConfig& c, Floor* floor) {
  PointCloud::Ptr out(new PointCloud);
  if (c.use_known_floor) {
    // "a plane removal that relies on an a-priori knowledge of plane
    // equation": cheaper than SAC, and it cannot mistake a wall for the floor.
    const double limit = c.floor_height_m + c.floor_tolerance_m;
    pcl::PassThrough<Point> pass;
    pass.setInputCloud(cloud);
    pass.setFilterFieldName("z");
    // PassThrough keeps its limits; "at or below" the limit is floor.
    pass.setFilterLimits(std::nextafter(static_cast<float>(limit), std::numeric_limits<float>::infinity()),
                         std::numeric_limits<float>::max());
    pass.filter(*out);
    floor->known = true;
    floor->plane = Eigen::Vector4d(0, 0, 1, -c.floor_height_m);
    return out;
  }
  // "the dominant plane is removed using the SAC Segmentation method": the
  // floor, so the search is restricted to near-horizontal planes (a kitchen's
  // largest plane may be a wall). RANSAC scores every hypothesis on every
  // point, so it runs on the voxel means when there are voxels.
  PointCloud::ConstPtr sample = cloud;
  std::optional<detail::SparseVoxels> voxels;
  if (c.voxel_leaf_m > 0.0) {
    voxels.emplace(*cloud, c.voxel_leaf_m);
    sample = borrow(voxels->means());
  }
  pcl::SACSegmentation<Point> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(c.sac_max_tilt_deg * std::numbers::pi / 180.0);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(c.sac_distance_m);
  seg.setMaxIterations(c.sac_max_iterations);
  seg.setInputCloud(sample);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (inliers.indices.empty() || coefficients.values.size() != 4) {
    *out = *cloud;  // no floor in view (section 3.3: the cloud may be too sparse)
    return out;
  }
  Eigen::Vector4d plane(coefficients.values[0], coefficients.values[1], coefficients.values[2], coefficients.values[3]);
  plane /= plane.head<3>().norm();
  if (plane[2] < 0) plane = -plane;
  floor->known = plane[2] > 1e-6;
  floor->plane = plane;
  // The floor and what is below it (noise, or a hole's far side) go.
  for (const auto& p : *cloud) {
    if (plane.head<3>().dot(p.getVector3fMap().cast<double>()) + plane[3] > c.sac_distance_m) out->push_back(p);
  }
  return out;
}

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  bool from_silhouette = false;
};

// A point's residual along the line of sight u (where a range sensor's
// noise is) from the near side of `circle`; v is across the line of sight.
// The geometric distance to the circle would not do: near the silhouette's
// edge it hardly changes with depth, so small circles would explain any
// depth there.
double depth_residual(const Point& p, const Circle& circle, const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  const Eigen::Vector2d d = Eigen::Vector2d(p.x, p.y) - circle.centre;
  const double db = d.dot(v);
  return d.dot(u) + std::sqrt(std::max(0.0, circle.radius * circle.radius - db * db));
}

double depth_residual_sum_of_squares(const pcl::PointCloud<Point>& points, const Circle& circle, const Eigen::Vector2d& u,
                                     const Eigen::Vector2d& v) {
  double rss = 0.0;
  for (const auto& p : points) {
    const double e = depth_residual(p, circle, u, v);
    rss += e * e;
  }
  return rss;
}

// Whether some of circle_max_iterations spread triples of the mantle's
// points span a circle within the radius range. A flat face (a box's front)
// spans none: every circle through three of its points is metres wide or
// degenerate, and PCL's RANSAC, which would reject them all too, says so on
// stderr ("RANSAC found no model", "Sample points too similar or
// collinear") for every such cluster. A mantle that a circle explains has
// most of its triples on it, so this probe does not change which circle the
// RANSAC finds; it only spares the call that cannot find one.
bool may_hold_a_circle(const PointCloud& mantle, const DetectorConfig& c) {
  const std::size_t n = mantle.size();
  for (std::size_t k = 0; k < static_cast<std::size_t>(c.circle_max_iterations); ++k) {
    const std::size_t i = (k * 7919) % n, j = (i + n / 3 + k) % n, l = (i + 2 * n / 3 + 2 * k) % n;
    if (i == j || j == l || i == l) continue;
    const Eigen::Vector2d a(mantle[i].x, mantle[i].y), b(mantle[j].x, mantle[j].y), d(mantle[l].x, mantle[l].y);
    const double cross = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();  // twice the triangle's area
    if (std::fabs(cross) < 1e-12) continue;
    const double radius = (b - a).norm() * (d - b).norm() * (a - d).norm() / (2.0 * std::fabs(cross));
    if (radius >= c.circle_min_radius_m && radius <= c.circle_max_radius_m) return true;
  }
  return false;
}

// The free circle of the header: RANSAC (PCL's SACMODEL_CIRCLE2D), least
// squares on its inliers, and "most points within circle_inlier of it".
std::optional<Circle> fit_free_circle(const PointCloud::Ptr& mantle, const DetectorConfig& c) {
  if (!may_hold_a_circle(*mantle, c)) return std::nullopt;
  pcl::SampleConsensusModelCircle2D<Point>::Ptr model(new pcl::SampleConsensusModelCircle2D<Point>(mantle, false));
  model->setRadiusLimits(c.circle_min_radius_m, c.circle_max_radius_m);
  pcl::RandomSampleConsensus<Point> ransac(model, c.circle_inlier_m);
  ransac.setMaxIterations(c.circle_max_iterations);
  if (!ransac.computeModel()) return std::nullopt;
  pcl::Indices inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients;
  ransac.getModelCoefficients(coefficients);
  if (inliers.size() >= 3) {
    Eigen::VectorXf refined;
    model->optimizeModelCoefficients(inliers, coefficients, refined);
    if (refined.size() == 3 && refined.allFinite()) coefficients = refined;
  }
  if (coefficients.size() != 3) return std::nullopt;
  Circle circle;
  circle.centre = Eigen::Vector2d(coefficients[0], coefficients[1]);
  circle.radius = static_cast<double>(coefficients[2]);
  if (!(circle.radius >= c.circle_min_radius_m && circle.radius <= c.circle_max_radius_m)) return std::nullopt;
  const std::size_t fitting = model->countWithinDistance(coefficients, c.circle_inlier_m);
  if (static_cast<double>(fitting) < c.circle_min_inlier_fraction * static_cast<double>(mantle->size())) {
    return std::nullopt;
  }
  return circle;
}

// The silhouette of a cylinder's mantle: across the line of sight u, v.
struct Silhouette {
  Eigen::Vector2d u, v;   // along and across the line of sight to the mantle's mean
  std::vector<double> b;  // each point's coordinate along v, sorted (m)
  double g = 0.0;         // lateral sampling step (m)
};

// Lateral sampling step g of sorted b: the gap between the columns the
// sensor's beams or pixels put on the object (points closer than
// circle_inlier are one column: repeated scans of one beam, or a densely
// sampled surface).
double lateral_step(const std::vector<double>& b, const DetectorConfig& c) {
  std::vector<double> column_centres;
  for (std::size_t i = 0; i < b.size();) {
    std::size_t j = i + 1;
    double sum = b[i];
    while (j < b.size() && b[j] - b[j - 1] <= c.circle_inlier_m) sum += b[j++];
    column_centres.push_back(sum / static_cast<double>(j - i));
    i = j;
  }
  std::vector<double> gaps;
  for (std::size_t i = 1; i < column_centres.size(); ++i) gaps.push_back(column_centres[i] - column_centres[i - 1]);
  double g = 0.0;
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
    g = gaps[gaps.size() / 2];
  }
  return g;
}

// The mantle across the line of sight, b, and along it, a; none when the
// mantle's mean is at the sensor.
std::optional<Silhouette> silhouette_of(const PointCloud& mantle, const DetectorConfig& c) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : mantle) mean += Eigen::Vector2d(p.x, p.y);
  mean /= static_cast<double>(mantle.size());
  if (mean.norm() < 1e-6) return std::nullopt;
  Silhouette s;
  s.u = mean.normalized();
  s.v = Eigen::Vector2d(-s.u.y(), s.u.x());
  s.b.reserve(mantle.size());
  for (const auto& p : mantle) s.b.push_back(Eigen::Vector2d(p.x, p.y).dot(s.v));
  std::sort(s.b.begin(), s.b.end());
  s.g = lateral_step(s.b, c);
  return s;
}

struct CircleHypothesis {
  Circle circle;
  double rss;  // depth_residual_sum_of_squares
};

// The silhouette's circles on a grid of edge offsets e_l, e_r in [0, g] (see
// fit_coarse_circle), within the radius range.
std::vector<CircleHypothesis> silhouette_hypotheses(const PointCloud& mantle, const Silhouette& s, const DetectorConfig& c) {
  constexpr int kSteps = 16;
  const std::vector<double>& b = s.b;
  const double g = s.g;
  std::vector<CircleHypothesis> hypotheses;
  hypotheses.reserve((kSteps + 1) * (kSteps + 1));
  const double extent = b.back() - b.front();
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      const double e_l = g * i / kSteps, e_r = g * j / kSteps;
      CircleHypothesis h;
      h.circle.from_silhouette = true;
      h.circle.radius = 0.5 * (extent + e_l + e_r);
      if (h.circle.radius < c.circle_min_radius_m || h.circle.radius > c.circle_max_radius_m) continue;
      const double b_c = 0.5 * (b.front() - e_l + b.back() + e_r);
      double a_c = 0.0;
      for (const auto& p : mantle) {
        const Eigen::Vector2d q(p.x, p.y);
        const double db = q.dot(s.v) - b_c;
        a_c += q.dot(s.u) + std::sqrt(std::max(0.0, h.circle.radius * h.circle.radius - db * db));
      }
      a_c /= static_cast<double>(mantle.size());
      h.circle.centre = a_c * s.u + b_c * s.v;
      h.rss = depth_residual_sum_of_squares(mantle, h.circle, s.u, s.v);
      hypotheses.push_back(h);
    }
  }
  return hypotheses;
}

// Coarse sampling (a laser's beams, centimetres apart): between
// neighbouring beams the mantle's sagitta is about the range noise, so the
// points alone do not determine the radius (the free fit's comes out
// anywhere from 2 to 7 cm for a 3.3 cm can). The silhouette bounds it: the
// true edges lie up to one step g beyond the outermost columns, e_l and e_r
// in [0, g], so r = (extent + e_l + e_r) / 2 and the lateral centre
// b_c = (b_min - e_l + b_max + e_r) / 2. Over that uniform prior the depth
// profile weighs each (e_l, e_r) by its Gaussian likelihood (the axis's
// depth given r, b_c in closed form: each point puts it
// sqrt(r^2 - (b - b_c)^2) behind itself), with the noise estimated from
// the best hypothesis; the circle is the posterior mean. With an
// uninformative profile that is the silhouette's middle, with a clear one
// the profile's fit. None when it does not fit the mantle.
std::optional<Circle> fit_coarse_circle(const PointCloud& mantle, const Silhouette& s, const DetectorConfig& c) {
  const std::vector<CircleHypothesis> hypotheses = silhouette_hypotheses(mantle, s, c);
  if (hypotheses.empty()) return std::nullopt;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& h : hypotheses) best = std::min(best, h.rss);
  // Noise from the best hypothesis (2 fitted parameters and the axis's
  // depth), at least 1 mm so that exact data do not make the weights a spike
  // on the grid.
  const double variance = std::max(best / static_cast<double>(mantle.size() - 3), 1e-6);
  Circle circle;
  circle.from_silhouette = true;
  double weight_sum = 0.0;
  for (const auto& h : hypotheses) {
    const double w = std::exp(-(h.rss - best) / (2.0 * variance));
    circle.centre += w * h.circle.centre;
    circle.radius += w * h.circle.radius;
    weight_sum += w;
  }
  circle.centre /= weight_sum;
  circle.radius /= weight_sum;
  std::size_t fitting = 0;
  for (const auto& p : mantle) {
    if (std::fabs(depth_residual(p, circle, s.u, s.v)) <= c.circle_silhouette_tolerance_m) ++fitting;
  }
  // Not a compact round-ish object otherwise: an edge, a corner, two objects.
  if (static_cast<double>(fitting) < c.circle_min_inlier_fraction * static_cast<double>(mantle.size())) {
    return std::nullopt;
  }
  return circle;
}

// The upright-cylinder completion of the header.
std::optional<Circle> fit_upright_cylinder(const PointCloud& cluster, double top_z, double closest_distance,
                                           const DetectorConfig& c) {
  PointCloud::Ptr mantle(new PointCloud);
  for (const auto& p : cluster) {
    if (static_cast<double>(p.z) < top_z - c.circle_top_band_m) mantle->push_back(p);
  }
  if (mantle->size() < 5) return std::nullopt;  // too few to tell a circle from noise

  const std::optional<Silhouette> silhouette = silhouette_of(*mantle, c);
  if (!silhouette) return std::nullopt;
  const bool coarse = silhouette->g > c.circle_inlier_m;

  // A convex object is seen from outside: its axis is farther away than its
  // nearest visible point. A circle bulging toward the robot is a concave
  // surface (a corner, the inside of a bowl), not a cylinder.
  const auto behind = [&](const Circle& circle) { return circle.centre.norm() > closest_distance; };

  // Fine lateral sampling: the free circle decides.
  if (!coarse) {
    std::optional<Circle> free = fit_free_circle(mantle, c);
    if (free && !behind(*free)) free.reset();
    return free;
  }
  std::optional<Circle> circle = fit_coarse_circle(*mantle, *silhouette, c);
  if (circle && !behind(*circle)) return std::nullopt;
  return circle;
}

bool size_fits(const Eigen::Vector3d& size, const DetectorConfig& c) {
  return (size.array() >= c.min_size_m.array()).all() && (size.array() <= c.max_size_m.array()).all();
}

}  // namespace

DetectorConfig load_detector_config(const config::YamlNode& n) {
  n.allow_only({"use_known_floor", "floor_height", "floor_tolerance", "sac_distance", "sac_max_iterations",
                "sac_max_tilt_deg", "voxel_leaf", "cluster_tolerance", "min_cluster_points", "max_cluster_points",
                "min_size", "max_size", "extend_to_floor", "complete_upright_cylinders", "circle_inlier",
                "circle_min_inlier_fraction", "circle_min_radius", "circle_max_radius", "circle_top_band",
                "circle_max_iterations", "circle_silhouette_tolerance", "view_edge_tolerance",
                "min_laser_only_points", "remove_walls", "wall_min_length", "wall_inlier", "wall_max_gap",
                "wall_band", "wall_band_growth", "max_walls", "coverage_bin_deg"});
  DetectorConfig c;
  c.use_known_floor = n.boolean_or("use_known_floor", c.use_known_floor);
  c.floor_height_m = n.number_or("floor_height", c.floor_height_m, -10.0, 10.0, "m");
  c.floor_tolerance_m = n.number_or("floor_tolerance", c.floor_tolerance_m, 0.0, 1.0, "m");
  c.sac_distance_m = n.number_or("sac_distance", c.sac_distance_m, 0.001, 1.0, "m");
  if (const auto v = n.optional("sac_max_iterations")) c.sac_max_iterations = static_cast<int>(v->integer(1, 100000));
  c.sac_max_tilt_deg = n.number_or("sac_max_tilt_deg", c.sac_max_tilt_deg, 0.0, 90.0, "deg");
  c.voxel_leaf_m = n.number_or("voxel_leaf", c.voxel_leaf_m, 0.0, 1.0, "m");
  if (c.voxel_leaf_m > 0.0 && c.voxel_leaf_m < 0.002) n["voxel_leaf"].fail("0 (off) or at least 0.002 m");
  c.cluster_tolerance_m = n.number_or("cluster_tolerance", c.cluster_tolerance_m, 0.001, 10.0, "m");
  if (const auto v = n.optional("min_cluster_points")) c.min_cluster_points = static_cast<int>(v->integer(1, 100000000));
  if (const auto v = n.optional("max_cluster_points")) c.max_cluster_points = static_cast<int>(v->integer(1, 100000000));
  if (c.max_cluster_points < c.min_cluster_points) n["max_cluster_points"].fail("a value no smaller than min_cluster_points");
  if (const auto v = n.optional("min_size")) c.min_size_m = v->vector3(0.0, 100.0, "m");
  if (const auto v = n.optional("max_size")) c.max_size_m = v->vector3(0.0, 100.0, "m");
  if ((c.max_size_m.array() < c.min_size_m.array()).any()) n["max_size"].fail("each side no smaller than min_size's");
  c.extend_to_floor = n.boolean_or("extend_to_floor", c.extend_to_floor);
  c.complete_upright_cylinders = n.boolean_or("complete_upright_cylinders", c.complete_upright_cylinders);
  c.circle_inlier_m = n.number_or("circle_inlier", c.circle_inlier_m, 0.0001, 1.0, "m");
  c.circle_min_inlier_fraction = n.number_or("circle_min_inlier_fraction", c.circle_min_inlier_fraction, 0.0, 1.0, "");
  c.circle_min_radius_m = n.number_or("circle_min_radius", c.circle_min_radius_m, 0.001, 10.0, "m");
  c.circle_max_radius_m = n.number_or("circle_max_radius", c.circle_max_radius_m, 0.001, 10.0, "m");
  if (c.circle_max_radius_m < c.circle_min_radius_m) n["circle_max_radius"].fail("a value no smaller than circle_min_radius");
  c.circle_top_band_m = n.number_or("circle_top_band", c.circle_top_band_m, 0.0, 1.0, "m");
  c.circle_silhouette_tolerance_m =
      n.number_or("circle_silhouette_tolerance", c.circle_silhouette_tolerance_m, 0.0001, 1.0, "m");
  if (const auto v = n.optional("circle_max_iterations")) c.circle_max_iterations = static_cast<int>(v->integer(1, 100000));
  c.view_edge_tolerance_m = n.number_or("view_edge_tolerance", c.view_edge_tolerance_m, 0.0, 1.0, "m");
  if (const auto v = n.optional("min_laser_only_points")) c.min_laser_only_points = static_cast<int>(v->integer(1, 100000000));
  c.remove_walls = n.boolean_or("remove_walls", c.remove_walls);
  c.wall_min_length_m = n.number_or("wall_min_length", c.wall_min_length_m, 0.1, 100.0, "m");
  c.wall_inlier_m = n.number_or("wall_inlier", c.wall_inlier_m, 0.001, 1.0, "m");
  c.wall_max_gap_m = n.number_or("wall_max_gap", c.wall_max_gap_m, 0.0, 10.0, "m");
  c.wall_band_m = n.number_or("wall_band", c.wall_band_m, 0.0, 1.0, "m");
  c.wall_band_growth = n.number_or("wall_band_growth", c.wall_band_growth, 0.0, 1.0, "1/m");
  if (const auto v = n.optional("max_walls")) c.max_walls = static_cast<int>(v->integer(0, 100));
  c.coverage_bin_deg = n.number_or("coverage_bin_deg", c.coverage_bin_deg, 0.01, 45.0, "deg");
  return c;
}

namespace {

// Step 2: "clusters of unconnected points are extracted ... using the
// euclidean cluster extraction method". k accumulated clouds repeat the
// same surfaces k times and a stereo surface has a point every few
// millimetres, so the extraction runs on one mean point per voxel (its
// radius queries, not the points, are the cost); each cluster is then
// measured on all of its points, the point-count range included. Returns
// each cluster's indices into `above`.
std::vector<pcl::Indices> cluster_members(const PointCloud::Ptr& above, const DetectorConfig& c) {
  std::optional<detail::SparseVoxels> voxels;
  PointCloud::ConstPtr nodes = above;
  if (c.voxel_leaf_m > 0.0) {
    voxels.emplace(*above, c.voxel_leaf_m);
    nodes = borrow(voxels->means());
  }
  // Radius queries from a grid, not FLANN's kd-tree (neighbour_search.h).
  const auto tree = std::make_shared<detail::GridSearch>(c.cluster_tolerance_m, 2.0);
  tree->setInputCloud(nodes);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<Point> extraction;
  extraction.setClusterTolerance(c.cluster_tolerance_m);
  extraction.setMinClusterSize(voxels ? 1 : static_cast<pcl::uindex_t>(c.min_cluster_points));
  extraction.setMaxClusterSize(voxels ? std::numeric_limits<pcl::uindex_t>::max()
                                      : static_cast<pcl::uindex_t>(c.max_cluster_points));
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(nodes);
  extraction.extract(clusters);

  std::vector<int> label(nodes->size(), -1);
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    for (const auto i : clusters[k].indices) label[static_cast<std::size_t>(i)] = static_cast<int>(k);
  }
  std::vector<pcl::Indices> members(clusters.size());
  for (std::size_t i = 0; i < above->size(); ++i) {
    const std::size_t node = voxels ? voxels->voxel_of()[i] : i;
    const int l = node < label.size() ? label[node] : -1;  // a non-finite point has no voxel
    if (l >= 0) members[static_cast<std::size_t>(l)].push_back(static_cast<pcl::index_t>(i));
  }
  return members;
}

// The directions of DetectedObject::outline: kOutlineDirections over a half
// turn, each taken both ways.
Eigen::Vector2d outline_direction(int k) {
  const double a = std::numbers::pi * k / DetectedObject::kOutlineDirections;
  return {std::cos(a), std::sin(a)};
}

void measure_outline(const PointCloud& cluster, DetectedObject* o) {
  constexpr int n = DetectedObject::kOutlineDirections;
  std::array<double, n> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  std::array<Eigen::Vector2d, n> dirs;
  for (int k = 0; k < n; ++k) dirs[k] = outline_direction(k);
  o->outline.assign(2 * n, Eigen::Vector2d::Zero());
  for (const auto& p : cluster) {
    const Eigen::Vector2d q(p.x, p.y);
    for (int k = 0; k < n; ++k) {
      const double t = dirs[k].dot(q);
      if (t < lo[k]) { lo[k] = t; o->outline[2 * k] = q; }
      if (t > hi[k]) { hi[k] = t; o->outline[2 * k + 1] = q; }
    }
  }
}

// Step 3 (lines 6-20) for one cluster: its box, centroid, size and closest
// point; none when the box is already larger than max_size (walls,
// furniture: no completion makes them smaller, so nothing more is computed).
std::optional<DetectedObject> measure_box(const PointCloud& cluster, const DetectorConfig& c) {
  Point lo, hi;
  pcl::getMinMax3D(cluster, lo, hi);
  DetectedObject o;
  o.min = lo.getVector3fMap().cast<double>();
  o.max = hi.getVector3fMap().cast<double>();
  if (((o.max - o.min).array() > c.max_size_m.array()).any()) return std::nullopt;
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
  pcl::compute3DCentroid(cluster, centroid);
  o.centroid = centroid.head<3>().cast<double>();
  o.points = cluster.size();
  measure_outline(cluster, &o);
  o.closest_distance_m = std::numeric_limits<double>::infinity();
  for (const auto& p : cluster) {
    o.closest_distance_m = std::min(o.closest_distance_m, std::hypot(static_cast<double>(p.x), static_cast<double>(p.y)));
  }
  return o;
}

// The old completion to the floor (header): the cluster reaches down to it.
bool touches_floor(const DetectedObject& o, const Floor& floor, const DetectorConfig& c) {
  return c.extend_to_floor && floor.known &&
         o.min.z() <= floor.height_at(o.centroid.x(), o.centroid.y()) + c.floor_tolerance_m + c.cluster_tolerance_m;
}

// The upright-cylinder completion (header) applied to `o`.
void complete_cylinder(const PointCloud& cluster, const DetectorConfig& c, DetectedObject* o) {
  if (!c.complete_upright_cylinders) return;
  if (const auto circle = fit_upright_cylinder(cluster, o->max.z(), o->closest_distance_m, c)) {
    o->cylinder_fit = true;
    o->radius_from_silhouette = circle->from_silhouette;
    o->radius_m = circle->radius;
    o->min.head<2>() = circle->centre.array() - circle->radius;
    o->max.head<2>() = circle->centre.array() + circle->radius;
    o->centroid.head<2>() = circle->centre;
    o->outline.resize(2 * DetectedObject::kOutlineDirections);
    for (int k = 0; k < DetectedObject::kOutlineDirections; ++k) {
      o->outline[2 * k] = circle->centre - circle->radius * outline_direction(k);
      o->outline[2 * k + 1] = circle->centre + circle->radius * outline_direction(k);
    }
    o->centroid.z() = 0.5 * (o->min.z() + o->max.z());
  }
}

// Steps 3 and 4 for one cluster: its object, completed, if its size fits.
std::optional<DetectedObject> measure_cluster(const PointCloud& cluster, const Floor& floor, const DetectorConfig& c) {
  std::optional<DetectedObject> o = measure_box(cluster, c);
  if (!o) return std::nullopt;
  // Completions (header comment).
  if (touches_floor(*o, floor, c)) o->min.z() = floor.height_at(o->centroid.x(), o->centroid.y());
  complete_cylinder(cluster, c, &*o);
  // Step 4 (line 21): the object's size within the user's range.
  if (!size_fits(o->max - o->min, c)) return std::nullopt;
  return o;
}

// --- With a SensorView (header: "With a SensorView") -------------------------

// One cluster of the floorless cloud and what the view says of it.
struct Fragment {
  pcl::Indices indices;  // into the floorless cloud
  std::size_t laser = 0, camera = 0;  // points of each sensor
  double min_z = std::numeric_limits<double>::infinity();  // all points (m)
  double max_z = -std::numeric_limits<double>::infinity();
  Eigen::AlignedBox2d xy;         // all points' x, y (m)
  Eigen::AlignedBox2d camera_xy;  // the camera points' (m)
  double camera_min_z = std::numeric_limits<double>::infinity();   // (m)
  double camera_max_z = -std::numeric_limits<double>::infinity();  // (m)
  bool cut_bottom = false, cut_top = false, cut_side = false;
  // The lowest lower edge of the view among the cut_bottom points (m).
  double bottom_edge_z = std::numeric_limits<double>::infinity();
  bool merged = false;  // joined another fragment
};

// A camera point's place in the view: the cut flags of the header. Where
// the laser hit the cluster and the view's lower edge lies in the band the
// fusion clears of stereo points around the laser's plane, the camera's
// points can start only at the band's top, and the laser's points fill it:
// the band's top is then the edge the camera points are judged against.
void judge_camera_point(const Point& p, const SensorView& view, const DetectorConfig& c, Fragment* f) {
  const Eigen::Vector3d q(p.x, p.y, p.z);
  const double tol = c.view_edge_tolerance_m;
  if (view.camera.side_margin_m(q) <= tol) f->cut_side = true;
  const std::optional<HeightRange> seen = view.camera.visible_heights(q.x(), q.y());
  if (!seen) return;  // outside today's view in x, y: a past cloud's point (cut_side has it)
  double edge = seen->min_z_m;
  if (f->laser > 0 && view.laser_plane_z_m) {
    const double band_top = *view.laser_plane_z_m + view.laser_priority_radius_m;
    if (edge >= *view.laser_plane_z_m - view.laser_priority_radius_m - tol && edge <= band_top) edge = band_top;
  }
  if (q.z() - edge <= tol) {
    f->cut_bottom = true;
    f->bottom_edge_z = std::min(f->bottom_edge_z, seen->min_z_m);
  }
  if (seen->max_z_m - q.z() <= tol) f->cut_top = true;
}

// A fragment's counts and boxes (not yet its cut flags).
Fragment fragment_of(const PointCloud& above, pcl::Indices indices) {
  Fragment f;
  f.indices = std::move(indices);
  for (const auto i : f.indices) {
    const Point& p = above[static_cast<std::size_t>(i)];
    const double z = p.z;
    f.min_z = std::min(f.min_z, z);
    f.max_z = std::max(f.max_z, z);
    f.xy.extend(Eigen::Vector2d(p.x, p.y));
    if (is_laser_point(p)) {
      ++f.laser;
      continue;
    }
    ++f.camera;
    f.camera_xy.extend(Eigen::Vector2d(p.x, p.y));
    f.camera_min_z = std::min(f.camera_min_z, z);
    f.camera_max_z = std::max(f.camera_max_z, z);
  }
  return f;
}

// `from` joins `into` (their boxes and counts; the cut flags come later).
void absorb(Fragment* into, Fragment* from) {
  into->indices.insert(into->indices.end(), from->indices.begin(), from->indices.end());
  into->laser += from->laser;
  into->camera += from->camera;
  into->min_z = std::min(into->min_z, from->min_z);
  into->max_z = std::max(into->max_z, from->max_z);
  into->xy.extend(from->xy);
  if (from->camera > 0) into->camera_xy.extend(from->camera_xy);
  into->camera_min_z = std::min(into->camera_min_z, from->camera_min_z);
  into->camera_max_z = std::max(into->camera_max_z, from->camera_max_z);
  from->merged = true;
}

// The camera points' x, y box grown by the clustering's reach (m).
Eigen::AlignedBox2d camera_reach(const Fragment& f, const DetectorConfig& c) {
  Eigen::AlignedBox2d reach = f.camera_xy;
  reach.min().array() -= c.cluster_tolerance_m;
  reach.max().array() += c.cluster_tolerance_m;
  return reach;
}

// The fusion clears the stereo points within laser_priority_radius of each
// laser point, so an object the laser hits shows a gap of about that
// radius between the laser's line and the camera's points above and below
// it, and the clustering may split it there. A laser-only fragment and the
// camera fragments it overlaps in x, y across no more than that gap (plus
// cluster_tolerance) are one object again; not in the paper, whose
// clustering sees the same gap.
void bridge_laser_band(std::vector<Fragment>* fragments, const SensorView& view, const DetectorConfig& c) {
  const double gap = view.laser_priority_radius_m + c.cluster_tolerance_m;
  for (Fragment& line : *fragments) {
    if (line.merged || line.camera != 0) continue;
    Fragment* owner = nullptr;
    for (Fragment& f : *fragments) {
      if (&f == &line || f.merged || f.camera == 0) continue;
      if (!camera_reach(f, c).intersects(line.xy)) continue;
      if (f.camera_min_z - line.max_z > gap || line.min_z - f.camera_max_z > gap) continue;
      if (!owner) {
        owner = &f;
        absorb(owner, &line);
      } else {
        absorb(owner, &f);  // the camera's parts above and below the line
      }
    }
  }
}

// The cut flags of every camera point of `f`.
void judge_fragment(const PointCloud& above, const SensorView& view, const DetectorConfig& c, Fragment* f) {
  for (const auto i : f->indices) {
    const Point& p = above[static_cast<std::size_t>(i)];
    if (!is_laser_point(p)) judge_camera_point(p, view, c, f);
  }
}

// A laser-only fragment under a cut_bottom camera fragment (within its
// camera points' x, y box + cluster_tolerance, below them) is its lower
// part, which the camera cannot see: they become one.
void merge_laser_parts(std::vector<Fragment>* fragments, const DetectorConfig& c) {
  for (Fragment& upper : *fragments) {
    if (upper.camera == 0 || !upper.cut_bottom || upper.merged) continue;
    const Eigen::AlignedBox2d reach = camera_reach(upper, c);
    for (Fragment& lower : *fragments) {
      if (&lower == &upper || lower.merged || lower.camera != 0) continue;
      if (!reach.intersects(lower.xy) || !(lower.max_z < upper.camera_min_z)) continue;
      absorb(&upper, &lower);
    }
  }
}

// Whether the laser saw what lies under the fragment's camera points.
bool laser_under(const PointCloud& cluster, const Fragment& f) {
  return std::any_of(cluster.begin(), cluster.end(),
                     [&](const Point& p) { return is_laser_point(p) && static_cast<double>(p.z) < f.camera_min_z; });
}

// DetectedObject::laser_coverage: of the object's bearing span seen from
// the laser, in bins of the scan's resolution, the fraction that holds one
// of its laser points.
double laser_coverage(const PointCloud& cluster, const Eigen::Vector2d& origin, double bin_rad) {
  // Bearings relative to the points' mean bearing, so that none wraps at +-pi.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : cluster) mean += Eigen::Vector2d(p.x, p.y) - origin;
  const double axis = std::atan2(mean.y(), mean.x());
  std::vector<double> bearings;
  bearings.reserve(cluster.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : cluster) {
    bearings.push_back(std::remainder(std::atan2(p.y - origin.y(), p.x - origin.x()) - axis, 2.0 * std::numbers::pi));
    lo = std::min(lo, bearings.back()), hi = std::max(hi, bearings.back());
  }
  const auto bins = static_cast<std::size_t>(std::floor((hi - lo) / bin_rad)) + 1;
  std::vector<bool> hit(bins, false);
  for (std::size_t i = 0; i < cluster.size(); ++i) {
    if (is_laser_point(cluster[i])) hit[std::min(bins - 1, static_cast<std::size_t>((bearings[i] - lo) / bin_rad))] = true;
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), true)) / static_cast<double>(bins);
}

// The completions of the header for a fragment's box `o`; sets its flags.
void complete_in_view(const PointCloud& cluster, const Fragment& f, const Floor& floor, const SensorView& view,
                      const DetectorConfig& c, DetectedObject* o) {
  o->laser_points = f.laser;

  o->camera_points = f.camera;
  o->visible_min_z = o->min.z();
  o->visible_max_z = o->max.z();
  o->laser_only = f.camera == 0;
  o->cut_bottom = f.cut_bottom;
  o->cut_top = f.cut_top;
  o->cut_side = f.cut_side;
  const bool floor_known = c.extend_to_floor && floor.known;
  const double floor_z = floor_known ? floor.height_at(o->centroid.x(), o->centroid.y()) : 0.0;
  if (o->laser_only && view.laser_plane_z_m) {
    // Hit at the level laser's plane, nothing seen below it: floor .. the hits.
    if (floor_known) o->min.z() = std::min(o->min.z(), floor_z);
    o->height_is_lower_bound = true;
  } else if (touches_floor(*o, floor, c)) {
    o->min.z() = floor_z;  // the bottom is seen: it stands on the floor
  } else if (f.cut_bottom) {
    // Below the view's lower edge nothing is seen; where the laser's plane
    // passes under that edge, the laser says whether something stands there.
    const bool laser_below_edge = view.laser_plane_z_m && *view.laser_plane_z_m < f.bottom_edge_z;
    if (floor_known && (!laser_below_edge || laser_under(cluster, f))) {
      o->min.z() = std::min(o->min.z(), floor_z);
      o->completed_to_floor = true;
    } else {
      o->height_is_lower_bound = true;  // an overhang, or no floor to extend to
    }
  }
  if (f.cut_top) o->height_is_lower_bound = true;
  if (view.laser_plane_z_m && o->visible_max_z > *view.laser_plane_z_m && o->visible_min_z < *view.laser_plane_z_m) {
    o->laser_coverage = laser_coverage(cluster, view.laser_origin_m, c.coverage_bin_deg * std::numbers::pi / 180.0);
  }
  complete_cylinder(cluster, c, o);
  // A top face is seen only from above it, and not when the view cuts it.
  const bool top_seen = !o->laser_only && !f.cut_top && f.camera_max_z <= view.camera.origin().z() - c.view_edge_tolerance_m;
  o->depth_is_lower_bound = !o->cylinder_fit && !top_seen;
}

// Step 4 on the completed box: no side above max_size, none below min_size
// unless that side is a lower bound (header).
bool completed_size_fits(const DetectedObject& o, const DetectorConfig& c) {
  const Eigen::Vector3d size = o.max - o.min;
  const bool lower_bound[3] = {o.depth_is_lower_bound, o.cut_side, o.height_is_lower_bound};
  for (int i = 0; i < 3; ++i) {
    if (size[i] > c.max_size_m[i]) return false;
    if (!lower_bound[i] && size[i] < c.min_size_m[i]) return false;
  }
  return true;
}

detail::WallRemovalConfig wall_config(const DetectorConfig& c) {
  detail::WallRemovalConfig w;
  w.min_length_m = c.wall_min_length_m;
  w.inlier_m = c.wall_inlier_m;
  w.max_gap_m = c.wall_max_gap_m;
  w.band_m = c.wall_band_m;
  w.band_growth_per_m2 = c.wall_band_growth;
  w.max_walls = c.max_walls;
  return w;
}

void sort_nearest_first(std::vector<DetectedObject>* objects) {
  std::stable_sort(objects->begin(), objects->end(), [](const DetectedObject& a, const DetectedObject& b) {
    return a.closest_distance_m < b.closest_distance_m;
  });
}

}  // namespace

std::vector<DetectedObject> detect_objects(const pcl::PointCloud<pcl::PointXYZRGB>& input, const DetectorConfig& c) {
  std::vector<DetectedObject> objects;
  Floor floor;
  const PointCloud::Ptr above = remove_floor(borrow(input), c, &floor);
  if (above->empty()) return objects;

  PointCloud cluster;
  for (const pcl::Indices& indices : cluster_members(above, c)) {
    if (indices.size() < static_cast<std::size_t>(c.min_cluster_points) ||
        indices.size() > static_cast<std::size_t>(c.max_cluster_points)) {
      continue;  // noise, or more than any object
    }
    cluster.clear();
    for (const auto i : indices) cluster.push_back((*above)[static_cast<std::size_t>(i)]);
    if (const std::optional<DetectedObject> o = measure_cluster(cluster, floor, c)) objects.push_back(*o);
  }
  sort_nearest_first(&objects);
  return objects;
}

std::vector<DetectedObject> detect_objects(const pcl::PointCloud<pcl::PointXYZRGB>& input, const DetectorConfig& c,
                                           const SensorView& view) {
  std::vector<DetectedObject> objects;
  Floor floor;
  PointCloud::Ptr above = remove_floor(borrow(input), c, &floor);
  if (c.remove_walls && view.laser_plane_z_m) above = detail::remove_walls(*above, view.laser_origin_m, wall_config(c)).cloud;
  if (above->empty()) return objects;

  std::vector<Fragment> fragments;
  for (pcl::Indices& indices : cluster_members(above, c)) fragments.push_back(fragment_of(*above, std::move(indices)));
  bridge_laser_band(&fragments, view, c);
  for (Fragment& f : fragments) {
    if (!f.merged && f.camera > 0) judge_fragment(*above, view, c, &f);
  }
  merge_laser_parts(&fragments, c);

  PointCloud cluster;
  for (const Fragment& f : fragments) {
    const int min_points = f.camera == 0 ? c.min_laser_only_points : c.min_cluster_points;
    if (f.merged || f.indices.size() < static_cast<std::size_t>(min_points) ||
        f.indices.size() > static_cast<std::size_t>(c.max_cluster_points)) {
      continue;  // part of another, noise, or more than any object
    }
    cluster.clear();
    for (const auto i : f.indices) cluster.push_back((*above)[static_cast<std::size_t>(i)]);
    std::optional<DetectedObject> o = measure_box(cluster, c);
    if (!o) continue;
    complete_in_view(cluster, f, floor, view, c, &*o);
    if (completed_size_fits(*o, c)) objects.push_back(*o);
  }
  sort_nearest_first(&objects);
  return objects;
}

}  // namespace perception
