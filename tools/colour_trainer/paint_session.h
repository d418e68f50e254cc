#pragma once
// PaintSession: the state of the trainer's interactive mode without the
// window: frames with a label layer each (kUnlabelled where not painted), the
// selected class and brush, strokes that can be undone, and the table
// trained from every painted pixel (report §2.1: the user selects image
// regions of each colour, and of non-relevant colours for background).
// PaintWindow (paint_window.h) draws it and turns mouse and keys into calls.
// Pixels are in frame C (+x right, +y down) of the current frame.

#include <cstdint>
#include <vector>

#include "perception/colour_class.h"
#include "perception/colour_table.h"
#include "tools/colour_trainer/frame_io.h"
#include "tools/colour_trainer/table_trainer.h"

namespace uchile::tools {

class PaintSession {
 public:
  /// Frames without labels get an empty layer; those with labels keep them
  /// (they count as samples from the start). Throws ConfigError when empty.
  PaintSession(std::vector<LabelledFrame> frames, const TableTrainer::Params& params);

  int num_frames() const { return static_cast<int>(frames_.size()); }
  int current() const { return current_; }
  const LabelledFrame& frame() const { return frames_[static_cast<std::size_t>(current_)]; }
  const std::vector<LabelledFrame>& frames() const { return frames_; }
  void Next();      ///< the following frame (stays at the last)
  void Previous();  ///< the one before (stays at the first)

  perception::ColourClass selected() const { return selected_; }
  void Select(perception::ColourClass c) { selected_ = c; }
  int brush_radius_px() const { return brush_radius_px_; }
  void SetBrushRadius(int r) { brush_radius_px_ = std::max(0, std::min(r, 20)); }

  /// A stroke: Begin, then Paint at every pointer position, then End (which
  /// retrains the table). Paint outside the frame is clipped.
  void BeginStroke();
  void Paint(int x_px, int y_px);
  /// Paints along the segment from the previous Paint of this stroke to
  /// (x_px, y_px), so a fast drag leaves no gaps; the first call is a Paint.
  void PaintTo(int x_px, int y_px);
  void EndStroke();
  /// Removes the last stroke (of any frame; goes to that frame). False if none.
  bool Undo();
  int num_strokes() const { return static_cast<int>(strokes_.size()); }

  /// The table trained from every labelled pixel of every frame.
  const perception::ColourTable& table() const { return table_; }
  const ColourSamples& samples() const { return samples_; }
  /// Retrains from the label layers (End and Undo call it).
  void Retrain();

 private:
  struct Stroke {
    int frame = 0;
    std::vector<std::pair<std::uint32_t, std::uint8_t>> old_labels;  // pixel, label before
  };
  std::vector<LabelledFrame> frames_;
  TableTrainer trainer_;
  int current_ = 0;
  perception::ColourClass selected_ = perception::ColourClass::kOrange;
  int brush_radius_px_ = 3;
  std::vector<Stroke> strokes_;
  bool in_stroke_ = false;
  bool has_last_ = false;              // the stroke has painted
  int last_x_px_ = 0, last_y_px_ = 0;  // its last brush centre
  ColourSamples samples_;
  perception::ColourTable table_;
};

}  // namespace uchile::tools
