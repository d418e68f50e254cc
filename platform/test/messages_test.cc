// Unit tests of the LCM wire types (platform/msgs/*.lcm): every type survives
// an encode/decode round trip with non-trivial values.
//
// To add a type: include its header, write a Sample<> specialization with
// values that differ from the defaults (non-empty arrays and strings), and list
// it in WireTypes. EveryLcmFileHasARoundTripTest fails until that is done.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "uchile_msgs/body_pose_t.hpp"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchile_msgs/game_state_t.hpp"
#include "uchile_msgs/ground_truth_t.hpp"
#include "uchile_msgs/joint_command_t.hpp"
#include "uchile_msgs/joint_state_t.hpp"
#include "uchile_msgs/line_point_t.hpp"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/object_percept_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/process_hello_t.hpp"
#include "uchile_msgs/sim_clock_t.hpp"
#include "uchile_msgs/stamped_channel_t.hpp"
#include "uchile_msgs/team_message_t.hpp"
#include "uchile_msgs/tick_ack_t.hpp"
#include "uchile_msgs/tick_t.hpp"
#include "uchile_msgs/strategy_status_t.hpp"
#include "uchile_msgs/team_inbox_t.hpp"
#include "uchile_msgs/tracked_ball_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace uchile_msgs {
namespace {

template <typename Msg>
Msg Sample();

template <>
body_pose_t Sample<body_pose_t>() {
  body_pose_t m{};
  m.name = "blue3";
  for (int i = 0; i < 3; ++i) {
    m.position[i] = 0.25 * (i + 1) - 1.0;
    m.linear_velocity[i] = -0.5 * i + 0.125;
    m.angular_velocity[i] = 1.5 - i;
  }
  m.orientation[0] = 0.5;
  m.orientation[1] = -0.5;
  m.orientation[2] = 0.5;
  m.orientation[3] = -0.5;
  return m;
}

template <>
camera_frame_t Sample<camera_frame_t>() {
  camera_frame_t m{};
  m.utime = 1234567890123;
  m.frame_index = 4242;
  m.width = 7;
  m.height = 5;
  m.exposure_time = 0.01f;
  m.head_tilt = -0.5f;
  m.head_pan = 0.75f;
  m.head_nod = 0.125f;
  m.body_roll = -0.03f;
  m.body_pitch = 0.07f;
  for (auto* plane : {&m.y, &m.u, &m.v}) {
    plane->assign(5, std::vector<uint8_t>(7));
  }
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 7; ++c) {
      m.y[r][c] = static_cast<uint8_t>(r * 40 + c);
      m.u[r][c] = static_cast<uint8_t>(255 - r * 7 - c);
      m.v[r][c] = static_cast<uint8_t>((r * 31 + c * 17) % 256);
    }
  }
  return m;
}

template <>
game_state_t Sample<game_state_t>() {
  game_state_t m{};
  m.utime = 600000000;
  m.phase = game_state_t::PHASE_PLAYING;
  m.half = 2;
  m.seconds_remaining = 311;
  m.kickoff_team = 1;
  m.score[0] = 3;
  m.score[1] = 2;
  m.blue_goal_color = game_state_t::GOAL_YELLOW;
  for (int team = 0; team < 2; ++team) {
    for (int player = 0; player < 4; ++player) {
      m.penalty[team][player] = static_cast<int8_t>((team * 4 + player) % 10);
      m.penalty_seconds[team][player] = 30 - team * 4 - player;
    }
  }
  return m;
}

template <>
ground_truth_t Sample<ground_truth_t>() {
  ground_truth_t m{};
  m.utime = 8000 * 77;
  body_pose_t ball = Sample<body_pose_t>();
  ball.name = "ball";
  ball.position[2] = 0.043;
  m.bodies = {Sample<body_pose_t>(), ball};
  m.num_bodies = 2;
  return m;
}

template <>
joint_command_t Sample<joint_command_t>() {
  joint_command_t m{};
  m.utime = 16000;
  m.num_joints = 18;
  for (int i = 0; i < 18; ++i) {
    m.position.push_back(0.05f * static_cast<float>(i) - 0.4f);
    m.p_gain.push_back(2.0f + 0.5f * static_cast<float>(i));
    m.i_gain.push_back(0.01f * static_cast<float>(i));
    m.d_gain.push_back(0.05f);
  }
  m.num_leds = 3;
  m.led = {0.0f, 0.5f, 1.0f};
  return m;
}

