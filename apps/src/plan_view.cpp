#include "apps/plan_view.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace apps {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  void set(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const auto i = static_cast<std::size_t>(3 * (y * width + x));
    rgb[i] = c[0], rgb[i + 1] = c[1], rgb[i + 2] = c[2];
  }
};

// Points on the shape's surface, in the world, enough for its footprint.
std::vector<Eigen::Vector3d> outline_points(const sim::PlacedGeometry& g) {
  std::vector<Eigen::Vector3d> local;
  constexpr int kRing = 24;
  const auto ring = [&](double r, double z) {
    for (int i = 0; i < kRing; ++i) {
      const double a = 2 * std::numbers::pi * i / kRing;
      local.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  };
  if (const auto* b = std::get_if<sim::Box>(g.geometry)) {
    for (int i = 0; i < 8; ++i) {
      local.emplace_back((i & 1 ? 0.5 : -0.5) * b->size.x(), (i & 2 ? 0.5 : -0.5) * b->size.y(), (i & 4 ? 0.5 : -0.5) * b->size.z());
    }
  } else if (const auto* c = std::get_if<sim::Cylinder>(g.geometry)) {
    ring(c->radius, -c->length / 2);
    ring(c->radius, c->length / 2);
  } else if (const auto* s = std::get_if<sim::Sphere>(g.geometry)) {
    ring(s->radius, 0.0);
    local.emplace_back(0, 0, s->radius);
    local.emplace_back(0, 0, -s->radius);
  } else {
    const auto& m = std::get<sim::Mesh>(*g.geometry);
    for (const auto& v : m.mesh->vertices) local.push_back(v.cast<double>().cwiseProduct(m.scale));
  }
  for (auto& p : local) p = g.pose * p;
  return local;
}

// Andrew's monotone chain: the convex hull of the points' xy, CCW.
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

struct Frame {
  double min_x, max_y, ppm;
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& w) const { return {(w.x() - min_x) * ppm, (max_y - w.y()) * ppm}; }
};

void fill_convex(Image* img, const std::vector<Eigen::Vector2d>& poly, const Rgb& c) {
  if (poly.size() < 3) return;
  double lo_x = 1e18, hi_x = -1e18, lo_y = 1e18, hi_y = -1e18;
  for (const auto& p : poly) lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x()), lo_y = std::min(lo_y, p.y()), hi_y = std::max(hi_y, p.y());
  const int x0 = std::max(0, static_cast<int>(std::floor(lo_x))), x1 = std::min(img->width - 1, static_cast<int>(std::ceil(hi_x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo_y))), y1 = std::min(img->height - 1, static_cast<int>(std::ceil(hi_y)));
  // Pixel rows flip y, so the world's CCW hull is CW here: inside is cross <= 0.
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d q(x + 0.5, y + 0.5);
      bool inside = true;
      for (std::size_t i = 0; i < poly.size() && inside; ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        inside = (b.x() - a.x()) * (q.y() - a.y()) - (b.y() - a.y()) * (q.x() - a.x()) <= 0;
      }
      if (inside) img->set(x, y, c);
    }
  }
}

void line(Image* img, Eigen::Vector2d a, Eigen::Vector2d b, const Rgb& c, int thickness) {
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length * 2)));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    for (int dy = -thickness; dy <= thickness; ++dy) {
      for (int dx = -thickness; dx <= thickness; ++dx) img->set(static_cast<int>(p.x()) + dx, static_cast<int>(p.y()) + dy, c);
    }
  }
}

void write_png(const std::filesystem::path& file, const Image& img) {
  const std::string tmp = file.string() + ".tmp";
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (fp == nullptr) throw std::runtime_error("cannot write " + tmp);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    throw std::runtime_error("libpng failed writing " + tmp);
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y) {
    png_write_row(png, img.rgb.data() + static_cast<std::size_t>(3 * y * img.width));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) throw std::runtime_error("cannot write " + tmp);
  std::filesystem::rename(tmp, file);
}

struct Footprint {
  std::string body;
  double top_z;
  std::vector<Eigen::Vector2d> hull;  // world (m)
  Rgb colour;
  std::array<double, 3> rgb;  // shaded, 0..1
};

// Every shape's footprint, lowest first (taller ones drawn over them).
std::vector<Footprint> footprints(const sim::World& world) {
  std::vector<Footprint> prints;
  for (const auto& g : world.shapes()) {
    Footprint f{g.body, -1e18, {}, {}, {}};
    std::vector<Eigen::Vector2d> xy;
    for (const auto& p : outline_points(g)) {
      f.top_z = std::max(f.top_z, p.z());
      xy.emplace_back(p.x(), p.y());
    }
    f.hull = hull(xy);
    // Brighter the taller: floors dark, table tops mid, walls bright.
    const double shade = 0.45 + 0.55 * std::clamp((f.top_z + 1.0) / 2.5, 0.0, 1.0);
    for (std::size_t i = 0; i < 3; ++i) {
      f.rgb[i] = std::clamp(g.material->rgba[i] * shade, 0.0, 1.0);
      f.colour[i] = static_cast<std::uint8_t>(std::lround(255.0 * f.rgb[i]));
    }
    prints.push_back(std::move(f));
  }
  if (prints.empty()) throw std::runtime_error("plan view: the world has no shapes");
  std::stable_sort(prints.begin(), prints.end(), [](const auto& a, const auto& b) { return a.top_z < b.top_z; });
  return prints;
}

}  // namespace

nlohmann::json plan_view_json(const sim::World& world, const render::Bounds& focus) {
  nlohmann::json j;
  j["focus_m"] = {{focus.min.x(), focus.min.y()}, {focus.max.x(), focus.max.y()}};
  j["footprints"] = nlohmann::json::array();
  for (const auto& f : footprints(world)) {
    nlohmann::json hull_m = nlohmann::json::array();
    for (const auto& p : f.hull) hull_m.push_back({p.x(), p.y()});
    j["footprints"].push_back({{"body", f.body}, {"top_z_m", f.top_z}, {"rgb", f.rgb}, {"hull_m", hull_m}});
  }
  return j;
}

void write_plan_view_png(const std::filesystem::path& file, const sim::World& world,
                         const std::vector<sim::TrajectorySample>& trajectory, const render::Bounds* focus, int pixels_per_metre) {
  std::vector<Footprint> prints = footprints(world);
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;
  if (focus != nullptr) {
    min_x = focus->min.x(), max_x = focus->max.x(), min_y = focus->min.y(), max_y = focus->max.y();
  } else {
    for (const auto& f : prints) {
      for (const auto& p : f.hull) min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x()), min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    }
  }
  const double ppm = pixels_per_metre;
  Image img;
  img.width = std::clamp(static_cast<int>(std::ceil((max_x - min_x) * ppm)), 1, 4096);
  img.height = std::clamp(static_cast<int>(std::ceil((max_y - min_y) * ppm)), 1, 4096);
  img.rgb.assign(static_cast<std::size_t>(3 * img.width * img.height), 30);
  const Frame frame{min_x, max_y, ppm};
  for (auto& f : prints) {
    for (auto& p : f.hull) p = frame.to_pixel(p);
    fill_convex(&img, f.hull, f.colour);
  }
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const auto& a = trajectory[i - 1].robot.pose.translation();
    const auto& b = trajectory[i].robot.pose.translation();
    line(&img, frame.to_pixel({a.x(), a.y()}), frame.to_pixel({b.x(), b.y()}), {255, 210, 0}, 1);
  }
  write_png(file, img);
}

}  // namespace apps
