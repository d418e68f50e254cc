// Unit tests of platform/bus.h (inboxes never trust what arrives) and
// platform/message_checks.h. The bus runs on LCM's in-process queue
// "memq://": what is published is dispatched by the next Handle() of the same
// bus, with no network involved.
#include "platform/bus.h"

#include <gtest/gtest.h>

#include "common/testing/assertions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/robot_model.h"
#include "platform/message_checks.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchile_msgs/joint_command_t.hpp"
#include "uchile_msgs/joint_state_t.hpp"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/tick_ack_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace uchile::platform {
namespace {

constexpr const char* kMemq = "memq://";
constexpr const char* kChannel = "blue1/joint_state";
constexpr const char* kCameraChannel = "blue1/camera";

const RobotModel& Ers7() {
  static const RobotModel model =
      RobotModel::Load(std::filesystem::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  return model;
}

using ::uchile::testing::Contains;

// A joint state that passes CheckJointState for the ERS-7.
uchile_msgs::joint_state_t GoodJointState(int64_t utime, float first_position = 0.1f) {
  const RobotModel& model = Ers7();
  uchile_msgs::joint_state_t m{};
  m.utime = utime;
  m.num_joints = static_cast<int8_t>(kNumJoints);
  m.position.assign(kNumJoints, 0.0f);
  m.position[0] = first_position;
  m.velocity.assign(kNumJoints, 0.0f);
  m.effort.assign(kNumJoints, 0.01f);
  m.acceleration[0] = 0.0f;
  m.acceleration[1] = 0.0f;
  m.acceleration[2] = 9.81f;
  m.num_switches = static_cast<int8_t>(model.switches.size());
  m.switch_pressed.assign(model.switches.size(), 0);
  m.num_ranges = static_cast<int8_t>(model.ranges.size());
  m.range.assign(model.ranges.size(), 0.5f);
  return m;
}

// A camera frame of the given size (the ERS-7's by default).
uchile_msgs::camera_frame_t Frame(int64_t utime, int16_t width = 208, int16_t height = 160) {
  uchile_msgs::camera_frame_t m{};
  m.utime = utime;
  m.frame_index = 3;
  m.width = width;
  m.height = height;
  m.exposure_time = 0.01f;
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  m.y.assign(h, std::vector<uint8_t>(w, 128));
  m.u.assign(h, std::vector<uint8_t>(w, 100));
  m.v.assign(h, std::vector<uint8_t>(w, 150));
  return m;
}

// A joint command that passes CheckJointCommand for the ERS-7: every joint
// at the middle of its range.
uchile_msgs::joint_command_t GoodCommand() {
  const RobotModel& model = Ers7();
  uchile_msgs::joint_command_t m{};
  m.utime = 8000;
  m.num_joints = static_cast<int8_t>(kNumJoints);
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointLimits& limits = model.joints.values[i];
    m.position.push_back(static_cast<float>(0.5 * (limits.min_position + limits.max_position)));
  }
  m.p_gain.assign(kNumJoints, 2.0f);
  m.i_gain.assign(kNumJoints, 0.0f);
  m.d_gain.assign(kNumJoints, 0.05f);
  m.num_leds = static_cast<int8_t>(model.leds.size());
  m.led.assign(model.leds.size(), 0.5f);
  return m;
}

template <typename Msg>
std::vector<uint8_t> Encode(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
  EXPECT_EQ(msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

// Writes a big-endian int16 at `offset`, as LCM encodes it.
void PatchInt16(std::vector<uint8_t>* bytes, std::size_t offset, int16_t value) {
  const auto bits = static_cast<uint16_t>(value);
  (*bytes)[offset] = static_cast<uint8_t>(bits >> 8);
  (*bytes)[offset + 1] = static_cast<uint8_t>(bits & 0xFF);
}

// camera_frame_t layout after the 8-byte hash: utime (8), frame_index (8), width (2), height (2).
constexpr std::size_t kWidthOffset = 8 + 8 + 8;
constexpr std::size_t kHeightOffset = kWidthOffset + 2;

class BusTest : public ::testing::Test {
 protected:
  BusTest() : bus_(kMemq, "", [this](std::string_view line) { log_.emplace_back(line); }) {}

  Inbox<uchile_msgs::joint_state_t>& JointStates(std::size_t keep = 4, std::size_t max_bytes = 1 << 20) {
    return bus_.Subscribe<uchile_msgs::joint_state_t>(
        kChannel, keep,
        [](const uchile_msgs::joint_state_t& m) { return CheckJointState(Ers7(), m); }, max_bytes);
  }

  void PublishBytes(const std::string& channel, const std::vector<uint8_t>& bytes, std::size_t size) {
    ASSERT_TRUE(bus_.PublishRaw(channel, bytes.data(), size));
  }
  void PublishBytes(const std::string& channel, const std::vector<uint8_t>& bytes) {
    PublishBytes(channel, bytes, bytes.size());
  }

  // Dispatches everything published so far; returns how many were dispatched.
  int Drain() {
    int total = 0;
    int n = bus_.Handle(100);
    while (n > 0) {
      total += n;
      n = bus_.Handle(0);
    }
    EXPECT_EQ(n, 0) << "the memq input never ends";
    return total;
  }

  Bus bus_;
  std::vector<std::string> log_;
};

// ------------------------------------------------------------------- the bus

TEST_F(BusTest, MemqDispatchesWhatTheSameBusPublished) {
  auto& inbox = JointStates();
  ASSERT_TRUE(bus_.Publish(kChannel, GoodJointState(8000)));
  EXPECT_EQ(Drain(), 1);
  EXPECT_EQ(inbox.stats().received, 1);
  EXPECT_NE(inbox.Find(8000), nullptr);
}

TEST_F(BusTest, HandleWithNothingQueuedDispatchesNothing) {
  JointStates();
  EXPECT_EQ(bus_.Handle(10), 0);
}

TEST_F(BusTest, MessagesOnOtherChannelsAreNotDelivered) {
  auto& inbox = JointStates();
  ASSERT_TRUE(bus_.Publish("blue2/joint_state", GoodJointState(8000)));
  Drain();
  EXPECT_EQ(inbox.Newest(), nullptr);
  EXPECT_EQ(inbox.stats().received, 0);
}

// ------------------------------------------------------------------ routes

TEST_F(BusTest, RoutedChannelsTravelOnTheirOwnInstanceAndTheRestStayOnTheMainOne) {
  bus_.Route("blue1/", kMemq);
  bus_.Route("blue2/", kMemq);
  auto& routed = JointStates();  // blue1/joint_state
  auto& other = bus_.Subscribe<uchile_msgs::joint_state_t>("blue2/joint_state");
  std::vector<int64_t> acks;
  bus_.Listen<uchile_msgs::tick_ack_t>("global_ack", [&](const uchile_msgs::tick_ack_t& ack) {
    acks.push_back(ack.utime);
  });
  uchile_msgs::tick_ack_t ack{};
  ack.utime = 16000;
  for (int64_t utime : {8000, 16000, 24000}) {
    ASSERT_TRUE(bus_.Publish(kChannel, GoodJointState(utime)));
    ASSERT_TRUE(bus_.Publish("blue2/joint_state", GoodJointState(utime)));
  }
  ASSERT_TRUE(bus_.Publish("global_ack", ack));
  EXPECT_EQ(Drain(), 7);
  EXPECT_EQ(routed.stats().received, 3);
  EXPECT_EQ(other.stats().received, 3);
  EXPECT_EQ(acks, std::vector<int64_t>{16000});
  EXPECT_EQ(bus_.Handle(10), 0);
}

TEST_F(BusTest, ReceiveTapsSeeEveryRouteEvenOnesAddedLater) {
  std::vector<std::string> seen;
  bus_.Route("blue1/", kMemq);
  bus_.TapReceived("(blue|red)[1-4]/.*", [&](const std::string& channel, const void*, std::size_t) {
    seen.push_back(channel);
  });
  bus_.Route("red4/", kMemq);
  ASSERT_TRUE(bus_.Publish("blue1/odometry", GoodJointState(8000)));
  ASSERT_TRUE(bus_.Publish("red4/odometry", GoodJointState(8000)));
  ASSERT_TRUE(bus_.Publish("blue3/odometry", GoodJointState(8000)));
  Drain();
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<std::string>{"blue1/odometry", "blue3/odometry", "red4/odometry"}));
}

TEST_F(BusTest, APublishOnlyRouteIsNeverReadHere) {
  std::vector<std::string> received, published;
  bus_.TapReceived(".*", [&](const std::string& channel, const void*, std::size_t) { received.push_back(channel); });
  bus_.TapPublished([&](const std::string& channel, const void*, std::size_t) { published.push_back(channel); });
  bus_.Route("ground_truth", kMemq, /*publish_only=*/true);
  ASSERT_TRUE(bus_.Publish("ground_truth", GoodJointState(8000)));
  Drain();
  EXPECT_EQ(published, std::vector<std::string>{"ground_truth"});  // recorded as sent
  EXPECT_TRUE(received.empty());                                    // not read back
  EXPECT_THROW(bus_.Subscribe<uchile_msgs::joint_state_t>("ground_truth"), std::logic_error);
}

TEST_F(BusTest, RoutingAChannelAlreadySubscribedIsALogicError) {
  JointStates();
  EXPECT_THROW(bus_.Route("blue1/", kMemq), std::logic_error);
  bus_.Route("red1/", kMemq);
  EXPECT_THROW(bus_.Route("red1/", kMemq), std::logic_error);
  EXPECT_THROW(bus_.Route("", kMemq), std::logic_error);
}

TEST_F(BusTest, ARouteToABadUrlIsConfigErrorNamingTheUrl) {
  try {
    bus_.Route("blue1/", "nonsense://x");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nonsense://x"), std::string::npos) << e.what();
  }
}

TEST(Bus, UnknownUrlIsConfigErrorNamingTheUrl) {
  try {
    Bus bus("nonsense://nowhere");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "nonsense://nowhere"));
  }
}

