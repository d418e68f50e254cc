#include "tools/colour_trainer/evaluation.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "uchilsim/render/image_io.h"

namespace uchile::tools {

using perception::kColourClassNames;

void Confusion::Add(const perception::ColourTable& table, const perception::YuvImage& image,
                    const std::vector<std::uint8_t>& truth) {
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] >= kN) continue;
    ++counts[truth[i]][table.Classify(image.y[i], image.u[i], image.v[i])];
  }
}

void Confusion::Add(const perception::ColourTable& table, const LabelledFrame& frame) {
  if (!frame.labels.empty()) Add(table, frame.image, frame.labels);
}

long Confusion::Total() const {
  long total = 0;
  for (const auto& row : counts) {
    for (const long n : row) total += n;
  }
  return total;
}

double Confusion::RelevantAccuracy() const {
  long right = 0, all = 0;
  for (int t = 1; t < kN; ++t) {
    right += counts[t][t];
    for (int p = 0; p < kN; ++p) all += counts[t][p];
  }
  return all > 0 ? static_cast<double>(right) / static_cast<double>(all) : 0.0;
}

double Confusion::Accuracy() const {
  long right = 0;
  for (int t = 0; t < kN; ++t) right += counts[t][t];
  const long all = Total();
  return all > 0 ? static_cast<double>(right) / static_cast<double>(all) : 0.0;
}

double Confusion::Recall(int c) const {
  long all = 0;
  for (int p = 0; p < kN; ++p) all += counts[c][p];
  return all > 0 ? static_cast<double>(counts[c][c]) / static_cast<double>(all) : 0.0;
}

std::string Confusion::Markdown() const {
  std::ostringstream out;
  out << "| true \\ table |";
  for (int p = 0; p < kN; ++p) out << ' ' << kColourClassNames[p] << " |";
  out << " recall |\n|---|";
  for (int p = 0; p <= kN; ++p) out << "---:|";
  out << '\n';
  for (int t = 0; t < kN; ++t) {
    out << "| " << kColourClassNames[t] << " |";
    for (int p = 0; p < kN; ++p) out << ' ' << counts[t][p] << " |";
    char recall[32];
    std::snprintf(recall, sizeof recall, " %.2f%% |", 100 * Recall(t));
    out << recall << '\n';
  }
  return out.str();
}

std::vector<std::uint8_t> Segment(const perception::ColourTable& table,
                                  const perception::YuvImage& image) {
  std::vector<std::uint8_t> classes(image.y.size());
  for (std::size_t i = 0; i < classes.size(); ++i) {
    classes[i] = table.Classify(image.y[i], image.u[i], image.v[i]);
  }
  return classes;
}

namespace {

void Blit(const sim::RgbImage& from, int x0, int y0, sim::RgbImage* to) {
  for (int y = 0; y < from.height; ++y) {
    std::copy(from.At(0, y), from.At(0, y) + 3 * from.width, to->At(x0, y0 + y));
  }
}

sim::RgbImage ClassesToRgb(const std::vector<std::uint8_t>& ids, int w, int h) {
  sim::ClassImage classes;
  classes.Resize(w, h);
  classes.pixels = ids;
  sim::RgbImage rgb = sim::ClassImageToRgb(classes);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == kUnlabelled) {  // not labelled: mid grey
      std::fill_n(&rgb.pixels[3 * i], 3, std::uint8_t{96});
    }
  }
  return rgb;
}

}  // namespace

sim::RgbImage SideBySide(const perception::ColourTable& table,
                         const std::vector<const LabelledFrame*>& frames, int scale) {
  int width = 0, height = 0, columns = 2;
  for (const LabelledFrame* f : frames) {
    if (!f->labels.empty()) columns = 3;
  }
  constexpr int kGap = 4;
  for (const LabelledFrame* f : frames) {
    width = std::max(width, columns * f->image.width * scale + (columns - 1) * kGap);
    height += f->image.height * scale + kGap;
  }
  sim::RgbImage out;
  out.Resize(std::max(width, 1), std::max(height - kGap, 1));
  std::fill(out.pixels.begin(), out.pixels.end(), std::uint8_t{40});
  int y0 = 0;
  for (const LabelledFrame* f : frames) {
    const int w = f->image.width, h = f->image.height, step = w * scale + kGap;
    Blit(sim::Enlarge(YuvToRgb(f->image), scale), 0, y0, &out);
    Blit(sim::Enlarge(ClassesToRgb(Segment(table, f->image), w, h), scale), step, y0, &out);
    if (!f->labels.empty()) {
      Blit(sim::Enlarge(ClassesToRgb(f->labels, w, h), scale), 2 * step, y0, &out);
    }
    y0 += h * scale + kGap;
  }
  return out;
}

std::string TrainingReport::Markdown() const {
  std::ostringstream out;
  char line[256];
  out << "# Colour table training report\n\n";
  out << "Table: `" << table_file << "`  \nTraining: " << params << "\n\n";
  out << "Frames: " << train_frames << " for training (" << train_labelled_frames << " annotated), "
      << test_frames << " held out (" << test_labelled_frames << " annotated)\n\n";
  out << "## Samples per class (training pixels)\n\n| class | pixels |\n|---|---:|\n";
  for (int k = 0; k < perception::kNumColourClasses; ++k) {
    out << "| " << kColourClassNames[k] << " | " << samples_per_class[k] << " |\n";
  }
  out << "\n## Table cells\n\nsampled " << stats.sampled_cells << ", changed by the median "
      << stats.after_median_changed << ", trained after dilation " << stats.after_dilation
      << ", after erosion " << stats.after_erosion << "; per class:";
  for (int k = 0; k < perception::kNumColourClasses; ++k) {
    out << ' ' << kColourClassNames[k] << ' ' << stats.cells_per_class[k];
  }
  out << "\n\n## Held-out frames\n\n";
  if (confusion.Total() == 0) {
    out << "No annotated held-out frames (give some with --test): no confusion matrix.\n";
  } else {
    std::snprintf(line, sizeof line,
                  "Pixel accuracy over the relevant classes (true class not background): "
                  "**%.2f%%**; over all labelled pixels: %.2f%% (%ld pixels)\n\n",
                  100 * confusion.RelevantAccuracy(), 100 * confusion.Accuracy(),
                  confusion.Total());
    out << line << "Confusion matrix (rows: true class, columns: the table's class):\n\n"
        << confusion.Markdown();
  }
  if (!picture_file.empty()) {
    out << "\nOriginal | segmented | labels: `" << picture_file << "`\n";
  }
  return out.str();
}

}  // namespace uchile::tools
