#include "nav/local_costmap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nav {
namespace {

constexpr double kBigDist2 = 1e12;  // "no obstacle" in the distance transform (cells^2)

bool point_in_polygon(const Eigen::Vector2d* poly, std::size_t n, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

bool point_in_polygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  return point_in_polygon(poly.data(), poly.size(), x, y);
}

// Liang-Barsky: does segment a-b meet the box?
bool segment_hits_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double x0, double x1, double y0,
                      double y1) {
  const double dx = b.x() - a.x();
  const double dy = b.y() - a.y();
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x() - x0, x1 - a.x(), a.y() - y0, y1 - a.y()};
  double t0 = 0.0;
  double t1 = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  return true;
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

std::vector<Eigen::Vector2d> rectangle(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<Eigen::Vector2d> transform_polygon(const std::vector<Eigen::Vector2d>& poly, const drivers::Pose2D& pose) {
  const drivers::CachedPose2D frame(pose);
  std::vector<Eigen::Vector2d> out;
  out.reserve(poly.size());
  for (const auto& p : poly) out.push_back(frame.apply(p));
  return out;
}

// The polygon grown outward by `pad` (each edge moved along its outward
// normal, corners mitred).
std::vector<Eigen::Vector2d> pad_polygon(const std::vector<Eigen::Vector2d>& poly, double pad) {
  const std::size_t n = poly.size();
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  const double outward = area2 >= 0.0 ? 1.0 : -1.0;  // counter-clockwise: the right-hand normal
  auto normal = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = (b - a).normalized();
    return Eigen::Vector2d(outward * d.y(), -outward * d.x());
  };
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d n1 = normal(poly[(i + n - 1) % n], poly[i]);
    const Eigen::Vector2d n2 = normal(poly[i], poly[(i + 1) % n]);
    const double c = std::max(1.0 + n1.dot(n2), 0.1);  // limit spikes
    out[i] = poly[i] + pad * (n1 + n2) / c;
  }
  return out;
}

// Felzenszwalb & Huttenlocher's 1D squared distance transform of f (n values)
// into d; v (n) and z (n + 1) are scratch.
void edt_1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    for (;;) {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = static_cast<double>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

void validate(const LocalCostmapConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("LocalCostmap: " + what); };
  if (!(c.resolution_m > 0.0)) fail("resolution must be positive");
  if (!(c.width_m >= 3.0 * c.resolution_m) || !(c.height_m >= 3.0 * c.resolution_m)) fail("window smaller than 3 cells");
  if (c.width_m / c.resolution_m > 10000.0 || c.height_m / c.resolution_m > 10000.0) fail("window over 10000 cells");
  if (!(c.obstacle_range_m >= 0.0) || !(c.raytrace_range_m >= 0.0)) fail("negative range");
  if (!(c.observation_persistence_s >= 0.0) || !(c.update_period_s >= 0.0)) fail("negative time");
  if (!(c.inflation_radius_m >= 0.0) || !(c.cost_scaling_factor >= 0.0)) fail("negative inflation parameter");
  if (!(c.clearing_height_tolerance_m >= 0.0) || !(c.view_height_tolerance_m >= 0.0)) fail("negative height tolerance");
  if (c.layers.empty()) fail("no footprint layers");
  for (std::size_t i = 0; i < c.layers.size(); ++i) {
    const FootprintLayer& l = c.layers[i];
    const std::string name = "layer " + std::to_string(i) + ": ";
    if (!(l.max_height_m > l.min_height_m)) fail(name + "max_height must be above min_height");
    if (l.footprint.size() < 3) fail(name + "footprint needs at least 3 vertices");
    if (!point_in_polygon(l.footprint, 0.0, 0.0)) fail(name + "footprint must contain the base_link origin");
  }
}

}  // namespace

std::vector<FootprintLayer> pioneer_footprint_layers() {
  return {
      {0.03, 0.26, rectangle(-0.23, 0.23, -0.19, 0.19)},  // deck, wheels, bumpers
      {0.26, 0.60, rectangle(-0.09, 0.20, -0.10, 0.10)},  // laser head, mast, stereo bar
  };
}

