#pragma once
// Recorded camera frames and their annotations for the colour trainer
// (docs/colour-trainer.md "Inputs").
//
// Frames come from
//  - an LCM log (the lcm-logger format) of camera_frame_t messages: every
//    channel that ends in "/camera", or one channel; a frame is named
//    "<robot>_<frame_index>" (the channel without "/camera");
//  - a PNG (any 8-bit image OpenCV reads; RGB converted to YUV with the
//    camera's BT.601 matrix, uchilsim/render/yuv.h), named by its stem;
//  - a raw planar .yuv file as the camera channel carries it (the Y plane,
//    then U, then V, each width x height bytes, no header), named by its stem;
//  - a folder: every .png and .yuv in it, sorted by name, except label files.
// Annotations of a frame named N are looked up in the labels folder (by
// default the frame's own folder):
//  - N_classes.png: a single-channel label image of class ids (0..8,
//    perception/colour_class.h), 255 = not labelled. UCHILSIM writes these
//    for its frames (colour-trainer sim-frames; uchile-match --camera-dumps);
//  - N_mask_<class>.png: a label image per class, non-zero = that class;
//  - N_polygons.yaml: `polygons: [{class: orange, points: [[x, y], ...]}, ...]`
//    in pixels of the frame (+x right, +y down), each filled.
// Later sources paint over earlier ones in that order.
// Errors: a missing or unreadable frame, a corrupt log (bad sync word,
// truncated event, undecodable message), a label image of the wrong size or
// with a value that is no class, an unknown class name: ConfigError naming
// the file (and the field, event or pixel).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "perception/yuv_image.h"
#include "uchilsim/render/image.h"

namespace uchile::tools {

inline constexpr std::uint8_t kUnlabelled = 255;

struct LabelledFrame {
  std::string name;              ///< annotation stem: file stem, or <robot>_<frame_index>
  std::string source;            ///< for messages: the file (and event)
  std::filesystem::path folder;  ///< where its annotations are looked up by default
  perception::YuvImage image;
  /// Empty: no annotation; else width x height class ids or kUnlabelled.
  std::vector<std::uint8_t> labels;
};

struct FrameReadOptions {
  std::string channel;     ///< LCM channel; empty: every "*/camera"
  int raw_width_px = 208;  ///< size of .yuv files (ERS-7)
  int raw_height_px = 160;
  std::filesystem::path labels_folder;  ///< empty: next to each frame
};

/// Frames of `input` (a log, an image, a .yuv file or a folder), annotations
/// attached where found. Throws ConfigError naming the file.
std::vector<LabelledFrame> ReadFrames(const std::filesystem::path& input,
                                      const FrameReadOptions& options);
/// Reads the frames of one LCM log.
std::vector<LabelledFrame> ReadLcmLog(const std::filesystem::path& log, const std::string& channel);
/// Attaches the annotations of `frame` found in `folder` (if any).
void AttachAnnotations(const std::filesystem::path& folder, LabelledFrame* frame);
/// A label image file (single channel, ids or 255) of the given size.
std::vector<std::uint8_t> ReadLabelImage(const std::filesystem::path& file, int width, int height);
/// Writes class ids (or kUnlabelled) as a single-channel PNG.
void WriteLabelImage(const std::vector<std::uint8_t>& labels, int width, int height,
                     const std::filesystem::path& file);

/// YUV (BT.601 full range, the inverse of uchilsim/render/yuv.h) -> RGB.
sim::RgbImage YuvToRgb(const perception::YuvImage& image);

}  // namespace uchile::tools
