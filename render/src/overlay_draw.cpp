#include "overlay_draw.h"

#include <GL/osmesa.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/pose2d.h"

namespace render {
namespace {

void colour(const Rgba& c) { glColor4f(c[0], c[1], c[2], c[3]); }

void vertex(const Eigen::Vector3d& p) { glVertex3d(p.x(), p.y(), p.z()); }

// Vertices with one colour each, drawn in one call: immediate mode costs a
// function call per vertex, which dominated a busy frame.
struct ColouredVertices {
  std::vector<float> xyz;
  std::vector<float> rgba;
  void add(double x, double y, double z, const Rgba& c) {
    xyz.insert(xyz.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
    rgba.insert(rgba.end(), c.begin(), c.end());
  }
  void draw(GLenum mode) const {
    if (xyz.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.data());
    glColorPointer(4, GL_FLOAT, 0, rgba.data());
    glDrawArrays(mode, 0, static_cast<GLsizei>(xyz.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
};

void draw_points(const std::vector<Eigen::Vector3d>& points, const Rgba& c, float size_px) {
  if (points.empty()) return;
  ColouredVertices v;
  for (const auto& p : points) v.add(p.x(), p.y(), p.z(), c);
  glPointSize(size_px);
  v.draw(GL_POINTS);
}

void draw_grid(const Grid2D& g) {
  const auto cells = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  if (g.width <= 0 || g.height <= 0 || g.cost.size() != cells || !(g.resolution_m > 0)) return;
  ColouredVertices v;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const float cost = g.cost[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(x)];
      if (!(cost > 0.0f)) continue;  // free or unknown (NaN): leave the scene visible
      const Rgba c = {g.colour[0], g.colour[1], g.colour[2], g.colour[3] * std::fmin(cost, 1.0f)};
      const double x0 = g.origin_m.x() + x * g.resolution_m, y0 = g.origin_m.y() + y * g.resolution_m;
      const double x1 = x0 + g.resolution_m, y1 = y0 + g.resolution_m;
      v.add(x0, y0, g.z_m, c);
      v.add(x1, y0, g.z_m, c);
      v.add(x1, y1, g.z_m, c);
      v.add(x0, y1, g.z_m, c);
    }
  }
  v.draw(GL_QUADS);
}

void draw_box(const Box3& b) {
  colour(b.colour);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  const auto corner = [&b](int i) {
    return Eigen::Vector3d(i & 1 ? b.max.x() : b.min.x(), i & 2 ? b.max.y() : b.min.y(), i & 4 ? b.max.z() : b.min.z());
  };
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if ((i & bit) == 0) {
        vertex(corner(i));
        vertex(corner(i | bit));
      }
    }
  }
  glEnd();
}

void draw_goal(const GoalPose& goal) {
  // A ring where the robot should stop and an arrow along its heading.
  constexpr double kZ = 0.02, kRadius = 0.18, kLength = 0.45;
  constexpr int kSegments = 48;
  glColor4f(1.0f, 0.2f, 0.9f, 1.0f);
  glLineWidth(3.0f);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < kSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSegments;
    glVertex3d(goal.x_m + kRadius * std::cos(a), goal.y_m + kRadius * std::sin(a), kZ);
  }
  glEnd();
  const Eigen::Vector3d o(goal.x_m, goal.y_m, kZ);
  const Eigen::Vector2d heading = drivers::heading(goal.yaw_rad);
  const Eigen::Vector3d ahead(heading.x(), heading.y(), 0.0);
  const Eigen::Vector3d side(-ahead.y(), ahead.x(), 0.0);
  const Eigen::Vector3d tip = o + kLength * ahead;
  glBegin(GL_LINES);
  vertex(o);
  vertex(tip - 0.1 * ahead);
  glEnd();
  glBegin(GL_TRIANGLES);
  vertex(tip);
  vertex(tip - 0.14 * ahead + 0.07 * side);
  vertex(tip - 0.14 * ahead - 0.07 * side);
  glEnd();
}

}  // namespace

void draw_overlays(const Overlays& overlays) {
  glDisable(GL_LIGHTING);
  // Overlays lie on the surfaces they describe: pulling them a hair toward
  // the camera keeps them from flickering into the floor they mark.
  glDepthRange(0.0, 0.9995);
  glDepthFunc(GL_LEQUAL);
  if (overlays.always_on_top) glDisable(GL_DEPTH_TEST);

  // Translucent cells first, without writing depth, so points and lines drawn
  // later are not hidden under them.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const auto& g : overlays.grids) draw_grid(g);
  glDepthMask(GL_TRUE);

  for (const auto& s : overlays.point_sets) draw_points(s.points, s.colour, s.size_px);
  if (!overlays.laser_points.empty()) {
    ColouredVertices v;
    for (const auto& p : overlays.laser_points) v.add(p.p.x(), p.p.y(), p.p.z(), colour_of(p.point_class));
    glPointSize(overlays.laser_point_size_px);
    v.draw(GL_POINTS);
  }
  for (const auto& line : overlays.polylines) {
    if (line.points.size() < 2) continue;
    colour(line.colour);
    glLineWidth(line.width_px);
    glBegin(GL_LINE_STRIP);
    for (const auto& p : line.points) vertex(p);
    glEnd();
  }
  for (const auto& b : overlays.boxes) draw_box(b);
  if (overlays.goal) draw_goal(*overlays.goal);

  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthRange(0.0, 1.0);
  glDepthFunc(GL_LESS);
}

}  // namespace render
