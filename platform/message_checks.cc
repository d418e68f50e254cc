#include "platform/message_checks.h"

#include <cmath>
#include <initializer_list>

namespace uchile::platform {
namespace {

std::string Count(const char* field, int got, std::size_t want) {
  if (got == static_cast<int>(want)) return "";
  return std::string(field) + " is " + std::to_string(got) + ", the model has " + std::to_string(want);
}

bool AllFinite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

template <typename Container>
bool AllFinite(const Container& values) {
  for (auto v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

std::string CheckCameraFrame(const RobotModel& model, const uchile_msgs::camera_frame_t& frame) {
  if (frame.width != model.camera.width_px || frame.height != model.camera.height_px) {
    return "image is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", " +
           model.name + " gives " + std::to_string(model.camera.width_px) + "x" +
           std::to_string(model.camera.height_px);
  }
  if (!AllFinite({frame.exposure_time, frame.head_tilt, frame.head_pan, frame.head_nod,
                  frame.body_roll, frame.body_pitch})) {
    return "camera pose or exposure is not finite";
  }
  return "";
}

std::string CheckJointState(const RobotModel& model, const uchile_msgs::joint_state_t& state) {
  if (auto why = Count("num_joints", state.num_joints, kNumJoints); !why.empty()) return why;
  if (auto why = Count("num_switches", state.num_switches, model.switches.size()); !why.empty()) return why;
  if (auto why = Count("num_ranges", state.num_ranges, model.ranges.size()); !why.empty()) return why;
  if (!AllFinite(state.position) || !AllFinite(state.velocity) || !AllFinite(state.effort)) {
    return "a joint value is not finite";
  }
  if (!AllFinite({state.acceleration[0], state.acceleration[1], state.acceleration[2]})) {
    return "acceleration is not finite";
  }
  return "";  // ranges may be NaN: out of the sensor's range
}

std::string CheckJointCommand(const RobotModel& model, const uchile_msgs::joint_command_t& command) {
  if (auto why = Count("num_joints", command.num_joints, kNumJoints); !why.empty()) return why;
  if (auto why = Count("num_leds", command.num_leds, model.leds.size()); !why.empty()) return why;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimits& limits = model.joints[JointAt(i)];
    const double q = command.position[i];
    // A small tolerance keeps float rounding at a limit from rejecting a command.
    if (!std::isfinite(q) || q < limits.min_position - 1e-4 || q > limits.max_position + 1e-4) {
      return std::string(JointName(JointAt(i))) + " reference " + std::to_string(q) +
             " rad is outside the joint limits";
    }
    for (float gain : {command.p_gain[i], command.i_gain[i], command.d_gain[i]}) {
      if (!std::isfinite(gain) || gain < 0) {
        return std::string(JointName(JointAt(i))) + " has a negative or non-finite gain";
      }
    }
  }
  for (float led : command.led) {
    if (!(led >= 0 && led <= 1)) return "an LED brightness is outside 0..1";
  }
  return "";
}

std::string CheckOdometry(const uchile_msgs::odometry_t& o) {
  if (!AllFinite({o.x, o.y, o.theta, o.dx, o.dy, o.dtheta, o.body_roll, o.body_pitch, o.body_height})) {
    return "a value is not finite";
  }
  return "";
}

std::string CheckPercepts(const uchile_msgs::vision_percepts_t& p) {
  if (p.num_objects < 0 || p.num_line_points < 0) return "negative count";
  for (const auto& object : p.objects) {
    if (!AllFinite({object.distance, object.azimuth})) return "an object's distance or azimuth is not finite";
  }
  for (const auto& point : p.line_points) {
    if (!AllFinite({point.alpha, point.beta})) return "a line point's angles are not finite";
  }
  const auto& ball = p.ball;
  if (!AllFinite({ball.x, ball.y, ball.vx, ball.vy, ball.position_sigma, ball.confidence})) {
    return "the tracked ball is not finite";
  }
  return "";
}

std::string CheckLocalization(const uchile_msgs::localization_t& l) {
  if (!AllFinite({l.x, l.y, l.theta, l.ball_x, l.ball_y, l.ball_vx, l.ball_vy, l.pose_dispersion})) {
    return "a value is not finite";
  }
  for (const auto& row : l.pose_covariance) {
    if (!AllFinite(row)) return "pose_covariance is not finite";
  }
  for (const auto& row : l.ball_covariance) {
    if (!AllFinite(row)) return "ball_covariance is not finite";
  }
  return "";
}

std::string CheckTeamMessage(const uchile_msgs::team_message_t& m) {
  if (m.team != uchile_msgs::team_message_t::TEAM_BLUE && m.team != uchile_msgs::team_message_t::TEAM_RED) {
    return "team is neither TEAM_BLUE nor TEAM_RED";
  }
  if (m.player < 1 || m.player > 4) return "player is not 1..4";
  if (m.kicks < 0) return "kicks is negative";
  if (!AllFinite({m.x, m.y, m.theta, m.pose_dispersion, m.ball_x, m.ball_y, m.ball_age, m.kick_target_x,
                  m.kick_target_y})) {
    return "a value is not finite";
  }
  for (const auto& row : m.ball_covariance) {
    if (!AllFinite(row)) return "ball_covariance is not finite";
  }
  return "";
}

std::string CheckTeamInbox(const uchile_msgs::team_inbox_t& inbox) {
  if (inbox.num_messages < 0) return "negative count";
  for (const auto& m : inbox.messages) {
    if (auto why = CheckTeamMessage(m); !why.empty()) return "a message: " + why;
  }
  return "";
}

std::string CheckGameState(const uchile_msgs::game_state_t& state) {
  if (state.blue_goal_color != uchile_msgs::game_state_t::GOAL_SKYBLUE &&
      state.blue_goal_color != uchile_msgs::game_state_t::GOAL_YELLOW) {
    return "blue_goal_color is neither GOAL_SKYBLUE nor GOAL_YELLOW";
  }
  if (state.half < 1) return "half is not 1 or more";
  return "";
}

}  // namespace uchile::platform
