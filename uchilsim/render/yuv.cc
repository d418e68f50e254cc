#include "uchilsim/render/yuv.h"

#include <cstddef>

namespace uchile::sim {

void RgbToYuvPlanar(const RgbImage& rgb, uchile_msgs::camera_frame_t* frame) {
  const auto w = static_cast<std::size_t>(rgb.width), h = static_cast<std::size_t>(rgb.height);
  frame->width = static_cast<std::int16_t>(rgb.width);
  frame->height = static_cast<std::int16_t>(rgb.height);
  for (auto* plane : {&frame->y, &frame->u, &frame->v}) {
    plane->resize(h);
    for (auto& row : *plane) row.resize(w);
  }
  for (std::size_t row = 0; row < h; ++row) {
    const std::uint8_t* p = rgb.pixels.data() + row * w * 3;
    std::uint8_t* y = frame->y[row].data();
    std::uint8_t* u = frame->u[row].data();
    std::uint8_t* v = frame->v[row].data();
    for (std::size_t x = 0; x < w; ++x, p += 3) {
      const Ycbcr c = RgbToYcbcr(p[0], p[1], p[2]);
      y[x] = c.y;
      u[x] = c.cb;
      v[x] = c.cr;
    }
  }
}

}  // namespace uchile::sim
