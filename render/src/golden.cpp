#include "render/golden.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "render/png_io.h"

namespace render {
namespace {

// Largest channel difference of pixel i over R, G, B (alpha is not stored in PNGs).
int pixel_difference(const Image& a, const Image& b, std::size_t i) {
  int d = 0;
  for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a.rgba[4 * i + c]} - int{b.rgba[4 * i + c]}));
  return d;
}

constexpr const char* kRegenerate = "regenerate goldens with NODSIM_UPDATE_GOLDENS=1 (see docs/rendering.md)";

}  // namespace

Image difference_image(const Image& actual, const Image& expected, int tolerance) {
  if (actual.width != expected.width || actual.height != expected.height) {
    throw std::invalid_argument("difference_image: sizes differ");
  }
  Image out = actual;
  const std::size_t n = static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* p = out.rgba.data() + 4 * i;
    if (pixel_difference(actual, expected, i) > tolerance) {
      p[0] = 255, p[1] = 0, p[2] = 0;
    } else {
      // Dim grey context, so the red stands out and the scene stays legible.
      const auto grey = static_cast<std::uint8_t>((int{p[0]} + int{p[1]} + int{p[2]}) / 9 + 20);
      p[0] = p[1] = p[2] = grey;
    }
    p[3] = 255;
  }
  return out;
}

GoldenResult compare_to_golden(const Image& image, const std::filesystem::path& golden, int tolerance,
                               double max_fraction, const std::filesystem::path& diff_out) {
  GoldenResult r;
  if (!std::filesystem::exists(golden)) {
    r.message = "golden " + golden.string() + " does not exist; " + kRegenerate;
    return r;
  }
  const Image expected = read_png(golden);
  if (expected.width != image.width || expected.height != image.height) {
    std::ostringstream m;
    m << "image is " << image.width << "x" << image.height << ", golden " << golden.string() << " is " << expected.width
      << "x" << expected.height << "; " << kRegenerate;
    r.message = m.str();
    return r;
  }
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  for (std::size_t i = 0; i < n; ++i) {
    const int d = pixel_difference(image, expected, i);
    r.max_channel_difference = std::max(r.max_channel_difference, d);
    if (d > tolerance) ++r.differing_pixels;
  }
  r.differing_fraction = n == 0 ? 0.0 : static_cast<double>(r.differing_pixels) / static_cast<double>(n);
  r.passed = r.differing_fraction <= max_fraction;
  if (r.passed) return r;
  std::ostringstream m;
  m << r.differing_pixels << " of " << n << " pixels (" << 100.0 * r.differing_fraction << "%, allowed "
    << 100.0 * max_fraction << "%) differ from " << golden.string() << " by more than " << tolerance
    << " (largest difference " << r.max_channel_difference << ")";
  if (!diff_out.empty()) {
    write_png(difference_image(image, expected, tolerance), diff_out);
    m << "; difference image: " << diff_out.string();
  }
  m << "; if the change is intended, " << kRegenerate;
  r.message = m.str();
  return r;
}

}  // namespace render
