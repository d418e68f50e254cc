#pragma once
// Scoring a colour table on labelled frames and the trainer's report
// (docs/colour-trainer.md "Report").
//  - Confusion: counts[true class][table class] over the labelled pixels.
//  - RelevantAccuracy: correct / labelled over the pixels whose true class is
//    a relevant colour (every class but background), the figure.
//  - SideBySide: per frame a row of original | segmented (| labels), each
//    enlarged, in the class colours of uchilsim/render/image_io.h.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "perception/colour_class.h"
#include "perception/colour_table.h"
#include "tools/colour_trainer/frame_io.h"
#include "tools/colour_trainer/table_trainer.h"
#include "uchilsim/render/image.h"

namespace uchile::tools {

struct Confusion {
  static constexpr int kN = perception::kNumColourClasses;
  std::array<std::array<long, kN>, kN> counts{};  ///< [true][predicted]

  /// Adds the labelled pixels of `frame` (none when it has no labels).
  void Add(const perception::ColourTable& table, const LabelledFrame& frame);
  /// Adds pixels given as YUV planes and true class ids (kUnlabelled skipped).
  void Add(const perception::ColourTable& table, const perception::YuvImage& image,
           const std::vector<std::uint8_t>& truth);
  long Total() const;
  /// Correct share over pixels of the relevant classes (true class not background).
  double RelevantAccuracy() const;
  /// Correct share over all labelled pixels.
  double Accuracy() const;
  /// Recall of class `c`: correct / labelled c (0 when there are none).
  double Recall(int c) const;
  /// A Markdown table.
  std::string Markdown() const;
};

/// The segmented image of `image` (class ids).
std::vector<std::uint8_t> Segment(const perception::ColourTable& table,
                                  const perception::YuvImage& image);
/// Original | segmented | labels (when given) per frame, one row each, enlarged `scale` times.
sim::RgbImage SideBySide(const perception::ColourTable& table,
                         const std::vector<const LabelledFrame*>& frames, int scale);

/// Everything the report says.
struct TrainingReport {
  std::string table_file;
  std::string params;
  int train_frames = 0, train_labelled_frames = 0, test_frames = 0, test_labelled_frames = 0;
  std::array<long, perception::kNumColourClasses> samples_per_class{};
  TableTrainer::Stats stats;
  Confusion confusion;       ///< on the held-out frames
  std::string picture_file;  ///< side-by-side PNG
  /// Markdown text of the report.
  std::string Markdown() const;
};

}  // namespace uchile::tools
