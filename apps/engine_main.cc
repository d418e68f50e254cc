// The engine process: motion + strategy, one tick per 8 ms motion frame.
// Reads the joint state, estimates the body's inclination, asks the motion
// engine for the frame's joint references (the requests come from the motion
// script until strategy makes them) and publishes the joint command and the
// odometry with the inclination; several times a second it tells its
// teammates where it and the ball are (team_message_t).

#include "apps/process_setup.h"
#include "common/kinematics.h"
#include "motion/inclination_estimator.h"
#include "motion/motion_engine.h"
#include "motion/motion_script.h"
#include "platform/message_checks.h"
#include "strategy/team_talk.h"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/team_message_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace {

using namespace uchile;

// What the robot knows, for its teammates (role and strategy state come with strategy).
void FillTeamMessage(const std::string& robot, const uchile_msgs::localization_t& belief, double time,
                     std::int32_t sequence, uchile_msgs::team_message_t* m) {
  m->team = static_cast<std::int8_t>(platform::TeamIndexOf(robot));
  m->player = static_cast<std::int8_t>(platform::PlayerOf(robot));
  m->sequence = sequence;
  m->x = belief.x;
  m->y = belief.y;
  m->theta = belief.theta;
  m->pose_dispersion = belief.pose_dispersion;
  m->ball_x = belief.ball_x;
  m->ball_y = belief.ball_y;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) m->ball_covariance[r][c] = belief.ball_covariance[r][c];
  }
  m->ball_age = belief.ball_last_seen_utime > 0 ? std::max(0.0, time - static_cast<double>(belief.ball_last_seen_utime) * 1e-6)
                                                : 1e6;
  m->role = uchile_msgs::team_message_t::ROLE_NONE;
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
  auto& percepts = process.bus().Subscribe<uchile_msgs::vision_percepts_t>(
      process.channels().percepts, 4, platform::CheckPercepts);
  auto& localization = process.bus().Subscribe<uchile_msgs::localization_t>(
      process.channels().localization, 4, platform::CheckLocalization);

  // Modules, in the order they run.
  motion::InclinationEstimator inclination(process.Load<motion::InclinationEstimator::Params>("inclination_estimator"));
  const RobotKinematics kinematics = RobotKinematics::Load(model);
  motion::MotionEngine motion(model, kinematics, process.Load<motion::MotionEngine::Params>("motion_engine"),
                              process.options().config_dir);
  motion::MotionScript script(process.Load<motion::MotionScript::Params>("motion_script"));
  strategy::TeamTalk team_talk(process.Load<strategy::TeamTalk::Params>("team_talk"));
  script.Bind(motion.library(), "motion_script");
  process.Log("gait " + motion.gait().source + ", " + std::to_string(motion.library().all().size()) +
              " itineraries");
  process.LogParameterOrigins();

  // Representations, sized once: nothing in the loop allocates for them.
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
  uchile_msgs::localization_t belief{};  // what strategy will read
  belief.ball_covariance[0][0] = belief.ball_covariance[1][1] = 1e6;  // nothing known yet
  uchile_msgs::team_message_t team_message{};

  platform::SensorReadings sensors;
  while (process.robot().Read(&sensors) == platform::RobotInterface::ReadStatus::kTick) {
    const double dt = runtime.tick().period_us * 1e-6;
    if (const auto* state = sensors.joint_state) {
      for (std::size_t i = 0; i < kNumJoints; ++i) measured.values[i] = state->position[i];
      motion::InclinationEstimator::Inputs in;
      for (int a = 0; a < 3; ++a) in.acceleration[a] = state->acceleration[a];  // float on the wire
      in.dt = dt;
      inclination.Update(in, &body);
    }
    if (runtime.Input(percepts)) {
      // Strategy consumes percepts from its issue on.
    }
    if (const auto* estimate = runtime.Input(localization)) belief = *estimate;

    if (runtime.ticks_served() % 125 == 0) {  // once a simulated second: edited gait files
      try {
        if (motion.ReloadGaitsIfChanged()) process.Log("reloaded " + motion.gait().source);
      } catch (const ConfigError& e) {
        process.Log(std::string("gait not reloaded, the old one walks on: ") + e.what());
      }
    }
    motion::MotionEngine::Inputs motion_in;
    motion_in.measured_position = sensors.joint_state ? &measured : nullptr;
    motion_in.body_roll = body.roll;
    motion_in.body_pitch = body.pitch;
    motion_in.dt = dt;
    const double time = static_cast<double>(sensors.utime) * 1e-6;  // [s] simulated, from the first tick
    if (motion.Update(script.At(time), motion_in, &references)) {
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
      FillTeamMessage(process.options().robot, belief, time, team_talk.sequence(), &team_message);
      runtime.Publish(process.channels().team_out, team_message);
    }
    process.robot().EndTick();
  }
  process.Log("end of run after " + std::to_string(runtime.ticks_served()) + " ticks");
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return apps::RunProcessMain("engine", EngineMain, argc, argv); }
