#include "render/png_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp: these frames hold only plain pointers
// and no C++ objects, so nothing is clobbered or leaked when it jumps.
bool encode(std::FILE* fp, png_uint_32 width, png_uint_32 height, png_bytepp rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  // Fixed settings, no tIME or text chunks: the bytes depend on the pixels only.
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const Image& image, const std::filesystem::path& file) {
  const auto pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != 4 * pixels) {
    throw std::invalid_argument("write_png: empty image or wrong buffer size for " + file.string());
  }
  std::vector<std::uint8_t> rgb(3 * pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    rgb[3 * i] = image.rgba[4 * i], rgb[3 * i + 1] = image.rgba[4 * i + 1], rgb[3 * i + 2] = image.rgba[4 * i + 2];
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = rgb.data() + 3 * y * static_cast<std::size_t>(image.width);

  const std::filesystem::path tmp = file.string() + ".tmp";
  std::FILE* raw = std::fopen(tmp.c_str(), "wb");
  if (raw == nullptr) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  File fp(raw);
  const bool encoded = encode(fp.get(), static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), rows.data());
  const bool closed = std::fclose(fp.release()) == 0;
  std::error_code ec;
  if (encoded && closed) std::filesystem::rename(tmp, file, ec);
  if (!encoded || !closed || ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + file.string() + (encoded ? "" : ": libpng failed"));
  }
}

Image read_png(const std::filesystem::path& file) {
  // libpng's simplified API: no longjmp to guard, any PNG converted to RGBA.
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!std::filesystem::exists(file)) throw std::runtime_error("cannot read " + file.string() + ": file does not exist");
  if (png_image_begin_read_from_file(&png, file.c_str()) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot read " + file.string() + ": " + why);
  }
  png.format = PNG_FORMAT_RGBA;
  Image img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgba.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, img.rgba.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot read " + file.string() + ": " + why);
  }
  return img;
}

}  // namespace render
