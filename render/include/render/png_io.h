#pragma once
#include <filesystem>

#include "render/image.h"

namespace render {

// Writes `image` as an 8-bit RGB PNG (alpha dropped) through a temporary
// file and a rename. Deterministic bytes: fixed compression level and
// filter, no time or text chunks. Throws std::runtime_error naming the path
// when it cannot be written, std::invalid_argument for an empty image.
void write_png(const Image& image, const std::filesystem::path& file);

// Reads an 8-bit RGB or RGBA PNG (others are converted); alpha 255 when the
// file has none. Throws std::runtime_error naming the path on failure.
Image read_png(const std::filesystem::path& file);

}  // namespace render
