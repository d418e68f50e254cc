// The interactive mode's state without a window: strokes, undo, frames.
#include "tools/colour_trainer/paint_session.h"

#include <gtest/gtest.h>

namespace uchile::tools {
namespace {

using perception::ColourClass;

// Frames of 20 x 10 px: left half orange-ish, right half green-ish (YUV).
std::vector<LabelledFrame> Frames(int n) {
  std::vector<LabelledFrame> frames(n);
  for (int k = 0; k < n; ++k) {
    frames[k].name = "f" + std::to_string(k);
    frames[k].image.Resize(20, 10);
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 20; ++x) {
        const std::size_t i = frames[k].image.Index(x, y);
        const bool left = x < 10;
        frames[k].image.y[i] = left ? 150 : 100;
        frames[k].image.u[i] = left ? 80 : 90;
        frames[k].image.v[i] = left ? 200 : 100;
      }
    }
  }
  return frames;
}

TEST(PaintSession, AStrokeTrainsTheTableAndUndoTakesItBack) {
  PaintSession s(Frames(2), TableTrainer::Params{});
  EXPECT_EQ(s.table().Classify(150, 80, 200), 0);
  s.Select(ColourClass::kOrange);
  s.SetBrushRadius(1);
  s.BeginStroke();
  s.Paint(3, 3);
  s.Paint(4, 3);
  s.EndStroke();
  EXPECT_EQ(s.num_strokes(), 1);
  EXPECT_EQ(s.samples().PixelsPerClass()[7], 8) << "two crosses of 5 px (radius 1) sharing 2";
  EXPECT_EQ(s.table().Classify(150, 80, 200), 7);
  EXPECT_EQ(s.table().Classify(100, 90, 100), 0);
  s.Next();
  s.Select(ColourClass::kGreen);
  s.Paint(15, 5);
  s.EndStroke();
  EXPECT_EQ(s.table().Classify(100, 90, 100), 3);
  s.Previous();
  EXPECT_TRUE(s.Undo());
  EXPECT_EQ(s.current(), 1) << "undo goes to the frame of the stroke";
  EXPECT_EQ(s.table().Classify(100, 90, 100), 0);
  EXPECT_TRUE(s.Undo());
  EXPECT_EQ(s.table().Classify(150, 80, 200), 0);
  EXPECT_FALSE(s.Undo());
}

TEST(PaintSession, ADragPaintsTheWholeSegmentBetweenPointerPositions) {
  PaintSession s(Frames(1), TableTrainer::Params{});
  s.SetBrushRadius(0);
  s.BeginStroke();
  s.PaintTo(2, 5);
  s.PaintTo(9, 5);  // one pointer event 7 px further
  s.EndStroke();
  EXPECT_EQ(s.samples().TotalPixels(), 8) << "x = 2..9 on row 5";
  for (int x = 2; x <= 9; ++x) EXPECT_EQ(s.frame().labels[5 * 20 + x], 7);
}

TEST(PaintSession, PaintingOutsideTheFrameIsClippedAndFramesStayInRange) {
  PaintSession s(Frames(1), TableTrainer::Params{});
  s.Paint(-5, 100);
  s.EndStroke();
  EXPECT_EQ(s.num_strokes(), 0);
  s.Next();
  s.Previous();
  EXPECT_EQ(s.current(), 0);
}

}  // namespace
}  // namespace uchile::tools
