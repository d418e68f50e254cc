// Physics tests of the shipped itineraries (config/motions/ers7): real ODE
// through the Trial rig (uchilsim/trial/itinerary_rig.h), ten seeds each. The
// seed jitters the robot's start by up to 3 mm and 1 deg and puts the ball
// anywhere within the kick's tolerance of its kick point (frame R: x forward,
// y left, on the carpet below the body centre, as the kick starts). Kicks are
// played as the motion engine plays them (walk stand, stand, settle, kick).
#include "uchilsim/trial/itinerary_rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <vector>

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kSeeds = 10;

struct Shipped {
  RobotModel model = RobotModel::Load(fs::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  motion::ItineraryLibrary library = motion::ItineraryLibrary::LoadFolder(
      fs::path(UCHILE_SOURCE_ROOT) / "config/motions/ers7", model);
};
const Shipped& Ers7() {
  static const Shipped shipped;
  return shipped;
}

ItineraryRig Rig() {
  RigSetup setup;
  setup.root = UCHILE_SOURCE_ROOT;
  return ItineraryRig(setup, *Ers7().library.Find("stand"));
}

// Every seed: the ball at least `min_distance` m away, within `max_error` of the kick's direction.
void ExpectKick(const char* name, double min_distance, double max_error) {
  const motion::Itinerary* kick = Ers7().library.Find(name);
  ASSERT_NE(kick, nullptr) << name;
  ItineraryRig rig = Rig();
  std::vector<double> distances, errors;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const KickResult result = rig.Kick(*kick, seed);
    const double error =
        std::remainder(result.direction - kick->kick->direction, 2 * std::numbers::pi);
    EXPECT_GE(result.distance, min_distance) << name << " seed " << seed;
    EXPECT_LE(std::abs(error), max_error)
        << name << " seed " << seed << ": " << result.direction / kDeg << " deg";
    distances.push_back(result.distance);
    errors.push_back(std::abs(error) / kDeg);
  }
  std::sort(distances.begin(), distances.end());
  std::printf("%s: distance min %.2f median %.2f max %.2f m, |direction error| max %.1f deg\n",
              name, distances.front(), distances[kSeeds / 2], distances.back(),
              *std::max_element(errors.begin(), errors.end()));
}

// Every seed (lying roll jittered by up to 5 deg): upright within 5 s, and stays up 1 s.
void ExpectGetUp(const char* name) {
  const motion::Itinerary* get_up = Ers7().library.Find(name);
  ASSERT_NE(get_up, nullptr) << name;
  ItineraryRig rig = Rig();
  std::vector<double> times;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const GetUpResult result = rig.GetUp(*get_up, seed, 5.0, 1.0);
    EXPECT_GE(result.time_up, 0) << name << " seed " << seed << ": ended with up_z "
                                 << result.final_up_z << ", body at " << result.final_height
                                 << " m";
    times.push_back(result.time_up);
  }
  std::sort(times.begin(), times.end());
  std::printf("%s: up after min %.3f median %.3f max %.3f s\n", name, times.front(),
              times[kSeeds / 2], times.back());
}

TEST(ItineraryPhysics, StandHoldsTheBodyLevelAtItsHeight) {
  ItineraryRig rig = Rig();
  // Paws 125 mm below the J1 plane and 11.7 mm paw radius: about 137 mm.
  EXPECT_NEAR(rig.stand_height(), 0.137, 0.01);
}

// The evolved strike (config/motions/ers7/kick_forward_head.yaml) rolls it 3.4-4 m.
TEST(ItineraryPhysics, ForwardHeadKickSendsTheBallThreeMetresStraightAhead) {
  ExpectKick("kick_forward_head", 3.0, 20 * kDeg);
}
// A robot lines up on the ball walking and turning, and places it only to
// within millimetres. After each of `walks` (2 s each) every ball on the 3 x 3
// grid of +-`grid` m around the kick point goes at least `min_distance` m,
// within `max_error` of the kick's way.
const motion::WalkCommand kTurningLeft{0, 0, 0.3}, kForwardRightTurningRight{0.05, -0.02, -0.3};

void ExpectKickAfterWalks(const char* name, std::initializer_list<motion::WalkCommand> walks, double grid,
                          double min_distance, double max_error) {
  const motion::Itinerary* kick = Ers7().library.Find(name);
  ASSERT_NE(kick, nullptr) << name;
  for (const motion::WalkCommand& walk : walks) {
    RigSetup setup;
    setup.root = UCHILE_SOURCE_ROOT;
    setup.walk_in = walk;
    setup.walk_in_time = 2.0;
    ItineraryRig rig(setup, *Ers7().library.Find("stand"));
    double shortest = 1e9;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const Eigen::Vector2d offset(grid * dx, grid * dy);
        const KickResult result = rig.Kick(*kick, 0, 8.0, &offset);
        const double error = std::remainder(result.direction - kick->kick->direction, 2 * std::numbers::pi);
        EXPECT_GE(result.distance, min_distance)
            << name << " after turning " << walk.turn << ", ball at " << offset.transpose();
        EXPECT_LE(std::abs(error), max_error)
            << name << " after turning " << walk.turn << ", ball at " << offset.transpose();
        shortest = std::min(shortest, result.distance);
      }
    }
    std::printf("%s after walking (%.2f, %.2f, %.2f): the shortest of nine kicks %.2f m\n", name,
                walk.forward, walk.left, walk.turn, shortest);
  }
}

// A ball 13 mm short of a point at 200 mm moved 0.04-0.09 m after such walks:
// the face met it early, the lunge stalled and the body yawed. The point is at 210 mm.
TEST(ItineraryPhysics, ForwardHeadKickStrikesAfterAWalkThatTurned) {
  ExpectKickAfterWalks("kick_forward_head", {kTurningLeft, kForwardRightTurningRight}, 0.013, 2.0, 15 * kDeg);
}
TEST(ItineraryPhysics, LeftSideKickSendsTheBallOneAndAHalfMetresToTheLeft) {
  ExpectKick("kick_left_side", 1.5, 20 * kDeg);
}
TEST(ItineraryPhysics, RightSideKickSendsTheBallOneAndAHalfMetresToTheRight) {
  ExpectKick("kick_right_side", 1.5, 20 * kDeg);
}

// Upright: B's z axis within 25 deg of vertical and B within 2 cm of its
// standing height, within 5 s of the start, and still so 1 s later.
TEST(ItineraryPhysics, GetsUpFromLyingOnTheLeftSideWithinFiveSeconds) {
  ExpectGetUp("get_up_left");
}
TEST(ItineraryPhysics, GetsUpFromLyingOnTheRightSideWithinFiveSeconds) {
  ExpectGetUp("get_up_right");
}

// The grab leaves a ball 175 mm ahead where it is (within 5 mm of it at the
// start), under the chin: it neither kicks it away nor lets it roll. Holding it
// while walking is the dribble walk's test, when there is one.
TEST(ItineraryPhysics, DribbleGrabKeepsTheBallUnderTheChin) {
  const motion::Itinerary* grab = Ers7().library.Find("dribble_grab");
  ASSERT_NE(grab, nullptr);
  ItineraryRig rig = Rig();
  for (int seed = 0; seed < kSeeds; ++seed) {
    const Eigen::Vector2d ball_R =
        rig.BallAfter(*grab, Eigen::Vector2d(0.175, 0), 0.005, seed, 1.0);
    EXPECT_NEAR(ball_R.x(), 0.175, 0.015) << "seed " << seed;
    EXPECT_NEAR(ball_R.y(), 0, 0.01) << "seed " << seed;
  }
}

}  // namespace
}  // namespace uchile::sim
