// The perceptual process: vision + localization, one tick per camera frame.
// Reads the camera frame (with the camera pose at exposure) and the engine's
// odometry, and publishes the frame's percepts and the localization estimate.
// Vision (perception/vision.h) runs on every frame: objects with distances and
// azimuths; line points join with the visual sonar. The EKF/MCL join in their
// issue; until then localization is dead reckoning.

#include <algorithm>
#include <filesystem>

#include "apps/process_setup.h"
#include "common/kinematics.h"
#include "localization/odometry_localizer.h"
#include "perception/vision.h"
#include "platform/message_checks.h"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace {

using namespace uchile;

static_assert(static_cast<int>(perception::ObjectKind::kBall) ==
                      uchile_msgs::object_percept_t::KIND_BALL &&
                  static_cast<int>(perception::ObjectKind::kBeaconPinkOverYellow) ==
                      uchile_msgs::object_percept_t::KIND_BEACON_PINK_OVER_YELLOW &&
                  static_cast<int>(perception::ObjectKind::kBeaconSkyblueOverPink) ==
                      uchile_msgs::object_percept_t::KIND_BEACON_SKYBLUE_OVER_PINK &&
                  static_cast<int>(perception::ObjectKind::kGoalSkyblue) ==
                      uchile_msgs::object_percept_t::KIND_GOAL_SKYBLUE &&
                  static_cast<int>(perception::ObjectKind::kRobotBlue) ==
                      uchile_msgs::object_percept_t::KIND_ROBOT_BLUE,
              "perception::ObjectKind follows object_percept_t's KIND_ constants");

// The colour table named by vision.yaml: relative to the --config folder, or,
// when that folder has no such file, to the project's config/ (where the
// shipped tables live), as a module without a parameter file keeps its defaults.
std::filesystem::path ColourTableFile(const apps::ProcessContext& process,
                                      const std::string& name) {
  const std::filesystem::path shipped = std::filesystem::path(apps::ProjectRoot()) / "config";
  if (std::filesystem::path(name).is_absolute()) return name;
  if (!process.options().config_dir.empty()) {
    const auto file = std::filesystem::path(process.options().config_dir) / name;
    if (std::filesystem::exists(file)) return file;
  }
  return shipped / name;
}

// The frame's row vectors into contiguous planes (the frame passed CheckCameraFrame:
// its size is the model's, every row `width` long).
void CopyPlanes(const uchile_msgs::camera_frame_t& frame, perception::YuvImage* image) {
  image->Resize(frame.width, frame.height);
  for (int row = 0; row < frame.height; ++row) {
    const std::size_t at = image->Index(0, row);
    const std::size_t n = std::min<std::size_t>(frame.width, frame.y[row].size());
    std::copy_n(frame.y[row].begin(), n, image->y.begin() + at);
    std::copy_n(frame.u[row].begin(), std::min(n, frame.u[row].size()), image->u.begin() + at);
    std::copy_n(frame.v[row].begin(), std::min(n, frame.v[row].size()), image->v.begin() + at);
  }
}

void FillObjects(const perception::ObjectDetector::Output& found,
                 uchile_msgs::vision_percepts_t* percepts) {
  percepts->objects.resize(found.num_objects);  // capacity reserved: no allocation
  percepts->num_objects = static_cast<std::int16_t>(found.num_objects);
  for (int i = 0; i < found.num_objects; ++i) {
    const perception::ObjectPercept& o = found.objects[i];
    uchile_msgs::object_percept_t& m = percepts->objects[i];
    m.kind = static_cast<std::int8_t>(o.kind);
    m.distance = static_cast<float>(o.distance);
    m.azimuth = static_cast<float>(o.azimuth);
    m.distance_confidence = static_cast<float>(o.distance_confidence);
    m.azimuth_confidence = static_cast<float>(o.azimuth_confidence);
    m.detection_confidence = static_cast<float>(o.detection_confidence);
    m.wholly_in_image = o.wholly_in_image;
    m.image_left_px = static_cast<std::int16_t>(o.left);
    m.image_top_px = static_cast<std::int16_t>(o.top);
    m.image_right_px = static_cast<std::int16_t>(o.right);
    m.image_bottom_px = static_cast<std::int16_t>(o.bottom);
  }
}