TEST_F(BusTest, FindReturnsTheSubscribedInboxOnly) {
  auto& inbox = JointStates();
  EXPECT_EQ(bus_.Find(kChannel), &inbox);
  EXPECT_EQ(bus_.Find("blue1/camera"), nullptr);
}

TEST_F(BusTest, SubscribingTwiceToOneChannelIsALogicError) {
  JointStates();
  EXPECT_THROW(JointStates(), std::logic_error);
}

// ------------------------------------------------------- accepted messages

TEST_F(BusTest, InboxAcceptsValidMessagesAndFindsThemByUtime) {
  auto& inbox = JointStates();
  bus_.Publish(kChannel, GoodJointState(8000, 0.1f));
  bus_.Publish(kChannel, GoodJointState(16000, 0.2f));
  bus_.Publish(kChannel, GoodJointState(24000, 0.3f));
  EXPECT_EQ(Drain(), 3);
  EXPECT_EQ(inbox.stats().received, 3);
  EXPECT_EQ(inbox.stats().rejected(), 0);
  ASSERT_NE(inbox.Find(16000), nullptr);
  EXPECT_FLOAT_EQ(inbox.Find(16000)->position[0], 0.2f);
  EXPECT_TRUE(inbox.Has(8000));
  EXPECT_FALSE(inbox.Has(12000));
  EXPECT_EQ(inbox.Find(12000), nullptr);
  ASSERT_NE(inbox.Newest(), nullptr);
  EXPECT_EQ(inbox.Newest()->utime, 24000);
  EXPECT_TRUE(log_.empty());
}

