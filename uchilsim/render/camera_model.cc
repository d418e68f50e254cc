#include "uchilsim/render/camera_model.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace uchile::sim {
namespace {

// Standard normal quantile by bisection on the CDF (set-up only).
double NormalQuantile(double p) {
  double lo = -10, hi = 10;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

template <typename T>
void CheckRange(const ParamReader& reader, const std::string& key, T value, T lo, T hi) {
  if (!(value >= lo && value <= hi)) {
    throw ConfigError(reader.Where(key) + ": expected a value in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "], got " + std::to_string(value));
  }
}

// out[i] = sum over k of weight[k] * src[k][i], summed in the order of k from
// zero, as a pass per tap would: one pass for all taps (radius 1 and 2
// unrolled) instead of one per tap.
template <std::size_t kTaps>
void ConvolveUnrolled(const float* const* src, const float* weight, float* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < kTaps; ++k) sum += weight[k] * src[k][i];
    out[i] = sum;
  }
}

void Convolve(const float* const* src, const std::vector<float>& weight, float* out,
              std::size_t n) {
  if (weight.size() == 3) return ConvolveUnrolled<3>(src, weight.data(), out, n);
  if (weight.size() == 5) return ConvolveUnrolled<5>(src, weight.data(), out, n);
  std::fill(out, out + n, 0.0f);
  for (std::size_t k = 0; k < weight.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) out[i] += weight[k] * src[k][i];
  }
}

}  // namespace

CameraModelParams CameraModelParams::Identity() {
  CameraModelParams p;
  p.blur.enabled = false;
  p.vignetting.enabled = false;
  p.color_cast.enabled = false;
  p.noise.enabled = false;
  return p;
}

void ReadParams(ParamReader& reader, CameraModelParams* params) {
  if (reader.Has("blur")) {
    ParamReader& blur = reader.Child("blur");
    blur.Read("enabled", &params->blur.enabled);
    std::string kind =
        params->blur.kind == CameraModelParams::Blur::Kind::kBox ? "box" : "gaussian";
    blur.Read("kind", &kind);
    if (kind == "box") {
      params->blur.kind = CameraModelParams::Blur::Kind::kBox;
    } else if (kind == "gaussian") {
      params->blur.kind = CameraModelParams::Blur::Kind::kGaussian;
    } else {
      throw ConfigError(blur.Where("kind") + ": expected 'box' or 'gaussian', got '" + kind + "'");
    }
    blur.Read("radius_px", &params->blur.radius_px);
    CheckRange(blur, "radius_px", params->blur.radius_px, 0, 10);
  }
  if (reader.Has("vignetting")) {
    ParamReader& vignetting = reader.Child("vignetting");
    vignetting.Read("enabled", &params->vignetting.enabled);
    vignetting.Read("strength", &params->vignetting.strength);
    CheckRange(vignetting, "strength", params->vignetting.strength, 0.0, 1.0);
  }
  if (reader.Has("color_cast")) {
    ParamReader& cast = reader.Child("color_cast");
    cast.Read("enabled", &params->color_cast.enabled);
    std::vector<double> gains(params->color_cast.gains.begin(), params->color_cast.gains.end());
    cast.Read("gains", &gains);
    if (gains.size() != 3) {
      throw ConfigError(cast.Where("gains") + ": expected 3 gains [R, G, B], got " +
                        std::to_string(gains.size()));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      CheckRange(cast, "gains", gains[i], 0.0, 4.0);
      params->color_cast.gains[i] = gains[i];
    }
  }
  if (reader.Has("noise")) {
    ParamReader& noise = reader.Child("noise");
    noise.Read("enabled", &params->noise.enabled);
    noise.Read("sigma", &params->noise.sigma);
    CheckRange(noise, "sigma", params->noise.sigma, 0.0, 1.0);
  }
}

CameraModel::CameraModel(const CameraModelParams& params) : params_(params) {
  const int r = params_.blur.radius_px;
  kernel_.assign(static_cast<std::size_t>(2 * r + 1), 1.0f);
  if (params_.blur.kind == CameraModelParams::Blur::Kind::kGaussian && r > 0) {
    const double sigma = r / 2.0;
    for (int k = -r; k <= r; ++k) {
      kernel_[static_cast<std::size_t>(k + r)] =
          static_cast<float>(std::exp(-k * k / (2 * sigma * sigma)));
    }
  }
  float sum = 0;
  for (float w : kernel_) sum += w;
  for (float& w : kernel_) w /= sum;
  const auto n = static_cast<double>(noise_levels_.size());
  const float sigma = static_cast<float>(params_.noise.sigma * 255.0);
  for (std::size_t i = 0; i < noise_levels_.size(); ++i) {
    noise_levels_[i] =
        sigma * static_cast<float>(NormalQuantile((static_cast<double>(i) + 0.5) / n));
  }
}

void CameraModel::BlurRow(const std::uint8_t* in, std::size_t row, float* out) {
  // Interleaved RGB rows are flat arrays in which the tap k of element i sits at i + 3k.
  const std::size_t pad = 3 * static_cast<std::size_t>(params_.blur.radius_px);
  float* padded = padded_row_.data();
  for (std::size_t i = 0; i < pad; ++i) {  // edges clamped: repeat the first and last pixel
    padded[i] = in[i % 3];
    padded[pad + row + i] = in[row - 3 + i % 3];
  }
  std::copy(in, in + row, padded + pad);
  for (std::size_t k = 0; k < kernel_.size(); ++k) taps_[k] = padded + 3 * k;
  Convolve(taps_.data(), kernel_, out, row);
}

