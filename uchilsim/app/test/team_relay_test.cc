// TeamRelay: a team message reaches each teammate (and nobody else) after the
// delay, in the order sent; with loss p, about p of them never arrive, drawn
// from the seed alone.
#include "uchilsim/app/team_relay.h"

#include <gtest/gtest.h>

namespace uchile::sim {
namespace {

constexpr bool kAll[8] = {true, true, true, true, true, true, true, true};

uchile_msgs::team_message_t From(int player, int sequence) {
  uchile_msgs::team_message_t m{};
  m.player = static_cast<std::int8_t>(player);
  m.sequence = sequence;
  return m;
}

TEST(TeamRelay, DeliversToTeammatesOnlyAfterTheDelayInTheOrderSent) {
  TeamRelay relay({0.1, 0.0}, 1);
  relay.Send(0, From(1, 1), 1'000'000, kAll);  // blue1
  relay.Send(0, From(1, 2), 1'008'000, kAll);
  uchile_msgs::team_inbox_t inbox;
  EXPECT_FALSE(relay.Deliver(1, 1'096'000, &inbox)) << "before the delay";
  ASSERT_TRUE(relay.Deliver(1, 1'108'000, &inbox));  // blue2, both due
  ASSERT_EQ(inbox.num_messages, 2);
  EXPECT_EQ(inbox.utime, 1'108'000);
  EXPECT_EQ(inbox.messages[0].sequence, 1);
  EXPECT_EQ(inbox.messages[1].sequence, 2);
  EXPECT_FALSE(relay.Deliver(1, 1'200'000, &inbox)) << "delivered once";
  EXPECT_FALSE(relay.Deliver(0, 2'000'000, &inbox)) << "not to the sender";
  EXPECT_FALSE(relay.Deliver(4, 2'000'000, &inbox)) << "not to the other team";
  EXPECT_TRUE(relay.Deliver(3, 2'000'000, &inbox)) << "blue4 too";
}

TEST(TeamRelay, LosesAboutTheConfiguredShareDeterministically) {
  constexpr bool kTwoOfEach[8] = {true, true, false, false, true, true, false, false};
  auto lost_with = [&](std::uint64_t seed) {
    TeamRelay relay({0.0, 0.3}, seed);
    for (int k = 0; k < 2000; ++k) relay.Send(4, From(1, k), k * 8000, kTwoOfEach);  // red1 to red2
    EXPECT_EQ(relay.sent(), 2000);
    int delivered = 0;
    uchile_msgs::team_inbox_t inbox;
    if (relay.Deliver(5, 2000 * 8000, &inbox)) delivered = inbox.num_messages;
    EXPECT_EQ(delivered + relay.lost(), 2000);
    return relay.lost();
  };
  const auto lost = lost_with(7);
  EXPECT_NEAR(static_cast<double>(lost) / 2000, 0.3, 0.04);
  EXPECT_EQ(lost_with(7), lost) << "the same seed loses the same messages";
  EXPECT_NE(lost_with(8), lost);
}

TEST(TeamRelay, RejectsADelayOrLossOutOfRange) {
  for (const char* text : {"delay: -1\n", "loss: 1.5\n"}) {
    ParamReader reader = ParamReader::FromString(text, "simulator.yaml");
    TeamRelay::Params params;
    EXPECT_THROW(ReadParams(reader, &params), ConfigError) << text;
  }
}

}  // namespace
}  // namespace uchile::sim
