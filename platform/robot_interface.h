#pragma once
// The hardware abstraction layer as the robot processes see it: read()
// sensors, write() commands, in ticks, with a staged start-up (a process must
// have sensed the robot before it may move it). Backends:
//   LcmRobot        the robot's channels on an LCM bus: a hardware bridge on an
//                   AIBO-class robot or UCHILSIM, the same channels either way;
//   LogReplayRobot  a recorded LCM log fed to the process, tick by tick.
// Nothing above this interface knows which backend runs.

#include <memory>
#include <string>

#include "common/robot_model.h"
#include "platform/bus.h"
#include "platform/channels.h"
#include "platform/lockstep.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchile_msgs/joint_command_t.hpp"
#include "uchile_msgs/joint_state_t.hpp"

namespace uchile::platform {

/// What the robot gave at one tick. Pointers stay valid until the next Read().
struct SensorReadings {
  int64_t utime = 0;                                   ///< [us] the tick
  const uchile_msgs::joint_state_t* joint_state = nullptr;  ///< null if none this tick
  const uchile_msgs::camera_frame_t* camera = nullptr;      ///< null if no image this tick
};

enum class StartStage {
  kConnecting,  ///< waiting for the first tick
  kSensing,     ///< the robot is being read; commands are refused
  kMoving,      ///< the robot has been sensed for a whole tick: commands go out
};

class RobotInterface {
 public:
  enum class ReadStatus { kTick, kEnded };

  virtual ~RobotInterface() = default;
  /// Blocks until the next tick this process serves and fills `readings`;
  /// kEnded when the run (or the replayed log) is over.
  virtual ReadStatus Read(SensorReadings* readings) = 0;
  /// Sends this tick's joint command; false (dropped) before StartStage::kMoving.
  virtual bool Write(const uchile_msgs::joint_command_t& command) = 0;
  /// Closes the tick: acknowledges it with everything published for it.
  virtual void EndTick() = 0;
  virtual StartStage stage() const = 0;
  /// The bus and tick runtime, for the process's own inputs and outputs
  /// (odometry, percepts, ...), which follow the same tick rules.
  virtual Bus& bus() = 0;
  virtual LockstepParticipant& runtime() = 0;
};

struct RobotLinkOptions {
  std::string robot;          ///< "blue1"
  std::string process;        ///< "perceptual" or "engine"
  bool read_camera = false;
  bool read_joint_state = false;
  LockstepParticipant::Options timing;  ///< robot/process/model are filled in from the above
};

class LcmRobot final : public RobotInterface {
 public:
  LcmRobot(Bus& bus, const RobotModel& model, RobotLinkOptions options);

  ReadStatus Read(SensorReadings* readings) override;
  bool Write(const uchile_msgs::joint_command_t& command) override;
  void EndTick() override { runtime_.Acknowledge(); }
  StartStage stage() const override { return stage_; }
  Bus& bus() override { return bus_; }
  LockstepParticipant& runtime() override { return runtime_; }
  int64_t commands_refused() const { return commands_refused_; }

 private:
  Bus& bus_;
  const RobotModel& model_;
  RobotLinkOptions options_;
  RobotChannels channels_;
  LockstepParticipant runtime_;
  Inbox<uchile_msgs::camera_frame_t>* camera_ = nullptr;
  Inbox<uchile_msgs::joint_state_t>* joint_state_ = nullptr;
  StartStage stage_ = StartStage::kConnecting;
  int64_t commands_refused_ = 0;
};

/// Replays a recorded LCM log into the process through LCM's file:// provider,
/// as fast as the process takes it. Outputs go to `output_url` (for example
/// file:///tmp/out.lcm?mode=w, or a live bus); no acknowledgements are sent.
class LogReplayRobot final : public RobotInterface {
 public:
  LogReplayRobot(const std::string& log_file, const std::string& output_url, const RobotModel& model,
                 RobotLinkOptions options);

  ReadStatus Read(SensorReadings* readings) override { return robot_->Read(readings); }
  bool Write(const uchile_msgs::joint_command_t& command) override { return robot_->Write(command); }
  void EndTick() override { robot_->EndTick(); }
  StartStage stage() const override { return robot_->stage(); }
  Bus& bus() override { return *bus_; }
  LockstepParticipant& runtime() override { return robot_->runtime(); }

 private:
  std::unique_ptr<Bus> bus_;
  std::unique_ptr<LcmRobot> robot_;
};

}  // namespace uchile::platform
