#include "tools/colour_trainer/frame_io.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <uchile_msgs/camera_frame_t.hpp>

#include "common/config.h"
#include "perception/colour_class.h"
#include "tools/vision_frames/vision_scene.h"
#include "uchilsim/render/image_io.h"

namespace uchile::tools {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kLcmSync = 0xEDA1DA01;

std::uint32_t BigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::string ReadWholeFile(const fs::path& file, const char* what) {
  if (!fs::exists(file)) throw ConfigError(file.string() + ": no such " + what + " file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open the " + what + " file");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool IsLabelFile(const std::string& stem) {
  return stem.ends_with("_classes") || stem.find("_mask_") != std::string::npos;
}

LabelledFrame ReadPng(const fs::path& file) {
  if (!fs::exists(file)) throw ConfigError(file.string() + ": no such frame file");
  sim::RgbImage rgb;
  try {
    rgb = sim::ReadImage(file);
  } catch (const std::exception&) {
    throw ConfigError(file.string() + ": cannot read the frame (not an image OpenCV reads?)");
  }
  LabelledFrame frame;
  frame.name = file.stem().string();
  frame.source = file.string();
  frame.folder = file.parent_path();
  RgbToYuvImage(rgb, &frame.image);
  return frame;
}

LabelledFrame ReadRawYuv(const fs::path& file, int width, int height) {
  const std::string bytes = ReadWholeFile(file, "frame");
  const std::size_t plane = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes.size() != 3 * plane) {
    throw ConfigError(file.string() + ": raw YUV frame of " + std::to_string(bytes.size()) +
                      " bytes, expected 3 x " + std::to_string(width) + " x " +
                      std::to_string(height) + " = " + std::to_string(3 * plane) +
                      " (planar Y, U, V; set the size with --raw-size)");
  }
  LabelledFrame frame;
  frame.name = file.stem().string();
  frame.source = file.string();
  frame.folder = file.parent_path();
  frame.image.Resize(width, height);
  std::memcpy(frame.image.y.data(), bytes.data(), plane);
  std::memcpy(frame.image.u.data(), bytes.data() + plane, plane);
  std::memcpy(frame.image.v.data(), bytes.data() + 2 * plane, plane);
  return frame;
}

// Paints the polygons of a YAML annotation file into `labels`.
void PaintPolygons(const fs::path& file, int width, int height, std::vector<std::uint8_t>* labels) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw ConfigError(file.string() + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap() || !root["polygons"] || !root["polygons"].IsSequence()) {
    throw ConfigError(file.string() + ": polygons: expected a list of {class, points}");
  }
  cv::Mat mask(height, width, CV_8UC1, labels->data());
  int index = 0;
  for (const YAML::Node& polygon : root["polygons"]) {
    const std::string field = "polygons[" + std::to_string(index++) + "]";
    if (!polygon.IsMap() || !polygon["class"] || !polygon["points"] ||
        !polygon["points"].IsSequence()) {
      throw ConfigError(file.string() + ": " + field +
                        ": expected {class: NAME, points: [[x, y], ...]}");
    }
    const std::string name = polygon["class"].as<std::string>();
    const auto c = perception::ColourClassFromName(name);
    if (!c) {
      throw ConfigError(file.string() + ": " + field + ".class: unknown class '" + name +
                        "' (expected background, pink, yellow, green, cyan, blue, red, orange "
                        "or white)");
    }
    std::vector<cv::Point> points;
    for (const YAML::Node& p : polygon["points"]) {
      if (!p.IsSequence() || p.size() != 2) {
        throw ConfigError(file.string() + ": " + field + ".points: expected [x, y] pairs");
      }
      try {
        points.emplace_back(p[0].as<int>(), p[1].as<int>());
      } catch (const YAML::Exception&) {
        throw ConfigError(file.string() + ": " + field + ".points: expected integer pixels");
      }
    }
    if (points.size() < 3) {
      throw ConfigError(file.string() + ": " + field + ".points: a polygon needs 3 points or more");
    }
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{points},
                 cv::Scalar(static_cast<int>(*c)));
  }
}