TEST_F(BusTest, InboxKeepsOnlyTheNewestKeepMessages) {
  auto& inbox = JointStates(/*keep=*/3);
  for (int64_t i = 1; i <= 5; ++i) bus_.Publish(kChannel, GoodJointState(i * 8000));
  Drain();
  EXPECT_EQ(inbox.stats().received, 5);
  EXPECT_EQ(inbox.Find(8000), nullptr);
  EXPECT_EQ(inbox.Find(16000), nullptr);
  for (int64_t i = 3; i <= 5; ++i) EXPECT_NE(inbox.Find(i * 8000), nullptr) << i;
  EXPECT_EQ(inbox.Newest()->utime, 40000);
}

TEST_F(BusTest, InboxKeepsTheNewestByArrivalEvenWhenUtimesGoBack) {
  auto& inbox = JointStates(/*keep=*/2);
  bus_.Publish(kChannel, GoodJointState(30000));
  bus_.Publish(kChannel, GoodJointState(10000));
  bus_.Publish(kChannel, GoodJointState(20000));
  Drain();
  EXPECT_EQ(inbox.Find(30000), nullptr);  // the oldest arrival is replaced
  EXPECT_NE(inbox.Find(10000), nullptr);
  EXPECT_NE(inbox.Find(20000), nullptr);
  EXPECT_EQ(inbox.Newest()->utime, 20000);
}

