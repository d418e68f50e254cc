// Player (strategy/player.h): the game controller's phases, the kick-off, the
// penalties, roles and the baseline mode; and TeamView (strategy/team_view.h):
// the team messages as the strategy sees them.
#include "strategy/player.h"

#include <gtest/gtest.h>

#include <cmath>

#include "strategy/team_view.h"
#include "strategy/test/strategy_test_util.h"

namespace uchile::strategy {
namespace {

using motion::HeadRequest;
using motion::MotionRequest;
using Phase = GameInfo::Phase;

FieldSpec Field() { return FieldSpec::Load(std::string(UCHILE_SOURCE_ROOT) + "/models/field/field_2005.yaml"); }

std::vector<KickOption> Kicks() { return {{0.0, {0.20, 0.0}, 1.7}}; }

Player::Models Shipped() {
  const ConfigPath path(std::string(UCHILE_SOURCE_ROOT) + "/config", "blue2", "");
  return LoadPlayerModels(path, nullptr);
}

WorldModel World(double time, double x, double y, double theta) {
  WorldModel w;
  w.time = time;
  w.x_W = Eigen::Vector3d(x, y, theta);
  w.pose_sigma = Eigen::Vector3d(0.05, 0.05, 0.05);
  return w;
}

void SeeBall(WorldModel* w, const Eigen::Vector2d& p_W) {
  const double c = std::cos(w->x_W.z()), s = std::sin(w->x_W.z());
  const Eigen::Vector2d d = p_W - w->x_W.head<2>();
  w->p_W_ball = p_W;
  w->ball_age = 0;
  w->ball_seen = true;
  w->p_R_ball = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  w->ball_R_age = 0;
}

bool Walks(const MotionRequest& r) { return r.body == MotionRequest::Body::kWalk; }
bool Stands(const MotionRequest& r) { return r.body == MotionRequest::Body::kStand; }

TEST(PlayerTest, InitialAndFinishedStandStillLookingAhead) {
  for (const Phase phase : {Phase::kInitial, Phase::kFinished}) {
    Player player(Shipped(), Field(), Kicks(), 2);
    Player::Output out;
    WorldModel w = World(1.0, -1.0, 0.5, 0.0);
    SeeBall(&w, {0.0, 0.0});
    player.Update(w, {phase, true, false}, TeamFrame{}, &out);
    EXPECT_TRUE(Stands(out.request));
    EXPECT_EQ(out.request.head.kind, HeadRequest::Kind::kAngles);
  }
}

TEST(PlayerTest, ReadyWalksToTheReadyPoseOfItsKickOffSide) {
  const Player::Models models = Shipped();
  for (const bool our_kickoff : {true, false}) {
    Player player(models, Field(), Kicks(), 2);
    Player::Output out;
    const Eigen::Vector3d pose = our_kickoff ? models.player.ready_kicking[1] : models.player.ready_other[1];
    // Far away: it walks toward the pose.
    WorldModel w = World(1.0, -2.0, 1.2, 0.0);
    player.Update(w, {Phase::kReady, our_kickoff, false}, TeamFrame{}, &out);
    ASSERT_TRUE(Walks(out.request));
    const Eigen::Vector2d to_pose = pose.head<2>() - w.x_W.head<2>();
    const Eigen::Vector2d v(out.request.walk.forward, out.request.walk.left);  // facing +x: R = W
    EXPECT_GT(v.normalized().dot(to_pose.normalized()), 0.8);
    EXPECT_NE(out.request.head.kind, HeadRequest::Kind::kAngles);  // it looks for landmarks
    // There: it stands.
    Player there(models, Field(), Kicks(), 2);
    there.Update(World(1.0, pose.x(), pose.y(), pose.z()), {Phase::kReady, our_kickoff, false}, TeamFrame{}, &out);
    EXPECT_TRUE(Stands(out.request));
  }
}

TEST(PlayerTest, SetStandsStillLookingAtTheCentreSpot) {
  Player player(Shipped(), Field(), Kicks(), 3);
  Player::Output out;
  player.Update(World(1.0, -1.0, 1.0, 0.0), {Phase::kSet, false, false}, TeamFrame{}, &out);
  EXPECT_TRUE(Stands(out.request));
  ASSERT_EQ(out.request.head.kind, HeadRequest::Kind::kLookAt);
  EXPECT_NEAR(out.request.head.target_R.x(), 1.0, 1e-9);  // the centre spot seen from (-1, 1) facing +x
  EXPECT_NEAR(out.request.head.target_R.y(), -1.0, 1e-9);
}

TEST(PlayerTest, APenalisedPlayerStandsStill) {
  Player player(Shipped(), Field(), Kicks(), 2);
  Player::Output out;
  WorldModel w = World(5.0, -0.5, 0.0, 0.0);
  SeeBall(&w, {0.3, 0.0});
  player.Update(w, {Phase::kPlaying, true, /*penalised=*/true}, TeamFrame{}, &out);
  EXPECT_TRUE(Stands(out.request));
  player.Update(w, {Phase::kPlaying, true, false}, TeamFrame{}, &out);  // back: it plays
  EXPECT_TRUE(out.going_to_ball);
  EXPECT_FALSE(Stands(out.request));
}

TEST(PlayerTest, PlayingTheGoalieIsTheGoalieAndAFieldPlayerGetsAFieldRole) {
  Player goalie(Shipped(), Field(), Kicks(), 1), field(Shipped(), Field(), Kicks(), 2);
  Player::Output out;
  WorldModel w = World(5.0, -2.3, 0.0, 0.0);
  SeeBall(&w, {0.5, 0.5});
  goalie.Update(w, {Phase::kPlaying, true, false}, TeamFrame{}, &out);
  EXPECT_EQ(out.role, Role::kGoalie);
  EXPECT_EQ(out.behaviour, HighLevelBehaviour::kGoaliePosition);
  w.x_W = Eigen::Vector3d(-0.5, 0.0, 0.0);
  SeeBall(&w, {0.5, 0.5});
  field.Update(w, {Phase::kPlaying, true, false}, TeamFrame{}, &out);
  EXPECT_TRUE(out.role == Role::kAttacker || out.role == Role::kDefender || out.role == Role::kSupportingAttacker);
  EXPECT_EQ(out.behaviour, HighLevelBehaviour::kGoToBallAndKick);  // alone, it goes
}

TEST(PlayerTest, AfterTheOtherTeamsKickOffFieldPlayersWaitOutsideTheCircle) {
  const Player::Models models = Shipped();
  Player player(models, Field(), Kicks(), 2);
  Player::Output out;
  WorldModel w = World(0.0, -0.8, 0.0, 0.0);
  SeeBall(&w, {0.0, 0.0});
  player.Update(w, {Phase::kPlaying, /*our_kickoff=*/false, false}, TeamFrame{}, &out);
  EXPECT_EQ(out.behaviour, HighLevelBehaviour::kPositionInField);
  w.time = models.player.kickoff_wait + 0.1;  // time up: it goes
  player.Update(w, {Phase::kPlaying, false, false}, TeamFrame{}, &out);
  EXPECT_EQ(out.behaviour, HighLevelBehaviour::kGoToBallAndKick);
  Player moved(models, Field(), Kicks(), 2);  // the ball played: it goes at once
  w.time = 1.0;
  SeeBall(&w, {0.3, 0.0});
  moved.Update(w, {Phase::kPlaying, false, false}, TeamFrame{}, &out);
  EXPECT_EQ(out.behaviour, HighLevelBehaviour::kGoToBallAndKick);
}

TEST(PlayerTest, TheBaselineEveryoneChasesTheBallWithoutRoles) {
  Player::Models models = Shipped();
  models.player.mode = Player::Mode::kBaseline;
  for (int number = 1; number <= 4; ++number) {
    Player player(models, Field(), Kicks(), number);
    Player::Output out;
    WorldModel w = World(5.0, -1.0, 0.0, 0.0);
    w.teammates.push_back(testing::Teammate(number == 1 ? 2 : 1, Role::kNone, 0.2, 0.0));  // nearer the ball
    SeeBall(&w, {0.5, 0.0});
    player.Update(w, {Phase::kPlaying, true, false}, TeamFrame{}, &out);
    EXPECT_EQ(out.role, Role::kNone);
    EXPECT_EQ(out.behaviour, HighLevelBehaviour::kGoToBallAndKick) << "player " << number;
    EXPECT_TRUE(out.going_to_ball);
    WorldModel lost = World(5.0, -1.0, 0.0, 0.0);  // nobody knows the ball: it searches
    player.Update(lost, {Phase::kPlaying, true, false}, TeamFrame{}, &out);
    EXPECT_EQ(out.behaviour, HighLevelBehaviour::kFieldSearchBall);
  }
}

TEST(PlayerTest, AFinishedKickIsCountedWithItsTarget) {
  Player player(Shipped(), Field(), Kicks(), 2);
  Player::Output out;
  WorldModel w = World(5.0, -0.5, 0.0, 0.0);
  SeeBall(&w, {-0.3, 0.0});
  player.Update(w, {Phase::kPlaying, true, false}, TeamFrame{}, &out);
  EXPECT_EQ(out.kicks, 0);
  w.kicked = true;
  player.Update(w, {Phase::kPlaying, true, false}, TeamFrame{}, &out);
  EXPECT_EQ(out.kicks, 1);
  EXPECT_NEAR(out.p_W_kick_target.x(), 2.7, 1e-9);  // the opponent goal
}

TEST(PlayerTest, ParametersReadStrictly) {
  auto message = [](const char* yaml) {
    try {
      ParamReader r = ParamReader::FromString(yaml, "strategy.yaml");
      Player::Params p;
      ReadParams(r, &p);
      r.Finish();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("mode: chaos").find("strategy.yaml: mode"), std::string::npos);
  EXPECT_NE(message("ready_kicking: {player2: [1, 2]}").find("ready_kicking.player2"), std::string::npos);
  EXPECT_NE(message("kickoff_wait: -1").find("kickoff_wait"), std::string::npos);
  EXPECT_NE(message("kick_off_wait: 3").find("kick_off_wait"), std::string::npos);  // unknown key
  EXPECT_EQ(message("mode: baseline"), "");
}

uchile_msgs::team_message_t Message(int team, int player, int sequence, double time, int kicks) {
  uchile_msgs::team_message_t m{};
  m.utime = static_cast<int64_t>(time * 1e6);
  m.team = static_cast<int8_t>(team);
  m.player = static_cast<int8_t>(player);
  m.sequence = sequence;
  m.x = 0.5 * player;
  m.role = uchile_msgs::team_message_t::ROLE_ATTACKER;
  m.strategy_state = static_cast<int8_t>(FieldPlayerState::kGoingToBall);
  m.kicks = static_cast<int16_t>(kicks);
  return m;
}

TEST(TeamViewTest, KeepsEachTeammatesNewestMessageAndSeesEachKickOnce) {
  TeamView view(uchile_msgs::team_message_t::TEAM_BLUE, 2);
  uchile_msgs::team_inbox_t inbox{};
  inbox.messages = {Message(0, 3, 5, 1.0, 0), Message(0, 2, 9, 1.0, 0) /* its own */,
                    Message(1, 3, 7, 1.0, 0) /* the other team's */};
  inbox.num_messages = static_cast<int16_t>(inbox.messages.size());
  view.Receive(inbox);
  std::vector<TeammateInfo> mates;
  view.Fill(1.5, &mates);
  ASSERT_EQ(mates.size(), 1u);
  EXPECT_EQ(mates[0].player, 3);
  EXPECT_NEAR(mates[0].message_age, 0.5, 1e-9);
  EXPECT_TRUE(mates[0].going_to_ball);
  EXPECT_FALSE(mates[0].kicked);

  inbox.messages = {Message(0, 3, 7, 2.0, 1), Message(0, 3, 6, 1.8, 1) /* late, older */};
  inbox.num_messages = 2;
  view.Receive(inbox);
  view.Fill(2.1, &mates);
  ASSERT_EQ(mates.size(), 1u);
  EXPECT_TRUE(mates[0].kicked);  // one kick more than before
  EXPECT_NEAR(mates[0].message_age, 0.1, 1e-9);
  view.Fill(2.2, &mates);
  EXPECT_FALSE(mates[0].kicked);  // once
}

TEST(TeamViewTest, TheMessageSentCarriesPoseBallRoleStateAndKicks) {
  uchile_msgs::localization_t belief{};
  belief.x = -1.0;
  belief.ball_x = 0.4;
  belief.ball_last_seen_utime = 9'500'000;
  Player::Output strategy;
  strategy.role = Role::kDefender;
  strategy.strategy_state = 1;
  strategy.kicks = 4;
  strategy.p_W_kick_target = Eigen::Vector2d(2.7, 0);
  uchile_msgs::team_message_t m{};
  FillTeamMessage(0, 4, 12, 10.0, belief, strategy, &m);
  EXPECT_EQ(m.player, 4);
  EXPECT_EQ(m.sequence, 12);
  EXPECT_DOUBLE_EQ(m.x, -1.0);
  EXPECT_DOUBLE_EQ(m.ball_x, 0.4);
  EXPECT_NEAR(m.ball_age, 0.5, 1e-9);
  EXPECT_EQ(m.role, static_cast<int8_t>(Role::kDefender));  // the ROLE_ values
  EXPECT_EQ(m.strategy_state, 1);
  EXPECT_EQ(m.kicks, 4);
  EXPECT_DOUBLE_EQ(m.kick_target_x, 2.7);
}

}  // namespace
}  // namespace uchile::strategy