template <>
joint_state_t Sample<joint_state_t>() {
  joint_state_t m{};
  m.utime = 24000;
  m.num_joints = 18;
  for (int i = 0; i < 18; ++i) {
    m.position.push_back(-0.3f + 0.04f * static_cast<float>(i));
    m.velocity.push_back(0.1f * static_cast<float>(i % 5) - 0.2f);
    m.effort.push_back(0.02f * static_cast<float>(i));
  }
  m.acceleration[0] = -0.5f;
  m.acceleration[1] = 0.25f;
  m.acceleration[2] = 9.81f;
  m.num_switches = 4;
  m.switch_pressed = {1, 0, 0, 1};
  m.num_ranges = 2;
  m.range = {0.35f, 0.9f};
  return m;
}

template <>
line_point_t Sample<line_point_t>() {
  line_point_t m{};
  m.line_class = line_point_t::LINE_SKYBLUE_GOAL;
  m.alpha = 0.3f;
  m.beta = 0.6f;
  m.confidence = 0.75f;
  return m;
}

template <>
localization_t Sample<localization_t>() {
  localization_t m{};
  m.utime = 33333;
  m.x = -1.25;
  m.y = 0.75;
  m.theta = 3.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.pose_covariance[r][c] = r == c ? 0.1 * (r + 1) : 0.01 * (r + c);
  }
  m.pose_dispersion = 0.4;
  m.ball_x = 0.5;
  m.ball_y = -0.2;
  m.ball_vx = 0.3;
  m.ball_vy = -0.1;
  m.ball_covariance[0][0] = 0.02;
  m.ball_covariance[0][1] = 0.001;
  m.ball_covariance[1][0] = 0.001;
  m.ball_covariance[1][1] = 0.03;
  m.ball_last_seen_utime = 30000;
  return m;
}

template <>
object_percept_t Sample<object_percept_t>() {
  object_percept_t m{};
  m.kind = object_percept_t::KIND_BEACON_PINK_OVER_SKYBLUE;
  m.distance = 1.75f;
  m.azimuth = -0.4f;
  m.distance_confidence = 0.6f;
  m.azimuth_confidence = 0.9f;
  m.detection_confidence = 0.8f;
  m.wholly_in_image = 1;
  m.image_left_px = 12;
  m.image_top_px = 30;
  m.image_right_px = 40;
  m.image_bottom_px = 95;
  return m;
}

template <>
odometry_t Sample<odometry_t>() {
  odometry_t m{};
  m.utime = 40000;
  m.x = 0.8;
  m.y = -0.3;
  m.theta = -2.5;
  m.dx = 0.002f;
  m.dy = -0.001f;
  m.dtheta = 0.004f;
  m.body_roll = 0.02f;
  m.body_pitch = 0.15f;
  m.body_height = 0.11f;
  return m;
}

template <>
process_hello_t Sample<process_hello_t>() {
  process_hello_t m{};
  m.utime = 1700000000000000;
  m.robot = "red4";
  m.process = "perceptual";
  m.model = "ERS-210";
  m.pid = 31337;
  return m;
}

template <>
sim_clock_t Sample<sim_clock_t>() {
  sim_clock_t m{};
  m.utime = 8000 * 125;
  m.tick = 125;
  m.period_us = 8000;
  m.mode = sim_clock_t::MODE_REAL_TIME;
  m.end_of_run = 1;
  return m;
}

template <>
stamped_channel_t Sample<stamped_channel_t>() {
  stamped_channel_t m{};
  m.channel = "blue1/camera";
  m.utime = 56000;
  return m;
}

template <>
team_message_t Sample<team_message_t>() {
  team_message_t m{};
  m.utime = 99000;
  m.team = team_message_t::TEAM_RED;
  m.player = 3;
  m.sequence = 812;
  m.x = 1.1;
  m.y = -0.9;
  m.theta = 0.3;
  m.pose_dispersion = 0.25;
  m.ball_x = -0.4;
  m.ball_y = 0.6;
  m.ball_covariance[0][0] = 0.05;
  m.ball_covariance[0][1] = -0.002;
  m.ball_covariance[1][0] = -0.002;
  m.ball_covariance[1][1] = 0.04;
  m.ball_age = 0.12;
  m.role = team_message_t::ROLE_SUPPORTING_ATTACKER;
  m.strategy_state = 5;
  m.kicks = 7;
  m.kick_target_x = 2.7;
  m.kick_target_y = 0.1;
  return m;
}

template <>
strategy_status_t Sample<strategy_status_t>() {
  strategy_status_t m{};
  m.utime = 123000;
  m.role = team_message_t::ROLE_DEFENDER;
  m.strategy_state = 1;
  m.behaviour = 2;
  m.activity = 1;
  m.x = -1.2;
  m.y = 0.4;
  m.theta = 0.5;
  m.has_destination = true;
  m.destination_x = -1.6;
  m.destination_y = 0.2;
  m.kicks = 3;
  return m;
}

