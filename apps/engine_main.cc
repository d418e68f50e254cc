// The engine process: motion + strategy, one tick per 8 ms motion frame.
// Reads the joint state, estimates the body's inclination, runs strategy
// (strategy/player.h: roles, state machines, behaviours; or, in mode script,
// the motion script), asks the motion engine for the frame's joint references
// and publishes the joint command and the odometry with the inclination;
// several times a second it tells its teammates where it and the ball are and
// what it does (team_message_t).

#include <algorithm>
#include <cmath>

#include "apps/process_setup.h"
#include "common/field.h"
#include "common/kinematics.h"
#include "localization/pose2.h"
#include "motion/inclination_estimator.h"
#include "motion/motion_engine.h"
#include "motion/motion_script.h"
#include "platform/message_checks.h"
#include "strategy/player.h"
#include "strategy/team_talk.h"
#include "strategy/team_view.h"
#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/strategy_status_t.hpp"
#include "uchile_msgs/team_inbox_t.hpp"
#include "uchile_msgs/team_message_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace {

using namespace uchile;
using localization::Pose2;

// b seen from a: a^-1 * b.
Pose2 Relative(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta), dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, localization::WrapAngle(b.theta - a.theta)};
}

// A place seen in R when the odometry was `then`, in R now.
Eigen::Vector2d CarryR(const Eigen::Vector2d& p_R, const Pose2& then, const Pose2& now) {
  const Pose2 moved = Relative(then, now);
  const double c = std::cos(moved.theta), s = std::sin(moved.theta);
  const Eigen::Vector2d d = p_R - Eigen::Vector2d(moved.x, moved.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// What strategy knows, kept between ticks: the newest belief and sighting, each
// carried to the present tick by the odometry since it arrived.
struct Knowledge {
  uchile_msgs::localization_t belief{};
  Pose2 odometry_at_belief;
  bool have_belief = false;
  Eigen::Vector2d p_R_ball = Eigen::Vector2d::Zero();  // at the last accepted candidate
  Eigen::Vector2d v_R_ball = Eigen::Vector2d::Zero();  // [m/s] its velocity then, in R
  Pose2 odometry_at_ball;
  double ball_R_time = -1e9;  // [s]
  Eigen::Vector2d p_R_goal = Eigen::Vector2d::Zero();  // the opponent goal, when last seen
  Pose2 odometry_at_goal;
  double goal_time = -1e9;  // [s]
  // Robots vision saw (either jacket), newest first; at most kRobotSightings.
  struct RobotSighting {
    Eigen::Vector2d p_R;
    Pose2 odometry;
    double time;  // [s]
  };
  std::vector<RobotSighting> robots;
  strategy::GameInfo game;
  TeamFrame frame;
};

// Robot sightings kept: about half a second of frames of a crowd.
constexpr std::size_t kRobotSightings = 32;
constexpr std::size_t kMaxRobotPercepts = 8;  // the detector's max_per_colour limit, both colours

void FillWorld(const Knowledge& k, const Pose2& odometry, double time, strategy::WorldModel* w) {
  w->time = time;
  const Pose2 moved = Relative(k.odometry_at_belief, odometry);
  const Pose2 now = localization::Compose({k.belief.x, k.belief.y, k.belief.theta}, moved);
  w->x_W = Eigen::Vector3d(now.x, now.y, now.theta);
  for (int i = 0; i < 3; ++i) w->pose_sigma[i] = std::sqrt(std::max(0.0, k.belief.pose_covariance[i][i]));
  w->p_W_ball = Eigen::Vector2d(k.belief.ball_x, k.belief.ball_y);
  w->v_W_ball = Eigen::Vector2d(k.belief.ball_vx, k.belief.ball_vy);
  w->ball_age = k.belief.ball_last_seen_utime > 0
                    ? std::max(0.0, time - static_cast<double>(k.belief.ball_last_seen_utime) * 1e-6)
                    : 1e9;
  // What vision saw, in R as the robot has moved since.
  w->ball_R_age = time - k.ball_R_time;
  // A rolling ball rolls on (for a second at most: it slows down). The
  // tracker's velocity of a ball at rest is the walk's odometry error: not used.
  const bool rolling = k.v_R_ball.norm() > 0.25;
  const double roll_time = rolling ? std::clamp(w->ball_R_age, 0.0, 1.0) : 0.0;
  w->p_R_ball = CarryR(k.p_R_ball + roll_time * k.v_R_ball, k.odometry_at_ball, odometry);
  if (w->ball_R_age < 0.3) {
    // Vision's own fresh sighting, through the pose now, is newer than the
    // localization's ball filter (which smooths, and crawls after a jump).
    w->p_W_ball = strategy::ToW(w->x_W, w->p_R_ball);
    w->ball_age = std::min(w->ball_age, w->ball_R_age);
  }
  w->p_R_opponent_goal = CarryR(k.p_R_goal, k.odometry_at_goal, odometry);
  w->opponent_goal_age = time - k.goal_time;
  w->ball_seen = w->ball_R_age < 0.2;
  w->robots.clear();
  for (const auto& r : k.robots) w->robots.push_back({CarryR(r.p_R, r.odometry, odometry), time - r.time});
}

int EngineMain(int argc, char** argv) {
  apps::ProcessContext process(
      apps::ParseProcessOptions(argc, argv, "engine",
                                "engine: the motion and strategy process of one robot. It serves "
                                "every tick (8 ms motion frame)\nof the clock (UCHILSIM, a robot "
                                "bridge or a test driver) on the robot's LCM channels."),
      "engine", /*read_camera=*/false, /*read_joint_state=*/true);
  const RobotModel& model = process.model();
  auto& runtime = process.runtime();
  auto& bus = process.bus();
  auto& percepts = bus.Subscribe<uchile_msgs::vision_percepts_t>(process.channels().percepts, 4, platform::CheckPercepts);
  auto& localization = bus.Subscribe<uchile_msgs::localization_t>(process.channels().localization, 4,
                                                                   platform::CheckLocalization);
  auto& game_state = bus.Subscribe<uchile_msgs::game_state_t>(std::string(platform::kGameStateChannel), 8,
                                                              platform::CheckGameState);
  auto& team_in = bus.Subscribe<uchile_msgs::team_inbox_t>(process.channels().team_in, 8, platform::CheckTeamInbox);

  // Modules, in the order they run.
  motion::InclinationEstimator inclination(process.Load<motion::InclinationEstimator::Params>("inclination_estimator"));
  const RobotKinematics kinematics = RobotKinematics::Load(model);
  motion::MotionEngine motion(model, kinematics, process.Load<motion::MotionEngine::Params>("motion_engine"),
                              process.options().config_dir);
  const auto strategy_models = process.LoadWith(strategy::LoadPlayerModels);
  const bool scripted = strategy_models.player.mode == strategy::Player::Mode::kScript;
  motion::MotionScript script(scripted ? process.Load<motion::MotionScript::Params>("motion_script")
                                       : motion::MotionScript::Params{});
  script.Bind(motion.library(), "motion_script");
  const std::string& robot = process.options().robot;
  const int team = platform::TeamIndexOf(robot), player_number = platform::PlayerOf(robot);
  const FieldSpec field = FieldSpec::Load(FieldFile(process.options().models_dir));
  strategy::Player player(strategy_models, field, strategy::KickOptions(motion.library()), player_number);
  strategy::TeamView team_view(team, player_number);
  strategy::TeamTalk team_talk(process.Load<strategy::TeamTalk::Params>("team_talk"));
  process.Log("gait " + motion.gait().source + ", " + std::to_string(motion.library().all().size()) +
              " itineraries; strategy " +
              (scripted ? "off (motion script)"
                        : strategy_models.player.mode == strategy::Player::Mode::kBaseline ? "baseline" : "team"));
  process.LogParameterOrigins();

  // Representations, sized once.
  JointArray<double> measured{};
  motion::InclinationEstimator::Output body{};
  motion::MotionEngine::Output references{};
  uchile_msgs::joint_command_t command{};
  command.num_joints = static_cast<int8_t>(kNumJoints);
  command.position.resize(kNumJoints);
  command.p_gain.resize(kNumJoints);
  command.i_gain.resize(kNumJoints);
  command.d_gain.resize(kNumJoints);
  command.num_leds = static_cast<int8_t>(model.leds.size());
  command.led.assign(model.leds.size(), 0.0f);
  uchile_msgs::odometry_t odometry{};
  Knowledge known;
  known.belief.ball_covariance[0][0] = known.belief.ball_covariance[1][1] = 1e6;  // nothing known yet
  known.frame.turned = team == uchile_msgs::team_message_t::TEAM_BLUE;  // the game controller's default
  known.robots.reserve(kRobotSightings + kMaxRobotPercepts);
  strategy::WorldModel world;
  world.player = player_number;
  world.teammates.reserve(3);
  world.robots.reserve(kRobotSightings + kMaxRobotPercepts);
  strategy::Player::Output decided;
  bool was_kicking = false;
  uchile_msgs::team_message_t team_message{};
  uchile_msgs::strategy_status_t status{};

  platform::SensorReadings sensors;
  while (process.robot().Read(&sensors) == platform::RobotInterface::ReadStatus::kTick) {
    const double dt = runtime.tick().period_us * 1e-6;
    const double time = static_cast<double>(sensors.utime) * 1e-6;  // [s] simulated, from the first tick
    const Pose2 odometry_now{references.x, references.y, references.theta};
    if (const auto* state = sensors.joint_state) {
      for (std::size_t i = 0; i < kNumJoints; ++i) measured.values[i] = state->position[i];
      motion::InclinationEstimator::Inputs in;
      for (int a = 0; a < 3; ++a) in.acceleration[a] = state->acceleration[a];  // float on the wire
      in.dt = dt;
      inclination.Update(in, &body);
    }
    if (const auto* p = runtime.Input(percepts)) {
      const double seen_at = static_cast<double>(p->utime) * 1e-6;
      if (p->ball.tracked && p->ball.frames_coasted == 0) {
        known.p_R_ball = Eigen::Vector2d(p->ball.x, p->ball.y);
        known.v_R_ball = Eigen::Vector2d(p->ball.vx, p->ball.vy);
        known.odometry_at_ball = odometry_now;
        known.ball_R_time = seen_at;
      }
      // The goal the team attacks: the yellow one when it defends the sky-blue one.
      const int8_t opponent_goal = known.frame.turned ? uchile_msgs::object_percept_t::KIND_GOAL_YELLOW
                                                      : uchile_msgs::object_percept_t::KIND_GOAL_SKYBLUE;
      std::size_t seen_robots = 0;
      for (const auto& o : p->objects) {
        const bool jacket = o.kind == uchile_msgs::object_percept_t::KIND_ROBOT_RED ||
                           o.kind == uchile_msgs::object_percept_t::KIND_ROBOT_BLUE;
        if (jacket && o.distance > 0 && seen_robots < kMaxRobotPercepts) {  // 0: above the horizon, no place
          const Eigen::Vector2d p_R = o.distance * Eigen::Vector2d(std::cos(o.azimuth), std::sin(o.azimuth));
          known.robots.insert(known.robots.begin() + static_cast<std::ptrdiff_t>(seen_robots++),
                              {p_R, odometry_now, seen_at});
        }
        if (o.kind != opponent_goal) continue;
        const double d = std::max(0.4, static_cast<double>(o.distance));  // a goal cut by the image looks nearer
        known.p_R_goal = d * Eigen::Vector2d(std::cos(o.azimuth), std::sin(o.azimuth));
        known.odometry_at_goal = odometry_now;
        known.goal_time = seen_at;
      }
      if (known.robots.size() > kRobotSightings) known.robots.resize(kRobotSightings);
    }
    if (const auto* estimate = runtime.Input(localization)) {
      known.belief = *estimate;
      known.odometry_at_belief = odometry_now;
      known.have_belief = true;
    }
    if (const auto* g = runtime.Input(game_state)) {
      known.game.phase = static_cast<strategy::GameInfo::Phase>(g->phase);
      known.game.our_kickoff = g->kickoff_team == team;
      known.game.penalised = g->penalty[team][player_number - 1] != uchile_msgs::game_state_t::PENALTY_NONE;
      const bool blue = team == uchile_msgs::team_message_t::TEAM_BLUE;
      known.frame.turned = blue == (g->blue_goal_color == uchile_msgs::game_state_t::GOAL_SKYBLUE);
    }
    if (const auto* inbox = runtime.Input(team_in)) team_view.Receive(*inbox);

    if (runtime.ticks_served() % 125 == 0) {  // once a simulated second: edited gait files
      try {
        if (motion.ReloadGaitsIfChanged()) process.Log("reloaded " + motion.gait().source);
      } catch (const ConfigError& e) {
        process.Log(std::string("gait not reloaded, the old one walks on: ") + e.what());
      }
    }

    // Strategy: what to ask of motion in this frame.
    const bool kicking = references.playing && references.playing->kind == motion::Itinerary::Kind::kKick;
    if (!scripted) {
      FillWorld(known, odometry_now, time, &world);
      world.kicking = kicking;
      world.standing = references.activity == motion::MotionEngine::Activity::kWalking && !references.walk.stepping;
      world.kicked = was_kicking && !kicking;
      team_view.Fill(time, &world.teammates);
      strategy::GameInfo game = known.game;
      if (!known.have_belief) game.phase = strategy::GameInfo::Phase::kInitial;  // not localized yet: wait
      player.Update(world, game, known.frame, &decided);
      for (const std::string& line : player.TakeTrace()) process.Log(line);
    }
    was_kicking = kicking;

    motion::MotionEngine::Inputs motion_in;
    motion_in.measured_position = sensors.joint_state ? &measured : nullptr;
    motion_in.body_roll = body.roll;
    motion_in.body_pitch = body.pitch;
    motion_in.dt = dt;
    if (motion.Update(scripted ? script.At(time) : decided.request, motion_in, &references)) {
      command.utime = sensors.utime;
      for (std::size_t i = 0; i < kNumJoints; ++i) {
        command.position[i] = static_cast<float>(references.position.values[i]);
        command.p_gain[i] = static_cast<float>(references.p_gain.values[i]);
        command.i_gain[i] = static_cast<float>(references.i_gain.values[i]);
        command.d_gain[i] = static_cast<float>(references.d_gain.values[i]);
      }
      process.robot().Write(command);  // refused until the robot has been sensed
    }

    odometry.utime = sensors.utime;
    odometry.x = references.x;
    odometry.y = references.y;
    odometry.theta = references.theta;
    odometry.dx = static_cast<float>(references.delta.x);
    odometry.dy = static_cast<float>(references.delta.y);
    odometry.dtheta = static_cast<float>(references.delta.theta);
    odometry.body_roll = static_cast<float>(body.roll);
    odometry.body_pitch = static_cast<float>(body.pitch);
    odometry.body_height = static_cast<float>(references.body_height);
    runtime.Publish(process.channels().odometry, odometry);
    if (team_talk.Due(time)) {
      team_message.utime = sensors.utime;
      strategy::FillTeamMessage(team, player_number, team_talk.sequence(), time, known.belief, decided,
                                &team_message);
      runtime.Publish(process.channels().team_out, team_message);
      if (!scripted) {
        status.utime = sensors.utime;
        status.role = static_cast<int8_t>(decided.role);
        status.strategy_state = decided.strategy_state;
        status.behaviour = static_cast<int8_t>(decided.behaviour);
        status.activity = static_cast<int8_t>(player.behaviours().activity());
        status.x = world.x_W.x();
        status.y = world.x_W.y();
        status.theta = world.x_W.z();
        status.has_destination = player.behaviours().has_destination();
        status.destination_x = player.behaviours().destination().x();
        status.destination_y = player.behaviours().destination().y();
        status.kicks = decided.kicks;
        runtime.Publish(process.channels().strategy, status);
      }
    }
    process.robot().EndTick();
  }
  process.Log("end of run after " + std::to_string(runtime.ticks_served()) + " ticks");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return apps::RunProcessMain("engine", EngineMain, argc, argv); }
