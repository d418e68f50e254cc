#pragma once
// TableTrainer: builds the 64x64x64 YUV colour table of vision from labelled
// sample pixels, as the UChile1 2005 technical report §2.1 describes.
//
//  1. Samples: every labelled pixel votes for its class in the cell of its
//     (Y, U, V) (ColourTable::PixelIndex). A cell is trained when it has at
//     least `min_votes` votes; it takes its majority class.
//     Conflict rule (several classes in one cell, or a tie): the class with
//     the most votes wins; a tie goes to the lowest class id, so background
//     (id 0, the non-relevant colours) wins every tie it is part of: a colour
//     the user marked as both "ball" and "not relevant" is not trusted.
//  2. Median mask (§2.1 "cleaning the interfaces between clusters"): every
//     trained cell takes the most common class among the trained cells of the
//     cube of radius `median_radius` around it (itself included); ties keep
//     the cell's class. Class ids are categories, so the median of the
//     indicator of each class (the majority) is what is taken. Empty cells
//     stay empty.
//  3. Dilation (§2.1 "filling the interior of the clusters"): `dilation_passes`
//     passes in which every empty cell with a trained cell of a relevant class
//     within the cube of radius `dilation_radius` takes the most common
//     relevant class among them (ties: lowest id). Trained cells never change.
//     Background is not a cluster but what is left, so it does not grow
//     (`dilate_background` lets it grow like the others: the generator of the
//     shipped UCHILSIM table did, and its command line keeps that).
//  4. Erosion (§2.1 "keeping them under their original size"): a cell that
//     the dilation added becomes empty again when a cell within the cube of
//     radius `erosion_radius` is empty or background. Cells trained from
//     samples are never eroded, so a cluster ends no larger than its
//     dilation and no smaller than its samples: what survives is the
//     interior the dilation filled (with a dilation of the same reach, a
//     closing). Without dilation it does nothing.
//  5. Cells still empty are background (a colour never seen is not relevant).
// Each step can be switched off; radii are in cells (one cell = 4 levels of
// each of Y, U, V). Requires nothing; no I/O. Throws std::invalid_argument on
// a radius or pass count out of range.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "perception/colour_class.h"
#include "perception/colour_table.h"

namespace uchile::tools {

/// Vote counts of labelled pixels per table cell and class.
class ColourSamples {
 public:
  ColourSamples();
  void Add(std::uint8_t y, std::uint8_t u, std::uint8_t v, perception::ColourClass c) {
    ++votes_[static_cast<std::size_t>(perception::ColourTable::PixelIndex(y, u, v))]
            [static_cast<std::size_t>(c)];
    ++pixels_per_class_[static_cast<std::size_t>(c)];
  }
  /// Removes one vote that Add gave (undo in the interactive mode).
  void Remove(std::uint8_t y, std::uint8_t u, std::uint8_t v, perception::ColourClass c);
  const std::array<std::uint32_t, perception::kNumColourClasses>& Votes(int cell) const {
    return votes_[static_cast<std::size_t>(cell)];
  }
  /// Sample pixels given per class.
  const std::array<long, perception::kNumColourClasses>& PixelsPerClass() const {
    return pixels_per_class_;
  }
  long TotalPixels() const;

 private:
  std::vector<std::array<std::uint32_t, perception::kNumColourClasses>> votes_;
  std::array<long, perception::kNumColourClasses> pixels_per_class_{};
};

class TableTrainer {
 public:
  struct Params {
    int min_votes = 1;               ///< votes a cell needs to be trained (>= 1)
    bool median = true;              ///< step 2 on
    int median_radius = 1;           ///< [cells] cube half-size, 1..4
    bool dilation = true;            ///< step 3 on
    int dilation_radius = 1;         ///< [cells] 1..4
    int dilation_passes = 4;         ///< 1..16
    bool dilate_background = false;  ///< background grows too (the shipped table's generator)
    bool erosion = true;             ///< step 4 on
    int erosion_radius = 1;          ///< [cells] 1..4
  };
  /// Trained cells after each step (for the report).
  struct Stats {
    int sampled_cells = 0, after_median_changed = 0, after_dilation = 0, after_erosion = 0;
    std::array<int, perception::kNumColourClasses> cells_per_class{};
  };

  explicit TableTrainer(const Params& params);
  /// The table from `samples`; `stats` (optional) says what each step did.
  perception::ColourTable Train(const ColourSamples& samples, Stats* stats = nullptr) const;
  /// A one-line description of the parameters (table file comment, report).
  std::string Describe() const;

  static constexpr int kEmpty = -1;
  /// The steps on a label table (kEmpty or a class id per cell); exposed for tests.
  static void Median(int radius, std::vector<int>* label);
  static void Dilate(int radius, int passes, bool background, std::vector<int>* label);
  /// Erodes the cells that differ from `before_dilation` (which was kEmpty there).
  static void Erode(int radius, const std::vector<int>& before_dilation, std::vector<int>* label);

 private:
  Params params_;
};

}  // namespace uchile::tools
