// LocalCostmap's update: the window's shift, the persistence, the clearing
// rays and the marks (paper 2, section 4 and Table 1; the differences from
// costmap_2d are listed in local_costmap.h).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstring>

#include "nav/local_costmap.h"

namespace nav {
namespace {

// Heights are stored as float and voxel means are rounded: a level laser's
// ray and its own returns may differ by this much (m).
constexpr double kHeightRoundingM = 1e-3;

// Largest t in [0, 1] with a + t (b - a) inside the box (a must be inside).
double exit_parameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double x0, double x1, double y0,
                      double y1) {
  double t = 1.0;
  const double dx = b.x() - a.x();
  const double dy = b.y() - a.y();
  if (dx > 0.0) t = std::min(t, (x1 - a.x()) / dx);
  if (dx < 0.0) t = std::min(t, (x0 - a.x()) / dx);
  if (dy > 0.0) t = std::min(t, (y1 - a.y()) / dy);
  if (dy < 0.0) t = std::min(t, (y0 - a.y()) / dy);
  return std::max(0.0, t);
}

// Where clearing rays may end: the window shrunk by kEdgeEps, and the
// planar ray length.
struct RayWindow {
  double x0, x1, y0, y1;  // odom (m)
  double range;           // raytrace_range (m)
};

// The ray from `origin` to the point `w` (odom), cut at the range and at the
// window, into *end; returns the fraction of the segment kept. `inside`:
// whether w is in the window.
double cut_ray(const RayWindow& win, const Eigen::Vector2d& origin, const Eigen::Vector2d& w, bool inside,
               Eigen::Vector2d* end) {
  *end = w;
  double t = 1.0;
  const double len = (*end - origin).norm();
  const bool cut = len > win.range;
  if (cut) {
    t = win.range / len;
    *end = origin + (*end - origin) * t;
  }
  if (cut || !inside) {
    if (!(end->x() >= win.x0 && end->x() <= win.x1 && end->y() >= win.y0 && end->y() <= win.y1)) {
      const double e = exit_parameter(origin, *end, win.x0, win.x1, win.y0, win.y1);
      *end = origin + (*end - origin) * e;
      t *= e;
    }
  }
  return t;
}

// costmap_2d's updateOrigin for one grid, in place: new cell (x, y) takes
// old cell (x + dx, y + dy), cells coming in get `fill`. Rows are visited in
// the order that reads each source row before it is overwritten.
template <typename T>
void shift_grid(std::vector<T>* grid, int sx, int sy, std::int64_t dx, std::int64_t dy, T fill) {
  T* g = grid->data();
  if (dx <= -sx || dx >= sx || dy <= -sy || dy >= sy) {
    std::fill(grid->begin(), grid->end(), fill);
    return;
  }
  const int x_lo = static_cast<int>(std::max<std::int64_t>(0, -dx));
  const int x_hi = static_cast<int>(std::min<std::int64_t>(sx, sx - dx));
  const int y_lo = static_cast<int>(std::max<std::int64_t>(0, -dy));
  const int y_hi = static_cast<int>(std::min<std::int64_t>(sy, sy - dy));
  const auto row = [&](int y) {
    T* dst = g + static_cast<std::ptrdiff_t>(y) * sx;
    const T* src = g + static_cast<std::ptrdiff_t>(y + dy) * sx + dx;
    std::memmove(dst + x_lo, src + x_lo, sizeof(T) * static_cast<std::size_t>(x_hi - x_lo));
    std::fill(dst, dst + x_lo, fill);
    std::fill(dst + x_hi, dst + sx, fill);
  };
  if (dy >= 0) {
    for (int y = y_lo; y < y_hi; ++y) row(y);
  } else {
    for (int y = y_hi - 1; y >= y_lo; --y) row(y);
  }
  std::fill(g, g + static_cast<std::ptrdiff_t>(y_lo) * sx, fill);
  std::fill(g + static_cast<std::ptrdiff_t>(y_hi) * sx, g + static_cast<std::ptrdiff_t>(sy) * sx, fill);
}

}  // namespace

struct LocalCostmap::RayStart {
  double ox = 0.0, oy = 0.0, oz = 0.0;  // the sensor in base_link (m)
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // ... on the plane, in odom (m)
  int ix = 0, iy = 0;      // its cell
  bool can_clear = false;  // the cell is in the window: rays start there
  RayWindow win{};
  double obstacle_range2 = 0.0;  // (m^2)
};