template <>
tick_t Sample<tick_t>() {
  tick_t m{};
  m.utime = 8000 * 9;
  m.tick = 9;
  m.period_us = 8000;
  m.lockstep = 1;
  m.serve = {"perceptual", "engine"};
  m.num_serve = 2;
  m.inputs.push_back(Sample<stamped_channel_t>());
  m.inputs.push_back({});
  m.inputs.back().channel = "blue1/joint_state";
  m.inputs.back().utime = 72000;
  m.inputs.push_back({});
  m.inputs.back().channel = "blue1/odometry";
  m.inputs.back().utime = 64000;
  m.num_inputs = 3;
  return m;
}

template <>
tick_ack_t Sample<tick_ack_t>() {
  tick_ack_t m{};
  m.utime = 8000 * 9;
  m.tick = 9;
  m.robot = "blue1";
  m.process = "engine";
  m.outputs.push_back(Sample<stamped_channel_t>());
  m.outputs.back().channel = "blue1/joint_command";
  m.outputs.push_back(Sample<stamped_channel_t>());
  m.outputs.back().channel = "blue1/odometry";
  m.num_outputs = 2;
  m.messages_received = 1000;
  m.messages_rejected = 3;
  m.messages_duplicate = 2;
  m.ticks_out_of_order = 1;
  return m;
}

template <>
tracked_ball_t Sample<tracked_ball_t>() {
  tracked_ball_t m{};
  m.tracked = 1;
  m.source = tracked_ball_t::SOURCE_MOTION;
  m.frames_coasted = 2;
  m.x = 1.25f;
  m.y = -0.5f;
  m.vx = 0.75f;
  m.vy = -0.125f;
  m.position_sigma = 0.0625f;
  m.confidence = 0.8f;
  return m;
}

template <>
team_inbox_t Sample<team_inbox_t>() {
  team_inbox_t m{};
  m.utime = 1234567890123;
  m.messages.push_back(Sample<team_message_t>());
  m.messages.push_back(Sample<team_message_t>());
  m.messages.back().player = 3;
  m.num_messages = 2;
  return m;
}

template <>
vision_percepts_t Sample<vision_percepts_t>() {
  vision_percepts_t m{};
  m.utime = 1234567890123;
  m.frame_index = 4242;
  m.head_tilt = -0.5f;
  m.head_pan = 0.75f;
  m.head_nod = 0.125f;
  m.body_roll = -0.03f;
  m.body_pitch = 0.07f;
  m.objects.push_back(Sample<object_percept_t>());
  object_percept_t ball = Sample<object_percept_t>();
  ball.kind = object_percept_t::KIND_BALL;
  ball.distance = 0.45f;
  ball.wholly_in_image = 0;
  m.objects.push_back(ball);
  m.num_objects = 2;
  for (int i = 0; i < 3; ++i) {
    line_point_t point = Sample<line_point_t>();
    point.line_class = static_cast<int8_t>(i);
    point.alpha = 0.1f * static_cast<float>(i) - 0.1f;
    m.line_points.push_back(point);
  }
  m.num_line_points = 3;
  m.ball = Sample<tracked_ball_t>();
  return m;
}

template <typename Msg>
std::vector<uint8_t> Encode(const Msg& msg) {
  const int size = msg.getEncodedSize();
  EXPECT_GT(size, 8) << Msg::getTypeName();
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  EXPECT_EQ(msg.encode(bytes.data(), 0, size), size) << Msg::getTypeName();
  return bytes;
}

// Every wire type; one per platform/msgs/*.lcm file.
using WireTypes = ::testing::Types<body_pose_t, camera_frame_t, game_state_t, ground_truth_t,
                                   joint_command_t, joint_state_t, line_point_t, localization_t,
                                   object_percept_t, odometry_t, process_hello_t, sim_clock_t,
                                   stamped_channel_t, strategy_status_t, team_inbox_t, team_message_t,
                                   tick_ack_t, tick_t, tracked_ball_t, vision_percepts_t>;

template <typename... Ts>
std::set<std::string> TypeNames(::testing::Types<Ts...>) {
  return {std::string(Ts::getTypeName())...};
}

struct TypeNameGenerator {
  template <typename Msg>
  static std::string GetName(int) {
    return Msg::getTypeName();
  }
};

template <typename Msg>
class WireType : public ::testing::Test {};
TYPED_TEST_SUITE(WireType, WireTypes, TypeNameGenerator);

TYPED_TEST(WireType, SampleHasNonDefaultValues) {
  // Guards the round trip below against testing only zeros.
  EXPECT_NE(Encode(Sample<TypeParam>()), Encode(TypeParam{}));
}