LocalCostmapConfig load_local_costmap_config(const config::YamlNode& node) {
  node.allow_only({"width", "height", "resolution", "obstacle_range", "raytrace_range", "observation_persistence",
                   "update_period", "inflation_radius", "cost_scaling_factor", "footprint_clearing",
                   "clearing_height_tolerance", "view_height_tolerance", "layers"});
  LocalCostmapConfig c;
  c.width_m = node.number_or("width", c.width_m, 0.5, 100.0, "m");
  c.height_m = node.number_or("height", c.height_m, 0.5, 100.0, "m");
  c.resolution_m = node.number_or("resolution", c.resolution_m, 0.005, 1.0, "m");
  c.obstacle_range_m = node.number_or("obstacle_range", c.obstacle_range_m, 0.0, 100.0, "m");
  c.raytrace_range_m = node.number_or("raytrace_range", c.raytrace_range_m, 0.0, 100.0, "m");
  c.observation_persistence_s = node.number_or("observation_persistence", c.observation_persistence_s, 0.0, 3600.0, "s");
  c.update_period_s = node.number_or("update_period", c.update_period_s, 0.0, 60.0, "s");
  c.inflation_radius_m = node.number_or("inflation_radius", c.inflation_radius_m, 0.0, 5.0, "m");
  c.cost_scaling_factor = node.number_or("cost_scaling_factor", c.cost_scaling_factor, 0.0, 1000.0, "1/m");
  c.footprint_clearing = node.boolean_or("footprint_clearing", c.footprint_clearing);
  c.clearing_height_tolerance_m =
      node.number_or("clearing_height_tolerance", c.clearing_height_tolerance_m, 0.0, 1.0, "m");
  c.view_height_tolerance_m = node.number_or("view_height_tolerance", c.view_height_tolerance_m, 0.0, 1.0, "m");
  if (const auto layers = node.optional("layers")) {
    if (layers->size() == 0) layers->fail("at least one layer");
    c.layers.clear();
    for (std::size_t i = 0; i < layers->size(); ++i) {
      const config::YamlNode l = layers->at(i);
      l.allow_only({"min_height", "max_height", "footprint"});
      FootprintLayer layer;
      layer.min_height_m = l["min_height"].number(-5.0, 5.0, "m");
      layer.max_height_m = l["max_height"].number(-5.0, 5.0, "m");
      if (layer.max_height_m <= layer.min_height_m) l["max_height"].fail("a value above min_height");
      const config::YamlNode fp = l["footprint"];
      if (fp.size() < 3) fp.fail("a polygon of at least 3 [x, y] vertices");
      for (std::size_t k = 0; k < fp.size(); ++k) {
        const auto v = fp.at(k).numbers(2, -5.0, 5.0, "m");
        layer.footprint.emplace_back(v[0], v[1]);
      }
      if (!point_in_polygon(layer.footprint, 0.0, 0.0)) fp.fail("a polygon containing the base_link origin");
      c.layers.push_back(std::move(layer));
    }
  }
  if (c.width_m < 3.0 * c.resolution_m) node["width"].fail("at least 3 cells");
  if (c.height_m < 3.0 * c.resolution_m) node["height"].fail("at least 3 cells");
  return c;
}