void LocalCostmap::shift_to(std::int64_t origin_cx, std::int64_t origin_cy) {
  const std::int64_t dx = origin_cx - origin_cx_;
  const std::int64_t dy = origin_cy - origin_cy_;
  origin_cx_ = origin_cx;
  origin_cy_ = origin_cy;
  for (Layer& l : layers_) {
    shift_grid(&l.last_seen, size_x_, size_y_, dx, dy, kNever);
    shift_grid(&l.z_lo, size_x_, size_y_, dx, dy, 0.0f);
    shift_grid(&l.z_hi, size_x_, size_y_, dx, dy, 0.0f);
  }
}

void LocalCostmap::update(const std::vector<CostmapObservation>& observations, const drivers::Pose2D& odom_pose,
                          drivers::TimeNs stamp_ns) {
  std::vector<ObservationRef> refs;
  refs.reserve(observations.size());
  for (const CostmapObservation& o : observations) {
    refs.push_back({o.points_base.data(), o.points_base.size(), o.origin_base, &o.view});
  }
  update_from(refs.data(), refs.size(), odom_pose, stamp_ns);
}

void LocalCostmap::update(const std::vector<Eigen::Vector3f>& points_base, const Eigen::Vector3f& sensor_origin_base,
                          const drivers::Pose2D& odom_pose, drivers::TimeNs stamp_ns) {
  static const SensorView kEverything;
  const ObservationRef ref{points_base.data(), points_base.size(), sensor_origin_base, &kEverything};
  update_from(&ref, 1, odom_pose, stamp_ns);
}

void LocalCostmap::update_from(const ObservationRef* observations, std::size_t count, const drivers::Pose2D& odom_pose,
                               drivers::TimeNs stamp_ns) {
  const double res = config_.resolution_m;
  {
    const auto cx = static_cast<std::int64_t>(std::floor(odom_pose.x_m / res)) - size_x_ / 2;
    const auto cy = static_cast<std::int64_t>(std::floor(odom_pose.y_m / res)) - size_y_ / 2;
    if (cx != origin_cx_ || cy != origin_cy_) shift_to(cx, cy);
  }
  // Short-term memory (section 4): forget what was not seen for too long,
  // where a sensor could have seen it.
  forget_observed(observations, count, odom_pose, stamp_ns - drivers::seconds_to_ns(config_.observation_persistence_s));

  // Clear first, then mark (costmap_2d's updateBounds order), so that a ray
  // passing through an obstacle seen in the same update does not erase it.
  marks_.clear();
  // Which cells hold a mark of any layer before the clearing (clearing only
  // removes marks, so this stays a superset while the rays run).
  // Only the viewed observations' rays read it.
  bool viewed = false;
  for (std::size_t k = 0; k < count; ++k) viewed = viewed || observations[k].view->kind() != SensorView::Kind::kEverything;
  if (viewed) {
    std::fill(marked_any_.begin(), marked_any_.end(), 0);
    for (const Layer& l : layers_) {
      for (std::size_t i = 0; i < marked_any_.size(); ++i) marked_any_[i] |= static_cast<std::uint8_t>(l.last_seen[i] != kNever);
    }
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (observations[k].view->kind() == SensorView::Kind::kEverything) {
      mark_and_clear_planar(observations[k], odom_pose);
    } else {
      mark_and_clear_viewed(observations[k], odom_pose);
    }
  }
  // A cell's heights are those of this update's points; the marks of one
  // update add up.
  for (const Mark& m : marks_) {
    Layer& l = layers_[m.layer];
    const auto c = static_cast<std::size_t>(m.cell);
    if (l.last_seen[c] != stamp_ns) {
      l.last_seen[c] = stamp_ns;
      l.z_lo[c] = m.z_lo;
      l.z_hi[c] = m.z_hi;
    } else {
      l.z_lo[c] = std::min(l.z_lo[c], m.z_lo);
      l.z_hi[c] = std::max(l.z_hi[c], m.z_hi);
    }
  }
  if (config_.footprint_clearing) {
    for (std::size_t li = 0; li < layers_.size(); ++li) clear_footprint(&layers_[li], config_.layers[li], odom_pose);
  }
  recompute_costs();
  last_update_ns_ = stamp_ns;
}

