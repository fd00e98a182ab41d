// PNG files, byte-for-byte determinism and bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "render/png_io.h"
#include "render/renderer.h"
#include "render_scenes.h"

namespace render {
namespace {

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Png, WriteThenReadGivesThePixelsBack) {
  Image img;
  img.width = 5;
  img.height = 3;
  for (int i = 0; i < 15; ++i) img.rgba.insert(img.rgba.end(), {static_cast<std::uint8_t>(17 * i), 3, 200, 255});
  const auto file = sim::test::scratch_dir("png") / "tiny.png";
  write_png(img, file);
  const Image back = read_png(file);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
}

TEST(Png, SameSceneSameBytesTwiceAndAcrossRenderers) {
  const auto s = test::make_scene(test::kitchen(), true, {0.0, 0.0, 0.7});
  const auto dir = sim::test::scratch_dir("png");
  Renderer a(200, 150);
  Renderer b(200, 150);
  // Interleaved: each Renderer keeps its own context and state.
  write_png(a.render(s.w(), resolve_camera("chase", s.w())), dir / "a1.png");
  write_png(b.render(s.w(), resolve_camera("world", s.w())), dir / "b1.png");
  write_png(a.render(s.w(), resolve_camera("chase", s.w())), dir / "a2.png");
  write_png(b.render(s.w(), resolve_camera("chase", s.w())), dir / "b2.png");
  EXPECT_EQ(bytes_of(dir / "a1.png"), bytes_of(dir / "a2.png"));
  EXPECT_EQ(bytes_of(dir / "a1.png"), bytes_of(dir / "b2.png"));
  EXPECT_NE(bytes_of(dir / "a1.png"), bytes_of(dir / "b1.png"));
}

TEST(Png, UnwritablePathNamesIt) {
  Image img;
  img.width = img.height = 1;
  img.rgba = {1, 2, 3, 255};
  try {
    write_png(img, "/nonexistent_dir/x.png");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/x.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_png("/nonexistent_dir/x.png"), std::runtime_error);
  EXPECT_THROW(write_png(Image{}, sim::test::scratch_dir("png") / "empty.png"), std::invalid_argument);
}

TEST(Png, NotAPngIsAClearError) {
  const auto file = sim::test::write_file(sim::test::scratch_dir("png"), "fake.png", "not a png at all");
  EXPECT_THROW(read_png(file), std::runtime_error);
}

TEST(Renderer, BadSizesAndCamerasAreRejected) {
  EXPECT_THROW(Renderer(0, 10), std::invalid_argument);
  EXPECT_THROW(Renderer(10, 5000), std::invalid_argument);
  const auto s = test::make_scene(sim::test::empty_room(), false);
  Renderer r(16, 16);
  CameraSpec c = resolve_camera("top", s.w());
  c.near_m = 0.0;
  EXPECT_THROW(r.render(s.w(), c), std::invalid_argument);
  c = resolve_camera("world", s.w());
  c.hfov_deg = 180.0;
  EXPECT_THROW(r.render(s.w(), c), std::invalid_argument);
}

}  // namespace
}  // namespace render
