#include "uchilsim/render/image_io.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

namespace uchile::sim {
namespace {

// A BGR copy for OpenCV (which stores colour images as BGR).
cv::Mat ToBgr(const RgbImage& image) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

void WritePng(const RgbImage& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0)
    throw std::runtime_error(path.string() + ": empty image");
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), ToBgr(image));
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot write the PNG: " + e.what());
  }
  if (!ok)
    throw std::runtime_error(path.string() +
                             ": cannot write the PNG (is the folder there and writable?)");
}

RgbImage ReadImage(const std::filesystem::path& path) {
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path.string() + ": cannot read the image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage image;
  image.Resize(rgb.cols, rgb.rows);
  for (int y = 0; y < rgb.rows; ++y) {
    std::copy(rgb.ptr<std::uint8_t>(y), rgb.ptr<std::uint8_t>(y) + 3 * rgb.cols, image.At(0, y));
  }
  return image;
}

void WriteClassPng(const ClassImage& classes, const std::filesystem::path& path) {
  if (classes.width <= 0 || classes.height <= 0)
    throw std::runtime_error(path.string() + ": empty class image");
  const cv::Mat ids(classes.height, classes.width, CV_8UC1,
                    const_cast<std::uint8_t*>(classes.pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), ids);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot write the PNG: " + e.what());
  }
  if (!ok)
    throw std::runtime_error(path.string() +
                             ": cannot write the PNG (is the folder there and writable?)");
}

RgbImage ClassImageToRgb(const ClassImage& classes) {
  static constexpr std::uint8_t kColours[][3] = {
      {0, 0, 0},        // background
      {255, 110, 180},  // pink
      {240, 215, 20},   // yellow
      {30, 140, 40},    // green
      {70, 180, 240},   // cyan (sky-blue)
      {20, 40, 200},    // blue
      {220, 20, 20},    // red
      {255, 120, 10},   // orange
      {255, 255, 255},  // white
  };
  RgbImage out;
  out.Resize(classes.width, classes.height);
  for (std::size_t i = 0; i < classes.pixels.size(); ++i) {
    const std::uint8_t c = classes.pixels[i] < 9 ? classes.pixels[i] : 0;
    std::copy(kColours[c], kColours[c] + 3, &out.pixels[3 * i]);
  }
  return out;
}

RgbImage Enlarge(const RgbImage& image, int factor) {
  if (factor < 1) throw std::invalid_argument("Enlarge: factor must be at least 1");
  RgbImage out;
  out.Resize(image.width * factor, image.height * factor);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const std::uint8_t* p = image.At(x / factor, y / factor);
      std::copy(p, p + 3, out.At(x, y));
    }
  }
  return out;
}

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  std::string path;
  int width = 0, height = 0;
};

VideoWriter::VideoWriter(const std::filesystem::path& path, int width_px, int height_px,
                         double frames_per_second)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path.string();
  impl_->width = width_px;
  impl_->height = height_px;
  if (width_px <= 0 || height_px <= 0 || !(frames_per_second > 0)) {
    throw std::runtime_error(impl_->path + ": a video needs a positive frame size and frame rate");
  }
  bool opened = false;
  try {
    opened = impl_->writer.open(impl_->path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                frames_per_second, cv::Size(width_px, height_px), true);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(impl_->path + ": cannot open the MP4 writer: " + e.what());
  }
  if (!opened || !impl_->writer.isOpened()) {
    throw std::runtime_error(
        impl_->path +
        ": cannot open an MP4 ('mp4v') video writer: check that the folder exists and is "
        "writable and that OpenCV was built with FFmpeg (cv::getBuildInformation())");
  }
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::Write(const RgbImage& frame) {
  if (!impl_->writer.isOpened()) throw std::runtime_error(impl_->path + ": the video is closed");
  if (frame.width != impl_->width || frame.height != impl_->height) {
    throw std::invalid_argument(impl_->path + ": frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " in a video of " +
                                std::to_string(impl_->width) + "x" + std::to_string(impl_->height));
  }
  impl_->writer.write(ToBgr(frame));
  ++frames_;
}

void VideoWriter::Close() { impl_->writer.release(); }

}  // namespace uchile::sim