void CameraModel::UpdateGains(int width, int height) {
  if (gain_size_[0] == width && gain_size_[1] == height) return;
  gain_size_ = {width, height};
  gain_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  const double cx = width / 2.0, cy = height / 2.0;
  const double corner2 = cx * cx + cy * cy;
  std::array<double, 3> cast{1, 1, 1};
  if (params_.color_cast.enabled) cast = params_.color_cast.gains;
  float* g = gain_.data();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const double vignette = params_.vignetting.enabled ? 1.0 - params_.vignetting.strength *
                                                                     (dx * dx + dy * dy) / corner2
                                                         : 1.0;
      for (std::size_t c = 0; c < 3; ++c) *g++ = static_cast<float>(vignette * cast[c]);
    }
  }
}

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a fast 64-bit generator whose
// outputs pass BigCrush; the per-frame noise needs 20000 words, which
// std::mt19937_64 took a third of the camera model's time to make.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t operator()() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

// The last pass, one loop per combination so that each vectorises:
// out = round(clamp(in * gain + noise, 0, 255)).
template <typename In, bool kGain, bool kNoise>
void FinalPass(const In* in, const float* gain, const float* noise, std::uint8_t* out,
               std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    float v = static_cast<float>(in[i]);
    if constexpr (kGain) v *= gain[i];
    if constexpr (kNoise) v += noise[i];
    // Round half up, then clamp as integers (|v| < 2000: no overflow); this
    // form vectorises, float clamping with std::min/max does not.
    int level = static_cast<int>(v + 0.5f);
    level = level < 0 ? 0 : level;
    level = level > 255 ? 255 : level;
    out[i] = static_cast<std::uint8_t>(level);
  }
}

template <typename In>
void FinalPass(const In* in, const float* gain, const float* noise, std::uint8_t* out,
               std::size_t n) {
  if (gain && noise) {
    FinalPass<In, true, true>(in, gain, noise, out, n);
  } else if (gain) {
    FinalPass<In, true, false>(in, gain, noise, out, n);
  } else if (noise) {
    FinalPass<In, false, true>(in, gain, noise, out, n);
  } else {
    FinalPass<In, false, false>(in, gain, noise, out, n);
  }
}

}  // namespace

void CameraModel::Apply(RgbImage* image, std::mt19937_64& rng) {
  const bool blur = params_.blur.enabled && params_.blur.radius_px > 0;
  const bool gains = params_.vignetting.enabled || params_.color_cast.enabled;
  const bool noise = params_.noise.enabled;
  if (!(blur || gains || noise) || image->pixels.empty()) return;
  const auto w = static_cast<std::size_t>(image->width),
             h = static_cast<std::size_t>(image->height);
  const std::size_t row = 3 * w;
  const int r = params_.blur.radius_px;
  const std::size_t taps = kernel_.size();
  if (gains) UpdateGains(image->width, image->height);
  // One draw per frame seeds the fast generator: the frame stays a function
  // of `rng`'s state, and `rng` advances one step per frame.
  SplitMix64 bits_source(noise ? rng() : 0);
  noise_row_.resize(noise ? row : 0);
  // Blur, rows then columns, in one sweep: the rows blurred along x live in a
  // ring of 2r+1; output row y is written once row y+r has been read, so in place.
  if (blur) {
    padded_row_.resize(row + 6 * static_cast<std::size_t>(r));
    blurred_rows_.resize(taps * row);
    blurred_.resize(row);
    taps_.resize(taps);
  }
  std::uint8_t* pixels = image->pixels.data();
  std::size_t rows_blurred = 0;
  for (std::size_t y = 0; y < h; ++y) {
    std::uint8_t* out = pixels + y * row;
    if (noise) {
      // One 64-bit word gives five 12-bit table indices.
      std::size_t i = 0;
      for (; i + 5 <= row; i += 5) {
        std::uint64_t bits = bits_source();
        for (std::size_t k = 0; k < 5; ++k, bits >>= 12)
          noise_row_[i + k] = noise_levels_[bits & 0xFFF];
      }
      for (std::uint64_t bits = bits_source(); i < row; ++i, bits >>= 12)
        noise_row_[i] = noise_levels_[bits & 0xFFF];
    }
    const float* gain = gains ? gain_.data() + y * row : nullptr;
    const float* noise_values = noise ? noise_row_.data() : nullptr;
    if (!blur) {
      FinalPass(out, gain, noise_values, out, row);
      continue;
    }
    for (; rows_blurred < std::min(h, y + static_cast<std::size_t>(r) + 1); ++rows_blurred) {
      BlurRow(pixels + rows_blurred * row, row, &blurred_rows_[(rows_blurred % taps) * row]);
    }
    for (std::size_t k = 0; k < taps; ++k) {
      const auto ys = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
          static_cast<std::ptrdiff_t>(y + k) - r, 0, static_cast<std::ptrdiff_t>(h) - 1));
      taps_[k] = &blurred_rows_[(ys % taps) * row];
    }
    Convolve(taps_.data(), kernel_, blurred_.data(), row);
    FinalPass(blurred_.data(), gain, noise_values, out, row);
  }
}

}  // namespace uchile::sim
