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
    std::string kind = params->blur.kind == CameraModelParams::Blur::Kind::kBox ? "box" : "gaussian";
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
      throw ConfigError(cast.Where("gains") + ": expected 3 gains [R, G, B], got " + std::to_string(gains.size()));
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
      kernel_[static_cast<std::size_t>(k + r)] = static_cast<float>(std::exp(-k * k / (2 * sigma * sigma)));
    }
  }
  float sum = 0;
  for (float w : kernel_) sum += w;
  for (float& w : kernel_) w /= sum;
  const auto n = static_cast<double>(normal_quantiles_.size());
  for (std::size_t i = 0; i < normal_quantiles_.size(); ++i) {
    normal_quantiles_[i] = static_cast<float>(NormalQuantile((static_cast<double>(i) + 0.5) / n));
  }
}

void CameraModel::Blur(int width, int height) {
  const int r = params_.blur.radius_px;
  const auto w = static_cast<std::ptrdiff_t>(width), h = static_cast<std::ptrdiff_t>(height);
  auto at = [](std::ptrdiff_t x, std::ptrdiff_t y, std::ptrdiff_t stride) { return (y * stride + x) * 3; };
  // Horizontal pass: work_ -> scratch_.
  for (std::ptrdiff_t y = 0; y < h; ++y) {
    for (std::ptrdiff_t x = 0; x < w; ++x) {
      float acc[3] = {0, 0, 0};
      for (int k = -r; k <= r; ++k) {
        const std::ptrdiff_t xs = std::clamp<std::ptrdiff_t>(x + k, 0, w - 1);
        const float weight = kernel_[static_cast<std::size_t>(k + r)];
        const float* p = &work_[static_cast<std::size_t>(at(xs, y, w))];
        acc[0] += weight * p[0];
        acc[1] += weight * p[1];
        acc[2] += weight * p[2];
      }
      float* out = &scratch_[static_cast<std::size_t>(at(x, y, w))];
      out[0] = acc[0];
      out[1] = acc[1];
      out[2] = acc[2];
    }
  }
  // Vertical pass: scratch_ -> work_.
  for (std::ptrdiff_t y = 0; y < h; ++y) {
    for (std::ptrdiff_t x = 0; x < w; ++x) {
      float acc[3] = {0, 0, 0};
      for (int k = -r; k <= r; ++k) {
        const std::ptrdiff_t ys = std::clamp<std::ptrdiff_t>(y + k, 0, h - 1);
        const float weight = kernel_[static_cast<std::size_t>(k + r)];
        const float* p = &scratch_[static_cast<std::size_t>(at(x, ys, w))];
        acc[0] += weight * p[0];
        acc[1] += weight * p[1];
        acc[2] += weight * p[2];
      }
      float* out = &work_[static_cast<std::size_t>(at(x, y, w))];
      out[0] = acc[0];
      out[1] = acc[1];
      out[2] = acc[2];
    }
  }
}

void CameraModel::Vignette(int width, int height) {
  if (vignette_size_[0] != width || vignette_size_[1] != height) {
    vignette_size_ = {width, height};
    vignette_gain_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    const double cx = width / 2.0, cy = height / 2.0;
    const double corner2 = cx * cx + cy * cy;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
        vignette_gain_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
            static_cast<float>(1.0 - params_.vignetting.strength * (dx * dx + dy * dy) / corner2);
      }
    }
  }
  const std::size_t n = vignette_gain_.size();
  for (std::size_t i = 0; i < n; ++i) {
    work_[3 * i] *= vignette_gain_[i];
    work_[3 * i + 1] *= vignette_gain_[i];
    work_[3 * i + 2] *= vignette_gain_[i];
  }
}

void CameraModel::Apply(RgbImage* image, std::mt19937_64& rng) {
  const bool blur = params_.blur.enabled && params_.blur.radius_px > 0;
  const bool any = blur || params_.vignetting.enabled || params_.color_cast.enabled || params_.noise.enabled;
  if (!any || image->pixels.empty()) return;
  const std::size_t n = image->pixels.size();
  work_.resize(n);
  if (blur) scratch_.resize(n);
  for (std::size_t i = 0; i < n; ++i) work_[i] = image->pixels[i];

  if (blur) Blur(image->width, image->height);
  if (params_.vignetting.enabled) Vignette(image->width, image->height);
  if (params_.color_cast.enabled) {
    const float gains[3] = {static_cast<float>(params_.color_cast.gains[0]),
                            static_cast<float>(params_.color_cast.gains[1]),
                            static_cast<float>(params_.color_cast.gains[2])};
    for (std::size_t i = 0; i < n; ++i) work_[i] *= gains[i % 3];
  }
  if (params_.noise.enabled) {
    // One 64-bit draw gives five 12-bit table indices.
    const float sigma = static_cast<float>(params_.noise.sigma * 255.0);
    std::uint64_t bits = 0;
    int left = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (left == 0) {
        bits = rng();
        left = 5;
      }
      work_[i] += sigma * normal_quantiles_[bits & 0xFFF];
      bits >>= 12;
      --left;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    image->pixels[i] = static_cast<std::uint8_t>(std::clamp(std::lround(work_[i]), 0L, 255L));
  }
}

}  // namespace uchile::sim
