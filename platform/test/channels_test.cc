// Unit tests of platform/channels.h: channel names and robot names.
#include "platform/channels.h"

#include <gtest/gtest.h>

#include "common/config.h"

#include <string>

namespace uchile::platform {
namespace {

TEST(RobotChannels, NamesEveryChannelUnderTheRobot) {
  const RobotChannels channels("blue1");
  EXPECT_EQ(channels.robot, "blue1");
  EXPECT_EQ(channels.tick, "blue1/tick");
  EXPECT_EQ(channels.tick_ack, "blue1/tick_ack");
  EXPECT_EQ(channels.camera, "blue1/camera");
  EXPECT_EQ(channels.joint_state, "blue1/joint_state");
  EXPECT_EQ(channels.joint_command, "blue1/joint_command");
  EXPECT_EQ(channels.odometry, "blue1/odometry");
  EXPECT_EQ(channels.percepts, "blue1/percepts");
  EXPECT_EQ(channels.localization, "blue1/localization");
  EXPECT_EQ(channels.team_out, "blue1/team_out");
  EXPECT_EQ(channels.team_in, "blue1/team_in");
}

TEST(RobotChannels, DifferentRobotsGetDifferentChannels) {
  const RobotChannels blue("blue2");
  const RobotChannels red("red2");
  EXPECT_EQ(red.camera, "red2/camera");
  EXPECT_NE(blue.camera, red.camera);
  EXPECT_NE(blue.joint_command, red.joint_command);
}

TEST(RobotChannels, GlobalChannelsAreNotUnderARobot) {
  for (std::string_view channel :
       {kClockChannel, kHelloChannel, kGameStateChannel, kGroundTruthChannel}) {
    EXPECT_FALSE(channel.empty());
    EXPECT_EQ(channel.find('/'), std::string_view::npos) << channel;
  }
  EXPECT_EQ(kClockChannel, "clock");
  EXPECT_EQ(kHelloChannel, "clock_hello");
  EXPECT_EQ(kGameStateChannel, "game_state");
  EXPECT_EQ(kGroundTruthChannel, "ground_truth");
}

TEST(RobotBusUrl, AddsOnePlusTheRobotIndexToThePortKeepingGroupAndOptions) {
  EXPECT_EQ(RobotBusUrl("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152", 0),
            "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=2097152");
  EXPECT_EQ(RobotBusUrl("udpm://239.255.76.67:7667?ttl=0", 7), "udpm://239.255.76.67:7675?ttl=0");
  EXPECT_EQ(RobotBusUrl("udpm://239.1.2.3:9000", 3), "udpm://239.1.2.3:9004");
}

TEST(RobotBusUrl, RejectsWhatHasNoPortToDeriveFrom) {
  for (const char* url : {"file:///tmp/x.lcm", "udpm://239.1.2.3", "udpm://239.1.2.3?ttl=0", "udpm://239.1.2.3:x",
                          "udpm://239.1.2.3:65535", "memq://"}) {
    EXPECT_THROW(RobotBusUrl(url, 0), ConfigError) << url;
  }
  EXPECT_THROW(RobotBusUrl("udpm://239.1.2.3:7667", -1), ConfigError);
}

TEST(CheckRobotName, AcceptsEveryPlayerOfBothTeams) {
  for (const char* team : {"blue", "red"}) {
    for (char player = '1'; player <= '4'; ++player) {
      const std::string name = std::string(team) + player;
      EXPECT_EQ(CheckRobotName(name), "") << name;
    }
  }
}

TEST(CheckRobotName, RejectsOtherNamesSayingWhatIsExpected) {
  for (const char* name : {"", "blue", "red", "blue0", "blue5", "red0", "red9", "blue10", "blue11",
                           "green1", "Blue1", "RED1", "blue1 ", " blue1", "blue-1", "1blue",
                           "redblue1", "bluered1", "blue1/camera", "re1", "bluex"}) {
    const std::string why = CheckRobotName(name);
    EXPECT_NE(why, "") << "'" << name << "'";
    EXPECT_NE(why.find("blue1..blue4 or red1..red4"), std::string::npos) << why;
    EXPECT_NE(why.find("'" + std::string(name) + "'"), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace uchile::platform
