// Frames as 8-bit RGB images, and their PNG encoding (libpng).
//
// PNG settings: encoding, not drawing, is the cost of a frame. Measured here at 640×480:
// libpng's default filters and level 6 ≈ 8 ms per frame; filter NONE and level 1 ≈ 2 ms.
// A display is mostly one flat black, so NONE + level 1 also gives small files; those are
// the defaults.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/display.h"

namespace dyadsim::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width · height · 3 bytes, rows top to bottom

  // The pixel in column x (0 = left) and row y counted from the bottom (0 = bottom row),
  // as GL and the display model count rows.
  Rgb at(int x, int y_from_bottom) const {
    const std::size_t i =
        (static_cast<std::size_t>(height - 1 - y_from_bottom) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

struct PngOptions {
  int compression_level = 1;  // zlib level, [0, 9]
  bool filter_none = true;    // PNG_FILTER_NONE; false = libpng's adaptive filters
};

// Encodes an image as PNG bytes. Throws std::runtime_error if libpng fails.
std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options = {});
// Writes an image as a PNG file, atomically (written beside it, then renamed).
void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options = {});

}  // namespace dyadsim::render