LocalCostmap::LocalCostmap(LocalCostmapConfig config) : config_(std::move(config)) {
  validate(config_);
  size_x_ = static_cast<int>(std::lround(config_.width_m / config_.resolution_m));
  size_y_ = static_cast<int>(std::lround(config_.height_m / config_.resolution_m));
  const std::size_t cells = static_cast<std::size_t>(size_x_) * static_cast<std::size_t>(size_y_);
  origin_cx_ = -static_cast<std::int64_t>(size_x_ / 2);
  origin_cy_ = -static_cast<std::int64_t>(size_y_ / 2);
  const double res = config_.resolution_m;
  for (const FootprintLayer& band : config_.layers) {
    Layer l;
    l.last_seen.assign(cells, kNever);
    l.z_lo.assign(cells, 0.0f);
    l.z_hi.assign(cells, 0.0f);
    l.cost.assign(cells, kCostFree);
    l.dist2_cells.assign(cells, static_cast<float>(kBigDist2));
    l.ray_end.assign(cells, 0);
    // Inscribed: the largest circle about the origin inside the polygon;
    // circumscribed: the smallest containing it (costmap_2d's definitions).
    l.inscribed_m = std::numeric_limits<double>::infinity();
    const std::size_t n = band.footprint.size();
    for (std::size_t i = 0; i < n; ++i) {
      l.inscribed_m = std::min(l.inscribed_m, segment_distance(band.footprint[i], band.footprint[(i + 1) % n], {0.0, 0.0}));
      l.circumscribed_m = std::max(l.circumscribed_m, band.footprint[i].norm());
    }
    // Padding moves each vertex by padding times its unit miter offset.
    const std::vector<Eigen::Vector2d> unit = pad_polygon(band.footprint, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      l.miter.push_back(unit[i] - band.footprint[i]);
      l.miter_factor = std::max(l.miter_factor, l.miter.back().norm());
    }
    // Nav2's InflationLayer::computeCost, by squared cell distance. The table
    // reaches at least the inscribed radius, so that the planner's "blocked"
    // band (kCostInscribed) exists even with a small inflation radius.
    const double reach_cells = std::max(config_.inflation_radius_m, l.inscribed_m) / res;
    const auto max_k = static_cast<std::size_t>(std::floor(reach_cells * reach_cells + 1e-9));
    l.cost_by_dist2.assign(max_k + 1, kCostFree);
    for (std::size_t k = 0; k <= max_k; ++k) {
      const double d = std::sqrt(static_cast<double>(k)) * res;
      if (k == 0) {
        l.cost_by_dist2[k] = kCostLethal;
      } else if (d <= l.inscribed_m) {
        l.cost_by_dist2[k] = kCostInscribed;
      } else if (d <= config_.inflation_radius_m) {
        const double factor = std::exp(-config_.cost_scaling_factor * (d - l.inscribed_m));
        l.cost_by_dist2[k] = static_cast<std::uint8_t>((kCostInscribed - 1) * factor);
      }
    }
    layers_.push_back(std::move(l));
  }
  combined_.assign(cells, kCostFree);
  ray_bins_.assign(cells, 0);
  marked_any_.assign(cells, 0);
}

double LocalCostmap::origin_x_m() const { return static_cast<double>(origin_cx_) * config_.resolution_m; }
double LocalCostmap::origin_y_m() const { return static_cast<double>(origin_cy_) * config_.resolution_m; }

Eigen::Vector2d LocalCostmap::cell_center(int ix, int iy) const {
  return {(static_cast<double>(origin_cx_ + ix) + 0.5) * config_.resolution_m,
          (static_cast<double>(origin_cy_ + iy) + 0.5) * config_.resolution_m};
}

double LocalCostmap::obstacle_distance_m(std::size_t layer, int ix, int iy) const {
  const double d2 = static_cast<double>(layers_.at(layer).dist2_cells[index(ix, iy)]);
  return d2 >= 0.5 * kBigDist2 ? 1e6 : std::sqrt(d2) * config_.resolution_m;
}

bool LocalCostmap::update_due(drivers::TimeNs now_ns) const {
  return last_update_ns_ == kNever || now_ns - last_update_ns_ >= drivers::seconds_to_ns(config_.update_period_s);
}

std::uint8_t LocalCostmap::cost_at(double x_m, double y_m) const {
  int ix = 0;
  int iy = 0;
  return world_to_cell(x_m, y_m, &ix, &iy) ? combined_[index(ix, iy)] : kCostNoInformation;
}

std::uint8_t LocalCostmap::layer_cost_at(std::size_t layer, double x_m, double y_m) const {
  const Layer& l = layers_.at(layer);
  int ix = 0;
  int iy = 0;
  return world_to_cell(x_m, y_m, &ix, &iy) ? l.cost[index(ix, iy)] : kCostNoInformation;
}

void LocalCostmap::clear() {
  for (Layer& l : layers_) std::fill(l.last_seen.begin(), l.last_seen.end(), kNever);
  recompute_costs();
}

void LocalCostmap::recenter(const drivers::Pose2D& odom_pose) {
  const double res = config_.resolution_m;
  const auto cx = static_cast<std::int64_t>(std::floor(odom_pose.x_m / res)) - size_x_ / 2;
  const auto cy = static_cast<std::int64_t>(std::floor(odom_pose.y_m / res)) - size_y_ / 2;
  if (cx == origin_cx_ && cy == origin_cy_) return;
  shift_to(cx, cy);
  recompute_costs();
}