void FillLines(const perception::LineDetector::Output& found,
               uchile_msgs::vision_percepts_t* percepts) {
  percepts->line_points.resize(found.num_points);  // capacity reserved: no allocation
  percepts->num_line_points = static_cast<std::int16_t>(found.num_points);
  for (int i = 0; i < found.num_points; ++i) {
    const perception::LinePoint& p = found.points[i];
    uchile_msgs::line_point_t& m = percepts->line_points[i];
    m.line_class = static_cast<std::int8_t>(p.line_class);
    m.alpha = static_cast<float>(p.alpha);
    m.beta = static_cast<float>(p.beta);
    m.confidence = static_cast<float>(p.confidence);
  }
}

void FillBall(const perception::Vision::Output& seen, uchile_msgs::tracked_ball_t* m) {
  const perception::BallTracker::Output& ball = seen.ball;
  m->tracked = ball.tracked;
  m->source = !ball.detected ? uchile_msgs::tracked_ball_t::SOURCE_NONE
              : seen.ball_source == perception::BallTracker::Source::kColour
                  ? uchile_msgs::tracked_ball_t::SOURCE_COLOUR
                  : uchile_msgs::tracked_ball_t::SOURCE_MOTION;
  m->frames_coasted = static_cast<std::int16_t>(std::min(ball.frames_coasted, 32767));
  m->x = static_cast<float>(ball.p_R.x());
  m->y = static_cast<float>(ball.p_R.y());
  m->vx = static_cast<float>(ball.v_R.x());
  m->vy = static_cast<float>(ball.v_R.y());
  m->position_sigma = static_cast<float>(ball.position_sigma);
  m->confidence = static_cast<float>(ball.confidence);
}

int PerceptualMain(int argc, char** argv) {
  apps::ProcessContext process(
      apps::ParseProcessOptions(
          argc, argv, "perceptual",
          "perceptual: the vision and localization process of one robot. "
          "It serves the ticks that\ncarry a camera frame, on the robot's LCM "
          "channels or from a recorded log (--replay)."),
      "perceptual", /*read_camera=*/true, /*read_joint_state=*/false);
  auto& runtime = process.runtime();
  auto& odometry = process.bus().Subscribe<uchile_msgs::odometry_t>(process.channels().odometry, 8,
                                                                    platform::CheckOdometry);

  localization::OdometryLocalizer localizer(
      process.Load<localization::OdometryLocalizer::Params>("odometry_localizer"));
  const auto vision_config = process.LoadWith(perception::Vision::LoadConfig);
  const std::filesystem::path table_file = ColourTableFile(process, vision_config.vision.colour_table);
  const RobotKinematics kinematics = RobotKinematics::Load(process.model());
  perception::Vision vision(vision_config, perception::ColourTable::Load(table_file),
                            process.model().camera, kinematics);
  process.LogParameterOrigins();
  process.Log("colour table " + table_file.string());

  localization::OdometryLocalizer::Inputs motion{};
  localization::OdometryLocalizer::Output estimate{};
  uchile_msgs::vision_percepts_t percepts{};
  percepts.objects.reserve(perception::ObjectDetector::kMaxObjects);
  percepts.line_points.reserve(perception::LineDetector::kMaxCandidates);
  perception::YuvImage image;
  perception::Vision::Output seen;
  double body_height = 0;  // [m] from odometry; 0 (unknown) makes vision use its default
  uchile_msgs::localization_t belief{};

  platform::SensorReadings sensors;
  while (process.robot().Read(&sensors) == platform::RobotInterface::ReadStatus::kTick) {
    // Odometry is cumulative, so the newest listed message is all that is needed.
    if (const auto* o = runtime.Input(odometry)) {
      motion.odometry = {o->x, o->y, o->theta};
      body_height = o->body_height;
    }
    if (const auto* frame = sensors.camera) {
      percepts.utime = frame->utime;
      percepts.frame_index = frame->frame_index;
      percepts.head_tilt = frame->head_tilt;
      percepts.head_pan = frame->head_pan;
      percepts.head_nod = frame->head_nod;
      percepts.body_roll = frame->body_roll;
      percepts.body_pitch = frame->body_pitch;
      CopyPlanes(*frame, &image);
      vision.Update({&image,
                     {{frame->head_tilt, frame->head_pan, frame->head_nod},
                      frame->body_roll,
                      frame->body_pitch,
                      body_height},
                     static_cast<double>(frame->utime) * 1e-6,
                     {motion.odometry.x, motion.odometry.y, motion.odometry.theta}},
                    &seen);
      FillObjects(seen.objects, &percepts);
      FillLines(seen.lines, &percepts);
      FillBall(seen, &percepts.ball);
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