TYPED_TEST(WireType, DecodingTheEncodingGivesIdenticalBytesAgain) {
  const TypeParam original = Sample<TypeParam>();
  const std::vector<uint8_t> bytes = Encode(original);
  TypeParam decoded{};
  EXPECT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  EXPECT_EQ(Encode(decoded), bytes);
}

TYPED_TEST(WireType, EncodedSizeIsWhatEncodeWrites) {
  const TypeParam original = Sample<TypeParam>();
  const int size = original.getEncodedSize();
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size) + 16, 0xAB);
  EXPECT_EQ(original.encode(bytes.data(), 0, static_cast<int>(bytes.size())), size);
  // Nothing is written past the encoded size.
  for (std::size_t i = static_cast<std::size_t>(size); i < bytes.size(); ++i) EXPECT_EQ(bytes[i], 0xAB);
}

TYPED_TEST(WireType, DecodingOverAFilledMessageReplacesEveryField) {
  // Inboxes decode into reused messages, so nothing of the old value may survive.
  const std::vector<uint8_t> empty_bytes = Encode(TypeParam{});
  TypeParam reused = Sample<TypeParam>();
  EXPECT_EQ(reused.decode(empty_bytes.data(), 0, static_cast<int>(empty_bytes.size())),
            static_cast<int>(empty_bytes.size()));
  EXPECT_EQ(Encode(reused), empty_bytes);
}

TYPED_TEST(WireType, DecodingRejectsAnotherTypesHash) {
  std::vector<uint8_t> bytes = Encode(Sample<TypeParam>());
  bytes[7] = static_cast<uint8_t>(bytes[7] ^ 0x01);  // last byte of the big-endian hash
  TypeParam decoded{};
  EXPECT_LT(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
}

TEST(WireTypes, EveryLcmFileHasARoundTripTest) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(UCHILE_SOURCE_ROOT) / "platform" / "msgs")) {
    if (entry.path().extension() == ".lcm") files.insert(entry.path().stem().string());
  }
  EXPECT_FALSE(files.empty());
  EXPECT_EQ(TypeNames(WireTypes{}), files);
}

TEST(WireTypes, HashesAreDistinct) {
  const std::set<int64_t> hashes = {
      body_pose_t::getHash(),      camera_frame_t::getHash(),   game_state_t::getHash(),
      ground_truth_t::getHash(),   joint_command_t::getHash(),  joint_state_t::getHash(),
      line_point_t::getHash(),     localization_t::getHash(),   object_percept_t::getHash(),
      odometry_t::getHash(),       process_hello_t::getHash(),  sim_clock_t::getHash(),
      stamped_channel_t::getHash(), team_message_t::getHash(), tick_ack_t::getHash(),
      tick_t::getHash(),           tracked_ball_t::getHash(),   vision_percepts_t::getHash(),
      team_inbox_t::getHash(),     strategy_status_t::getHash()};
  EXPECT_EQ(hashes.size(), TypeNames(WireTypes{}).size());
}

TEST(WireTypes, RoundTripKeepsNestedEntries) {
  // Spot check of the decoded values themselves, for the nested types.
  const std::vector<uint8_t> bytes = Encode(Sample<vision_percepts_t>());
  vision_percepts_t decoded{};
  ASSERT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  ASSERT_EQ(decoded.objects.size(), 2u);
  EXPECT_EQ(static_cast<int>(decoded.objects[0].kind), static_cast<int>(object_percept_t::KIND_BEACON_PINK_OVER_SKYBLUE));
  EXPECT_EQ(static_cast<int>(decoded.objects[1].kind), static_cast<int>(object_percept_t::KIND_BALL));
  EXPECT_FLOAT_EQ(decoded.objects[1].distance, 0.45f);
  EXPECT_EQ(decoded.objects[0].image_bottom_px, 95);
  ASSERT_EQ(decoded.line_points.size(), 3u);
  EXPECT_EQ(static_cast<int>(decoded.line_points[2].line_class), static_cast<int>(line_point_t::LINE_SKYBLUE_GOAL));
  EXPECT_FLOAT_EQ(decoded.line_points[2].alpha, 0.1f);

  const std::vector<uint8_t> truth_bytes = Encode(Sample<ground_truth_t>());
  ground_truth_t truth{};
  ASSERT_GT(truth.decode(truth_bytes.data(), 0, static_cast<int>(truth_bytes.size())), 0);
  ASSERT_EQ(truth.bodies.size(), 2u);
  EXPECT_EQ(truth.bodies[1].name, "ball");
  EXPECT_DOUBLE_EQ(truth.bodies[1].position[2], 0.043);
  EXPECT_DOUBLE_EQ(truth.bodies[0].orientation[3], -0.5);
}

}  // namespace
}  // namespace uchile_msgs
