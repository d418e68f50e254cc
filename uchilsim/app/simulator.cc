#include "uchilsim/app/simulator.h"

#include "uchilsim/app/camera_pipeline.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "common/robot_model.h"
#include "motion/safe_posture.h"
#include "platform/bus.h"
#include "platform/channels.h"
#include "platform/lockstep.h"
#include "platform/message_checks.h"
#include "platform/process_group.h"
#include "platform/run_recorder.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/ground_truth_t.hpp"
#include "uchile_msgs/joint_command_t.hpp"
#include "uchile_msgs/joint_state_t.hpp"
#include "uchilsim/game/game_controller.h"
#include "uchilsim/game/game_state_message.h"
#include "uchilsim/game/scene.h"
#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/physics/physics_world.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;
using platform::Bus;
using platform::Inbox;
using platform::LockstepClock;
using platform::ProcessName;

constexpr int32_t kPeriodUs = 8000;  // one motion frame
constexpr double kPeriod = kPeriodUs * 1e-6;

/// "ERS-7" -> models/ers7/ers7.urdf
fs::path UrdfOf(const std::string& root, const std::string& model) {
  const std::string folder = ModelFolder(model);
  return fs::path(root) / "models" / folder / (folder + ".urdf");
}

std::size_t LinkIndex(const Description& d, const std::string& name) {
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    if (d.links[i].name == name) return i;
  }
  throw ConfigError(d.source + ": no link '" + name + "'");
}

struct SimRobot {
  std::string name;
  PlayerId id;
  platform::RobotChannels channels;
  int physics = -1;
  Inbox<uchile_msgs::joint_command_t>* commands = nullptr;
  Inbox<uchile_msgs::team_message_t>* team_out = nullptr;
  int64_t frames = 0;
  bool on_field = true;
  // This tick's joint state, made before any message is sent (a send wakes
  // the robot's processes, which would compete with the physics for the cores).
  uchile_msgs::joint_state_t state{};
};

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void ReadParams(ParamReader& reader, SimulatorParams* params) {
  reader.Read("camera_period_ticks", &params->camera_period_ticks);
  reader.Read("game_state_period_ticks", &params->game_state_period_ticks);
  reader.Read("overview_width_px", &params->overview_width_px);
  reader.Read("overview_height_px", &params->overview_height_px);
  reader.Read("overview_period_ticks", &params->overview_period_ticks);
  reader.Read("joint_position_noise", &params->joint_position_noise);
  reader.Read("accelerometer_noise", &params->accelerometer_noise);
  if (reader.Has("team_relay")) ReadParams(reader.Child("team_relay"), &params->team_relay);
  if (reader.Has("kidnaps")) {
    for (ParamReader* item : reader.Items("kidnaps")) {
      SimulatorParams::Kidnap k;
      double yaw_deg = 0;
      item->Require("at", &k.at);
      item->Require("robot", &k.robot);
      item->Require("x", &k.x);
      item->Require("y", &k.y);
      item->Require("yaw_deg", &yaw_deg);
      k.yaw = yaw_deg * std::numbers::pi / 180;
      if (!(k.at >= 0)) throw ConfigError(item->Where("at") + ": must not be negative [s]");
      if (auto why = platform::CheckRobotName(k.robot); !why.empty()) throw ConfigError(item->Where("robot") + ": " + why);
      params->kidnaps.push_back(k);
    }
  }
  if (reader.Has("ball_throws")) {
    for (ParamReader* item : reader.Items("ball_throws")) {
      SimulatorParams::BallThrow b;
      item->Require("at", &b.at);
      b.placed = item->Has("x") || item->Has("y");
      if (b.placed) {
        item->Require("x", &b.x);
        item->Require("y", &b.y);
      }
      item->Read("vx", &b.vx);
      item->Read("vy", &b.vy);
      if (!(b.at >= 0)) throw ConfigError(item->Where("at") + ": must not be negative [s]");
      if (!std::isfinite(b.x + b.y + b.vx + b.vy)) throw ConfigError(item->Where("x") + ": x, y, vx, vy must be numbers");
      params->ball_throws.push_back(b);
    }
  }
  if (!(params->joint_position_noise >= 0) || !(params->accelerometer_noise >= 0)) {
    throw ConfigError(reader.source() + ": sensor noise must not be negative");
  }
  for (const char* key : {"camera_period_ticks", "game_state_period_ticks", "overview_width_px",
                          "overview_height_px", "overview_period_ticks"}) {
    int value = 0;
    reader.Read(key, &value);
    if (reader.Has(key) && value <= 0) throw ConfigError(reader.Where(key) + ": must be positive");
  }
}