TEST_F(BusTest, InboxWithKeepZeroStillKeepsOne) {
  auto& inbox = JointStates(/*keep=*/0);
  bus_.Publish(kChannel, GoodJointState(8000));
  bus_.Publish(kChannel, GoodJointState(16000));
  Drain();
  EXPECT_EQ(inbox.Find(8000), nullptr);
  EXPECT_NE(inbox.Find(16000), nullptr);
}

TEST_F(BusTest, DuplicateUtimeIsCountedNotStored) {
  auto& inbox = JointStates();
  bus_.Publish(kChannel, GoodJointState(8000, 0.1f));
  bus_.Publish(kChannel, GoodJointState(8000, 0.7f));
  bus_.Publish(kChannel, GoodJointState(8000, 0.9f));
  Drain();
  EXPECT_EQ(inbox.stats().received, 1);
  EXPECT_EQ(inbox.stats().duplicates, 2);
  EXPECT_EQ(inbox.stats().rejected(), 0);
  ASSERT_NE(inbox.Find(8000), nullptr);
  EXPECT_FLOAT_EQ(inbox.Find(8000)->position[0], 0.1f);  // the first one stays
}

TEST_F(BusTest, TakeNewGivesEachNewestMessageOnce) {
  auto& inbox = JointStates();
  EXPECT_EQ(inbox.TakeNew(), nullptr);
  bus_.Publish(kChannel, GoodJointState(8000));
  bus_.Publish(kChannel, GoodJointState(16000));
  Drain();
  const auto* first = inbox.TakeNew();
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->utime, 16000);
  EXPECT_EQ(inbox.TakeNew(), nullptr);
  bus_.Publish(kChannel, GoodJointState(24000));
  Drain();
  ASSERT_NE(inbox.TakeNew(), nullptr);
  EXPECT_EQ(inbox.TakeNew(), nullptr);
}

// ---------------------------------------------------------- rejected messages

TEST_F(BusTest, TruncatedMessagesAreCountedMalformedAndNeverDelivered) {
  auto& inbox = JointStates();
  const std::vector<uint8_t> bytes = Encode(GoodJointState(8000));
  const std::vector<std::size_t> lengths = {0, 1, 7, 8, 9, 16, 17, bytes.size() / 2, bytes.size() - 4,
                                            bytes.size() - 1};
  for (std::size_t length : lengths) PublishBytes(kChannel, bytes, length);
  EXPECT_EQ(Drain(), static_cast<int>(lengths.size()));
  EXPECT_EQ(inbox.stats().malformed, static_cast<int64_t>(lengths.size()));
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.stats().oversized, 0);
  EXPECT_EQ(inbox.stats().out_of_range, 0);
  EXPECT_EQ(inbox.Find(8000), nullptr);
  EXPECT_EQ(inbox.Newest(), nullptr);
  // The whole message still goes through afterwards.
  PublishBytes(kChannel, bytes);
  Drain();
  EXPECT_NE(inbox.Find(8000), nullptr);
}

TEST_F(BusTest, RandomGarbageIsCountedMalformedAndNeverDelivered) {
  auto& inbox = JointStates();
  std::mt19937 random(20240611);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(1, 400);
  constexpr int kMessages = 300;
  for (int i = 0; i < kMessages; ++i) {
    std::vector<uint8_t> garbage(length(random));
    for (auto& b : garbage) b = static_cast<uint8_t>(byte(random));
    PublishBytes(kChannel, garbage);
  }
  Drain();
  EXPECT_EQ(inbox.stats().malformed, kMessages);  // a random hash never matches
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.Newest(), nullptr);
}

TEST_F(BusTest, GarbageAfterAValidHashIsRejectedAndNeverDelivered) {
  auto& inbox = JointStates();
  const std::vector<uint8_t> valid = Encode(GoodJointState(8000));
  std::mt19937 random(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(8, 2 * valid.size());
  constexpr int kMessages = 300;
  for (int i = 0; i < kMessages; ++i) {
    std::vector<uint8_t> garbage(length(random));
    std::copy(valid.begin(), valid.begin() + 8, garbage.begin());
    for (std::size_t j = 8; j < garbage.size(); ++j) garbage[j] = static_cast<uint8_t>(byte(random));
    PublishBytes(kChannel, garbage);
  }
  Drain();
  EXPECT_EQ(inbox.stats().rejected(), kMessages);
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.stats().duplicates, 0);
  EXPECT_EQ(inbox.Newest(), nullptr);
}

