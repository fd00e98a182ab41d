#pragma once
// Plane geometry the region and edge assertions share (never_enters,
// never_crosses, stops_before_edge): segments, simple polygons and the
// robot's footprint, in world metres. Touching counts as meeting
// everywhere: a footprint that reaches a line has crossed it.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace sim::planar {

using Polygon = std::vector<Eigen::Vector2d>;  // vertices in order, either orientation; closed implicitly

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// Whether segments pq and ab share a point (touching and collinear overlap count).
bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// Whether x lies inside or on the boundary of the simple polygon (convex or not).
bool contains(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& x);

// Whether two simple polygons share a point: an edge of one meets an edge of
// the other, or one lies wholly inside the other. A region thinner than the
// gap between two footprint corners is caught by the edges.
bool polygons_meet(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b);

// Whether the polygon and the segment share a point.
bool polygon_meets_segment(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& from, const Eigen::Vector2d& to);

// Why `polygon` is not a simple polygon with an area ("" when it is one):
// fewer than 3 vertices, two equal neighbours, two edges that cross or
// touch (other than neighbours at their shared vertex), or no area.
std::string simplicity_problem(std::span<const Eigen::Vector2d> polygon);

// The corners of a box of `size` (length along its yaw, width across) centred
// at `center`, counter-clockwise.
Polygon oriented_box(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double yaw_rad);

}  // namespace sim::planar