std::string MatchResult::ToJson(const MatchOptions& options) const {
  std::ostringstream out;
  const char* winner = score_blue > score_red ? "blue" : score_red > score_blue ? "red" : "draw";
  out << "{\n  \"seed\": " << options.seed << ",\n  \"model\": " << JsonString(options.model)
      << ",\n  \"robots_per_team\": " << options.robots_per_team << ",\n  \"half_length_s\": " << options.half_length_s
      << ",\n  \"halves\": " << options.halves << ",\n  \"ticks\": " << ticks
      << ",\n  \"simulated_seconds\": " << simulated_seconds << ",\n  \"score\": {\"blue\": " << score_blue
      << ", \"red\": " << score_red << "},\n  \"winner\": \"" << winner << "\",\n  \"events\": [";
  for (std::size_t i = 0; i < events.size(); ++i) out << (i ? ",\n    " : "\n    ") << JsonString(events[i]);
  out << (events.empty() ? "]" : "\n  ]") << "\n}\n";
  return out.str();
}

struct Simulator::Impl {
  MatchOptions options;
  SimulatorParams params;
  ConfigPath config;
  std::vector<ParamOrigin> origins;
  FieldSpec field;
  Description field_description, ball_description, robot_description;
  RobotModel robot_model;
  JointArray<double> stand{};
  std::unique_ptr<PhysicsWorld> physics;
  std::unique_ptr<GameController> game;
  std::unique_ptr<CameraPipeline> cameras;
  WorldSnapshot snapshot;                         // the world handed to the cameras at this tick
  std::vector<uchile_msgs::camera_frame_t> frames;  // exposed at the last tick, published at this one
  std::vector<bool> exposed;
  std::mt19937_64 rng;
  std::unique_ptr<Bus> bus;
  std::unique_ptr<LockstepClock> clock;
  std::unique_ptr<platform::RunRecorder> recorder;
  platform::ProcessGroup processes;
  std::vector<SimRobot> robots;
  std::vector<ProcessName> process_names;
  std::size_t camera_link = 0;
  std::unique_ptr<TeamRelay> relay;
  bool present[8] = {};                 // which robots play, by RobotIndex
  uchile_msgs::team_inbox_t inbox{};    // delivered at this tick, reused
  int64_t game_state_utime = -1;        // of the last game_state published

