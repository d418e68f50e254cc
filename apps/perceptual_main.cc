// The perceptual process: vision + localization, one tick per camera frame.
// Reads the camera frame (with the camera pose at exposure), the engine's
// odometry, the game state (which goal the team defends) and the teammates'
// messages, and publishes the frame's percepts and the localization estimate.
// Vision (perception/vision.h) and localization (localization/localization.h,
// in the field's frame F) run on every frame; the estimate goes out in the
// team's frame W.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <span>

#include "apps/process_setup.h"
#include "common/kinematics.h"
#include "common/field.h"
#include "localization/localization.h"
#include "perception/vision.h"
#include "platform/message_checks.h"
#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/team_inbox_t.hpp"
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
static_assert(static_cast<int>(perception::ObjectKind::kBeaconPinkOverYellow) ==
                      static_cast<int>(Landmark::kBeaconPinkOverYellow) &&
                  static_cast<int>(perception::ObjectKind::kGoalSkyblue) == static_cast<int>(Landmark::kGoalSkyblue),
              "perception::ObjectKind's beacons and goals are common/field.h's Landmark");
static_assert(static_cast<int>(perception::LineClass::kField) == static_cast<int>(localization::LineClass::kField) &&
                  static_cast<int>(perception::LineClass::kYellowGoal) ==
                      static_cast<int>(localization::LineClass::kYellowGoal) &&
                  static_cast<int>(perception::LineClass::kSkyblueGoal) ==
                      static_cast<int>(localization::LineClass::kSkyblueGoal),
              "the vision's line classes are localization's");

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

// What localization takes from vision: the beacons and goals, and the colour ball.
int LandmarksOf(const perception::ObjectDetector::Output& found,
                std::array<localization::LandmarkPercept, perception::ObjectDetector::kMaxObjects>* landmarks,
                localization::BallObservation* ball, bool* ball_seen) {
  int n = 0;
  *ball_seen = false;
  for (int i = 0; i < found.num_objects; ++i) {
    const perception::ObjectPercept& o = found.objects[i];
    if (o.kind == perception::ObjectKind::kBall) {
      *ball = {o.distance, o.azimuth, o.wholly_in_image};
      *ball_seen = o.distance > 0;
      continue;
    }
    if (o.kind < perception::ObjectKind::kBeaconPinkOverYellow || o.kind > perception::ObjectKind::kGoalSkyblue) continue;
    if (!(o.distance > 0)) continue;  // a goal seen above the horizon has no distance
    (*landmarks)[static_cast<std::size_t>(n++)] = {static_cast<Landmark>(o.kind), o.distance, o.azimuth,
                                                   o.wholly_in_image};
  }
  return n;
}

// Up to lines->size() of the frame's line points, evenly spread over them all.
int LinesOf(const perception::LineDetector::Output& found,
            std::array<localization::LineObservation, localization::MonteCarloLocalizer::kMaxLinePoints>* lines) {
  const int n = std::min<int>(found.num_points, static_cast<int>(lines->size()));
  for (int i = 0; i < n; ++i) {
    const perception::LinePoint& p = found.points[static_cast<std::size_t>(i * found.num_points / n)];
    (*lines)[static_cast<std::size_t>(i)] = {static_cast<localization::LineClass>(p.line_class), p.alpha, p.beta};
  }
  return n;
}

// The teammates' ball estimates of an inbox, in F, aged by the message's
// travel and the sender's own ball age.
int TeammatesOf(const uchile_msgs::team_inbox_t& inbox, int team, int player, double now, const TeamFrame& frame,
                std::array<localization::TeammateBall, 3>* teammates) {
  int n = 0;
  for (const auto& m : inbox.messages) {
    if (m.team != team || m.player == player || n == static_cast<int>(teammates->size())) continue;
    if (!(m.ball_covariance[0][0] < 1e5)) continue;  // the sender does not know where the ball is
    localization::TeammateBall& t = (*teammates)[static_cast<std::size_t>(n++)];
    t.p_W = frame.Map(Eigen::Vector2d(m.ball_x, m.ball_y));  // W to F
    t.covariance << m.ball_covariance[0][0], m.ball_covariance[0][1], m.ball_covariance[1][0],
        m.ball_covariance[1][1];
    t.age = std::max(0.0, now - static_cast<double>(m.utime) * 1e-6) + m.ball_age;
  }
  return n;
}