void LocalCostmap::clear_footprint(Layer* layer, const FootprintLayer& band, const drivers::Pose2D& pose) {
  const std::vector<Eigen::Vector2d> poly = transform_polygon(band.footprint, pose);
  const double res = config_.resolution_m;
  double x0 = poly[0].x(), x1 = x0, y0 = poly[0].y(), y1 = y0;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  const int ix0 = std::max(0, static_cast<int>(std::floor(x0 / res) - static_cast<double>(origin_cx_)));
  const int ix1 = std::min(size_x_ - 1, static_cast<int>(std::floor(x1 / res) - static_cast<double>(origin_cx_)));
  const int iy0 = std::max(0, static_cast<int>(std::floor(y0 / res) - static_cast<double>(origin_cy_)));
  const int iy1 = std::min(size_y_ - 1, static_cast<int>(std::floor(y1 / res) - static_cast<double>(origin_cy_)));
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Eigen::Vector2d c = cell_center(ix, iy);
      if (point_in_polygon(poly, c.x(), c.y())) layer->last_seen[index(ix, iy)] = kNever;
    }
  }
}

void LocalCostmap::inflate(Layer* layer) {
  const std::size_t cells = layer->last_seen.size();
  bool any = false;
  for (const drivers::TimeNs t : layer->last_seen) any = any || t != kNever;
  if (!any) {
    std::fill(layer->dist2_cells.begin(), layer->dist2_cells.end(), static_cast<float>(kBigDist2));
    std::fill(layer->cost.begin(), layer->cost.end(), kCostFree);
    return;
  }
  // Exact Euclidean distance transform (Felzenszwalb & Huttenlocher, 2012):
  // columns, then rows. O(cells) whatever the clutter.
  const int n_max = std::max(size_x_, size_y_);
  edt_f_.resize(static_cast<std::size_t>(n_max));
  edt_d_.resize(static_cast<std::size_t>(n_max));
  edt_z_.resize(static_cast<std::size_t>(n_max) + 1);
  edt_v_.resize(static_cast<std::size_t>(n_max));
  edt_col_.resize(cells);
  for (int x = 0; x < size_x_; ++x) {
    bool column_has_obstacle = false;
    for (int y = 0; y < size_y_; ++y) {
      const bool lethal = layer->last_seen[index(x, y)] != kNever;
      edt_f_[y] = lethal ? 0.0 : kBigDist2;
      column_has_obstacle = column_has_obstacle || lethal;
    }
    if (column_has_obstacle) {
      edt_1d(edt_f_.data(), size_y_, edt_d_.data(), edt_v_.data(), edt_z_.data());
      for (int y = 0; y < size_y_; ++y) edt_col_[index(x, y)] = edt_d_[y];
    } else {
      for (int y = 0; y < size_y_; ++y) edt_col_[index(x, y)] = kBigDist2;
    }
  }
  const std::size_t table = layer->cost_by_dist2.size();
  for (int y = 0; y < size_y_; ++y) {
    const double* row = edt_col_.data() + index(0, y);
    edt_1d(row, size_x_, edt_d_.data(), edt_v_.data(), edt_z_.data());
    for (int x = 0; x < size_x_; ++x) {
      const double d2 = edt_d_[x];
      const std::size_t i = index(x, y);
      layer->dist2_cells[i] = static_cast<float>(d2);
      // d2 is a sum of two squared integers where it matters: exact.
      layer->cost[i] = d2 < static_cast<double>(table) ? layer->cost_by_dist2[static_cast<std::size_t>(d2)] : kCostFree;
    }
  }
}

void LocalCostmap::recompute_costs() {
  for (Layer& l : layers_) inflate(&l);
  std::fill(combined_.begin(), combined_.end(), kCostFree);
  for (const Layer& l : layers_) {
    for (std::size_t i = 0; i < combined_.size(); ++i) combined_[i] = std::max(combined_[i], l.cost[i]);
  }
}

