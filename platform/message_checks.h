#pragma once
// Range checks for received messages, against the robot model: a message that
// decodes but cannot be right (wrong joint count, wrong image size, NaN where
// a number must be) is rejected and counted by the bus, never used.
// Each returns "" for a good message, else what is wrong.

#include <string>

#include "common/robot_model.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchile_msgs/joint_command_t.hpp"
#include "uchile_msgs/joint_state_t.hpp"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/team_inbox_t.hpp"
#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace uchile::platform {

std::string CheckCameraFrame(const RobotModel& model, const uchile_msgs::camera_frame_t& frame);
std::string CheckJointState(const RobotModel& model, const uchile_msgs::joint_state_t& state);
std::string CheckJointCommand(const RobotModel& model, const uchile_msgs::joint_command_t& command);
std::string CheckOdometry(const uchile_msgs::odometry_t& odometry);
std::string CheckPercepts(const uchile_msgs::vision_percepts_t& percepts);
std::string CheckLocalization(const uchile_msgs::localization_t& localization);
std::string CheckTeamMessage(const uchile_msgs::team_message_t& message);
std::string CheckTeamInbox(const uchile_msgs::team_inbox_t& inbox);
std::string CheckGameState(const uchile_msgs::game_state_t& state);

}  // namespace uchile::platform
