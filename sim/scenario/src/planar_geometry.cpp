#include "planar_geometry.h"

#include <algorithm>
#include <cmath>

namespace sim::planar {
namespace {

// Whether x, known to be collinear with s-e, lies within their bounding box.
bool on_segment(const Eigen::Vector2d& s, const Eigen::Vector2d& e, const Eigen::Vector2d& x) {
  return x.x() >= std::min(s.x(), e.x()) && x.x() <= std::max(s.x(), e.x()) && x.y() >= std::min(s.y(), e.y()) &&
         x.y() <= std::max(s.y(), e.y());
}

double signed_area(std::span<const Eigen::Vector2d> polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice;
}

}  // namespace

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p), d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(p, q, a)) || (d2 == 0 && on_segment(p, q, b)) || (d3 == 0 && on_segment(a, b, p)) ||
         (d4 == 0 && on_segment(a, b, q));
}

bool contains(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& x) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[j];
    const Eigen::Vector2d& b = polygon[i];
    if (cross(b - a, x - a) == 0 && on_segment(a, b, x)) return true;  // on the boundary
    // Even-odd rule: a ray toward +x crosses the edges an odd number of times from inside.
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) in = !in;
  }
  return in;
}

bool polygons_meet(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (polygon_meets_segment(b, a[i], a[(i + 1) % a.size()])) return true;
  }
  return contains(a, b.front());  // b wholly inside a (a inside b was caught by a's first edge)
}

bool polygon_meets_segment(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (segments_meet(polygon[i], polygon[(i + 1) % polygon.size()], from, to)) return true;
  }
  return contains(polygon, from);  // the segment wholly inside
}

std::string simplicity_problem(std::span<const Eigen::Vector2d> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return "at least 3 points";
  for (std::size_t i = 0; i < n; ++i) {
    if ((polygon[i] - polygon[(i + 1) % n]).norm() < 1e-6) return "no two equal points in a row (point " + std::to_string(i) + ")";
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      const Eigen::Vector2d &p = polygon[i], &q = polygon[(i + 1) % n], &a = polygon[j], &b = polygon[(j + 1) % n];
      if (!neighbours && segments_meet(p, q, a, b)) {
        return "a simple polygon (edges " + std::to_string(i) + " and " + std::to_string(j) + " cross or touch)";
      }
      // Neighbours share one vertex; folding back along each other is a crossing too.
      if (neighbours && std::fabs(cross(q - p, b - a)) < 1e-12 && (q - p).dot(b - a) < 0) {
        return "a simple polygon (edges " + std::to_string(i) + " and " + std::to_string(j) + " fold back)";
      }
    }
  }
  if (std::fabs(signed_area(polygon)) < 1e-6) return "a polygon with an area (its points lie on a line)";
  return "";
}

Polygon oriented_box(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double yaw_rad) {
  const Eigen::Vector2d along(std::cos(yaw_rad), std::sin(yaw_rad)), across(-along.y(), along.x());
  const Eigen::Vector2d l = 0.5 * size.x() * along, w = 0.5 * size.y() * across;
  return {center - l - w, center + l - w, center + l + w, center - l + w};
}

}  // namespace sim::planar