bool LocalCostmap::polygon_hits_lethal(const Layer& layer, const Eigen::Vector2d* poly, std::size_t n) const {
  const double res = config_.resolution_m;
  double x0 = poly[0].x(), x1 = x0, y0 = poly[0].y(), y1 = y0;
  for (std::size_t k = 1; k < n; ++k) {
    x0 = std::min(x0, poly[k].x());
    x1 = std::max(x1, poly[k].x());
    y0 = std::min(y0, poly[k].y());
    y1 = std::max(y1, poly[k].y());
  }
  const double fx0 = std::floor(x0 / res) - static_cast<double>(origin_cx_);
  const double fx1 = std::floor(x1 / res) - static_cast<double>(origin_cx_);
  const double fy0 = std::floor(y0 / res) - static_cast<double>(origin_cy_);
  const double fy1 = std::floor(y1 / res) - static_cast<double>(origin_cy_);
  if (fx1 < 0.0 || fy1 < 0.0 || fx0 >= size_x_ || fy0 >= size_y_) return false;
  const int ix0 = static_cast<int>(std::max(0.0, fx0));
  const int ix1 = static_cast<int>(std::min(static_cast<double>(size_x_ - 1), fx1));
  const int iy0 = static_cast<int>(std::max(0.0, fy0));
  const int iy1 = static_cast<int>(std::min(static_cast<double>(size_y_ - 1), fy1));
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      if (layer.cost[index(ix, iy)] != kCostLethal) continue;
      const double cx0 = (static_cast<double>(origin_cx_ + ix)) * res;
      const double cy0 = (static_cast<double>(origin_cy_ + iy)) * res;
      if (point_in_polygon(poly, n, cx0 + 0.5 * res, cy0 + 0.5 * res)) return true;
      for (std::size_t k = 0; k < n; ++k) {
        if (segment_hits_box(poly[k], poly[(k + 1) % n], cx0 + kEdgeEps, cx0 + res - kEdgeEps, cy0 + kEdgeEps,
                             cy0 + res - kEdgeEps)) {
          return true;
        }
      }
    }
  }
  return false;
}

// 0: certainly free, 1: certainly colliding, -1: needs the polygon. From the
// distance of the pose's cell centre to the nearest lethal centre (`cell` < 0:
// outside the window, undecided); the pose is within half a cell diagonal of
// that centre.
int LocalCostmap::quick_collision_test(const Layer& layer, std::ptrdiff_t cell, double padding_m) const {
  if (cell < 0) return -1;
  const double res = config_.resolution_m;
  const double hd = res * std::sqrt(0.5);
  const double d2 = static_cast<double>(layer.dist2_cells[static_cast<std::size_t>(cell)]) * res * res;
  const double reach = layer.circumscribed_m + layer.miter_factor * padding_m + 2.0 * hd;
  if (d2 > reach * reach) return 0;  // no lethal cell can reach the polygon
  const double inner = layer.inscribed_m + padding_m - hd;
  if (inner > 0.0 && d2 < inner * inner) return 1;  // a lethal centre inside the inscribed circle
  return -1;
}

bool LocalCostmap::exact_collision_test(std::size_t layer_index, const drivers::Pose2D& pose, double padding_m) const {
  const Layer& layer = layers_[layer_index];
  const std::vector<Eigen::Vector2d>& footprint = config_.layers[layer_index].footprint;
  const std::size_t n = footprint.size();
  // The padded polygon in odom, on the stack for the usual few vertices.
  std::array<Eigen::Vector2d, 16> small;
  std::vector<Eigen::Vector2d> large;
  Eigen::Vector2d* poly = small.data();
  if (n > small.size()) {
    large.resize(n);
    poly = large.data();
  }
  const drivers::CachedPose2D base_in_odom(pose);
  for (std::size_t k = 0; k < n; ++k) poly[k] = base_in_odom.apply(footprint[k] + padding_m * layer.miter[k]);
  return polygon_hits_lethal(layer, poly, n);
}

std::ptrdiff_t LocalCostmap::cell_of(double x_m, double y_m) const {
  int ix = 0;
  int iy = 0;
  return world_to_cell(x_m, y_m, &ix, &iy) ? static_cast<std::ptrdiff_t>(index(ix, iy)) : -1;
}

bool LocalCostmap::layer_footprint_in_collision(std::size_t layer_index, const drivers::Pose2D& pose,
                                                double padding_m) const {
  const int quick = quick_collision_test(layers_.at(layer_index), cell_of(pose.x_m, pose.y_m), padding_m);
  return quick >= 0 ? quick == 1 : exact_collision_test(layer_index, pose, padding_m);
}

bool LocalCostmap::footprint_in_collision(const drivers::Pose2D& pose, double padding_m) const {
  const std::ptrdiff_t cell = cell_of(pose.x_m, pose.y_m);
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const int quick = quick_collision_test(layers_[i], cell, padding_m);
    if (quick == 1 || (quick < 0 && exact_collision_test(i, pose, padding_m))) return true;
  }
  return false;
}

}  // namespace nav
