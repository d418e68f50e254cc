// Vision::Update allocates nothing once its output has held one frame of the
// size (docs/vision.md): counted by replacing the global operator new, so this
// is its own program. The frame is synthetic (a table mapping luma cells to
// classes; an orange disc, a pink-over-yellow beacon, a cyan block).
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/testing/allocation_counter.h"
#include "perception/vision.h"

namespace uchile::perception {
namespace {

TEST(VisionAllocation, UpdateAllocatesNothingAfterTheFirstFrame) {
  const RobotModel model =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  const RobotKinematics kinematics = RobotKinematics::Load(model);
  ColourTable table;
  for (int k = 0; k < kNumColourClasses; ++k) {
    for (int u = 0; u < 64; ++u) {
      for (int v = 0; v < 64; ++v) {
        table.SetCell(ColourTable::CellIndex(k, u, v), static_cast<ColourClass>(k));
      }
    }
  }
  Vision vision({}, table, model.camera, kinematics);
  YuvImage image;
  image.Resize(model.camera.width_px, model.camera.height_px);
  auto paint = [&](int x0, int y0, int x1, int y1, ColourClass c) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x)
        image.y[image.Index(x, y)] = static_cast<std::uint8_t>(4 * static_cast<int>(c));
    }
  };
  paint(0, 0, 207, 159, ColourClass::kGreen);
  for (int y = 100; y < 130; ++y) {
    for (int x = 90; x < 120; ++x) {
      if ((x - 104.5) * (x - 104.5) + (y - 114.5) * (y - 114.5) < 196) {
        image.y[image.Index(x, y)] = 4 * static_cast<int>(ColourClass::kOrange);
      }
    }
  }
  paint(30, 20, 40, 30, ColourClass::kPink);
  paint(30, 31, 40, 41, ColourClass::kYellow);
  paint(150, 40, 200, 70, ColourClass::kCyan);
  Vision::Output out;
  const Vision::Inputs inputs{&image, {{-0.3, 0.1, 0.0}, 0.0, 0.0, 0.14}};
  vision.Update(inputs, &out);  // sizes the buffers
  ASSERT_GE(out.objects.num_objects, 3);
  const long before = uchile::testing::AllocationCount();
  for (int i = 0; i < 20; ++i) vision.Update(inputs, &out);
  EXPECT_EQ(uchile::testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace uchile::perception
