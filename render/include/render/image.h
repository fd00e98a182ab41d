#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace render {

// An RGBA picture, top row first (as PNG stores it).
struct Image {
  int width = 0;                   // pixels
  int height = 0;                  // pixels
  std::vector<std::uint8_t> rgba;  // 4 bytes per pixel, row-major, each channel 0..255

  std::array<std::uint8_t, 4> at(int x, int y) const;  // x right, y down from the top-left pixel
};

// The object-ID pass: which body each pixel shows.
struct IdImage {
  int width = 0;                    // pixels
  int height = 0;                   // pixels
  std::vector<std::uint32_t> ids;   // per pixel, top row first: 0 nothing, else index in World::bodies() + 1
  std::vector<std::string> bodies;  // bodies[id - 1] is the name of body `id`

  int id_of(const std::string& body) const;  // -1 when there is no such body
  int count(int id) const;                   // pixels showing body `id`
};

// Metric depth as a camera sees it.
struct DepthImage {
  int width = 0;               // pixels
  int height = 0;              // pixels
  std::vector<float> depth_m;  // per pixel, top row first: distance along the optical axis (m), NaN where nothing
};

}  // namespace render