TEST_F(BusTest, TrailingBytesAfterAValidMessageAreCountedOversized) {
  auto& inbox = JointStates();
  for (std::size_t extra : {1u, 8u, 1000u}) {
    std::vector<uint8_t> bytes = Encode(GoodJointState(8000));
    bytes.resize(bytes.size() + extra, 0);
    PublishBytes(kChannel, bytes);
  }
  Drain();
  EXPECT_EQ(inbox.stats().oversized, 3);
  EXPECT_EQ(inbox.stats().malformed, 0);
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.Find(8000), nullptr);
}

TEST_F(BusTest, MessagesOverTheChannelLimitAreCountedOversized) {
  const std::vector<uint8_t> bytes = Encode(GoodJointState(8000));
  auto& inbox = JointStates(4, /*max_bytes=*/bytes.size() - 1);
  PublishBytes(kChannel, bytes);
  std::vector<uint8_t> huge(1 << 16, 0x5A);
  PublishBytes(kChannel, huge);
  Drain();
  EXPECT_EQ(inbox.stats().oversized, 2);
  EXPECT_EQ(inbox.stats().malformed, 0);
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.Find(8000), nullptr);
}

TEST_F(BusTest, AMessageExactlyAtTheChannelLimitIsAccepted) {
  const std::vector<uint8_t> bytes = Encode(GoodJointState(8000));
  auto& inbox = JointStates(4, /*max_bytes=*/bytes.size());
  PublishBytes(kChannel, bytes);
  Drain();
  EXPECT_EQ(inbox.stats().received, 1);
}

TEST_F(BusTest, MessagesFailingTheCheckAreCountedOutOfRangeAndNeverDelivered) {
  auto& inbox = JointStates();
  auto wrong_count = GoodJointState(8000);
  wrong_count.num_joints = 17;
  wrong_count.position.resize(17);
  wrong_count.velocity.resize(17);
  wrong_count.effort.resize(17);
  auto nan_position = GoodJointState(16000);
  nan_position.position[5] = std::numeric_limits<float>::quiet_NaN();
  auto infinite_velocity = GoodJointState(24000);
  infinite_velocity.velocity[2] = std::numeric_limits<float>::infinity();
  auto nan_acceleration = GoodJointState(32000);
  nan_acceleration.acceleration[1] = std::numeric_limits<float>::quiet_NaN();
  auto wrong_switches = GoodJointState(40000);
  wrong_switches.num_switches = 2;
  wrong_switches.switch_pressed.resize(2);
  for (const auto& m : {wrong_count, nan_position, infinite_velocity, nan_acceleration, wrong_switches}) {
    ASSERT_TRUE(bus_.Publish(kChannel, m));
  }
  Drain();
  EXPECT_EQ(inbox.stats().out_of_range, 5);
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.stats().malformed + inbox.stats().oversized, 0);
  for (int64_t utime : {8000, 16000, 24000, 32000, 40000}) EXPECT_EQ(inbox.Find(utime), nullptr) << utime;
}

TEST_F(BusTest, ARejectedMessageDoesNotDisplaceKeptOnes) {
  auto& inbox = JointStates(/*keep=*/1);
  bus_.Publish(kChannel, GoodJointState(8000, 0.4f));
  auto bad = GoodJointState(16000);
  bad.num_joints = 3;
  bus_.Publish(kChannel, bad);
  const std::vector<uint8_t> bytes = Encode(GoodJointState(24000));
  PublishBytes(kChannel, bytes, bytes.size() - 1);
  Drain();
  ASSERT_NE(inbox.Find(8000), nullptr);
  EXPECT_FLOAT_EQ(inbox.Find(8000)->position[0], 0.4f);
  EXPECT_EQ(inbox.Newest()->utime, 8000);
}

