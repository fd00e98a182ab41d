#include "speckle_filter.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdint>

namespace perception::detail {

std::vector<std::size_t> speckle_pixels(const std::vector<float>& disparity_px, std::size_t width, std::size_t height,
                                        int speckle_size, double speckle_range_px) {
  std::vector<std::size_t> removed;
  if (speckle_size <= 0 || width == 0 || height == 0 || disparity_px.size() != width * height) return removed;
  // OpenCV's matchers' fixed point: 1/16 pixel, 0 for no match.
  constexpr double kScale = 16.0;
  cv::Mat disparity(static_cast<int>(height), static_cast<int>(width), CV_16SC1);
  for (std::size_t i = 0; i < disparity_px.size(); ++i) {
    const float d = disparity_px[i];
    const bool valid = std::isfinite(d) && d > 0.0f && d * kScale < 32767.0;
    disparity.at<std::int16_t>(static_cast<int>(i / width), static_cast<int>(i % width)) =
        valid ? static_cast<std::int16_t>(std::lround(d * kScale)) : std::int16_t{0};
  }
  const cv::Mat before = disparity.clone();
  cv::filterSpeckles(disparity, 0.0, speckle_size, speckle_range_px * kScale);
  for (std::size_t i = 0; i < disparity_px.size(); ++i) {
    const int r = static_cast<int>(i / width), c = static_cast<int>(i % width);
    if (before.at<std::int16_t>(r, c) != 0 && disparity.at<std::int16_t>(r, c) == 0) removed.push_back(i);
  }
  return removed;
}

}  // namespace perception::detail
