#pragma once
// RegionExtractor: colour segmentation (report §2.1), run-length encoding
// (§2.2), connected-region labelling on the runs (§2.3) and region descriptors
// (§2.4), in one pass per row plus one pass over the runs.
//
// Requires: a YuvImage (perception/yuv_image.h) and a ColourTable.
// Provides (Output):
//   segmented  one class id per pixel, row-major (frame C);
//   runs       (x, y, length, label) of every maximal horizontal run of one
//              foreground class (Params::foreground), in row order then x;
//              `label` is the index of its region in `regions`;
//   regions    one per 4-connected set of runs of the same class, with the
//              descriptors of Region, in order of their first (top-left) run.
// Labelling (§2.3): each run looks at the runs of the row above that overlap
// it in x and have its class, and takes their label; when two such upper
// neighbours carry different labels the labels are merged (a union-find over
// run indices whose root is always the earliest run, so "replaced going
// upwards along each branch" is the root update plus path compression); a run
// with no upper neighbour starts a new label.
// Parameters: Params (which classes are foreground).
// Allocation: none per frame once the output has held a frame of this size
// (the run buffer holds width x height runs, the worst case).

#include <array>
#include <cstdint>
#include <vector>

#include "perception/colour_class.h"
#include "perception/colour_table.h"
#include "perception/yuv_image.h"

namespace uchile::perception {

struct Run {
  std::int16_t x = 0;       ///< [px] first pixel
  std::int16_t y = 0;       ///< [px] row
  std::int16_t length = 0;  ///< [px]
  std::uint8_t colour = 0;  ///< ColourClass id
  std::int32_t label = 0;   ///< region index once labelled (union-find parent while labelling)
};

struct Region {
  ColourClass colour = ColourClass::kBackground;
  int left = 0, top = 0, right = 0, bottom = 0;  ///< [px] bounding box, inclusive
  int mass = 0;                                  ///< [px] number of pixels
  /// [px] centre of mass in pixel-centre coordinates (pixel (i, j) at (i, j))
  double centre_x = 0, centre_y = 0;
  /// [px] pixel edges between the region and anything else (4-neighbour
  /// boundary length; a lone pixel has 4, a w x h box 2 (w + h))
  int perimeter = 0;
  double density = 0;  ///< mass / bounding-box area, 0..1
  int first_run = 0;   ///< index of its first run; its runs all have label == this region
  int num_runs = 0;
  int width() const { return right - left + 1; }
  int height() const { return bottom - top + 1; }
};

class RegionExtractor {
 public:
  struct Params {
    /// Classes that form runs and regions (default: the object colours; green
    /// carpet and white lines are read from `segmented` by the line scan).
    std::array<bool, kNumColourClasses> foreground{false, true, true, false, true,
                                                   true,  true, true, false};
  };
  struct Output {
    int width = 0, height = 0;
    std::vector<std::uint8_t> segmented;
    std::vector<Run> runs;
    std::vector<Region> regions;
  };

  RegionExtractor();
  explicit RegionExtractor(const Params& params) : params_(params) {}

  /// Segments `image` with `table` and fills `output` (see the header comment).
  void Update(const YuvImage& image, const ColourTable& table, Output* output);

  /// The bare colour look-up pass alone (the benchmark's baseline): `segmented` only.
  static void Segment(const YuvImage& image, const ColourTable& table, Output* output);

 private:
  Params params_;
  std::vector<std::int32_t> overlap_;         // per run: pixels shared with same-class runs above
  std::vector<std::int32_t> region_of_root_;  // per root run: its region index
};

}  // namespace uchile::perception
