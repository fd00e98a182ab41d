// The top-down kitchen with every kind of overlay against a stored image.
// NODSIM_UPDATE_GOLDENS=1 rewrites the stored image instead of comparing
// (or: cmake --build build --target update_goldens); see docs/rendering.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "render/golden.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "render_scenes.h"

namespace render {
namespace {

constexpr int kTolerance = 8;           // per channel, 0..255: rasterizer rounding, not content
constexpr double kMaxFraction = 0.002;  // of the pixels

std::filesystem::path golden_path() { return sim::test::source_dir() / "render/test/goldens/kitchen_top_overlays.png"; }

// One of each overlay, made up but plausible: a scan ring around the robot,
// maps as points, a costmap patch, a planned and a driven path, a detected
// can's box and the goal.
Overlays sample_overlays() {
  Overlays o;
  for (int i = 0; i < 90; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 90;
    const double r = 0.6 + 0.25 * (i % 3);
    const auto point_class = static_cast<PointClass>(i % 4);
    o.laser_points.push_back({Eigen::Vector3d(-1.0 + r * std::cos(a), 0.5 + r * std::sin(a), 0.02), point_class});
  }
  PointSet obstacles;
  obstacles.colour = {1.0f, 0.5f, 0.0f, 1.0f};
  for (int i = 0; i < 20; ++i) obstacles.points.emplace_back(2.4, -0.9 + 0.09 * i, 0.3);
  o.point_sets.push_back(obstacles);
  Grid2D cost;
  cost.origin_m = {-0.2, -1.6};
  cost.resolution_m = 0.1;
  cost.width = 12;
  cost.height = 8;
  for (int y = 0; y < cost.height; ++y) {
    for (int x = 0; x < cost.width; ++x) cost.cost.push_back(x < 2 ? std::nanf("") : static_cast<float>(x) / static_cast<float>(cost.width));
  }
  o.grids.push_back(cost);
  Polyline planned;
  planned.colour = {0.2f, 1.0f, 1.0f, 1.0f};
  planned.points = {{-1.0, 0.5, 0.02}, {0.0, 0.2, 0.02}, {1.2, -0.6, 0.02}, {1.8, -0.4, 0.02}};
  Polyline driven;
  driven.points = {{-1.8, 1.2, 0.02}, {-1.4, 0.9, 0.02}, {-1.0, 0.5, 0.02}};
  o.polylines = {planned, driven};
  o.boxes.push_back({Eigen::Vector3d(0.95, -1.05, 0.0), Eigen::Vector3d(1.05, -0.95, 0.12)});
  o.goal = GoalPose{1.8, -0.4, 0.3};
  return o;
}

Image kitchen_top() {
  const auto s = test::make_scene(test::kitchen(), true, {-1.0, 0.5, -0.6});
  Renderer r(320, 240);
  return r.render(s.w(), resolve_camera("top", s.w()), sample_overlays());
}

bool updating() {
  const char* v = std::getenv("NODSIM_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

TEST(Golden, KitchenTopViewWithOverlays) {
  const Image image = kitchen_top();
  if (updating()) {
    write_png(image, golden_path());
    GTEST_SKIP() << "rewrote " << golden_path();
  }
  const auto diff = sim::test::scratch_dir("golden") / "kitchen_top_overlays.diff.png";
  const GoldenResult r = compare_to_golden(image, golden_path(), kTolerance, kMaxFraction, diff);
  if (!r.passed) write_png(image, diff.parent_path() / "kitchen_top_overlays.actual.png");
  EXPECT_TRUE(r.passed) << r.message;
}

TEST(Overlays, AlwaysOnTopShowsAPathUnderATable) {
  const auto s = test::make_scene(test::kitchen(), false);
  Renderer r(320, 240);
  const CameraSpec top = resolve_camera("top", s.w());
  Overlays o;
  Polyline under;  // along the kitchen table's long axis, beneath its top
  under.colour = {1.0f, 0.0f, 1.0f, 1.0f};
  under.width_px = 3.0f;
  under.points = {{-1.3, -1.2, 0.02}, {-0.3, -1.2, 0.02}};
  o.polylines.push_back(under);
  const auto magenta = [](const Image& img) {
    int n = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) n += img.rgba[i] == 255 && img.rgba[i + 1] == 0 && img.rgba[i + 2] == 255;
    return n;
  };
  EXPECT_EQ(magenta(r.render(s.w(), top, o)), 0);
  o.always_on_top = true;
  EXPECT_GT(magenta(r.render(s.w(), top, o)), 100);
}

TEST(Golden, APerturbedImageFailsAndWritesTheDifference) {
  Image image = kitchen_top();
  // Invert a 30 x 30 block: 900 of 76800 pixels, over the 0.2 % allowed.
  for (int y = 100; y < 130; ++y) {
    for (int x = 150; x < 180; ++x) {
      std::uint8_t* p = image.rgba.data() + 4 * (static_cast<std::size_t>(y) * 320 + static_cast<std::size_t>(x));
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(255 - p[c]);
    }
  }
  const auto diff = sim::test::scratch_dir("golden") / "perturbed.diff.png";
  const GoldenResult r = compare_to_golden(image, golden_path(), kTolerance, kMaxFraction, diff);
  EXPECT_FALSE(r.passed);
  EXPECT_GE(r.differing_pixels, 800);
  EXPECT_NE(r.message.find("perturbed.diff.png"), std::string::npos) << r.message;
  ASSERT_TRUE(std::filesystem::exists(diff));
  const Image d = read_png(diff);
  const auto red = d.at(165, 115);
  EXPECT_EQ(red[0], 255);
  EXPECT_EQ(red[1], 0);
  const auto calm = d.at(10, 10);
  EXPECT_EQ(calm[0], calm[1]);  // grey where nothing differs
}

TEST(Golden, SmallNoiseBelowTheTolerancePasses) {
  Image image = kitchen_top();
  for (std::size_t i = 0; i < image.rgba.size(); i += 4 * 7) image.rgba[i] = static_cast<std::uint8_t>(std::min(255, image.rgba[i] + 3));
  const GoldenResult r = compare_to_golden(image, golden_path(), kTolerance, kMaxFraction, {});
  EXPECT_TRUE(r.passed) << r.message;
}

TEST(Golden, MissingGoldenFailsWithHowToRegenerate) {
  const GoldenResult r = compare_to_golden(kitchen_top(), sim::test::scratch_dir("golden") / "none.png", kTolerance,
                                           kMaxFraction, {});
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.message.find("NODSIM_UPDATE_GOLDENS=1"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace render
