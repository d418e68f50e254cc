// The perceptual process: vision + localization, one tick per camera frame.
// Reads the camera frame (with the camera pose at exposure) and the engine's
// odometry, and publishes the frame's percepts and the localization estimate.
// Vision modules and the EKF/MCL join the pipeline in their issues; until
// then percepts carry the camera pose only and localization is dead reckoning.

#include "apps/process_setup.h"
#include "localization/odometry_localizer.h"
#include "platform/message_checks.h"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace {

using namespace uchile;

int PerceptualMain(int argc, char** argv) {
  apps::ProcessContext process(
      apps::ParseProcessOptions(argc, argv, "perceptual",
                                "perceptual: the vision and localization process of one robot. "
                                "It serves the ticks that\ncarry a camera frame, on the robot's LCM "
                                "channels or from a recorded log (--replay)."),
      "perceptual", /*read_camera=*/true, /*read_joint_state=*/false);
  auto& runtime = process.runtime();
  auto& odometry = process.bus().Subscribe<uchile_msgs::odometry_t>(process.channels().odometry, 8,
                                                                    platform::CheckOdometry);

  localization::OdometryLocalizer localizer(process.Load<localization::OdometryLocalizer::Params>("odometry_localizer"));
  process.LogParameterOrigins();

  localization::OdometryLocalizer::Inputs motion{};
  localization::OdometryLocalizer::Output estimate{};
  uchile_msgs::vision_percepts_t percepts{};
  uchile_msgs::localization_t belief{};

  platform::SensorReadings sensors;
  while (process.robot().Read(&sensors) == platform::RobotInterface::ReadStatus::kTick) {
    // Odometry is cumulative, so the newest listed message is all that is needed.
    if (const auto* o = runtime.Input(odometry)) motion.odometry = {o->x, o->y, o->theta};
    if (const auto* frame = sensors.camera) {
      percepts.utime = frame->utime;
      percepts.frame_index = frame->frame_index;
      percepts.head_tilt = frame->head_tilt;
      percepts.head_pan = frame->head_pan;
      percepts.head_nod = frame->head_nod;
      percepts.body_roll = frame->body_roll;
      percepts.body_pitch = frame->body_pitch;
      runtime.Publish(process.channels().percepts, percepts);

      localizer.Update(motion, &estimate);
      belief.utime = frame->utime;
      belief.x = estimate.pose.x;
      belief.y = estimate.pose.y;
      belief.theta = estimate.pose.theta;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) belief.pose_covariance[r][c] = estimate.covariance[r][c];
      }
      belief.pose_dispersion = estimate.dispersion;
      belief.ball_covariance[0][0] = belief.ball_covariance[1][1] = 1e6;  // never seen: unknown
      runtime.Publish(process.channels().localization, belief);
    }
    process.robot().EndTick();
  }
  process.Log("end of run after " + std::to_string(runtime.ticks_served()) + " ticks");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return apps::RunProcessMain("perceptual", PerceptualMain, argc, argv);
}
