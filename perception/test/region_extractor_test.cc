// RegionExtractor: run-length labelling equals a brute-force 4-connected flood
// fill on thousands of random images (property test), and the descriptors are
// exact on hand-made images. Images are built directly as class ids through an
// identity-like table: Y selects the class (class k at Y = 4k), U = V = 0.
#include "perception/region_extractor.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

namespace uchile::perception {
namespace {

// A table mapping Y cell k to class k (k < 9), everything else background.
ColourTable ClassByLuma() {
  ColourTable table;
  for (int k = 0; k < kNumColourClasses; ++k) {
    for (int u = 0; u < 64; ++u) {
      for (int v = 0; v < 64; ++v) {
        table.SetCell(ColourTable::CellIndex(k, u, v), static_cast<ColourClass>(k));
      }
    }
  }
  return table;
}

YuvImage FromClasses(int width, int height, const std::vector<int>& classes) {
  YuvImage image;
  image.Resize(width, height);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    image.y[i] = static_cast<std::uint8_t>(4 * classes[i] + 1);
    image.u[i] = image.v[i] = 0;
  }
  return image;
}

// Reference: 4-connected flood fill over foreground pixels of equal class.
std::vector<int> FloodFill(int width, int height, const std::vector<int>& classes,
                           const std::array<bool, kNumColourClasses>& foreground) {
  std::vector<int> label(classes.size(), -1);
  int next = 0;
  std::vector<int> stack;
  for (int start = 0; start < width * height; ++start) {
    if (label[start] >= 0 || !foreground[classes[start]]) continue;
    label[start] = next;
    stack.push_back(start);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      const int x = p % width, y = p / width;
      const int neighbours[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= width || n[1] >= height) continue;
        const int q = n[1] * width + n[0];
        if (label[q] < 0 && classes[q] == classes[p]) {
          label[q] = next;
          stack.push_back(q);
        }
      }
    }
    ++next;
  }
  return label;
}

// Region index of every pixel, from the runs.
std::vector<int> PixelRegions(const RegionExtractor::Output& out) {
  std::vector<int> label(static_cast<std::size_t>(out.width) * out.height, -1);
  for (const Run& run : out.runs) {
    for (int x = run.x; x < run.x + run.length; ++x) label[run.y * out.width + x] = run.label;
  }
  return label;
}

TEST(RegionExtractor, LabellingEqualsFloodFillOnRandomImages) {
  const ColourTable table = ClassByLuma();
  RegionExtractor extractor;
  const auto& foreground = RegionExtractor::Params{}.foreground;
  RegionExtractor::Output out;
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 3000; ++trial) {
    const int width = 1 + static_cast<int>(rng() % 24), height = 1 + static_cast<int>(rng() % 18);
    // Few classes and some smoothness, so regions branch and merge.
    const int palette = 2 + static_cast<int>(rng() % 3);
    const int classes_used[4] = {0, 7, 1, 3};  // background, orange, pink, green (not foreground)
    std::vector<int> classes(static_cast<std::size_t>(width) * height);
    for (auto& c : classes) c = classes_used[rng() % palette];
    const YuvImage image = FromClasses(width, height, classes);
    extractor.Update(image, table, &out);

    // Segmentation is the table's classification.
    for (std::size_t i = 0; i < classes.size(); ++i) ASSERT_EQ(out.segmented[i], classes[i]);
    const std::vector<int> expected = FloodFill(width, height, classes, foreground);
    const std::vector<int> got = PixelRegions(out);
    // Same partition: a bijection between reference labels and regions.
    std::map<int, int> to_got, to_expected;
    for (std::size_t i = 0; i < classes.size(); ++i) {
      ASSERT_EQ(expected[i] < 0, got[i] < 0) << "trial " << trial << " pixel " << i;
      if (expected[i] < 0) continue;
      const auto [a, new_a] = to_got.emplace(expected[i], got[i]);
      const auto [b, new_b] = to_expected.emplace(got[i], expected[i]);
      ASSERT_EQ(a->second, got[i]) << "trial " << trial << " pixel " << i;
      ASSERT_EQ(b->second, expected[i]) << "trial " << trial << " pixel " << i;
    }
    ASSERT_EQ(to_got.size(), out.regions.size()) << "trial " << trial;
    // Mass and bounding box of each region agree with the pixels.
    std::vector<int> mass(out.regions.size(), 0);
    for (std::size_t i = 0; i < classes.size(); ++i) {
      if (got[i] < 0) continue;
      ++mass[got[i]];
      const Region& r = out.regions[got[i]];
      const int x = static_cast<int>(i) % width, y = static_cast<int>(i) / width;
      ASSERT_TRUE(x >= r.left && x <= r.right && y >= r.top && y <= r.bottom);
      ASSERT_EQ(static_cast<int>(r.colour), classes[i]);
    }
    for (std::size_t k = 0; k < mass.size(); ++k) ASSERT_EQ(mass[k], out.regions[k].mass);
  }
}

