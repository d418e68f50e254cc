// The 8 ms loop allocates nothing: the motion engine's Update, walking,
// turning, scanning with the head, counted by replacing the global operator new.
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/testing/allocation_counter.h"
#include "motion/motion_engine.h"

namespace uchile::motion {
namespace {

TEST(MotionEngineAllocations, TheFrameLoopAllocatesNothing) {
  const std::filesystem::path root = UCHILE_SOURCE_ROOT;
  const RobotModel model = RobotModel::Load(root / "models", "ERS-7");
  const RobotKinematics kinematics = RobotKinematics::Load(model);
  MotionEngine engine(model, kinematics, {}, root / "config");
  JointArray<double> measured{};
  MotionEngine::Inputs in;
  in.measured_position = &measured;
  MotionEngine::Output out;
  MotionRequest request;
  const long before = uchile::testing::AllocationCount();
  auto frames = [&](int n) {
    for (int i = 0; i < n; ++i) ASSERT_TRUE(engine.Update(request, in, &out));
  };
  frames(200);  // start-up to the stand
  request.body = MotionRequest::Body::kWalk;
  request.walk = {0.3, 0.05, 0.5};
  request.head.kind = HeadRequest::Kind::kModifiedEllipse;
  frames(500);
  request.body = MotionRequest::Body::kTurn;
  request.head.kind = HeadRequest::Kind::kLookAt;
  frames(300);
  request.body = MotionRequest::Body::kKick;  // stops, then kicks if the model has kicks
  frames(500);
  in.body_roll = 1.5;  // lying on its side: the get-up
  frames(300);
  in.body_roll = 0;
  request.body = MotionRequest::Body::kStand;
  request.dribble = true;
  frames(400);
  EXPECT_EQ(uchile::testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace uchile::motion
