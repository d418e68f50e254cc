// RGB -> full-range BT.601 YCbCr, the planes of camera_frame_t (Y, U = Cb, V = Cr).
#include "uchilsim/render/yuv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uchile::sim {
namespace {

TEST(RgbToYcbcr, KnownColoursGiveTheFullRangeBt601Values) {
  EXPECT_EQ(RgbToYcbcr(0, 0, 0), (Ycbcr{0, 128, 128}));
  EXPECT_EQ(RgbToYcbcr(255, 255, 255), (Ycbcr{255, 128, 128}));
  EXPECT_EQ(RgbToYcbcr(128, 128, 128), (Ycbcr{128, 128, 128}));
  EXPECT_EQ(RgbToYcbcr(255, 0, 0), (Ycbcr{76, 85, 255}));  // Cr 255.5 clamped
  EXPECT_EQ(RgbToYcbcr(0, 255, 0), (Ycbcr{150, 44, 21}));
  EXPECT_EQ(RgbToYcbcr(0, 0, 255), (Ycbcr{29, 255, 107}));     // Cb 255.5 clamped
  EXPECT_EQ(RgbToYcbcr(255, 115, 13), (Ycbcr{145, 53, 206}));  // ball orange, lit
}

TEST(RgbToYcbcr, MatchesTheFloatingPointFormulaWithinHalfALevel) {
  for (int r = 0; r < 256; r += 15) {
    for (int g = 0; g < 256; g += 15) {
      for (int b = 0; b < 256; b += 15) {
        const Ycbcr c = RgbToYcbcr(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                                   static_cast<std::uint8_t>(b));
        const double y = 0.299 * r + 0.587 * g + 0.114 * b;
        const double cb = 128 - 0.168736 * r - 0.331264 * g + 0.5 * b;
        const double cr = 128 + 0.5 * r - 0.418688 * g - 0.081312 * b;
        EXPECT_LE(std::abs(c.y - std::clamp(y, 0.0, 255.0)), 0.51);
        EXPECT_LE(std::abs(c.cb - std::clamp(cb, 0.0, 255.0)), 0.51);
        EXPECT_LE(std::abs(c.cr - std::clamp(cr, 0.0, 255.0)), 0.51);
      }
    }
  }
}

TEST(RgbToYuvPlanar, FillsTheFrameRowsTopFirst) {
  RgbImage rgb;
  rgb.Resize(3, 2);
  const std::uint8_t colours[6][3] = {{255, 0, 0}, {0, 255, 0},     {0, 0, 255},
                                      {0, 0, 0},   {255, 255, 255}, {128, 128, 128}};
  for (int i = 0; i < 6; ++i) std::copy(colours[i], colours[i] + 3, rgb.At(i % 3, i / 3));
  uchile_msgs::camera_frame_t frame{};
  RgbToYuvPlanar(rgb, &frame);
  EXPECT_EQ(frame.width, 3);
  EXPECT_EQ(frame.height, 2);
  ASSERT_EQ(frame.y.size(), 2u);
  ASSERT_EQ(frame.u[1].size(), 3u);
  for (int i = 0; i < 6; ++i) {
    const Ycbcr c = RgbToYcbcr(colours[i][0], colours[i][1], colours[i][2]);
    const auto row = static_cast<std::size_t>(i / 3), col = static_cast<std::size_t>(i % 3);
    EXPECT_EQ(frame.y[row][col], c.y);
    EXPECT_EQ(frame.u[row][col], c.cb);
    EXPECT_EQ(frame.v[row][col], c.cr);
  }
  EXPECT_EQ(frame.y[0][0], 76);  // red, top-left
  EXPECT_EQ(frame.v[0][0], 255);
  // The message encodes with the sizes it declares.
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(frame.getEncodedSize()));
  EXPECT_EQ(frame.encode(buffer.data(), 0, static_cast<int>(buffer.size())),
            frame.getEncodedSize());
}

}  // namespace
}  // namespace uchile::sim
