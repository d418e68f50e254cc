#pragma once
// CameraModel: the optics and sensor effects applied to a rendered RGB image
// before it is converted to YUV, so that simulated images are not cleaner than
// the AIBO's (UChile1 2005 technical report §6.3: "camera distortion and CMOS
// filters"). Each effect can be switched off; with all off, Apply is the
// identity bit for bit.
//
// Requires: an RgbImage and a random generator owned by the caller (seeded
// explicitly; the same seed and image give the same output bit for bit).
// Provides: the image, modified in place, in this order (optics, then sensor):
//   1. blur         separable box or Gaussian (sigma = r/2) of radius r: 2r+1 taps,
//                   edges clamped;
//   2. vignetting   gain 1 - strength * (d / d_corner)^2, d the distance from the image centre;
//   3. colour cast  per-channel gains (R, G, B), e.g. a white-balance error;
//   4. noise        additive zero-mean Gaussian, per channel and pixel, sigma in full-scale units
//                   (1.0 = 255 levels), drawn by inverse-CDF lookup in a 4096-entry table
//                   (tails at +-3.66 sigma) with 12-bit indices from a SplitMix64 stream
//                   seeded by one draw of the caller's generator per frame;
// then rounding to the nearest level and clamping to 0..255.
// Parameters: config/defaults/camera_model.yaml (module name "camera_model").
// Allocation: only when the image size changes (scratch buffers are kept).

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "common/config.h"
#include "uchilsim/render/image.h"

namespace uchile::sim {

struct CameraModelParams {
  struct Blur {
    enum class Kind { kBox, kGaussian };
    bool enabled = true;
    Kind kind = Kind::kGaussian;  ///< "box" or "gaussian" in the file
    int radius_px = 1;            ///< [px] 0..10
  } blur;
  struct Vignetting {
    bool enabled = true;
    double strength = 0.35;  ///< 0..1: brightness lost at the image corners
  } vignetting;
  struct ColorCast {
    bool enabled = true;
    std::array<double, 3> gains{1.0, 1.0, 1.08};  ///< R, G, B, each 0..4
  } color_cast;
  struct Noise {
    bool enabled = true;
    double sigma = 0.012;  ///< full-scale units (1.0 = 255 levels), 0..1
  } noise;

  /// All effects off: Apply leaves images unchanged.
  static CameraModelParams Identity();
};

/// Reads the keys of config/defaults/camera_model.yaml; throws ConfigError
/// naming the file and key for a value out of range or an unknown blur kind.
void ReadParams(ParamReader& reader, CameraModelParams* params);

class CameraModel {
 public:
  explicit CameraModel(const CameraModelParams& params);

  /// Applies the enabled effects to `image` in place, drawing noise from `rng`.
  void Apply(RgbImage* image, std::mt19937_64& rng);

  const CameraModelParams& params() const { return params_; }

 private:
  // Blurs one interleaved RGB row of `row` samples along x into `out`.
  void BlurRow(const std::uint8_t* in, std::size_t row, float* out);
  void UpdateGains(int width, int height);

  CameraModelParams params_;
  std::vector<float> kernel_;  // 2r+1 blur taps, normalised
  std::array<float, 4096>
      noise_levels_{};               // sigma x standard normal at (i + 0.5) / 4096, in levels
  std::vector<float> padded_row_;    // one row with r pixels each side
  std::vector<float> blurred_rows_;  // ring of 2r+1 rows blurred along x
  std::vector<float> blurred_;       // one row blurred along x and y
  std::vector<float> noise_row_;     // per sample of one row
  std::vector<const float*> taps_;   // the rows (or row offsets) under each blur tap
  std::vector<float> gain_;          // vignetting x colour cast per sample, for gain_size_
  std::array<int, 2> gain_size_{0, 0};
};

}  // namespace uchile::sim
