#pragma once
// Plain images the renderer produces: RGB colour and per-pixel colour class.
// Pixels are row-major from the top-left pixel, rows top to bottom, each row
// left to right (the axes of camera frame C: +x right, +y down; docs/frames.md).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "uchilsim/model/description.h"

namespace uchile::sim {

/// 8-bit RGB, 3 bytes per pixel (R, G, B), no row padding.
struct RgbImage {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  std::vector<std::uint8_t> pixels;

  /// Sets the size; reuses the storage when it is large enough (no allocation
  /// once an image has had its final size).
  void Resize(int w, int h) {
    width = w;
    height = h;
    pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  }
  std::size_t Index(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           3;
  }
  const std::uint8_t* At(int x, int y) const { return &pixels[Index(x, y)]; }
  std::uint8_t* At(int x, int y) { return &pixels[Index(x, y)]; }
};

/// One ColorClass value (as uint8) per pixel; 0 (kBackground) where nothing
/// with a colour class is seen.
struct ClassImage {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  std::vector<std::uint8_t> pixels;

  void Resize(int w, int h) {
    width = w;
    height = h;
    pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  }
  ColorClass At(int x, int y) const {
    return static_cast<ColorClass>(
        pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x)]);
  }
};

}  // namespace uchile::sim
