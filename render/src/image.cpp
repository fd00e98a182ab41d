#include "render/image.h"

#include <algorithm>
#include <stdexcept>

namespace render {

std::array<std::uint8_t, 4> Image::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) throw std::out_of_range("Image::at: pixel outside the image");
  const auto i = 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

int IdImage::id_of(const std::string& body) const {
  const auto it = std::find(bodies.begin(), bodies.end(), body);
  return it == bodies.end() ? -1 : static_cast<int>(it - bodies.begin()) + 1;
}

int IdImage::count(int id) const {
  if (id <= 0) return 0;
  return static_cast<int>(std::count(ids.begin(), ids.end(), static_cast<std::uint32_t>(id)));
}

}  // namespace render
