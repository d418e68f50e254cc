// The motion-based ball tracking of report §2.5.3 through the whole Vision
// step, on UCHILSIM frames with camera noise: a ball rolls at 0.8 m/s across
// the view of a robot that turns in place while its head pans, and for five
// consecutive frames vision cannot see its colour:
//   - washed out (its pixels lose their chroma, as under a glare): the moving
//     blobs on the stabilised background keep the track detected;
//   - gone (the frames are rendered without it): the Kalman filter coasts on
//     the velocity it has learnt.
// Either way the track must hold, within 10 cm of the truth on every frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "common/config.h"
#include "perception/vision.h"
#include "tools/vision_frames/vision_scene.h"

namespace uchile::perception {
namespace {

constexpr double kFramePeriod = 0.032;  // s, 31.25 fps
constexpr int kBlindFrom = 14, kBlindFrames = 5, kFrames = 26;

enum class Blindness { kWashedOut, kGone };

struct Trace {
  int tracked_blind = 0, by_motion_blind = 0, colour_seen_blind = 0;
  double worst_error = 0;  // [m] over every frame after the first detection
  bool lost = false;
};

Trace RollBallPast(Blindness blindness) {
  const std::filesystem::path root = UCHILE_SOURCE_ROOT;
  tools::VisionScene scene({root, "ERS-7", 0, true});
  const auto config = Vision::LoadConfig(ConfigPath(root / "config", "", ""), nullptr);
  Vision vision(config, ColourTable::Load(root / "config" / config.vision.colour_table),
                scene.model().camera, scene.kinematics());
  Vision::Output out;
  tools::VisionSceneFrame frame;
  std::mt19937_64 rng(11);
  const Eigen::Vector3d start(1.1, 0.45, scene.field().ball_radius);
  const Eigen::Vector3d velocity(0, -0.8, 0);  // m/s, left to right
  const double turn_rate = -0.25;              // rad/s, following it
  Trace trace;
  bool started = false;
  for (int k = 0; k < kFrames; ++k) {
    const double t = k * kFramePeriod;
    const double yaw = 0.2 + turn_rate * t;
    Eigen::Isometry3d X_FR = Eigen::Isometry3d::Identity();
    X_FR.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const HeadAngles head{-0.35, 0.15 * std::sin(4 * t), 0};
    const Eigen::Vector3d ball = start + velocity * t;
    const bool blind = k >= kBlindFrom && k < kBlindFrom + kBlindFrames;
    const Eigen::Vector3d rendered_ball =
        blind && blindness == Blindness::kGone ? Eigen::Vector3d(0, 30, 0.042) : ball;
    scene.Render(X_FR, head, 0, 0, rendered_ball, rng, &frame);
    if (blind && blindness == Blindness::kWashedOut) {
      for (std::size_t i = 0; i < frame.classes.pixels.size(); ++i) {
        if (frame.classes.pixels[i] != static_cast<std::uint8_t>(sim::ColorClass::kOrange)) continue;
        frame.image.u[i] = frame.image.v[i] = 128;
      }
    }
    vision.Update({&frame.image, frame.pose, t, {0, 0, yaw}}, &out);

    bool colour_ball = false;
    for (int i = 0; i < out.objects.num_objects; ++i) {
      colour_ball |= out.objects.objects[i].kind == ObjectKind::kBall;
    }
    started |= out.ball.tracked;
    if (!started) continue;
    const Eigen::Vector2d truth_R = (X_FR.inverse() * ball).head<2>();
    const double error = (out.ball.p_R - truth_R).norm();
    std::printf("frame %2d%s: %s, colour ball %s, source %s, error %.3f m, coasted %d\n", k,
                blind ? " (blind)" : "        ", out.ball.tracked ? "tracked" : "LOST",
                colour_ball ? "seen" : "not seen",
                !out.ball.detected ? "none"
                : out.ball_source == BallTracker::Source::kColour ? "colour"
                                                                  : "motion",
                error, out.ball.frames_coasted);
    if (!out.ball.tracked) trace.lost = true;
    trace.worst_error = std::max(trace.worst_error, error);
    if (blind) {
      trace.tracked_blind += out.ball.tracked;
      trace.colour_seen_blind += colour_ball;
      trace.by_motion_blind += out.ball.detected && out.ball_source == BallTracker::Source::kMotion;
    }
  }
  return trace;
}

TEST(BallTracking, AWashedOutBallIsKeptByItsMotionThroughFiveFrames) {
  const Trace trace = RollBallPast(Blindness::kWashedOut);
  EXPECT_EQ(trace.colour_seen_blind, 0) << "the premise: vision cannot see its colour";
  EXPECT_FALSE(trace.lost);
  EXPECT_EQ(trace.tracked_blind, kBlindFrames);
  EXPECT_GE(trace.by_motion_blind, 3) << "the moving blobs feed the track";
  EXPECT_LT(trace.worst_error, 0.10);
}

TEST(BallTracking, AVanishedBallIsBridgedByTheFilterThroughFiveFrames) {
  const Trace trace = RollBallPast(Blindness::kGone);
  EXPECT_EQ(trace.colour_seen_blind, 0);
  EXPECT_FALSE(trace.lost);
  EXPECT_EQ(trace.tracked_blind, kBlindFrames);
  EXPECT_LT(trace.worst_error, 0.10);
}

}  // namespace
}  // namespace uchile::perception
