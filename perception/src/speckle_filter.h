#pragma once
// The stereo matcher's speckle filter (internal to perception/src).
//
// A block matcher's wrong matches ("speckles") are small patches whose
// disparity differs from all around them. OpenCV's matchers, and ROS's
// stereo_image_proc that paper 2's pair ran through (section 6), remove
// every 4-connected region of at most speckle_size pixels whose neighbours
// differ by at most speckle_range pixels of disparity (defaults 100 and 4,
// stereo_image_proc's), before any point is made. SOR (Algorithm 1, line 5)
// alone does not catch them: its threshold comes from the whole frame's
// statistics, where a far surface's own spread is large, so a speckle a few
// tens of centimetres off the far floor passes, and the costmap, which keeps
// what it can no longer see (issue 13), keeps it as an obstacle.
#include <cstddef>
#include <vector>

namespace perception::detail {

// The pixels (row-major indices) of `disparity_px` (width x height, NaN or
// <= 0: no match) that the filter removes.
std::vector<std::size_t> speckle_pixels(const std::vector<float>& disparity_px, std::size_t width, std::size_t height,
                                        int speckle_size, double speckle_range_px);

}  // namespace perception::detail
