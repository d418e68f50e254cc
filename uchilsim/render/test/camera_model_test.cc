// The camera model's effects on synthetic images: identity when off, repeatable
// noise for a seed, and each effect doing what its parameter says.
#include "uchilsim/render/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>

namespace uchile::sim {
namespace {

RgbImage Gradient(int w, int h) {
  RgbImage image;
  image.Resize(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.At(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = static_cast<std::uint8_t>((x + y) % 256);
    }
  }
  return image;
}

RgbImage Flat(int w, int h, std::uint8_t value) {
  RgbImage image;
  image.Resize(w, h);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

TEST(CameraModel, AllEffectsOffIsTheIdentity) {
  CameraModel model(CameraModelParams::Identity());
  const RgbImage original = Gradient(208, 160);
  RgbImage image = original;
  std::mt19937_64 rng(1);
  model.Apply(&image, rng);
  EXPECT_EQ(image.pixels, original.pixels);
}

TEST(CameraModel, BlurOfRadiusZeroAndUnitGainsAreIdentitiesToo) {
  CameraModelParams p;
  p.blur.radius_px = 0;
  p.vignetting.strength = 0;
  p.color_cast.gains = {1, 1, 1};
  p.noise.sigma = 0;
  CameraModel model(p);
  const RgbImage original = Gradient(50, 40);
  RgbImage image = original;
  std::mt19937_64 rng(1);
  model.Apply(&image, rng);
  EXPECT_EQ(image.pixels, original.pixels);
}

TEST(CameraModel, NoiseWithTheSameSeedIsRepeatableBitForBit) {
  const CameraModelParams defaults;  // every effect on
  const RgbImage original = Gradient(208, 160);
  RgbImage a = original, b = original, c = original;
  CameraModel model_a(defaults), model_b(defaults);
  std::mt19937_64 rng_a(42), rng_b(42), rng_c(43);
  model_a.Apply(&a, rng_a);
  model_b.Apply(&b, rng_b);
  model_a.Apply(&c, rng_c);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
  EXPECT_NE(a.pixels, original.pixels);
}

TEST(CameraModel, NoiseHasZeroMeanAndTheConfiguredSigma) {
  CameraModelParams p = CameraModelParams::Identity();
  p.noise.enabled = true;
  p.noise.sigma = 0.02;  // 5.1 levels
  CameraModel model(p);
  RgbImage image = Flat(208, 160, 128);
  std::mt19937_64 rng(7);
  model.Apply(&image, rng);
  double sum = 0, sum2 = 0;
  for (std::uint8_t v : image.pixels) {
    sum += v - 128.0;
    sum2 += (v - 128.0) * (v - 128.0);
  }
  const double n = static_cast<double>(image.pixels.size());
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  // Rounding to levels adds 1/12 level^2 of variance.
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(5.1 * 5.1 + 1.0 / 12), 0.1);
}

// The noise words come from a fast generator seeded once per frame: samples
// must still be independent of their neighbours (in a row, across channels)
// and of the same sample in the next frame.
TEST(CameraModel, NoiseIsUncorrelatedBetweenNeighboursAndFrames) {
  CameraModelParams p = CameraModelParams::Identity();
  p.noise.enabled = true;
  p.noise.sigma = 0.02;
  CameraModel model(p);
  std::mt19937_64 rng(11);
  RgbImage first = Flat(208, 160, 128), second = Flat(208, 160, 128);
  model.Apply(&first, rng);
  model.Apply(&second, rng);
  auto correlation = [](const std::vector<std::uint8_t>& a, std::size_t a_offset,
                        const std::vector<std::uint8_t>& b, std::size_t b_offset) {
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i + std::max(a_offset, b_offset) < a.size(); ++i) {
      const double x = a[i + a_offset] - 128.0, y = b[i + b_offset] - 128.0;
      sab += x * y;
      saa += x * x;
      sbb += y * y;
    }
    return sab / std::sqrt(saa * sbb);
  };
  // 99840 samples: the standard error of a zero correlation is 0.003.
  EXPECT_NEAR(correlation(first.pixels, 0, first.pixels, 1), 0, 0.015);   // next channel
  EXPECT_NEAR(correlation(first.pixels, 0, first.pixels, 3), 0, 0.015);   // next pixel
  EXPECT_NEAR(correlation(first.pixels, 0, first.pixels, 5), 0, 0.015);   // 5 samples share a word
  EXPECT_NEAR(correlation(first.pixels, 0, second.pixels, 0), 0, 0.015);  // next frame
}

TEST(CameraModel, VignettingDarkensTheCornersAndNotTheCentre) {
  CameraModelParams p = CameraModelParams::Identity();
  p.vignetting.enabled = true;
  p.vignetting.strength = 0.4;
  CameraModel model(p);
  RgbImage image = Flat(208, 160, 200);
  std::mt19937_64 rng(1);
  model.Apply(&image, rng);
  EXPECT_NEAR(image.At(104, 80)[0], 200, 1);
  EXPECT_NEAR(image.At(0, 0)[1], 200 * 0.6,
              2);  // at the corner pixel's centre, slightly inside the corner
  EXPECT_NEAR(image.At(207, 159)[2], 200 * 0.6, 2);
  EXPECT_GT(image.At(0, 80)[0], image.At(0, 0)[0]);
}

TEST(CameraModel, ColourCastScalesEachChannel) {
  CameraModelParams p = CameraModelParams::Identity();
  p.color_cast.enabled = true;
  p.color_cast.gains = {0.5, 1.0, 1.5};
  CameraModel model(p);
  RgbImage image = Flat(10, 10, 100);
  std::mt19937_64 rng(1);
  model.Apply(&image, rng);
  EXPECT_EQ(image.At(3, 3)[0], 50);
  EXPECT_EQ(image.At(3, 3)[1], 100);
  EXPECT_EQ(image.At(3, 3)[2], 150);
}

TEST(CameraModel, BlurSpreadsAnEdgeAndKeepsFlatAreas) {
  for (const auto kind :
       {CameraModelParams::Blur::Kind::kBox, CameraModelParams::Blur::Kind::kGaussian}) {
    CameraModelParams p = CameraModelParams::Identity();
    p.blur.enabled = true;
    p.blur.kind = kind;
    p.blur.radius_px = 2;
    CameraModel model(p);
    RgbImage image = Flat(40, 20, 0);
    for (int y = 0; y < 20; ++y) {
      for (int x = 20; x < 40; ++x) std::fill(image.At(x, y), image.At(x, y) + 3, 250);
    }
    std::mt19937_64 rng(1);
    model.Apply(&image, rng);
    EXPECT_EQ(image.At(5, 10)[0], 0);  // flat areas stay
    EXPECT_EQ(image.At(35, 10)[0], 250);
    EXPECT_GT(image.At(19, 10)[0], 0);  // the edge spreads
    EXPECT_LT(image.At(20, 10)[0], 250);
    EXPECT_EQ(image.At(19, 10)[0] + image.At(20, 10)[0], 250);  // symmetric kernel
    if (kind == CameraModelParams::Blur::Kind::kBox) {
      EXPECT_EQ(image.At(19, 10)[0], 100);  // 2 of 5 taps
    }
  }
}

TEST(CameraModelParams, DefaultsFileReadsIntoTheStructDefaults) {
  const auto file = std::filesystem::path(UCHILE_SOURCE_ROOT) / "config/defaults/camera_model.yaml";
  ParamReader reader = ParamReader::FromFile(file);
  CameraModelParams read = CameraModelParams::Identity();
  ReadParams(reader, &read);
  reader.Finish();
  const CameraModelParams defaults;
  EXPECT_EQ(read.blur.enabled, defaults.blur.enabled);
  EXPECT_EQ(read.blur.kind, defaults.blur.kind);
  EXPECT_EQ(read.blur.radius_px, defaults.blur.radius_px);
  EXPECT_EQ(read.vignetting.enabled, defaults.vignetting.enabled);
  EXPECT_DOUBLE_EQ(read.vignetting.strength, defaults.vignetting.strength);
  EXPECT_EQ(read.color_cast.enabled, defaults.color_cast.enabled);
  EXPECT_EQ(read.color_cast.gains, defaults.color_cast.gains);
  EXPECT_EQ(read.noise.enabled, defaults.noise.enabled);
  EXPECT_DOUBLE_EQ(read.noise.sigma, defaults.noise.sigma);
}

TEST(CameraModelParams, BadValuesNameTheKey) {
  const char* cases[][2] = {
      {"blur: {kind: median}", "blur.kind"},
      {"blur: {radius_px: 40}", "blur.radius_px"},
      {"vignetting: {strength: 1.5}", "vignetting.strength"},
      {"color_cast: {gains: [1, 1]}", "color_cast.gains"},
      {"noise: {sigma: -0.1}", "noise.sigma"},
  };
  for (const auto& c : cases) {
    ParamReader reader = ParamReader::FromString(c[0], "test.yaml");
    CameraModelParams p;
    try {
      ReadParams(reader, &p);
      FAIL() << c[0];
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c[1]), std::string::npos) << e.what();
    }
  }
  ParamReader unknown = ParamReader::FromString("noise: {sigma: 0.1, mean: 2}", "test.yaml");
  CameraModelParams p;
  ReadParams(unknown, &p);
  EXPECT_THROW(unknown.Finish(), ConfigError);
}

}  // namespace
}  // namespace uchile::sim
