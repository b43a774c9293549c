#include "harness/sensors/png_io.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include <png.h>

namespace tts::sensors {
namespace {

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<FILE, FileCloser>;

File Open(const std::string& path, const char* mode) {
  File f(std::fopen(path.c_str(), mode));
  if (!f) throw std::runtime_error(path + ": cannot open for " + (mode[0] == 'w' ? "writing" : "reading"));
  return f;
}

void Write(const std::string& path, int width, int height, int bit_depth, int color_type,
           const std::vector<png_bytep>& rows) {
  File f = Open(path, "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error(path + ": libpng could not start writing");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": writing the PNG failed");
  }
  png_init_io(png, f.get());
  png_set_compression_level(png, 3);  // fast; the images are small or many
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // our uint16 are little-endian, PNG is big-endian
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

// Reads a PNG into rows of `expected_bit_depth` and colour type; throws when it differs.
std::vector<uint8_t> Read(const std::string& path, int expected_bit_depth, int expected_color, int* width,
                          int* height) {
  File f = Open(path, "rb");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error(path + ": libpng could not start reading");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not a readable PNG file");
  }
  png_init_io(png, f.get());
  png_read_info(png, info);
  *width = static_cast<int>(png_get_image_width(png, info));
  *height = static_cast<int>(png_get_image_height(png, info));
  const int depth = png_get_bit_depth(png, info);
  const int color = png_get_color_type(png, info);
  if (depth != expected_bit_depth || color != expected_color) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": expected a " + std::to_string(expected_bit_depth) + "-bit " +
                             (expected_color == PNG_COLOR_TYPE_RGB ? "RGB" : "grey") + " PNG, got bit depth " +
                             std::to_string(depth));
  }
  if (depth == 16) png_set_swap(png);
  const size_t row_bytes = png_get_rowbytes(png, info);
  std::vector<uint8_t> data(row_bytes * *height);
  std::vector<png_bytep> rows(*height);
  for (int r = 0; r < *height; ++r) rows[r] = data.data() + r * row_bytes;
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return data;
}

}  // namespace

void WritePng(const std::string& path, const robots::RgbImage& image) {
  std::vector<png_bytep> rows(image.height);
  for (int r = 0; r < image.height; ++r)
    rows[r] = const_cast<png_bytep>(image.data.data() + static_cast<size_t>(r) * image.width * 3);
  Write(path, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, rows);
}

void WriteDepthPng16(const std::string& path, const robots::DepthImage& depth_m) {
  std::vector<uint16_t> mm(depth_m.data.size());
  for (size_t i = 0; i < mm.size(); ++i)
    mm[i] = static_cast<uint16_t>(std::clamp(std::lround(depth_m.data[i] * 1000.0), 0L, 65535L));
  std::vector<png_bytep> rows(depth_m.height);
  for (int r = 0; r < depth_m.height; ++r)
    rows[r] = reinterpret_cast<png_bytep>(mm.data() + static_cast<size_t>(r) * depth_m.width);
  Write(path, depth_m.width, depth_m.height, 16, PNG_COLOR_TYPE_GRAY, rows);
}

robots::RgbImage ReadPng(const std::string& path) {
  int w = 0, h = 0;
  std::vector<uint8_t> data = Read(path, 8, PNG_COLOR_TYPE_RGB, &w, &h);
  robots::RgbImage image(w, h);
  image.data = std::move(data);
  return image;
}

robots::DepthImage ReadDepthPng16(const std::string& path) {
  int w = 0, h = 0;
  const std::vector<uint8_t> data = Read(path, 16, PNG_COLOR_TYPE_GRAY, &w, &h);
  robots::DepthImage depth(w, h);
  const auto* mm = reinterpret_cast<const uint16_t*>(data.data());
  for (size_t i = 0; i < depth.data.size(); ++i) depth.data[i] = mm[i] / 1000.0f;
  return depth;
}

}  // namespace tts::sensors
