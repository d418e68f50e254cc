#include "tools/colour_trainer/table_trainer.h"

#include <sstream>
#include <stdexcept>

namespace uchile::tools {

namespace {

using perception::ColourTable;
using perception::kNumColourClasses;
constexpr int kN = ColourTable::kCellsPerAxis;

// Calls f(neighbour cell index) for every cell of the cube of `radius` around
// (y, u, v) that lies inside the table, the centre included.
template <typename F>
void ForCube(int y, int u, int v, int radius, F&& f) {
  for (int yy = std::max(0, y - radius); yy <= std::min(kN - 1, y + radius); ++yy) {
    for (int uu = std::max(0, u - radius); uu <= std::min(kN - 1, u + radius); ++uu) {
      for (int vv = std::max(0, v - radius); vv <= std::min(kN - 1, v + radius); ++vv) {
        f(ColourTable::CellIndex(yy, uu, vv));
      }
    }
  }
}

// The class with the most counts (ties: the lowest id); kEmpty when all are 0.
int Majority(const std::array<int, kNumColourClasses>& count) {
  int best = TableTrainer::kEmpty, best_count = 0;
  for (int k = 0; k < kNumColourClasses; ++k) {
    if (count[k] > best_count) {
      best_count = count[k];
      best = k;
    }
  }
  return best;
}

void CheckRange(const char* field, int value, int lo, int hi) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string(field) + ": expected " + std::to_string(lo) + ".." +
                                std::to_string(hi) + ", got " + std::to_string(value));
  }
}

}  // namespace

ColourSamples::ColourSamples() : votes_(ColourTable::kNumCells) {}

void ColourSamples::Remove(std::uint8_t y, std::uint8_t u, std::uint8_t v,
                           perception::ColourClass c) {
  auto& n = votes_[static_cast<std::size_t>(ColourTable::PixelIndex(y, u, v))]
                  [static_cast<std::size_t>(c)];
  if (n > 0) {
    --n;
    --pixels_per_class_[static_cast<std::size_t>(c)];
  }
}

long ColourSamples::TotalPixels() const {
  long total = 0;
  for (const long n : pixels_per_class_) total += n;
  return total;
}

TableTrainer::TableTrainer(const Params& params) : params_(params) {
  CheckRange("min_votes", params.min_votes, 1, 1000000);
  CheckRange("median_radius", params.median_radius, 1, 4);
  CheckRange("dilation_radius", params.dilation_radius, 1, 4);
  CheckRange("dilation_passes", params.dilation_passes, 1, 16);
  CheckRange("erosion_radius", params.erosion_radius, 1, 4);
}

std::string TableTrainer::Describe() const {
  std::ostringstream out;
  out << "min votes " << params_.min_votes << ", median ";
  if (params_.median) {
    out << "radius " << params_.median_radius;
  } else {
    out << "off";
  }
  out << ", dilation ";
  if (params_.dilation) {
    out << "radius " << params_.dilation_radius << " x " << params_.dilation_passes << " passes"
        << (params_.dilate_background ? " (background too)" : "");
  } else {
    out << "off";
  }
  out << ", erosion ";
  if (params_.erosion) {
    out << "radius " << params_.erosion_radius;
  } else {
    out << "off";
  }
  return out.str();
}

void TableTrainer::Median(int radius, std::vector<int>* label) {
  const std::vector<int> before = *label;
  for (int y = 0; y < kN; ++y) {
    for (int u = 0; u < kN; ++u) {
      for (int v = 0; v < kN; ++v) {
        const int c = ColourTable::CellIndex(y, u, v);
        if (before[c] == kEmpty) continue;
        std::array<int, kNumColourClasses> count{};
        ForCube(y, u, v, radius, [&](int n) {
          if (before[n] != kEmpty) ++count[before[n]];
        });
        const int best = Majority(count);
        if (count[best] > count[before[c]]) (*label)[c] = best;  // ties keep the class
      }
    }
  }
}

void TableTrainer::Dilate(int radius, int passes, bool background, std::vector<int>* label) {
  const int lowest = background ? 0 : 1;
  for (int pass = 0; pass < passes; ++pass) {
    const std::vector<int> before = *label;  // each pass reads the previous one
    for (int y = 0; y < kN; ++y) {
      for (int u = 0; u < kN; ++u) {
        for (int v = 0; v < kN; ++v) {
          const int c = ColourTable::CellIndex(y, u, v);
          if (before[c] != kEmpty) continue;
          std::array<int, kNumColourClasses> count{};
          ForCube(y, u, v, radius, [&](int n) {
            if (before[n] >= lowest) ++count[before[n]];
          });
          (*label)[c] = Majority(count);
        }
      }
    }
  }
}

void TableTrainer::Erode(int radius, const std::vector<int>& before_dilation,
                         std::vector<int>* label) {
  const std::vector<int> before = *label;
  constexpr int kBackground = static_cast<int>(perception::ColourClass::kBackground);
  for (int y = 0; y < kN; ++y) {
    for (int u = 0; u < kN; ++u) {
      for (int v = 0; v < kN; ++v) {
        const int c = ColourTable::CellIndex(y, u, v);
        if (before[c] == kEmpty || before_dilation[c] != kEmpty)
          continue;  // only what dilation added
        bool faces_outside = false;
        ForCube(y, u, v, radius, [&](int n) {
          faces_outside = faces_outside || before[n] == kEmpty || before[n] == kBackground;
        });
        if (faces_outside) (*label)[c] = kEmpty;
      }
    }
  }
}

perception::ColourTable TableTrainer::Train(const ColourSamples& samples, Stats* stats) const {
  Stats local;
  Stats& s = stats != nullptr ? *stats : local;
  s = Stats{};
  // 1. Samples straight into the table by their coordinates; majority per cell.
  std::vector<int> label(ColourTable::kNumCells, kEmpty);
  for (int c = 0; c < ColourTable::kNumCells; ++c) {
    const auto& votes = samples.Votes(c);
    std::array<int, kNumColourClasses> count{};
    std::uint32_t total = 0;
    for (int k = 0; k < kNumColourClasses; ++k) {
      count[k] = static_cast<int>(votes[k]);
      total += votes[k];
    }
    if (total >= static_cast<std::uint32_t>(params_.min_votes)) {
      label[c] = Majority(count);
      ++s.sampled_cells;
    }
  }
  auto trained = [&] {
    int n = 0;
    for (const int l : label) n += l != kEmpty;
    return n;
  };
  if (params_.median) {
    const std::vector<int> before = label;
    Median(params_.median_radius, &label);
    for (int c = 0; c < ColourTable::kNumCells; ++c)
      s.after_median_changed += before[c] != label[c];
  }
  const std::vector<int> before_dilation = label;
  if (params_.dilation) {
    Dilate(params_.dilation_radius, params_.dilation_passes, params_.dilate_background, &label);
  }
  s.after_dilation = trained();
  if (params_.erosion) Erode(params_.erosion_radius, before_dilation, &label);
  s.after_erosion = trained();

  perception::ColourTable table;
  for (int c = 0; c < ColourTable::kNumCells; ++c) {
    const int l = label[c] == kEmpty ? 0 : label[c];
    table.SetCell(c, static_cast<perception::ColourClass>(l));
    ++s.cells_per_class[l];
  }
  return table;
}

}  // namespace uchile::tools