TEST_F(BusTest, CameraFrameWithAbsurdSizeFieldsIsRejectedWithoutCrash) {
  auto& inbox = bus_.Subscribe<uchile_msgs::camera_frame_t>(
      kCameraChannel, 2, [](const uchile_msgs::camera_frame_t& m) { return CheckCameraFrame(Ers7(), m); });
  const std::vector<uint8_t> valid = Encode(Frame(8000));
  struct Patch {
    int16_t width, height;
  };
  const std::vector<Patch> patches = {
      {32767, 32767}, {208, 32767}, {32767, 160}, {-1, 160}, {208, -1},
      {-32768, -32768}, {-208, -160}, {0, 32767}, {1, 1},    {208, 1}};
  for (const Patch& patch : patches) {
    std::vector<uint8_t> bytes = valid;
    PatchInt16(&bytes, kWidthOffset, patch.width);
    PatchInt16(&bytes, kHeightOffset, patch.height);
    PublishBytes(kCameraChannel, bytes);
  }
  Drain();
  EXPECT_EQ(inbox.stats().rejected(), static_cast<int64_t>(patches.size()));
  EXPECT_EQ(inbox.stats().received, 0);
  EXPECT_EQ(inbox.Find(8000), nullptr);
  // The unpatched frame is still accepted.
  PublishBytes(kCameraChannel, valid);
  Drain();
  EXPECT_EQ(inbox.stats().received, 1);
  ASSERT_NE(inbox.Find(8000), nullptr);
  EXPECT_EQ(inbox.Find(8000)->y.size(), 160u);
}

TEST_F(BusTest, CameraFrameWithNegativeSizeIsCountedMalformed) {
  auto& inbox = bus_.Subscribe<uchile_msgs::camera_frame_t>(kCameraChannel);
  const std::vector<uint8_t> valid = Encode(Frame(8000));
  for (int16_t height : {int16_t{-1}, int16_t{-32768}}) {
    std::vector<uint8_t> bytes = valid;
    PatchInt16(&bytes, kHeightOffset, height);
    PublishBytes(kCameraChannel, bytes);
  }
  std::vector<uint8_t> bytes = valid;
  PatchInt16(&bytes, kWidthOffset, -5);
  PublishBytes(kCameraChannel, bytes);
  Drain();
  EXPECT_EQ(inbox.stats().malformed, 3);
  EXPECT_EQ(inbox.stats().received, 0);
}

TEST_F(BusTest, CameraFrameOfAnotherModelsSizeIsCountedOutOfRange) {
  auto& inbox = bus_.Subscribe<uchile_msgs::camera_frame_t>(
      kCameraChannel, 2, [](const uchile_msgs::camera_frame_t& m) { return CheckCameraFrame(Ers7(), m); });
  bus_.Publish(kCameraChannel, Frame(8000, 176, 144));  // an ERS-210 frame
  Drain();
  EXPECT_EQ(inbox.stats().out_of_range, 1);
  EXPECT_EQ(inbox.Find(8000), nullptr);
}

TEST_F(BusTest, RejectionsAreLoggedNamingChannelAndKind) {
  JointStates();
  const std::vector<uint8_t> bytes = Encode(GoodJointState(8000));
  PublishBytes(kChannel, bytes, 5);
  Drain();
  ASSERT_EQ(log_.size(), 1u);
  EXPECT_TRUE(Contains(log_[0], "malformed"));
  EXPECT_TRUE(Contains(log_[0], kChannel));
}

TEST_F(BusTest, RejectionLogIsRateLimited) {
  JointStates();
  const std::vector<uint8_t> bytes = Encode(GoodJointState(8000));
  for (int i = 0; i < 50; ++i) PublishBytes(kChannel, bytes, 5);
  Drain();
  EXPECT_EQ(bus_.Find(kChannel)->stats().malformed, 50);
  EXPECT_EQ(log_.size(), 3u);
}

TEST_F(BusTest, TotalStatsSumsOverChannels) {
  auto& states = JointStates();
  auto& frames = bus_.Subscribe<uchile_msgs::camera_frame_t>(kCameraChannel);
  bus_.Publish(kChannel, GoodJointState(8000));
  bus_.Publish(kChannel, GoodJointState(8000));
  bus_.Publish(kCameraChannel, Frame(8000));
  const std::vector<uint8_t> bytes = Encode(Frame(16000));
  PublishBytes(kCameraChannel, bytes, 30);
  Drain();
  const ChannelStats total = bus_.TotalStats();
  EXPECT_EQ(total.received, 2);
  EXPECT_EQ(total.duplicates, 1);
  EXPECT_EQ(total.malformed, 1);
  EXPECT_EQ(total.rejected(), 1);
  EXPECT_EQ(states.stats().received + frames.stats().received, 2);
}