  /// Uniform noise of standard deviation `sigma`, from the match's generator.
  double Noise(double sigma) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
    return sigma * std::sqrt(3.0) * (2 * u - 1);
  }

  explicit Impl(const MatchOptions& o)
      : options(o), config(fs::path(o.root) / "config", "", o.scenario), rng(o.seed) {
    if (!o.scenario.empty() && !fs::is_directory(fs::path(o.root) / "config/scenarios" / o.scenario)) {
      throw ConfigError("--scenario " + o.scenario + ": no folder config/scenarios/" + o.scenario);
    }
    params = LoadParams<SimulatorParams>(config, "simulator", &origins);
    field = FieldSpec::Load(FieldFile(fs::path(o.root) / "models"));
    field_description = BuildFieldDescription(field);
    ball_description = BuildBallDescription(field);
    robot_description = LoadUrdf(UrdfOf(o.root, o.model));
    CheckRobotJoints(robot_description);
    robot_model = RobotModel::Load(fs::path(o.root) / "models", o.model);
    camera_link = LinkIndex(robot_description, "camera");
    stand = LoadParams<motion::SafePosture::Params>(config, "safe_posture", &origins).posture;

    auto game_params = LoadParams<GameController::Params>(config, "game_controller", &origins);
    game_params.half_duration = o.half_length_s;
    game_params.number_of_halves = o.halves;
    const Scene scene = o.scene.empty()
                            ? KickoffScene(game_params, game_params.first_kickoff_team,
                                           game_params.blue_defends_first_half, o.robots_per_team, o.model)
                            : LoadScene(o.scene, field);
    game = std::make_unique<GameController>(field, game_params);

    physics = std::make_unique<PhysicsWorld>(LoadParams<PhysicsParams>(config, "physics", &origins));
    physics->AddStatic(field_description);
    const Eigen::Vector2d ball_start = scene.ball ? scene.ball->p_F : Eigen::Vector2d::Zero();
    physics->AddBall(ball_description, Eigen::Vector3d(ball_start.x(), ball_start.y(), field.ball_radius));
    if (scene.ball) {
      physics->SetBallState(Eigen::Vector3d(ball_start.x(), ball_start.y(), field.ball_radius),
                            Eigen::Vector3d(scene.ball->v_F.x(), scene.ball->v_F.y(), 0));
    }
    CameraPipelineSetup cameras_setup;
    cameras_setup.camera_model = LoadParams<CameraModelParams>(config, "camera_model", &origins);

    bus = std::make_unique<Bus>(o.lcm_url);
    // Every robot's own traffic on a bus of its own: its packets reach only
    // this process and the robot's two processes (docs/decisions/0006).
    for (const SceneRobot& entry : scene.robots) {
      if (const auto id = ParseRobotName(entry.name)) {
        bus->Route(entry.name + "/", platform::RobotBusUrl(o.lcm_url, RobotIndex(*id)));
        // The camera frames (100 kB each) on a bus only the perceptual process reads.
        bus->Route(platform::RobotChannels(entry.name).camera, platform::CameraBusUrl(o.lcm_url, RobotIndex(*id)),
                   /*publish_only=*/true);
      }
    }
    // The ground truth on a bus of its own: every tick, and no robot process woken by it.
    bus->Route(std::string(platform::kGroundTruthChannel), platform::GroundTruthBusUrl(o.lcm_url),
               /*publish_only=*/true);
    LockstepClock::Options clock_options;
    clock_options.period_us = kPeriodUs;
    clock_options.lockstep = !o.real_time;
    clock_options.ack_timeout_ms = o.ack_timeout_ms;
    clock = std::make_unique<LockstepClock>(*bus, clock_options);
    fs::create_directories(o.output_dir);
    recorder = std::make_unique<platform::RunRecorder>(*bus, (fs::path(o.output_dir) / "match.lcm").string(),
                                                       o.log_camera);

    for (const SceneRobot& entry : scene.robots) {
      const auto id = ParseRobotName(entry.name);
      if (!id) throw ConfigError(o.scene + ": robot '" + entry.name + "' is not a robot name");
      if (entry.model != o.model) {
        throw ConfigError(o.scene + ": robot '" + entry.name + "' is an " + entry.model + "; this match plays " + o.model);
      }
      SimRobot robot{entry.name, *id, platform::RobotChannels(entry.name)};
      robot.physics = physics->AddRobot(robot_description, entry.name, Eigen::Isometry3d::Identity(), stand);
      physics->SetRobotPoseOnCarpet(robot.physics, entry.X_FR.p.x(), entry.X_FR.p.y(), entry.X_FR.theta, stand);
      const Eigen::Vector4d tint = id->team == Team::kBlue ? Eigen::Vector4d(0.2, 0.3, 1.0, 1) : Eigen::Vector4d(1.0, 0.2, 0.2, 1);
      cameras_setup.robots.push_back({entry.name, tint});
      robot.commands = &bus->Subscribe<uchile_msgs::joint_command_t>(
          robot.channels.joint_command, 8,
          [this](const auto& command) { return platform::CheckJointCommand(robot_model, command); });
      robot.team_out = &bus->Subscribe<uchile_msgs::team_message_t>(robot.channels.team_out, 8,
                                                                    platform::CheckTeamMessage);
      present[RobotIndex(*id)] = true;
      robots.push_back(std::move(robot));
    }
    for (const SimulatorParams::Kidnap& k : params.kidnaps) {
      if (std::none_of(robots.begin(), robots.end(), [&](const SimRobot& r) { return r.name == k.robot; })) {
        throw ConfigError("simulator.yaml kidnaps: robot '" + k.robot + "' does not play in this match");
      }
    }
    if (o.camera_dump_every > 0) fs::create_directories(fs::path(o.output_dir) / "frames");
    cameras_setup.field = field_description;
    cameras_setup.ball = ball_description;
    cameras_setup.robot = robot_description;
    cameras_setup.camera_link = camera_link;
    cameras_setup.camera = robot_model.camera;
    cameras_setup.seed = o.seed ^ 0x9e3779b97f4a7c15ULL;  // a stream of its own, independent of the sensors'
    cameras_setup.dump_every = o.camera_dump_every;
    cameras_setup.dump_dir = fs::path(o.output_dir) / "frames";
    if (o.video) {
      cameras_setup.video_path = fs::path(o.output_dir) / "overview.mp4";
      cameras_setup.video_width_px = params.overview_width_px;
      cameras_setup.video_height_px = params.overview_height_px;
      cameras_setup.video_frames_per_second = 1.0 / (params.overview_period_ticks * kPeriod);
    }
    cameras = std::make_unique<CameraPipeline>(std::move(cameras_setup));
    relay = std::make_unique<TeamRelay>(params.team_relay, o.seed ^ 0x5851f42d4c957f2dULL);  // a stream of its own
    fs::create_directories(fs::path(o.output_dir) / "logs");
    for (const SimRobot& robot : robots) {
      for (const char* process : {"perceptual", "engine"}) {
        process_names.push_back({robot.name, process});
        std::vector<std::string> argv = {o.bin_dir + "/" + process, "--robot", robot.name, "--model", o.model,
                                         "--lcm-url", o.lcm_url,
                                         "--robot-lcm-url", platform::RobotBusUrl(o.lcm_url, RobotIndex(robot.id)),
                                         "--config", (fs::path(o.root) / "config").string(),
                                         "--models", (fs::path(o.root) / "models").string(),
                                         "--seed", std::to_string(o.seed)};
        if (!o.scenario.empty()) argv.insert(argv.end(), {"--scenario", o.scenario});
        if (std::string(process) == "perceptual") {
          argv.insert(argv.end(), {"--camera-lcm-url", platform::CameraBusUrl(o.lcm_url, RobotIndex(robot.id))});
        }
        processes.Spawn(robot.name + "/" + process, argv,
                        (fs::path(o.output_dir) / "logs" / (robot.name + "_" + process + ".log")).string());
      }
    }
  }

  void ApplyCommands(int64_t utime) {
    JointArray<double> q{}, p{}, i{}, d{};
    for (SimRobot& robot : robots) {
      const auto* command = robot.commands->Find(utime);
      if (!command) continue;
      for (std::size_t j = 0; j < kNumJoints; ++j) {
        q.values[j] = command->position[j];
        p.values[j] = command->p_gain[j];
        i.values[j] = command->i_gain[j];
        d.values[j] = command->d_gain[j];
      }
      physics->SetJointTargets(robot.physics, q, p, i, d);
    }
  }

  void Judge(int64_t utime, GameController::Output* out, MatchResult* result) {
    GameController::Inputs in;
    in.utime = utime;
    in.p_F_ball = physics->ReadBall().p_WBall;
    for (const SimRobot& robot : robots) {
      const Eigen::Isometry3d X_WB = physics->RobotPose(robot.physics);
      const Eigen::Vector3d x_axis = X_WB.linear().col(0);
      auto& entry = in.robots[static_cast<std::size_t>(RobotIndex(robot.id))];
      entry.present = true;
      entry.on_field = robot.on_field;
      entry.X_FB.p = X_WB.translation().head<2>();
      entry.X_FB.theta = std::atan2(x_axis.y(), x_axis.x());
    }
    game->Update(in, out);
    for (const Placement& placement : out->placements) {
      if (placement.kind == Placement::Kind::kPlaceBall) {
        physics->SetBallState(Eigen::Vector3d(placement.X_F.p.x(), placement.X_F.p.y(), field.ball_radius),
                              Eigen::Vector3d::Zero());
        continue;
      }
      for (SimRobot& robot : robots) {
        if (RobotIndex(robot.id) != placement.robot) continue;
        physics->SetRobotPoseOnCarpet(robot.physics, placement.X_F.p.x(), placement.X_F.p.y(), placement.X_F.theta, stand);
        if (placement.kind == Placement::Kind::kRemoveRobot) robot.on_field = false;
        if (placement.kind == Placement::Kind::kReturnRobot) robot.on_field = true;
      }
    }
    for (const GameEvent& event : out->events) result->events.push_back(ToString(event));
    result->score_blue = out->state.score[static_cast<std::size_t>(TeamIndex(Team::kBlue))];
    result->score_red = out->state.score[static_cast<std::size_t>(TeamIndex(Team::kRed))];
  }

  /// The robot's joint state, and its entry in the cameras' snapshot.
  void Sense(int64_t tick, int64_t utime, std::size_t index, SimRobot& robot) {
    uchile_msgs::joint_state_t* state = &robot.state;
    RobotSensors sensors;
    physics->ReadRobot(robot.physics, &sensors);
    state->utime = utime;
    state->num_joints = static_cast<int8_t>(kNumJoints);
    state->position.resize(kNumJoints);
    state->velocity.resize(kNumJoints);
    state->effort.resize(kNumJoints);
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      state->position[j] = static_cast<float>(sensors.position.values[j] + Noise(params.joint_position_noise));
      state->velocity[j] = static_cast<float>(sensors.velocity.values[j]);
      state->effort[j] = static_cast<float>(sensors.torque.values[j]);
    }
    for (int a = 0; a < 3; ++a) {
      state->acceleration[a] = static_cast<float>(sensors.acceleration_B[a] + Noise(params.accelerometer_noise));
    }
    state->num_switches = static_cast<int8_t>(robot_model.switches.size());
    state->switch_pressed.assign(robot_model.switches.size(), false);
    for (std::size_t leg = 0; leg < kNumLegs && leg < robot_model.switches.size(); ++leg) {
      state->switch_pressed[leg] = sensors.paw_contact[leg];  // the paws come first in every model
    }
    state->num_ranges = static_cast<int8_t>(robot_model.ranges.size());
    state->range.assign(robot_model.ranges.size(), std::numeric_limits<float>::quiet_NaN());  // not simulated yet

    WorldSnapshot::Robot& shot = snapshot.robots[index];
    shot.X_FL = physics->LinkPoses(robot.physics);
    // Cameras are staggered over the camera period so each tick renders about the same.
    shot.exposes = (tick + static_cast<int64_t>(index)) % params.camera_period_ticks == 0;
    if (!shot.exposes) return;
    uchile_msgs::camera_frame_t* frame = &shot.frame;
    frame->utime = utime;
    frame->frame_index = robot.frames++;
    frame->exposure_time = static_cast<float>(robot_model.camera.default_exposure_time);
    frame->head_tilt = static_cast<float>(sensors.position[Joint::kHeadTilt]);
    frame->head_pan = static_cast<float>(sensors.position[Joint::kHeadPan]);
    frame->head_nod = static_cast<float>(sensors.position[Joint::kHeadNod]);
    const Eigen::Matrix3d R = sensors.X_WB.linear();
    frame->body_roll = static_cast<float>(std::atan2(R(2, 1), R(2, 2)));
    frame->body_pitch = static_cast<float>(std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2))));
  }

  /// The joint state of this tick and the camera frame exposed at the last one.
  void PublishSensors(std::size_t index) {
    const SimRobot& robot = robots[index];
    bus->Publish(robot.channels.joint_state, robot.state);
    clock->List(robot.name, robot.channels.joint_state);
    clock->Serve({robot.name, "engine"});
    if (index >= exposed.size() || !exposed[index]) return;
    bus->Publish(robot.channels.camera, frames[index]);
    clock->List(robot.name, robot.channels.camera, frames[index].utime);
    clock->Serve({robot.name, "perceptual"});
    // What both processes read on these ticks only: the game state (which goal
    // the team defends, the phase) and the team messages due.
    if (game_state_utime >= 0) clock->List(robot.name, std::string(platform::kGameStateChannel), game_state_utime);
    if (relay->Deliver(RobotIndex(robot.id), clock->utime(), &inbox)) {
      bus->Publish(robot.channels.team_in, inbox);
      clock->List(robot.name, robot.channels.team_in);
    }
  }

  /// The scenario's ball throws due at this tick.
  void ThrowBall(int64_t utime, MatchResult* result) {
    for (const SimulatorParams::BallThrow& b : params.ball_throws) {
      const auto at = static_cast<int64_t>(std::llround(b.at * 1e6));
      if (at > utime || at <= utime - kPeriodUs) continue;
      const Eigen::Vector2d p = b.placed ? Eigen::Vector2d(b.x, b.y) : physics->ReadBall().p_WBall.head<2>();
      physics->SetBallState(Eigen::Vector3d(p.x(), p.y(), field.ball_radius), Eigen::Vector3d(b.vx, b.vy, 0));
      result->events.push_back(std::to_string(utime / 1000) + " ms: ball thrown in at (" + std::to_string(p.x()) +
                               ", " + std::to_string(p.y()) + ")");
    }
  }

  /// The scenario's kidnaps due at this tick.
  void Kidnap(int64_t utime, MatchResult* result) {
    for (const SimulatorParams::Kidnap& k : params.kidnaps) {
      const auto at = static_cast<int64_t>(std::llround(k.at * 1e6));
      if (at > utime || at <= utime - kPeriodUs) continue;
      for (const SimRobot& robot : robots) {
        if (robot.name != k.robot) continue;
        physics->SetRobotPoseOnCarpet(robot.physics, k.x, k.y, k.yaw, stand);
        result->events.push_back(std::to_string(utime / 1000) + " ms: kidnap " + robot.name + " to (" +
                                 std::to_string(k.x) + ", " + std::to_string(k.y) + ")");
      }
    }
  }

  /// The team messages the engines sent at this tick (acknowledged, so here), to the relay.
  void RelayTeamMessages(int64_t utime) {
    for (const SimRobot& robot : robots) {
      if (const auto* message = robot.team_out->Find(utime)) relay->Send(RobotIndex(robot.id), *message, utime, present);
    }
  }

  void PublishGroundTruth(int64_t utime, uchile_msgs::ground_truth_t* truth) {
    truth->utime = utime;
    truth->bodies.resize(robots.size() + 1);
    auto fill = [](uchile_msgs::body_pose_t* body, const std::string& name, const Eigen::Isometry3d& X,
                   const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
      body->name = name;
      const Eigen::Quaterniond q(X.linear());
      for (int i = 0; i < 3; ++i) {
        body->position[i] = X.translation()[i];
        body->linear_velocity[i] = v[i];
        body->angular_velocity[i] = w[i];
      }
      body->orientation[0] = q.w();
      body->orientation[1] = q.x();
      body->orientation[2] = q.y();
      body->orientation[3] = q.z();
    };
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotSensors sensors;
      physics->ReadRobot(robots[i].physics, &sensors);
      fill(&truth->bodies[i], robots[i].name, sensors.X_WB, sensors.v_WB_W, sensors.w_WB_W);
    }
    const BallState ball = physics->ReadBall();
    Eigen::Isometry3d X_ball = Eigen::Isometry3d::Identity();
    X_ball.translation() = ball.p_WBall;
    fill(&truth->bodies.back(), "ball", X_ball, ball.v_WBall_W, ball.w_WBall_W);
    truth->num_bodies = static_cast<int16_t>(truth->bodies.size());
    bus->Publish(std::string(platform::kGroundTruthChannel), *truth);
  }

  /// Where everything ended up, as a scene a later match can start from.
  Scene FinalScene() {
    Scene scene;
    for (const SimRobot& robot : robots) {
      const Eigen::Isometry3d X_WB = physics->RobotPose(robot.physics);
      const Eigen::Vector3d x_axis = X_WB.linear().col(0);
      SceneRobot entry;
      entry.name = robot.name;
      entry.model = options.model;
      entry.X_FR.p = X_WB.translation().head<2>();
      entry.X_FR.theta = std::atan2(x_axis.y(), x_axis.x());
      scene.robots.push_back(entry);
    }
    const BallState ball = physics->ReadBall();
    scene.ball = SceneBall{ball.p_WBall.head<2>(), ball.v_WBall_W.head<2>()};
    return scene;
  }
};

