// The training steps of report §2.1 on tiny hand-made tables (cells given by
// their (y, u, v) indices, 0..63 each).
#include "tools/colour_trainer/table_trainer.h"

#include <gtest/gtest.h>

namespace uchile::tools {
namespace {

using perception::ColourClass;
using perception::ColourTable;
constexpr int kEmpty = TableTrainer::kEmpty;
constexpr int kOrange = static_cast<int>(ColourClass::kOrange);
constexpr int kRed = static_cast<int>(ColourClass::kRed);

std::vector<int> EmptyLabels() { return std::vector<int>(ColourTable::kNumCells, kEmpty); }
int At(const std::vector<int>& l, int y, int u, int v) {
  return l[ColourTable::CellIndex(y, u, v)];
}
void Set(std::vector<int>* l, int y, int u, int v, int c) {
  (*l)[ColourTable::CellIndex(y, u, v)] = c;
}

// A pixel in the middle of cell (y, u, v).
void AddCell(ColourSamples* s, int y, int u, int v, ColourClass c, int votes = 1) {
  auto level = [](int cell) { return static_cast<std::uint8_t>(cell * 4 + 1); };
  for (int i = 0; i < votes; ++i) s->Add(level(y), level(u), level(v), c);
}

TableTrainer::Params RawOnly() {
  TableTrainer::Params p;
  p.median = p.dilation = p.erosion = false;
  return p;
}

TEST(TableTrainer, SamplesGoIntoTheCellOfTheirYuvAndTheMajorityWins) {
  ColourSamples s;
  AddCell(&s, 10, 20, 30, ColourClass::kOrange, 3);
  AddCell(&s, 10, 20, 30, ColourClass::kRed, 2);
  const ColourTable t = TableTrainer(RawOnly()).Train(s);
  EXPECT_EQ(t.Classify(41, 81, 121), kOrange);
  EXPECT_EQ(t.Classify(44, 81, 121), 0) << "the next cell along Y was never sampled: background";
}

TEST(TableTrainer, ATieGoesToTheLowestIdSoBackgroundWinsItsTies) {
  ColourSamples s;
  AddCell(&s, 5, 5, 5, ColourClass::kOrange, 2);
  AddCell(&s, 5, 5, 5, ColourClass::kBackground, 2);
  AddCell(&s, 6, 6, 6, ColourClass::kOrange, 2);
  AddCell(&s, 6, 6, 6, ColourClass::kRed, 2);
  const ColourTable t = TableTrainer(RawOnly()).Train(s);
  EXPECT_EQ(t.Cell(ColourTable::CellIndex(5, 5, 5)), 0);
  EXPECT_EQ(t.Cell(ColourTable::CellIndex(6, 6, 6)), kRed) << "red (6) before orange (7)";
}

TEST(TableTrainer, MinVotesLeavesSparseCellsUntrained) {
  ColourSamples s;
  AddCell(&s, 5, 5, 5, ColourClass::kOrange, 1);
  AddCell(&s, 9, 9, 9, ColourClass::kOrange, 2);
  auto p = RawOnly();
  p.min_votes = 2;
  const ColourTable t = TableTrainer(p).Train(s);
  EXPECT_EQ(t.Cell(ColourTable::CellIndex(5, 5, 5)), 0);
  EXPECT_EQ(t.Cell(ColourTable::CellIndex(9, 9, 9)), kOrange);
}

TEST(TableTrainer, TheMedianFlipsACellSurroundedByAnotherClassAndLeavesEmptyCells) {
  auto l = EmptyLabels();
  for (int y = 19; y <= 21; ++y)
    for (int u = 19; u <= 21; ++u)
      for (int v = 19; v <= 21; ++v) Set(&l, y, u, v, kOrange);
  Set(&l, 20, 20, 20, kRed);  // a lone red cell inside an orange cluster
  TableTrainer::Median(1, &l);
  EXPECT_EQ(At(l, 20, 20, 20), kOrange);
  EXPECT_EQ(At(l, 19, 19, 19), kOrange) << "a corner with 7 orange of 8 trained stays";
  EXPECT_EQ(At(l, 30, 30, 30), kEmpty);
}

TEST(TableTrainer, DilationFillsEmptyCellsNextToARelevantClusterButNotBackground) {
  auto l = EmptyLabels();
  Set(&l, 20, 20, 20, kOrange);
  Set(&l, 40, 40, 40, 0);
  auto with_background = l;
  TableTrainer::Dilate(1, 1, false, &l);
  EXPECT_EQ(At(l, 21, 21, 21), kOrange);
  EXPECT_EQ(At(l, 22, 20, 20), kEmpty) << "one pass of radius 1 reaches one cell";
  EXPECT_EQ(At(l, 41, 40, 40), kEmpty) << "background does not grow";
  TableTrainer::Dilate(1, 1, true, &with_background);
  EXPECT_EQ(At(with_background, 41, 40, 40), 0) << "unless asked (the shipped table)";
  TableTrainer::Dilate(1, 1, false, &l);
  EXPECT_EQ(At(l, 22, 20, 20), kOrange) << "a second pass reaches the next";
}

TEST(TableTrainer, ErosionRemovesOnlyWhatTheDilationAddedOnTheOutside) {
  // A 5-cell-long bar of orange with a hole in the middle.
  auto l = EmptyLabels();
  for (int v = 10; v <= 14; ++v) Set(&l, 20, 20, v, kOrange);
  Set(&l, 20, 20, 12, kEmpty);
  const auto sampled = l;
  TableTrainer::Dilate(1, 1, false, &l);
  EXPECT_EQ(At(l, 20, 20, 12), kOrange) << "the hole is filled";
  EXPECT_EQ(At(l, 21, 20, 12), kOrange) << "and a margin grows";
  TableTrainer::Erode(1, sampled, &l);
  EXPECT_EQ(At(l, 21, 20, 12), kEmpty) << "the margin goes again";
  EXPECT_EQ(At(l, 20, 20, 10), kOrange) << "sampled cells are never eroded";
  EXPECT_EQ(At(l, 20, 20, 12), kOrange) << "the filled hole stays: all it touches is orange";
}

TEST(TableTrainer, ErosionKeepsTheFilledInteriorOfAThickCluster) {
  auto l = EmptyLabels();
  for (int y = 10; y <= 14; ++y)
    for (int u = 10; u <= 14; ++u)
      for (int v = 10; v <= 14; ++v) Set(&l, y, u, v, kOrange);
  Set(&l, 12, 12, 12, kEmpty);  // an interior hole
  const auto sampled = l;
  auto twice = l;
  TableTrainer::Dilate(1, 1, false, &l);
  TableTrainer::Erode(1, sampled, &l);
  EXPECT_EQ(At(l, 12, 12, 12), kOrange);
  EXPECT_EQ(At(l, 15, 12, 12), kEmpty) << "back to the sampled size";
  TableTrainer::Dilate(1, 2, false, &twice);
  TableTrainer::Erode(1, sampled, &twice);
  EXPECT_EQ(At(twice, 15, 12, 12), kOrange) << "dilation reaching 2 cells, erosion 1: 1 left";
  EXPECT_EQ(At(twice, 16, 12, 12), kEmpty);
}

TEST(TableTrainer, EachStepCanBeSwitchedOffAndRadiiAreChecked) {
  ColourSamples s;
  AddCell(&s, 20, 20, 20, ColourClass::kOrange);
  TableTrainer::Params p = RawOnly();
  TableTrainer::Stats stats;
  TableTrainer(p).Train(s, &stats);
  EXPECT_EQ(stats.cells_per_class[kOrange], 1);
  p.dilation = true;
  p.dilation_passes = 1;
  TableTrainer(p).Train(s, &stats);
  EXPECT_EQ(stats.cells_per_class[kOrange], 27);
  p.median_radius = 0;
  EXPECT_THROW(TableTrainer{p}, std::invalid_argument);
}

TEST(ColourSamples, RemoveTakesBackOneVote) {
  ColourSamples s;
  s.Add(1, 2, 3, ColourClass::kPink);
  s.Remove(1, 2, 3, ColourClass::kPink);
  s.Remove(1, 2, 3, ColourClass::kPink);  // nothing left: no underflow
  EXPECT_EQ(s.TotalPixels(), 0);
  EXPECT_EQ(s.Votes(ColourTable::PixelIndex(1, 2, 3))[1], 0u);
}

}  // namespace
}  // namespace uchile::tools