void LocalCostmap::forget_observed(const ObservationRef* observations, std::size_t count,
                                   const drivers::Pose2D& odom_pose, drivers::TimeNs keep_after) {
  bool everything = false;
  for (std::size_t k = 0; k < count; ++k) everything = everything || observations[k].view->kind() == SensorView::Kind::kEverything;
  if (everything) {
    for (Layer& l : layers_) {
      for (drivers::TimeNs& t : l.last_seen) {
        if (t < keep_after) t = kNever;  // kNever is below anything
      }
    }
    return;
  }
  if (count == 0) return;
  // Occlusion: a sensor observes a cell only up to its farthest return in the
  // cell's bearing (0.5 degree bins; no return: nothing observed there). The
  // far side of a ring of boxes is in the laser's aperture and range, but
  // hidden by its near side; forgetting it opened a way in that was never seen.
  constexpr int kBins = 720;
  const double bin_per_rad = kBins / (2.0 * std::numbers::pi);
  auto bin_of = [&](double dx, double dy) {
    const int b = static_cast<int>(std::floor((std::atan2(dy, dx) + std::numbers::pi) * bin_per_rad));
    return std::clamp(b, 0, kBins - 1);
  };
  reach_.assign(count * kBins, -1.0f);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3f& o = observations[k].origin_base;
    for (std::size_t j = 0; j < observations[k].count; ++j) {
      const Eigen::Vector3f& p = observations[k].points[j];
      const float dx = p.x() - o.x(), dy = p.y() - o.y();
      float& r = reach_[k * kBins + static_cast<std::size_t>(bin_of(dx, dy))];
      r = std::max(r, std::sqrt(dx * dx + dy * dy));
    }
  }
  const double margin = 2.0 * config_.resolution_m;
  const drivers::CachedPose2D odom_to_base(drivers::inverse(odom_pose));
  const double tol = config_.view_height_tolerance_m;
  for (Layer& l : layers_) {
    for (int iy = 0; iy < size_y_; ++iy) {
      for (int ix = 0; ix < size_x_; ++ix) {
        const std::size_t i = index(ix, iy);
        if (l.last_seen[i] == kNever || l.last_seen[i] >= keep_after) continue;
        const Eigen::Vector2d b = odom_to_base.apply(cell_center(ix, iy));
        for (std::size_t k = 0; k < count; ++k) {
          const Eigen::Vector3f& o = observations[k].origin_base;
          const double dx = b.x() - o.x(), dy = b.y() - o.y();
          const float r = reach_[k * kBins + static_cast<std::size_t>(bin_of(dx, dy))];
          if (r < 0.0f || std::hypot(dx, dy) > r + margin) continue;  // hidden, or nothing returned there
          if (observations[k].view->observes(b.x(), b.y(), l.z_lo[i], l.z_hi[i], tol)) {
            l.last_seen[i] = kNever;
            break;
          }
        }
      }
    }
  }
}

// What both ray passes start from: the sensor's place on the plane (its
// height only enters the range and, for viewed observations, the rays'
// heights), its cell, and the window the rays are cut at.
LocalCostmap::RayStart LocalCostmap::ray_start(const ObservationRef& obs, const drivers::CachedPose2D& base_in_odom) const {
  const double res = config_.resolution_m;
  RayStart r;
  r.ox = static_cast<double>(obs.origin_base.x());
  r.oy = static_cast<double>(obs.origin_base.y());
  r.oz = static_cast<double>(obs.origin_base.z());
  r.origin = base_in_odom.apply({r.ox, r.oy});
  r.can_clear = world_to_cell(r.origin.x(), r.origin.y(), &r.ix, &r.iy);
  r.win = {origin_x_m() + kEdgeEps, origin_x_m() + size_x_ * res - kEdgeEps, origin_y_m() + kEdgeEps,
           origin_y_m() + size_y_ * res - kEdgeEps, config_.raytrace_range_m};
  r.obstacle_range2 = config_.obstacle_range_m * config_.obstacle_range_m;
  return r;
}

