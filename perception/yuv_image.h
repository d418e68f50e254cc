#pragma once
// A planar YUV image as vision reads it: Y, U (Cb), V (Cr), 8 bits per sample,
// full resolution in each plane, each plane row-major from the top-left pixel
// (frame C: +x right, +y down), no row padding. camera_frame_t carries one
// vector per row; the process copies them into this (contiguous planes keep
// the per-pixel loops simple and cost ~100 KB of memcpy per frame).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace uchile::perception {

struct YuvImage {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  std::vector<std::uint8_t> y, u, v;

  /// Sets the size; no allocation once the planes have had this size.
  void Resize(int w, int h) {
    width = w;
    height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    y.resize(n);
    u.resize(n);
    v.resize(n);
  }
  std::size_t Index(int x, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
};

}  // namespace uchile::perception
