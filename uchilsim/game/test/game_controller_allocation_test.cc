// The game controller runs inside the simulator step, where nothing may
// allocate: with output vectors reserved up front, a whole scripted match
// (phases, goals, outs, penalties and returns) makes no heap allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common/testing/allocation_counter.h"
#include "uchilsim/game/game_controller.h"

namespace uchile::sim {
namespace {

TEST(GameControllerAllocation, AWholeMatchMakesNoHeapAllocationOnceTheOutputIsReserved) {
  const FieldSpec field =
      FieldSpec::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models/field/field_2005.yaml");
  GameController::Params params;
  params.half_duration = 40;
  params.ready_duration = 3;
  params.penalty_duration = 10;
  GameController controller(field, params);
  GameController::Inputs in;
  GameController::Output out;
  out.placements.reserve(3 * kNumRobots);
  out.events.reserve(3 * kNumRobots);
  for (int robot = 0; robot < kNumRobots; ++robot) {
    in.robots[static_cast<std::size_t>(robot)].present = true;
    in.robots[static_cast<std::size_t>(robot)].X_FB =
        controller.KickoffPose(PlayerAt(robot), controller.state());
  }
  in.p_F_ball = {0, 0, field.ball_radius};
  int events = 0;
  const long before = uchile::testing::AllocationCount();
  for (int k = 0; k < 20000 && controller.state().phase != Phase::kFinished; ++k) {
    in.utime = k * 8000LL;
    const double t = k * 0.008;
    if (controller.state().phase == Phase::kPlaying) {
      // The ball sweeps the field (outs, goals); red3 wanders over the sideline.
      in.p_F_ball.x() = 2.9 * std::sin(0.3 * t);
      in.p_F_ball.y() = 1.9 * std::cos(0.9 * t);
      in.robots[6].X_FB.p = {1.5 * std::sin(0.2 * t), 1.95 * std::sin(0.5 * t)};
    }
    controller.Update(in, &out);
    events += static_cast<int>(out.events.size());
    for (const Placement& p : out.placements) {
      if (p.kind == Placement::Kind::kPlaceBall) {
        in.p_F_ball = {p.X_F.p.x(), p.X_F.p.y(), field.ball_radius};
      } else {
        in.robots[static_cast<std::size_t>(p.robot)].X_FB = p.X_F;
      }
    }
  }
  EXPECT_EQ(uchile::testing::AllocationCount() - before, 0);
  EXPECT_EQ(controller.state().phase, Phase::kFinished);
  EXPECT_GT(events, 20);
}

}  // namespace
}  // namespace uchile::sim