// ------------------------------------------------------------------ listener

TEST_F(BusTest, ListenerGetsEveryAcceptedMessageAndNoRejectedOne) {
  std::vector<std::string> processes;
  bus_.Listen<uchile_msgs::tick_ack_t>("blue1/tick_ack", [&](const uchile_msgs::tick_ack_t& ack) {
    processes.push_back(ack.robot + "/" + ack.process);
  });
  uchile_msgs::tick_ack_t ack{};
  ack.utime = 8000;
  ack.robot = "blue1";
  ack.process = "engine";
  bus_.Publish("blue1/tick_ack", ack);
  ack.process = "perceptual";  // same utime: a listener keeps no utimes, so no duplicates
  bus_.Publish("blue1/tick_ack", ack);
  const std::vector<uint8_t> bytes = Encode(ack);
  PublishBytes("blue1/tick_ack", bytes, bytes.size() - 2);
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  PublishBytes("blue1/tick_ack", longer);
  Drain();
  EXPECT_EQ(processes, (std::vector<std::string>{"blue1/engine", "blue1/perceptual"}));
  const ChannelStats& stats = bus_.Find("blue1/tick_ack")->stats();
  EXPECT_EQ(stats.received, 2);
  EXPECT_EQ(stats.malformed, 1);
  EXPECT_EQ(stats.oversized, 1);
  EXPECT_FALSE(bus_.Find("blue1/tick_ack")->Has(8000));
}

// ------------------------------------------------------------ message checks

TEST(MessageChecks, JointStateOfTheModelPasses) {
  EXPECT_EQ(CheckJointState(Ers7(), GoodJointState(8000)), "");
}

TEST(MessageChecks, JointStateWithWrongJointCountIsRejectedSayingSo) {
  auto m = GoodJointState(8000);
  m.num_joints = 15;
  m.position.resize(15);
  const std::string why = CheckJointState(Ers7(), m);
  EXPECT_TRUE(Contains(why, "num_joints"));
  EXPECT_TRUE(Contains(why, "15"));
}

TEST(MessageChecks, JointStateWithWrongRangeCountIsRejected) {
  auto m = GoodJointState(8000);
  m.num_ranges = 1;
  m.range.resize(1);
  EXPECT_TRUE(Contains(CheckJointState(Ers7(), m), "num_ranges"));
}

TEST(MessageChecks, JointStateWithNanEffortIsRejected) {
  auto m = GoodJointState(8000);
  m.effort[17] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(CheckJointState(Ers7(), m), "");
}

TEST(MessageChecks, JointStateMayHaveNanRangesOutOfSensorRange) {
  auto m = GoodJointState(8000);
  m.range[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(CheckJointState(Ers7(), m), "");
}

TEST(MessageChecks, JointCommandWithinLimitsPasses) {
  EXPECT_EQ(CheckJointCommand(Ers7(), GoodCommand()), "");
}

TEST(MessageChecks, JointCommandExactlyAtTheLimitsPasses) {
  auto m = GoodCommand();
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    m.position[i] = static_cast<float>(i % 2 ? Ers7().joints.values[i].max_position
                                             : Ers7().joints.values[i].min_position);
  }
  EXPECT_EQ(CheckJointCommand(Ers7(), m), "");
}

TEST(MessageChecks, JointCommandAboveTheMaximumIsRejectedNamingTheJoint) {
  auto m = GoodCommand();
  m.position[Index(Joint::kHeadTilt)] = 0.2f;  // ERS-7 head tilt max is 0 rad
  const std::string why = CheckJointCommand(Ers7(), m);
  EXPECT_TRUE(Contains(why, "head_tilt"));
  EXPECT_TRUE(Contains(why, "outside the joint limits"));
}

TEST(MessageChecks, JointCommandBelowTheMinimumIsRejectedNamingTheJoint) {
  auto m = GoodCommand();
  m.position[Index(Joint::kTailTilt)] = 0.0f;  // ERS-7 tail tilt min is 5 deg
  EXPECT_TRUE(Contains(CheckJointCommand(Ers7(), m), "tail_tilt"));
}