Simulator::Simulator(const MatchOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Simulator::~Simulator() = default;

MatchResult Simulator::Run(const std::function<void(const Progress&)>& on_progress) {
  Impl& s = *impl_;
  s.clock->SetWatchdog([&s, last = std::chrono::steady_clock::now()]() mutable {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(20)) return;
    last = now;
    s.processes.Check();
  });
  s.clock->AwaitHello(s.process_names);

  MatchResult result;
  GameController::Output judged;
  uchile_msgs::game_state_t game_state{};
  uchile_msgs::ground_truth_t truth{};
  const auto start = std::chrono::steady_clock::now();
  for (int64_t tick = 0;; ++tick) {
    const int64_t utime = s.clock->utime();
    if (tick > 0) {
      s.ApplyCommands(utime - kPeriodUs);
      s.physics->Advance(kPeriod);
    }
    s.Judge(utime, &judged, &result);
    s.Kidnap(utime, &result);
    s.ThrowBall(utime, &result);
    if (tick > 0) s.cameras->Collect(&s.frames, &s.exposed);
    s.snapshot.robots.resize(s.robots.size());  // the first snapshots come back empty
    s.snapshot.X_FBall = Eigen::Isometry3d::Identity();
    s.snapshot.X_FBall.translation() = s.physics->ReadBall().p_WBall;
    for (std::size_t i = 0; i < s.robots.size(); ++i) s.Sense(tick, utime, i, s.robots[i]);
    s.snapshot.video_frame = s.options.video && tick % s.params.overview_period_ticks == 0;
    s.cameras->Submit(&s.snapshot);  // rendered while the processes compute and the physics steps
    if (tick % s.params.game_state_period_ticks == 0 || !judged.events.empty()) {
      GameStateToMessage(judged.state, utime, &game_state);
      s.bus->Publish(std::string(platform::kGameStateChannel), game_state);
      s.game_state_utime = utime;
    }
    for (std::size_t i = 0; i < s.robots.size(); ++i) s.PublishSensors(i);
    s.PublishGroundTruth(utime, &truth);

    s.clock->PublishTick();
    s.clock->AwaitAcks();
    s.RelayTeamMessages(utime);
    s.recorder->WriteTick(*s.clock, s.process_names);
    s.clock->Advance();
    result.ticks = tick + 1;
    result.simulated_seconds = static_cast<double>(result.ticks) * kPeriod;
    if (on_progress && result.ticks % 125 == 0) {
      on_progress({result.simulated_seconds,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                   result.score_blue, result.score_red, std::string(PhaseName(judged.state.phase))});
    }
    if (judged.state.phase == Phase::kFinished) break;
  }
  s.clock->PublishEnd();
  s.processes.AwaitExit(5000);
  SaveScene(s.FinalScene(), fs::path(s.options.output_dir) / "final_scene.yaml");
  s.cameras->Close();
  return result;
}

}  // namespace uchile::sim