cv::Mat ReadSingleChannel(const fs::path& file, int width, int height) {
  if (!fs::exists(file)) throw ConfigError(file.string() + ": no such label image");
  const cv::Mat raw = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw ConfigError(file.string() + ": cannot read the label image");
  if (raw.depth() != CV_8U) {
    throw ConfigError(file.string() + ": label image: expected 8 bits per sample");
  }
  cv::Mat gray;
  if (raw.channels() == 1) {
    gray = raw;
  } else {
    // An RGB(A) picture of a gray label image: all colour channels must agree.
    std::vector<cv::Mat> planes;
    cv::split(raw, planes);
    for (int i = 1; i < std::min(raw.channels(), 3); ++i) {
      if (cv::countNonZero(planes[0] != planes[i]) > 0) {
        throw ConfigError(file.string() +
                          ": label image: expected one channel of class ids (0..8, 255 "
                          "unlabelled), got a colour image");
      }
    }
    gray = planes[0];
  }
  if (gray.cols != width || gray.rows != height) {
    throw ConfigError(file.string() + ": label image is " + std::to_string(gray.cols) + "x" +
                      std::to_string(gray.rows) + " px, its frame is " + std::to_string(width) +
                      "x" + std::to_string(height));
  }
  return gray.isContinuous() ? gray : gray.clone();
}

}  // namespace

std::vector<std::uint8_t> ReadLabelImage(const fs::path& file, int width, int height) {
  const cv::Mat gray = ReadSingleChannel(file, width, height);
  std::vector<std::uint8_t> labels(gray.data, gray.data + gray.total());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] >= perception::kNumColourClasses && labels[i] != kUnlabelled) {
      throw ConfigError(file.string() + ": pixel (" + std::to_string(i % width) + ", " +
                        std::to_string(i / width) + "): value " + std::to_string(labels[i]) +
                        " is no class id (0..8, or 255 for not labelled)");
    }
  }
  return labels;
}

void WriteLabelImage(const std::vector<std::uint8_t>& labels, int width, int height,
                     const fs::path& file) {
  const cv::Mat gray(height, width, CV_8UC1, const_cast<std::uint8_t*>(labels.data()));
  if (!cv::imwrite(file.string(), gray)) {
    throw ConfigError(file.string() + ": cannot write the label image");
  }
}

void AttachAnnotations(const fs::path& folder, LabelledFrame* frame) {
  const int w = frame->image.width, h = frame->image.height;
  const fs::path classes = folder / (frame->name + "_classes.png");
  bool found = false;
  std::vector<std::uint8_t> labels(static_cast<std::size_t>(w) * h, kUnlabelled);
  if (fs::exists(classes)) {
    labels = ReadLabelImage(classes, w, h);
    found = true;
  }
  // Per-class masks: N_mask_<class>.png.
  const std::string prefix = frame->name + "_mask_";
  std::vector<fs::path> masks;
  if (fs::is_directory(folder)) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string file = entry.path().filename().string();
      if (file.starts_with(prefix) && entry.path().extension() == ".png")
        masks.push_back(entry.path());
    }
  }
  std::sort(masks.begin(), masks.end());
  for (const fs::path& mask_file : masks) {
    const std::string name = mask_file.stem().string().substr(prefix.size());
    const auto c = perception::ColourClassFromName(name);
    if (!c) {
      throw ConfigError(mask_file.string() + ": unknown class '" + name +
                        "' in the file name (expected N_mask_<class>.png with class one of "
                        "background, pink, yellow, green, cyan, blue, red, orange, white)");
    }
    const cv::Mat mask = ReadSingleChannel(mask_file, w, h);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (mask.data[i] != 0) labels[i] = static_cast<std::uint8_t>(*c);
    }
    found = true;
  }
  const fs::path polygons = folder / (frame->name + "_polygons.yaml");
  if (fs::exists(polygons)) {
    PaintPolygons(polygons, w, h, &labels);
    found = true;
  }
  if (found) frame->labels = std::move(labels);
}

