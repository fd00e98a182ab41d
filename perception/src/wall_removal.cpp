#include "wall_removal.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "perception/cloud_fusion.h"

namespace perception::detail {
namespace {

struct Line {
  Eigen::Vector2d point;
  Eigen::Vector2d dir;     // unit
  Eigen::Vector2d normal;  // unit, toward the laser
  double distance(const Eigen::Vector2d& p) const { return std::fabs(normal.dot(p - point)); }
  double along(const Eigen::Vector2d& p) const { return dir.dot(p - point); }
};

struct Run {
  double t0 = 0.0, t1 = 0.0;
  double length() const { return t1 - t0; }
};

std::optional<Line> line_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& origin) {
  const Eigen::Vector2d d = b - a;
  if (d.norm() < 0.1) return std::nullopt;  // too short to give a direction
  Line l{a, d.normalized(), Eigen::Vector2d(-d.y(), d.x()).normalized()};
  if (l.normal.dot(origin - a) < 0.0) l.normal = -l.normal;
  return l;
}

double bearing(const Eigen::Vector2d& p, const Eigen::Vector2d& origin) {
  return std::atan2(p.y() - origin.y(), p.x() - origin.x());
}

// Every laser point with its bearing from the laser, in bearing order.
struct LaserPoints {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> bearings;  // (rad)
};

// Where the ray from `origin` at `bearing_rad` meets the line, as a
// position along it; nullopt for a ray parallel to it.
std::optional<double> along_at_bearing(const Line& line, const Eigen::Vector2d& origin, double bearing_rad) {
  const Eigen::Vector2d u(std::cos(bearing_rad), std::sin(bearing_rad));
  const double facing = line.normal.dot(u);
  if (std::fabs(facing) < 1e-9) return std::nullopt;
  const double s = line.normal.dot(line.point - origin) / facing;
  return line.along(origin + s * u);
}

// Whether the laser saw something in front of the line all along the gap
// between the inliers a and b: points off the line on the laser's side,
// within the bearings between them, that leave no stretch of the line
// longer than max_gap unexplained. One table leg in front of a 1 m gap
// hides 4 cm of it, not the gap (a gap of beams without a return, dropped
// from the cloud, is nothing seen: the line ends there).
bool gap_hidden(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Line& line, const LaserPoints& laser,
                const Eigen::Vector2d& origin, const WallRemovalConfig& c) {
  const double ba = bearing(a, origin);
  const double span = std::remainder(bearing(b, origin) - ba, 2.0 * std::numbers::pi);
  std::vector<double> offsets{0.0, span};  // bearings relative to a's, the gap's ends included
  for (std::size_t i = 0; i < laser.points.size(); ++i) {
    const double s = std::remainder(laser.bearings[i] - ba, 2.0 * std::numbers::pi);
    const bool between = span > 0 ? (s > 0 && s < span) : (s < 0 && s > span);
    if (between && line.normal.dot(laser.points[i] - line.point) > c.inlier_m) offsets.push_back(s);
  }
  if (offsets.size() == 2) return false;
  std::sort(offsets.begin(), offsets.end());
  for (std::size_t i = 1; i < offsets.size(); ++i) {
    const auto t0 = along_at_bearing(line, origin, ba + offsets[i - 1]);
    const auto t1 = along_at_bearing(line, origin, ba + offsets[i]);
    if (!t0 || !t1 || std::fabs(*t1 - *t0) > c.max_gap_m) return false;
  }
  return true;
}

// The longest run of the line's inliers (header).
Run longest_run(std::vector<Eigen::Vector2d> inliers, const Line& line, const LaserPoints& laser,
                const Eigen::Vector2d& origin, const WallRemovalConfig& c) {
  std::sort(inliers.begin(), inliers.end(),
            [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) { return line.along(p) < line.along(q); });
  Run best, run{line.along(inliers.front()), line.along(inliers.front())};
  for (std::size_t i = 1; i < inliers.size(); ++i) {
    const double t = line.along(inliers[i]);
    if (t - run.t1 > c.max_gap_m && !gap_hidden(inliers[i - 1], inliers[i], line, laser, origin, c)) {
      if (run.length() > best.length()) best = run;
      run = Run{t, t};
    }
    run.t1 = t;
  }
  return run.length() > best.length() ? run : best;
}

// The line through the most laser points, from pairs `step` apart in bearing order.
std::optional<Line> best_line(const std::vector<Eigen::Vector2d>& laser, const Eigen::Vector2d& origin,
                              const WallRemovalConfig& c) {
  const std::size_t n = laser.size();
  const std::size_t step = std::max<std::size_t>(1, n / 20);
  const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(c.hypotheses));
  std::optional<Line> best;
  std::size_t best_count = 0;
  for (std::size_t i = 0; i < n; i += stride) {
    const auto line = line_through(laser[i], laser[(i + step) % n], origin);
    if (!line) continue;
    const auto count = static_cast<std::size_t>(std::count_if(
        laser.begin(), laser.end(), [&](const Eigen::Vector2d& p) { return line->distance(p) <= c.inlier_m; }));
    if (count > best_count) {
      best = line;
      best_count = count;
    }
  }
  return best;
}

}  // namespace

WallRemovalResult remove_walls(const pcl::PointCloud<pcl::PointXYZRGB>& cloud, const Eigen::Vector2d& origin,
                               const WallRemovalConfig& c) {
  std::vector<std::pair<double, Eigen::Vector2d>> by_bearing;
  for (const auto& p : cloud) {
    if (is_laser_point(p)) by_bearing.emplace_back(bearing(Eigen::Vector2d(p.x, p.y), origin), Eigen::Vector2d(p.x, p.y));
  }
  std::sort(by_bearing.begin(), by_bearing.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
  LaserPoints all_laser;
  for (const auto& [b, p] : by_bearing) all_laser.bearings.push_back(b), all_laser.points.push_back(p);
  std::vector<Eigen::Vector2d> laser = all_laser.points;
  std::vector<bool> removed(cloud.size(), false);
  WallRemovalResult result;
  for (int w = 0; w < c.max_walls && laser.size() >= 10; ++w) {
    const std::optional<Line> line = best_line(laser, origin, c);
    if (!line) break;
    std::vector<Eigen::Vector2d> inliers, rest;
    for (const Eigen::Vector2d& p : laser) (line->distance(p) <= c.inlier_m ? inliers : rest).push_back(p);
    laser = std::move(rest);  // a line that is not a wall is not sought again either
    if (inliers.size() < 2) break;
    const Run run = longest_run(inliers, *line, all_laser, origin, c);
    if (run.length() < c.min_length_m) continue;
    ++result.walls;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector2d q(cloud[i].x, cloud[i].y);
      const double band = c.band_m + c.band_growth_per_m2 * (q - origin).squaredNorm();
      const double t = line->along(q);
      if (line->distance(q) <= band && t >= run.t0 - band && t <= run.t1 + band) removed[i] = true;
    }
  }
  result.cloud.reset(new pcl::PointCloud<pcl::PointXYZRGB>);
  result.cloud->reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!removed[i]) result.cloud->push_back(cloud[i]);
  }
  return result;
}

}  // namespace perception::detail
