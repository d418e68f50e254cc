#include "tools/colour_trainer/paint_session.h"

#include <algorithm>
#include <cstdlib>

#include "common/config.h"

namespace uchile::tools {

PaintSession::PaintSession(std::vector<LabelledFrame> frames, const TableTrainer::Params& params)
    : frames_(std::move(frames)), trainer_(params) {
  if (frames_.empty()) throw ConfigError("paint: no frames to paint on (give --frames)");
  for (LabelledFrame& f : frames_) {
    if (f.labels.empty()) f.labels.assign(f.image.y.size(), kUnlabelled);
  }
  Retrain();
}

void PaintSession::Next() { current_ = std::min(current_ + 1, num_frames() - 1); }
void PaintSession::Previous() { current_ = std::max(current_ - 1, 0); }

void PaintSession::BeginStroke() {
  if (in_stroke_) EndStroke();
  strokes_.push_back({current_, {}});
  in_stroke_ = true;
  has_last_ = false;
}

void PaintSession::Paint(int x_px, int y_px) {
  if (!in_stroke_) BeginStroke();
  last_x_px_ = x_px;
  last_y_px_ = y_px;
  has_last_ = true;
  LabelledFrame& f = frames_[static_cast<std::size_t>(current_)];
  const int r = brush_radius_px_;
  const auto label = static_cast<std::uint8_t>(selected_);
  for (int y = std::max(0, y_px - r); y <= std::min(f.image.height - 1, y_px + r); ++y) {
    for (int x = std::max(0, x_px - r); x <= std::min(f.image.width - 1, x_px + r); ++x) {
      if ((x - x_px) * (x - x_px) + (y - y_px) * (y - y_px) > r * r) continue;  // a round brush
      const auto i = static_cast<std::uint32_t>(f.image.Index(x, y));
      if (f.labels[i] == label) continue;
      strokes_.back().old_labels.emplace_back(i, f.labels[i]);
      f.labels[i] = label;
    }
  }
}

void PaintSession::PaintTo(int x_px, int y_px) {
  if (!in_stroke_ || !has_last_) {
    Paint(x_px, y_px);
    return;
  }
  const int x0 = last_x_px_, y0 = last_y_px_;
  const int steps = std::max({std::abs(x_px - x0), std::abs(y_px - y0), 1});
  for (int i = 1; i <= steps; ++i) {
    Paint(x0 + (x_px - x0) * i / steps, y0 + (y_px - y0) * i / steps);
  }
}

void PaintSession::EndStroke() {
  if (!in_stroke_) return;
  in_stroke_ = false;
  if (strokes_.back().old_labels.empty()) {
    strokes_.pop_back();  // a click that changed nothing is no stroke
    return;
  }
  Retrain();
}

bool PaintSession::Undo() {
  if (in_stroke_) EndStroke();
  if (strokes_.empty()) return false;
  const Stroke& s = strokes_.back();
  LabelledFrame& f = frames_[static_cast<std::size_t>(s.frame)];
  for (auto it = s.old_labels.rbegin(); it != s.old_labels.rend(); ++it)
    f.labels[it->first] = it->second;
  current_ = s.frame;
  strokes_.pop_back();
  Retrain();
  return true;
}

void PaintSession::Retrain() {
  samples_ = ColourSamples();
  for (const LabelledFrame& f : frames_) {
    for (std::size_t i = 0; i < f.labels.size(); ++i) {
      if (f.labels[i] == kUnlabelled) continue;
      samples_.Add(f.image.y[i], f.image.u[i], f.image.v[i],
                   static_cast<perception::ColourClass>(f.labels[i]));
    }
  }
  table_ = trainer_.Train(samples_);
}

}  // namespace uchile::tools