void LocalCostmap::mark_and_clear_planar(const ObservationRef& obs, const drivers::Pose2D& odom_pose) {
  const drivers::CachedPose2D base_in_odom(odom_pose);
  const auto [ox, oy, oz, origin, origin_ix, origin_iy, can_clear, win, obstacle_range2] = ray_start(obs, base_in_odom);
  for (std::size_t k = 0; k < obs.count; ++k) {
    const Eigen::Vector3f& p = obs.points[k];
    const double px = static_cast<double>(p.x());
    const double py = static_cast<double>(p.y());
    const double pz = static_cast<double>(p.z());
    if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(pz)) continue;
    // Section 4: a point counts only where it meets a part of the robot
    // (floor and overhead points leave at once).
    bool in_some_band = false;
    for (const FootprintLayer& band : config_.layers) {
      in_some_band = in_some_band || (pz >= band.min_height_m && pz < band.max_height_m);
    }
    if (!in_some_band) continue;
    const Eigen::Vector2d w = base_in_odom.apply({px, py});
    const double r2 = (px - ox) * (px - ox) + (py - oy) * (py - oy) + (pz - oz) * (pz - oz);
    int ix = -1;
    int iy = -1;
    const bool inside = world_to_cell(w.x(), w.y(), &ix, &iy);
    for (std::size_t li = 0; li < layers_.size(); ++li) {
      const FootprintLayer& band = config_.layers[li];
      if (pz < band.min_height_m || pz >= band.max_height_m) continue;
      Layer& layer = layers_[li];
      if (inside && r2 <= obstacle_range2) {
        marks_.push_back({static_cast<std::uint32_t>(li), static_cast<std::int32_t>(index(ix, iy)), p.z(), p.z()});
      }
      if (!can_clear) continue;
      int ex = ix;
      int ey = iy;
      Eigen::Vector2d end;
      if (cut_ray(win, origin, w, inside, &end) < 1.0 || !inside) {
        if (!world_to_cell(end.x(), end.y(), &ex, &ey)) continue;
      }
      // Many points end in the same cell: trace each end cell once.
      const std::size_t e = index(ex, ey);
      if (layer.ray_end[e] == 0) {
        layer.ray_end[e] = 1;
        layer.ray_ends.push_back(static_cast<std::int32_t>(e));
      }
    }
  }
  for (Layer& layer : layers_) {
    for (const std::int32_t e : layer.ray_ends) {
      clear_ray(&layer, origin_ix, origin_iy, e % size_x_, e / size_x_);
      layer.ray_end[static_cast<std::size_t>(e)] = 0;
    }
    layer.ray_ends.clear();
  }
}

void LocalCostmap::clear_ray(Layer* layer, int x0, int y0, int x1, int y1) {
  // Bresenham from the sensor's cell up to, not including, the end cell
  // (costmap_2d's raytraceLine with ClearCell).
  const int dx = std::abs(x1 - x0);
  const int dy = std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  int err = dx - dy;
  int x = x0;
  int y = y0;
  drivers::TimeNs* cells = layer->last_seen.data();
  while (x != x1 || y != y1) {
    cells[index(x, y)] = kNever;
    const int e2 = 2 * err;
    if (e2 > -dy) {
      err -= dy;
      x += sx;
    }
    if (e2 < dx) {
      err += dx;
      y += sy;
    }
  }
}

void LocalCostmap::mark_and_clear_viewed(const ObservationRef& obs, const drivers::Pose2D& odom_pose) {
  const double res = config_.resolution_m;  // also the rays' height bins
  const bool laser = obs.view->kind() == SensorView::Kind::kPlanarLaser;
  const drivers::CachedPose2D base_in_odom(odom_pose);
  const auto [ox, oy, oz, origin, origin_ix, origin_iy, can_clear, win, obstacle_range2] = ray_start(obs, base_in_odom);
  height_rays_.clear();
  for (std::size_t k = 0; k < obs.count; ++k) {
    const Eigen::Vector3f& p = obs.points[k];
    const double px = static_cast<double>(p.x());
    const double py = static_cast<double>(p.y());
    const double pz = static_cast<double>(p.z());
    if (!std::isfinite(px) || !std::isfinite(py) || !std::isfinite(pz)) continue;
    const Eigen::Vector2d w = base_in_odom.apply({px, py});
    int ix = -1;
    int iy = -1;
    const bool inside = world_to_cell(w.x(), w.y(), &ix, &iy);
    const double r2 = (px - ox) * (px - ox) + (py - oy) * (py - oy) + (pz - oz) * (pz - oz);
    // The layers the point's ray may clear: its band's (as in the planar
    // case), and for a laser point the bands below, which it marks too.
    std::uint32_t layers = 0;
    bool in_some_band = false;
    for (const FootprintLayer& band : config_.layers) in_some_band = in_some_band || (pz >= band.min_height_m && pz < band.max_height_m);
    for (std::size_t li = 0; li < config_.layers.size() && li < 32; ++li) {
      const FootprintLayer& band = config_.layers[li];
      if ((pz >= band.min_height_m && pz < band.max_height_m) || (laser && band.max_height_m <= pz)) layers |= 1u << li;
    }
    // Section 4: only what meets a part of the robot marks, and (as in the
    // planar case) clears: rays to the floor and the ceiling would clear
    // low objects the camera sees past, but the accumulated cloud holds
    // points seen from the last k poses, and rays from here to them crossed
    // a closed ring of boxes until the robot found a way in.
    if (!in_some_band) continue;
    if (inside && r2 <= obstacle_range2) mark_point(static_cast<std::int32_t>(index(ix, iy)), p.z(), laser);
    if (!can_clear) continue;
    int ex = ix;
    int ey = iy;
    Eigen::Vector2d end;
    const double t = cut_ray(win, origin, w, inside, &end);
    if (t < 1.0 || !inside) {
      if (!world_to_cell(end.x(), end.y(), &ex, &ey)) continue;
    }
    // Many points end in the same cell at about the same height: trace each
    // (end cell, height bin) once.
    const auto end_z = static_cast<float>(oz + (pz - oz) * t);
    const int bin = std::clamp(static_cast<int>(std::floor((end_z - kRayHeightBinsFrom_m) / res)), 0, kRayHeightBins - 1);
    const std::size_t e = index(ex, ey);
    const std::uint64_t bit = std::uint64_t{1} << bin;
    if ((ray_bins_[e] & bit) == 0) {
      ray_bins_[e] |= bit;
      height_rays_.push_back({static_cast<std::int32_t>(e), end_z, end, layers});
    }
  }
  for (const HeightRay& ray : height_rays_) {
    clear_height_ray(origin, static_cast<float>(oz), origin_ix, origin_iy, ray);
    ray_bins_[static_cast<std::size_t>(ray.end_cell)] = 0;
  }
}