TEST(MessageChecks, JointCommandWithNanReferenceIsRejected) {
  auto m = GoodCommand();
  m.position[Index(Joint::kHeadPan)] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(Contains(CheckJointCommand(Ers7(), m), "head_pan"));
}

TEST(MessageChecks, JointCommandWithNegativeGainIsRejected) {
  auto m = GoodCommand();
  m.d_gain[Index(Joint::kMouth)] = -0.1f;
  EXPECT_TRUE(Contains(CheckJointCommand(Ers7(), m), "mouth"));
}

TEST(MessageChecks, JointCommandWithInfiniteGainIsRejected) {
  auto m = GoodCommand();
  m.p_gain[Index(Joint::kFrontLeftKnee)] = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(Contains(CheckJointCommand(Ers7(), m), "front_left_knee"));
}

TEST(MessageChecks, JointCommandWithNanLedIsRejected) {
  auto m = GoodCommand();
  m.led[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(CheckJointCommand(Ers7(), m), "");
}

TEST(MessageChecks, JointCommandWithWrongLedCountIsRejected) {
  auto m = GoodCommand();
  m.num_leds = 9;
  m.led.resize(9);
  EXPECT_TRUE(Contains(CheckJointCommand(Ers7(), m), "num_leds"));
}

TEST(MessageChecks, JointCommandWithWrongJointCountIsRejected) {
  auto m = GoodCommand();
  m.num_joints = 19;
  m.position.push_back(0.0f);
  EXPECT_TRUE(Contains(CheckJointCommand(Ers7(), m), "num_joints"));
}

TEST(MessageChecks, CameraFrameOfTheModelsSizePasses) {
  EXPECT_EQ(CheckCameraFrame(Ers7(), Frame(8000)), "");
}

TEST(MessageChecks, CameraFrameOfWrongImageSizeIsRejectedSayingBothSizes) {
  const std::string why = CheckCameraFrame(Ers7(), Frame(8000, 176, 144));
  EXPECT_TRUE(Contains(why, "176x144"));
  EXPECT_TRUE(Contains(why, "208x160"));
  EXPECT_NE(CheckCameraFrame(Ers7(), Frame(8000, 160, 208)), "");  // transposed
}

TEST(MessageChecks, CameraFrameWithNonFinitePoseIsRejected) {
  auto m = Frame(8000);
  m.body_pitch = std::numeric_limits<float>::infinity();
  EXPECT_NE(CheckCameraFrame(Ers7(), m), "");
  m = Frame(8000);
  m.exposure_time = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(CheckCameraFrame(Ers7(), m), "");
}

TEST(MessageChecks, OdometryWithNonFiniteValueIsRejected) {
  uchile_msgs::odometry_t m{};
  EXPECT_EQ(CheckOdometry(m), "");
  m.theta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(CheckOdometry(m), "");
  m = {};
  m.body_height = -std::numeric_limits<float>::infinity();
  EXPECT_NE(CheckOdometry(m), "");
}

TEST(MessageChecks, PerceptsWithNonFiniteAnglesOrNegativeCountsAreRejected) {
  uchile_msgs::vision_percepts_t m{};
  m.objects.resize(1);
  m.num_objects = 1;
  m.line_points.resize(1);
  m.num_line_points = 1;
  EXPECT_EQ(CheckPercepts(m), "");
  auto bad = m;
  bad.objects[0].azimuth = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(CheckPercepts(bad), "");
  bad = m;
  bad.line_points[0].beta = std::numeric_limits<float>::infinity();
  EXPECT_NE(CheckPercepts(bad), "");
  bad = m;
  bad.num_objects = -1;
  EXPECT_NE(CheckPercepts(bad), "");
}

TEST(MessageChecks, LocalizationWithNonFiniteValueIsRejected) {
  uchile_msgs::localization_t m{};
  EXPECT_EQ(CheckLocalization(m), "");
  m.ball_y = std::numeric_limits<double>::infinity();
  EXPECT_NE(CheckLocalization(m), "");
}

TEST(MessageChecks, LocalizationWithNanCovarianceIsRejected) {
  uchile_msgs::localization_t m{};
  m.pose_covariance[1][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(CheckLocalization(m), "");
}

}  // namespace
}  // namespace uchile::platform
