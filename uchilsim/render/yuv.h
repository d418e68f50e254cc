#pragma once
// RGB -> planar YCbCr as the AIBO camera delivers it (camera_frame_t: planes
// Y, U = Cb, V = Cr, full resolution each, 8 bits per sample).
//
// Full-range ITU-R BT.601 (the JPEG/JFIF matrix), R, G, B, Y, Cb, Cr all 0..255:
//   Y  =       0.299    R + 0.587    G + 0.114    B
//   Cb = 128 - 0.168736 R - 0.331264 G + 0.5      B
//   Cr = 128 + 0.5      R - 0.418688 G - 0.081312 B
// computed in 16-bit fixed point (coefficients x 65536, each row of the matrix
// sums exactly to 65536 or 0), rounded to nearest and clamped to 0..255 (only
// Cb of pure blue and Cr of pure red reach 255.5 and are clamped).
// Requires nothing; provides the planes; no allocation once the frame's rows
// have their size.

#include <algorithm>
#include <cstdint>

#include <uchile_msgs/camera_frame_t.hpp>

#include "uchilsim/render/image.h"

namespace uchile::sim {

struct Ycbcr {
  std::uint8_t y = 0, cb = 128, cr = 128;
  bool operator==(const Ycbcr&) const = default;
};

constexpr Ycbcr RgbToYcbcr(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8) {
  const std::int32_t r = r8, g = g8, b = b8;
  constexpr std::int32_t kHalf = 1 << 15;      // rounding
  constexpr std::int32_t kOffset = 128 << 16;  // chroma offset
  const std::int32_t y = (19595 * r + 38470 * g + 7471 * b + kHalf) >> 16;
  const std::int32_t cb = (-11058 * r - 21710 * g + 32768 * b + kOffset + kHalf) >> 16;
  const std::int32_t cr = (32768 * r - 27439 * g - 5329 * b + kOffset + kHalf) >> 16;
  return {static_cast<std::uint8_t>(std::clamp(y, 0, 255)),
          static_cast<std::uint8_t>(std::clamp(cb, 0, 255)),
          static_cast<std::uint8_t>(std::clamp(cr, 0, 255))};
}

/// Fills frame->width, height and the y, u (Cb), v (Cr) rows from `rgb`; the
/// other fields (utime, pose, exposure) are the caller's.
void RgbToYuvPlanar(const RgbImage& rgb, uchile_msgs::camera_frame_t* frame);

}  // namespace uchile::sim