void FillBelief(const localization::Localization::Output& estimate, const TeamFrame& frame,
                uchile_msgs::localization_t* belief) {
  const Eigen::Vector2d p = frame.Map(Eigen::Vector2d(estimate.pose.x, estimate.pose.y));
  belief->x = p.x();
  belief->y = p.y();
  belief->theta = localization::WrapAngle(frame.MapHeading(estimate.pose.theta));
  // Turning by pi negates x and y but not theta: their cross terms change sign.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const bool cross = (r == 2) != (c == 2);
      belief->pose_covariance[r][c] = (frame.turned && cross ? -1 : 1) * estimate.covariance(r, c);
    }
  }
  belief->pose_dispersion = estimate.dispersion;
  const Eigen::Vector2d ball = frame.Map(estimate.ball), velocity = frame.Map(estimate.ball_velocity);
  belief->ball_x = ball.x();
  belief->ball_y = ball.y();
  belief->ball_vx = velocity.x();
  belief->ball_vy = velocity.y();
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) belief->ball_covariance[r][c] = estimate.ball_covariance(r, c);
  }
  belief->ball_last_seen_utime =
      estimate.ball_last_seen < 0 ? 0 : static_cast<std::int64_t>(std::llround(estimate.ball_last_seen * 1e6));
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
  auto& game_state = process.bus().Subscribe<uchile_msgs::game_state_t>(std::string(platform::kGameStateChannel), 8,
                                                                        platform::CheckGameState);
  auto& team_in = process.bus().Subscribe<uchile_msgs::team_inbox_t>(process.channels().team_in, 8,
                                                                     platform::CheckTeamInbox);

  const auto vision_config = process.LoadWith(perception::Vision::LoadConfig);
  const std::filesystem::path table_file = ColourTableFile(process, vision_config.vision.colour_table);
  const RobotKinematics kinematics = RobotKinematics::Load(process.model());
  perception::Vision vision(vision_config, perception::ColourTable::Load(table_file),
                            process.model().camera, kinematics);
  const FieldSpec field = FieldSpec::Load(FieldFile(process.options().models_dir));
  // A stream of the match's seed of this robot's own.
  std::mt19937_64 rng(process.options().seed ^ (std::hash<std::string>{}(process.options().robot) | 1));
  localization::Localization localization(process.Load<localization::Localization::Params>("localization"), field,
                                          &rng);
  process.LogParameterOrigins();
  process.Log("colour table " + table_file.string());

  const int team = platform::TeamIndexOf(process.options().robot);
  const int player = platform::PlayerOf(process.options().robot);
  const bool blue = team == uchile_msgs::team_message_t::TEAM_BLUE;
  // Until the game controller says otherwise, blue defends the sky-blue goal (its default).
  TeamFrame frame{blue};

  localization::Localization::Inputs seen_by_localization;
  localization::Localization::Output estimate;
  std::array<localization::LandmarkPercept, perception::ObjectDetector::kMaxObjects> landmarks{};
  std::array<localization::TeammateBall, 3> teammates{};
  std::array<localization::LineObservation, localization::MonteCarloLocalizer::kMaxLinePoints> lines{};
  localization::BallObservation ball{};
  uchile_msgs::vision_percepts_t percepts{};
  percepts.objects.reserve(perception::ObjectDetector::kMaxObjects);
  percepts.line_points.reserve(perception::LineDetector::kMaxCandidates);
  perception::YuvImage image;
  perception::Vision::Output seen;
  double body_height = 0;  // [m] from odometry; 0 (unknown) makes vision use its default
  localization::Pose2 odometry_pose;
  uchile_msgs::localization_t belief{};

  platform::SensorReadings sensors;
  while (process.robot().Read(&sensors) == platform::RobotInterface::ReadStatus::kTick) {
    // Odometry is cumulative, so the newest listed message is all that is needed.
    if (const auto* o = runtime.Input(odometry)) {
      odometry_pose = {o->x, o->y, o->theta};
      body_height = o->body_height;
    }
    if (const auto* g = runtime.Input(game_state)) {
      const bool blue_defends_skyblue = g->blue_goal_color == uchile_msgs::game_state_t::GOAL_SKYBLUE;
      frame.turned = blue == blue_defends_skyblue;
    }
    if (const auto* frame_in = sensors.camera) {
      const double now = static_cast<double>(frame_in->utime) * 1e-6;
      percepts.utime = frame_in->utime;
      percepts.frame_index = frame_in->frame_index;
      percepts.head_tilt = frame_in->head_tilt;
      percepts.head_pan = frame_in->head_pan;
      percepts.head_nod = frame_in->head_nod;
      percepts.body_roll = frame_in->body_roll;
      percepts.body_pitch = frame_in->body_pitch;
      CopyPlanes(*frame_in, &image);
      vision.Update({&image,
                     {{frame_in->head_tilt, frame_in->head_pan, frame_in->head_nod},
                      frame_in->body_roll,
                      frame_in->body_pitch,
                      body_height},
                     now,
                     {odometry_pose.x, odometry_pose.y, odometry_pose.theta}},
                    &seen);
      FillObjects(seen.objects, &percepts);
      FillLines(seen.lines, &percepts);
      FillBall(seen, &percepts.ball);
      runtime.Publish(process.channels().percepts, percepts);

      bool ball_seen = false;
      const int num_landmarks = LandmarksOf(seen.objects, &landmarks, &ball, &ball_seen);
      int num_teammates = 0;
      if (const auto* inbox = runtime.Input(team_in)) {
        num_teammates = TeammatesOf(*inbox, team, player, now, frame, &teammates);
      }
      seen_by_localization.time = now;
      seen_by_localization.odometry = odometry_pose;
      seen_by_localization.landmarks = std::span(landmarks.data(), static_cast<std::size_t>(num_landmarks));
      seen_by_localization.ball = ball_seen ? &ball : nullptr;
      seen_by_localization.ball_velocity_R = seen.ball.tracked ? seen.ball.v_R : Eigen::Vector2d::Zero();
      seen_by_localization.teammates = std::span(teammates.data(), static_cast<std::size_t>(num_teammates));
      const int num_lines = LinesOf(seen.lines, &lines);
      seen_by_localization.lines = std::span(lines.data(), static_cast<std::size_t>(num_lines));
      seen_by_localization.p_RC = vision.camera().X_RC().translation();
      localization.Update(seen_by_localization, &estimate);
      belief.utime = frame_in->utime;
      FillBelief(estimate, frame, &belief);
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
