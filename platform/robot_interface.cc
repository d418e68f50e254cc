#include "platform/robot_interface.h"

#include <filesystem>

#include "common/config.h"
#include "platform/message_checks.h"

namespace uchile::platform {

LcmRobot::LcmRobot(Bus& bus, const RobotModel& model, RobotLinkOptions options)
    : bus_(bus),
      model_(model),
      options_(std::move(options)),
      channels_(options_.robot),
      runtime_(bus, [&] {
        LockstepParticipant::Options timing = options_.timing;
        timing.robot = options_.robot;
        timing.process = options_.process;
        timing.model = model.name;
        return timing;
      }()) {
  if (options_.read_camera) {
    camera_ = &bus_.Subscribe<uchile_msgs::camera_frame_t>(
        channels_.camera, 4, [this](const auto& frame) { return CheckCameraFrame(model_, frame); });
  }
  if (options_.read_joint_state) {
    joint_state_ = &bus_.Subscribe<uchile_msgs::joint_state_t>(
        channels_.joint_state, 8, [this](const auto& state) { return CheckJointState(model_, state); });
  }
}

RobotInterface::ReadStatus LcmRobot::Read(SensorReadings* readings) {
  if (runtime_.AwaitTick() != LockstepParticipant::Next::kServe) return ReadStatus::kEnded;
  readings->utime = runtime_.tick().utime;
  readings->camera = camera_ ? runtime_.Input(*camera_) : nullptr;
  readings->joint_state = joint_state_ ? runtime_.Input(*joint_state_) : nullptr;
  // Staged start-up: the tick after the first one with a joint state may move.
  if (stage_ == StartStage::kSensing) stage_ = StartStage::kMoving;
  if (stage_ == StartStage::kConnecting && (readings->joint_state || !joint_state_)) {
    stage_ = StartStage::kSensing;
  }
  return ReadStatus::kTick;
}

bool LcmRobot::Write(const uchile_msgs::joint_command_t& command) {
  if (stage_ != StartStage::kMoving) {
    ++commands_refused_;
    return false;
  }
  return runtime_.Publish(channels_.joint_command, command);
}

namespace {

std::string ReplayUrl(const std::string& log_file) {
  if (!std::filesystem::is_regular_file(log_file)) {
    throw ConfigError("--replay " + log_file + ": no such log file");
  }
  // speed=0: as fast as the process reads, so replay time never depends on the machine.
  return "file://" + std::filesystem::absolute(log_file).string() + "?speed=0";
}

}  // namespace

LogReplayRobot::LogReplayRobot(const std::string& log_file, const std::string& output_url,
                               const RobotModel& model, RobotLinkOptions options)
    : bus_(std::make_unique<Bus>(ReplayUrl(log_file), output_url)) {
  options.timing.acknowledge = false;
  robot_ = std::make_unique<LcmRobot>(*bus_, model, std::move(options));
}

}  // namespace uchile::platform