std::vector<LabelledFrame> ReadLcmLog(const fs::path& log, const std::string& channel) {
  const std::string bytes = ReadWholeFile(log, "LCM log");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::vector<LabelledFrame> frames;
  std::size_t at = 0;
  long event = 0;
  constexpr std::size_t kHeader = 4 + 8 + 8 + 4 + 4;
  while (at < bytes.size()) {
    const std::string where =
        log.string() + ": event " + std::to_string(event) + " at byte " + std::to_string(at);
    if (bytes.size() - at < kHeader)
      throw ConfigError(where + ": truncated event header (corrupt log?)");
    if (BigEndian32(data + at) != kLcmSync) {
      throw ConfigError(where + ": bad sync word (not an LCM log, or corrupt)");
    }
    const std::uint32_t channel_len = BigEndian32(data + at + 20);
    const std::uint32_t data_len = BigEndian32(data + at + 24);
    if (bytes.size() - at - kHeader < std::uint64_t{channel_len} + data_len) {
      throw ConfigError(where + ": truncated event (corrupt log?)");
    }
    const std::string name(bytes.data() + at + kHeader, channel_len);
    const unsigned char* payload = data + at + kHeader + channel_len;
    at += kHeader + channel_len + data_len;
    ++event;
    const bool wanted = channel.empty() ? name.ends_with("/camera") : name == channel;
    if (!wanted) continue;
    uchile_msgs::camera_frame_t msg{};
    if (msg.decode(payload, 0, static_cast<int>(data_len)) < 0 || msg.width <= 0 ||
        msg.height <= 0 || static_cast<int>(msg.y.size()) != msg.height) {
      throw ConfigError(where + ": channel " + name + ": not a camera_frame_t (corrupt log?)");
    }
    LabelledFrame frame;
    frame.name = name.substr(0, name.rfind('/')) + "_" + std::to_string(msg.frame_index);
    frame.source = where + " (" + name + ")";
    frame.folder = log.parent_path();
    frame.image.Resize(msg.width, msg.height);
    for (int r = 0; r < msg.height; ++r) {
      std::copy(msg.y[r].begin(), msg.y[r].end(), frame.image.y.begin() + r * msg.width);
      std::copy(msg.u[r].begin(), msg.u[r].end(), frame.image.u.begin() + r * msg.width);
      std::copy(msg.v[r].begin(), msg.v[r].end(), frame.image.v.begin() + r * msg.width);
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty()) {
    throw ConfigError(log.string() + ": no camera frames on " +
                      (channel.empty() ? std::string("any */camera channel") : channel) +
                      " (was the log recorded with the camera, e.g. uchile-match --log-camera?)");
  }
  return frames;
}

std::vector<LabelledFrame> ReadFrames(const fs::path& input, const FrameReadOptions& options) {
  std::vector<LabelledFrame> frames;
  if (!fs::exists(input)) throw ConfigError(input.string() + ": no such frame file or folder");
  std::vector<fs::path> files;
  if (fs::is_directory(input)) {
    for (const auto& entry : fs::directory_iterator(input)) {
      const std::string ext = entry.path().extension().string();
      if ((ext == ".png" || ext == ".yuv") && !IsLabelFile(entry.path().stem().string())) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw ConfigError(input.string() + ": no .png or .yuv frames in the folder");
  } else {
    files.push_back(input);
  }
  for (const fs::path& file : files) {
    const std::string ext = file.extension().string();
    if (ext == ".lcm" || ext == ".log" || (ext != ".png" && ext != ".yuv" && ext != ".jpg")) {
      for (LabelledFrame& f : ReadLcmLog(file, options.channel)) frames.push_back(std::move(f));
    } else if (ext == ".yuv") {
      frames.push_back(ReadRawYuv(file, options.raw_width_px, options.raw_height_px));
    } else {
      frames.push_back(ReadPng(file));
    }
  }
  for (LabelledFrame& f : frames) {
    AttachAnnotations(options.labels_folder.empty() ? f.folder : options.labels_folder, &f);
  }
  return frames;
}

sim::RgbImage YuvToRgb(const perception::YuvImage& image) {
  sim::RgbImage rgb;
  rgb.Resize(image.width, image.height);
  for (std::size_t i = 0; i < image.y.size(); ++i) {
    const double y = image.y[i], cb = image.u[i] - 128.0, cr = image.v[i] - 128.0;
    const double r = y + 1.402 * cr, g = y - 0.344136 * cb - 0.714136 * cr, b = y + 1.772 * cb;
    rgb.pixels[3 * i] = static_cast<std::uint8_t>(std::clamp(r + 0.5, 0.0, 255.0));
    rgb.pixels[3 * i + 1] = static_cast<std::uint8_t>(std::clamp(g + 0.5, 0.0, 255.0));
    rgb.pixels[3 * i + 2] = static_cast<std::uint8_t>(std::clamp(b + 0.5, 0.0, 255.0));
  }
  return rgb;
}

}  // namespace uchile::tools
