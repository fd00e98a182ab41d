#pragma once
#include <filesystem>
#include <string>

#include "render/image.h"

namespace render {

struct GoldenResult {
  bool passed = false;
  long differing_pixels = 0;      // pixels with a channel off by more than the tolerance
  double differing_fraction = 0;  // of all pixels, in [0, 1]
  int max_channel_difference = 0; // largest |a - b| over every channel, 0..255
  std::string message;            // what failed and where the difference image went; "" when passed
};

// Compares `image` with the PNG at `golden` (RGB only; alpha is not stored).
// A pixel differs when any channel is off by more than `tolerance` (0..255);
// the comparison passes when at most `max_fraction` of the pixels differ.
// On failure writes a difference image to `diff_out` (the result dimmed to
// grey, differing pixels in red) unless it is empty. A missing golden or a
// size mismatch fails with a message saying how to regenerate goldens.
GoldenResult compare_to_golden(const Image& image, const std::filesystem::path& golden, int tolerance,
                               double max_fraction, const std::filesystem::path& diff_out);

// The difference image compare_to_golden writes: `actual` dimmed to grey,
// pixels differing by more than `tolerance` in red. Same sizes required.
Image difference_image(const Image& actual, const Image& expected, int tolerance);

}  // namespace render