void LocalCostmap::mark_point(std::int32_t cell, float z, bool laser) {
  for (std::size_t li = 0; li < layers_.size(); ++li) {
    const FootprintLayer& band = config_.layers[li];
    if (z >= band.min_height_m && z < band.max_height_m) {
      marks_.push_back({static_cast<std::uint32_t>(li), cell, z, z});
    } else if (laser && band.max_height_m <= z) {
      // Below a laser return nothing was observed: the band counts as hit,
      // with the heights from its bottom up to the return.
      marks_.push_back({static_cast<std::uint32_t>(li), cell, static_cast<float>(band.min_height_m), z});
    }
  }
}

void LocalCostmap::clear_height_ray(const Eigen::Vector2d& origin, float origin_z, int x0, int y0, const HeightRay& ray) {
  const int x1 = ray.end_cell % size_x_;
  const int y1 = ray.end_cell / size_x_;
  const double res = config_.resolution_m;
  // The ray's height over a cell: from the cell centre's position along the
  // major axis of the exact segment (t = 0 at the origin, 1 at the end),
  // with half a cell's change of height added to the tolerance.
  const Eigen::Vector2d d = ray.end_xy - origin;
  const bool x_major = std::fabs(d.x()) >= std::fabs(d.y());
  const double d_major = x_major ? d.x() : d.y();
  const double o_major = x_major ? origin.x() : origin.y();
  const double c0_major = (static_cast<double>(x_major ? origin_cx_ : origin_cy_) + 0.5) * res;
  const double dz = static_cast<double>(ray.end_z) - static_cast<double>(origin_z);
  const double inv = std::fabs(d_major) > 1e-12 ? 1.0 / d_major : 0.0;
  const double tol = config_.clearing_height_tolerance_m + kHeightRoundingM + 0.5 * std::fabs(dz) * res * std::fabs(inv);
  // Bresenham from the sensor's cell up to, not including, the end cell.
  const int adx = std::abs(x1 - x0);
  const int ady = std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  int err = adx - ady;
  int x = x0;
  int y = y0;
  const std::uint8_t* marked = marked_any_.data();
  while (x != x1 || y != y1) {
    const std::size_t i = index(x, y);
    if (marked[i] != 0) {  // most cells are free: the height only where a mark is
      const double c_major = c0_major + static_cast<double>(x_major ? x : y) * res;
      const double t = inv != 0.0 ? std::clamp((c_major - o_major) * inv, 0.0, 1.0) : 1.0;
      const double h = static_cast<double>(origin_z) + dz * t;
      for (std::size_t li = 0; li < layers_.size(); ++li) {
        Layer& l = layers_[li];
        if ((ray.layers >> li & 1u) != 0 && l.last_seen[i] != kNever && h >= static_cast<double>(l.z_lo[i]) - tol &&
            h <= static_cast<double>(l.z_hi[i]) + tol) {
          l.last_seen[i] = kNever;
        }
      }
    }
    const int e2 = 2 * err;
    if (e2 > -ady) {
      err -= ady;
      x += sx;
    }
    if (e2 < adx) {
      err += adx;
      y += sy;
    }
  }
}

}  // namespace nav
