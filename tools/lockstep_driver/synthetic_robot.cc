#include "tools/lockstep_driver/synthetic_robot.h"

#include <algorithm>
#include <cmath>

namespace uchile::tools {

SyntheticRobot::SyntheticRobot(const RobotModel& model, uint64_t seed, int64_t camera_phase_us)
    : model_(model), state_(seed), camera_phase_us_(camera_phase_us) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimits& limits = model.joints.values[i];
    position_.values[i] = std::clamp(0.0, limits.min_position, limits.max_position);
  }
  reference_ = position_;
}

double SyntheticRobot::Noise() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

void SyntheticRobot::Step(double dt, const uchile_msgs::joint_command_t* command) {
  if (command && command->num_joints == static_cast<int>(kNumJoints)) {
    for (std::size_t i = 0; i < kNumJoints; ++i) reference_.values[i] = command->position[i];
  }
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const double max_step = model_.joints.values[i].max_speed * dt;
    const double step = std::clamp(reference_.values[i] - position_.values[i], -max_step, max_step);
    position_.values[i] += step;
    velocity_.values[i] = step / dt;
  }
}

void SyntheticRobot::FillJointState(int64_t utime, uchile_msgs::joint_state_t* state) {
  state->utime = utime;
  state->num_joints = static_cast<int8_t>(kNumJoints);
  state->position.resize(kNumJoints);
  state->velocity.resize(kNumJoints);
  state->effort.resize(kNumJoints);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    state->position[i] = static_cast<float>(position_.values[i] + 1e-4 * Noise());
    state->velocity[i] = static_cast<float>(velocity_.values[i]);
    state->effort[i] = 0.0f;
  }
  state->acceleration[0] = static_cast<float>(0.05 * Noise());
  state->acceleration[1] = static_cast<float>(0.05 * Noise());
  state->acceleration[2] = static_cast<float>(9.80665 + 0.05 * Noise());
  state->num_switches = static_cast<int8_t>(model_.switches.size());
  state->switch_pressed.assign(model_.switches.size(), false);
  for (std::size_t i = 0; i < std::min<std::size_t>(4, model_.switches.size()); ++i) {
    state->switch_pressed[i] = true;  // the four paws (first in every model) stand on the carpet
  }
  state->num_ranges = static_cast<int8_t>(model_.ranges.size());
  state->range.assign(model_.ranges.size(), 0.9f);
}

bool SyntheticRobot::CameraDue(int64_t utime) {
  const double frame_time_us =
      static_cast<double>(camera_phase_us_) + static_cast<double>(frames_) * 1e6 / model_.camera.frame_rate;
  if (static_cast<double>(utime) < frame_time_us) return false;
  ++frames_;
  return true;
}

void SyntheticRobot::FillCameraFrame(int64_t utime, uchile_msgs::camera_frame_t* frame) {
  const int width = model_.camera.width_px, height = model_.camera.height_px;
  frame->utime = utime;
  frame->frame_index = frames_ - 1;
  frame->width = static_cast<int16_t>(width);
  frame->height = static_cast<int16_t>(height);
  frame->exposure_time = static_cast<float>(model_.camera.default_exposure_time);
  frame->head_tilt = static_cast<float>(position_[Joint::kHeadTilt]);
  frame->head_pan = static_cast<float>(position_[Joint::kHeadPan]);
  frame->head_nod = static_cast<float>(position_[Joint::kHeadNod]);
  frame->body_roll = 0.0f;
  frame->body_pitch = 0.0f;
  // A diagonal ramp that slides one pixel per frame, with a seeded offset.
  const int offset = static_cast<int>(frame->frame_index + static_cast<int64_t>(8 * Noise()));
  for (auto* plane : {&frame->y, &frame->u, &frame->v}) plane->resize(static_cast<std::size_t>(height));
  for (int r = 0; r < height; ++r) {
    auto& y = frame->y[static_cast<std::size_t>(r)];
    y.resize(static_cast<std::size_t>(width));
    for (int c = 0; c < width; ++c) y[static_cast<std::size_t>(c)] = static_cast<uint8_t>((r + c + offset) & 0xff);
    frame->u[static_cast<std::size_t>(r)].assign(static_cast<std::size_t>(width), 128);
    frame->v[static_cast<std::size_t>(r)].assign(static_cast<std::size_t>(width), static_cast<uint8_t>(96 + (r & 63)));
  }
}

}  // namespace uchile::tools