TEST(RegionExtractor, DescriptorsAreExactOnHandMadeImages) {
  const ColourTable table = ClassByLuma();
  RegionExtractor extractor;
  RegionExtractor::Output out;
  // 8 x 6, frame C: a 3 x 2 orange box at (1..3, 1..2); a pink "U" whose arms
  // join only in the bottom row (two branches merging upward); one lone pink pixel.
  const int O = 7, P = 1, _ = 0;
  const std::vector<int> classes = {
      _, _, _, _, _, _, _, _,  //
      _, O, O, O, _, P, _, P,  //
      _, O, O, O, _, P, _, P,  //
      _, _, _, _, _, P, P, P,  //
      _, _, _, _, _, _, _, _,  //
      P, _, _, _, _, _, _, _,  //
  };
  extractor.Update(FromClasses(8, 6, classes), table, &out);
  ASSERT_EQ(out.regions.size(), 3u);

  const Region& box = out.regions[0];
  EXPECT_EQ(box.colour, ColourClass::kOrange);
  EXPECT_EQ(box.mass, 6);
  EXPECT_EQ(box.left, 1);
  EXPECT_EQ(box.right, 3);
  EXPECT_EQ(box.top, 1);
  EXPECT_EQ(box.bottom, 2);
  EXPECT_DOUBLE_EQ(box.centre_x, 2.0);
  EXPECT_DOUBLE_EQ(box.centre_y, 1.5);
  EXPECT_EQ(box.perimeter, 10);  // 2 (3 + 2)
  EXPECT_DOUBLE_EQ(box.density, 1.0);

  const Region& u = out.regions[1];
  EXPECT_EQ(u.colour, ColourClass::kPink);
  EXPECT_EQ(u.mass, 7);
  EXPECT_EQ(u.left, 5);
  EXPECT_EQ(u.right, 7);
  EXPECT_EQ(u.top, 1);
  EXPECT_EQ(u.bottom, 3);
  EXPECT_DOUBLE_EQ(u.centre_x, (5 + 7 + 5 + 7 + 5 + 6 + 7) / 7.0);
  EXPECT_DOUBLE_EQ(u.centre_y, (1 + 1 + 2 + 2 + 3 + 3 + 3) / 7.0);
  EXPECT_EQ(u.perimeter, 16);  // the 3 x 3 box's 12 plus the notch's 4 inner edges
  EXPECT_DOUBLE_EQ(u.density, 7.0 / 9.0);
  EXPECT_EQ(u.num_runs, 5);

  const Region& dot = out.regions[2];
  EXPECT_EQ(dot.mass, 1);
  EXPECT_EQ(dot.perimeter, 4);
  EXPECT_EQ(dot.left, 0);
  EXPECT_EQ(dot.bottom, 5);

  // Runs: (x, y, length, label) in row order.
  ASSERT_EQ(out.runs.size(), 8u);
  EXPECT_EQ(out.runs[0].x, 1);
  EXPECT_EQ(out.runs[0].length, 3);
  EXPECT_EQ(out.runs[0].label, 0);
  EXPECT_EQ(out.runs[6].x, 5);
  EXPECT_EQ(out.runs[6].y, 3);
  EXPECT_EQ(out.runs[6].length, 3);
  EXPECT_EQ(out.runs[6].label, 1);
}

TEST(RegionExtractor, ARunCanMergeManyBranchesAndARowOfOneColourIsOneRun) {
  const ColourTable table = ClassByLuma();
  RegionExtractor extractor;
  RegionExtractor::Output out;
  // A comb: four teeth joined by the bottom row.
  const int O = 7, _ = 0;
  const std::vector<int> classes = {O, _, O, _, O, _, O,  //
                                    O, _, O, _, O, _, O,  //
                                    O, O, O, O, O, O, O};
  extractor.Update(FromClasses(7, 3, classes), table, &out);
  ASSERT_EQ(out.regions.size(), 1u);
  EXPECT_EQ(out.regions[0].mass, 15);
  EXPECT_EQ(out.runs.back().length, 7);
  // Outline: 2 (7 + 3) = 20 plus both sides of each of the three 2-deep slots: 12.
  EXPECT_EQ(out.regions[0].perimeter, 32);
}

}  // namespace
}  // namespace uchile::perception
