#pragma once
// Writing rendered images to files: PNG pictures and MP4 videos (OpenCV).
// Set-up style errors: a file that cannot be written throws std::runtime_error
// naming the path and what failed.

#include <filesystem>
#include <memory>

#include "uchilsim/render/image.h"

namespace uchile::sim {

/// Writes `image` as an 8-bit RGB PNG. Throws std::runtime_error on failure.
void WritePng(const RgbImage& image, const std::filesystem::path& path);
/// Reads a PNG (or any format OpenCV reads) into RGB; throws when it cannot.
RgbImage ReadImage(const std::filesystem::path& path);
/// Writes `classes` as a single-channel 8-bit PNG of ColorClass ids (0..8),
/// the label images colour-trainer reads. Throws std::runtime_error on failure.
void WriteClassPng(const ClassImage& classes, const std::filesystem::path& path);
/// A false-colour picture of a class image: each ColorClass in its nominal
/// colour (background black), for looking at ground truth.
RgbImage ClassImageToRgb(const ClassImage& classes);
/// Nearest-neighbour enlargement by an integer factor (small camera frames for documents).
RgbImage Enlarge(const RgbImage& image, int factor);

/// An MP4 file (fourcc 'mp4v', cv::VideoWriter) of frames of one size.
class VideoWriter {
 public:
  /// Opens `path` for `width_px` x `height_px` frames at `frames_per_second`;
  /// throws std::runtime_error naming the path when OpenCV cannot open it
  /// (no writable folder, or no MP4 encoder in this OpenCV build).
  VideoWriter(const std::filesystem::path& path, int width_px, int height_px,
              double frames_per_second);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame; throws std::invalid_argument if its size differs.
  void Write(const RgbImage& frame);
  /// Finishes the file (also done by the destructor).
  void Close();
  long frames_written() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
};

}  // namespace uchile::sim
