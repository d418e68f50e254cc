// The role rules of report §5.4. Frame W: own goal mouth centre (-2.7, 0),
// opponent's (2.7, 0); metres. Player 1 is the goalie, 2..4 field players.
#include "strategy/roles.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "strategy/test/strategy_test_util.h"

namespace uchile::strategy {
namespace {

using testing::TestField;
using R = Role;

TeamPlayer P(int player, R role, double x, double y, bool going = false) {
  TeamPlayer p;
  p.player = player;
  p.role = role;
  p.p_W = {x, y};
  p.going_to_ball = going;
  return p;
}

struct Result {
  std::vector<Role> roles;
  std::vector<RoleChange> changes;
};

Result Assign(const std::vector<TeamPlayer>& team) {
  RoleAssigner assigner(RoleAssigner::Params{}, TestField());
  Result r;
  assigner.Update(team, &r.roles, &r.changes);
  return r;
}

TEST(Roles, FirstAssignmentDefendsNearestOwnGoalAttacksNearestOpponentGoal) {
  const Result r = Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kNone, 1.0, 0),
                           P(3, R::kNone, -1.0, 0), P(4, R::kNone, 0.2, 1.0)});
  EXPECT_EQ(r.roles,
            (std::vector<Role>{R::kGoalie, R::kAttacker, R::kDefender, R::kSupportingAttacker}));
  EXPECT_EQ(r.changes.size(), 3u);
  EXPECT_EQ(r.changes[0].rule, RoleRule::kRepair);
}

TEST(Roles, SettledRolesStayWhenNoRuleHolds) {
  const std::vector<TeamPlayer> team = {P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 1.0, 0),
                                        P(3, R::kDefender, -1.0, 0),
                                        P(4, R::kSupportingAttacker, 0.2, 1.0)};
  const Result r = Assign(team);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(r.roles[1], R::kAttacker);
}

TEST(Roles, SupporterGoingForTheBallNearestTheOpponentGoalBecomesAttacker) {
  Result r =
      Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 0.5, 0), P(3, R::kDefender, -1.0, 0),
              P(4, R::kSupportingAttacker, 1.5, 0.5, /*going=*/true)});
  EXPECT_EQ(r.roles,
            (std::vector<Role>{R::kGoalie, R::kSupportingAttacker, R::kDefender, R::kAttacker}));
  ASSERT_EQ(r.changes.size(), 2u);
  EXPECT_EQ(r.changes[0].rule, RoleRule::kSupporterGoesForBall);
  // Not going, or not the nearest: nothing.
  r = Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 0.5, 0), P(3, R::kDefender, -1.0, 0),
              P(4, R::kSupportingAttacker, 1.5, 0.5, false)});
  EXPECT_TRUE(r.changes.empty());
  r = Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 1.5, 0), P(3, R::kDefender, -1.0, 0),
              P(4, R::kSupportingAttacker, 0.5, 0.5, true)});
  EXPECT_TRUE(r.changes.empty());
}

TEST(Roles, SupporterNearestOwnGoalDefendsAndTheDefenderSupports) {
  const Result r = Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 1.0, 0),
                           P(3, R::kDefender, -0.5, 0), P(4, R::kSupportingAttacker, -1.5, 0.5)});
  EXPECT_EQ(r.roles,
            (std::vector<Role>{R::kGoalie, R::kAttacker, R::kSupportingAttacker, R::kDefender}));
  EXPECT_EQ(r.changes[0].rule, RoleRule::kSupporterNearestOwnGoal);
}

TEST(Roles, AnAttackerNearestOwnGoalDoesNotDefendDirectly) {
  const Result r = Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, -1.8, 0),
                           P(3, R::kDefender, -0.5, 0), P(4, R::kSupportingAttacker, 1.0, 0.5)});
  EXPECT_TRUE(r.changes.empty());
}

TEST(Roles, WithTheSupportingRoleFreeADefenderNoLongerLastSupports) {
  const Result r =
      Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, -1.8, 0), P(3, R::kDefender, -0.5, 0)});
  EXPECT_EQ(r.roles, (std::vector<Role>{R::kGoalie, R::kAttacker, R::kSupportingAttacker}));
  EXPECT_EQ(r.changes[0].rule, RoleRule::kDefenderNoLongerLast);
}

TEST(Roles, HysteresisNeedsALeadOfTheMargin) {
  // The supporter only 5 cm nearer the own goal than the defender: no change.
  const Result r = Assign({P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 1.0, 0),
                           P(3, R::kDefender, -1.0, 0), P(4, R::kSupportingAttacker, -1.05, 0)});
  EXPECT_TRUE(r.changes.empty());
}

TEST(Roles, InactivePlayersKeepTheirRolesAndTakeNoPart) {
  std::vector<TeamPlayer> team = {P(1, R::kGoalie, -2.5, 0), P(2, R::kAttacker, 1.0, 0),
                                  P(3, R::kDefender, -0.5, 0),
                                  P(4, R::kSupportingAttacker, -1.5, 0.5)};
  team[3].active = false;  // without it, the defender is the last player
  const Result r = Assign(team);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(r.roles[3], R::kSupportingAttacker);
}

TEST(Roles, DuplicateRolesAreRepairedAndOnlyTheGoaliePlayerIsGoalie) {
  const Result r = Assign({P(1, R::kAttacker, -2.5, 0), P(2, R::kAttacker, 1.0, 0),
                           P(3, R::kAttacker, -1.0, 0), P(4, R::kGoalie, 0.2, 1.0)});
  EXPECT_EQ(r.roles,
            (std::vector<Role>{R::kGoalie, R::kAttacker, R::kDefender, R::kSupportingAttacker}));
  EXPECT_EQ(r.changes[0].rule, RoleRule::kGoalieFixed);
  EXPECT_EQ(r.changes[0].player, 1);
}

TEST(Roles, ALoneFieldPlayerAttacks) {
  const Result r = Assign({P(1, R::kGoalie, -2.5, 0), P(3, R::kNone, -1.0, 0)});
  EXPECT_EQ(r.roles[1], R::kAttacker);
}

// ---- the rules over a long random sequence of team states ----

TEST(Roles, RulesHoldOverARandomisedSequenceOfTeamStates) {
  std::mt19937 rng(20050405);  // fixed seed: the sequence is the same on every run
  std::uniform_real_distribution<double> step(-0.15, 0.15);
  std::uniform_real_distribution<double> unit(0, 1);
  RoleAssigner assigner(RoleAssigner::Params{}, TestField());
  std::vector<TeamPlayer> team = {P(1, R::kGoalie, -2.5, 0), P(2, R::kNone, 0, 0),
                                  P(3, R::kNone, -1, 1), P(4, R::kNone, 1, -1)};
  const Eigen::Vector2d own_goal(-2.7, 0);
  std::vector<Role> roles;
  std::vector<RoleChange> changes;
  int fired[5] = {0, 0, 0, 0, 0};  // per RoleRule
  for (int k = 0; k < 20000; ++k) {
    // Field players wander; now and then one goes for the ball.
    for (std::size_t i = 1; i < team.size(); ++i) {
      Eigen::Vector2d& p = team[i].p_W;
      p += Eigen::Vector2d(step(rng), step(rng));
      p.x() = std::clamp(p.x(), -2.6, 2.6);
      p.y() = std::clamp(p.y(), -1.7, 1.7);
      team[i].going_to_ball = unit(rng) < 0.3;
    }
    // The field player nearest its own goal by the margin, if there is one.
    int nearest = -1;
    for (std::size_t i = 1; i < team.size(); ++i) {
      bool lead = true;
      for (std::size_t j = 1; j < team.size(); ++j) {
        if (j != i && (team[i].p_W - own_goal).norm() + 0.10 > (team[j].p_W - own_goal).norm())
          lead = false;
      }
      if (lead) nearest = static_cast<int>(i);
    }

    assigner.Update(team, &roles, &changes);

    ASSERT_EQ(roles[0], R::kGoalie) << "step " << k;  // the goalie is fixed
    int goalies = 0;
    for (Role r : roles) goalies += r == R::kGoalie;
    ASSERT_EQ(goalies, 1) << "step " << k;
    std::vector<Role> field(roles.begin() + 1, roles.end());
    std::sort(field.begin(), field.end());
    ASSERT_EQ(field, (std::vector<Role>{R::kDefender, R::kSupportingAttacker, R::kAttacker}))
        << "step " << k;
    bool attacker_rule = false;
    for (const RoleChange& c : changes) {
      fired[static_cast<int>(c.rule)]++;
      attacker_rule = attacker_rule || c.rule == RoleRule::kSupporterGoesForBall;
      if (k == 0) continue;  // the first assignment
      ASSERT_NE(c.rule, RoleRule::kRepair) << "step " << k;
      // Defender <-> attacker only through supporting attacker.
      ASSERT_FALSE(c.from == R::kDefender && c.to == R::kAttacker) << "step " << k;
      ASSERT_FALSE(c.from == R::kAttacker && c.to == R::kDefender) << "step " << k;
    }
    ASSERT_LE(changes.size(), k == 0 ? 3u : 2u);
    // The nearest to its own goal defends when the rules say so: a defender
    // stays one, a supporter becomes one unless it just took the attacker's role.
    if (k > 0 && nearest >= 0) {
      const Role before = team[nearest].role;
      if (before == R::kDefender || (before == R::kSupportingAttacker && !attacker_rule)) {
        ASSERT_EQ(roles[nearest], R::kDefender) << "step " << k;
      }
    }
    for (std::size_t i = 0; i < team.size(); ++i) team[i].role = roles[i];
  }
  // Every rule of the walk fired, many times.
  EXPECT_GT(fired[static_cast<int>(RoleRule::kSupporterGoesForBall)], 100);
  EXPECT_GT(fired[static_cast<int>(RoleRule::kSupporterNearestOwnGoal)], 100);
}

TEST(RolesParams, ShippedFileLoadsAndBadValuesNameFileAndKey) {
  ParamReader reader = ParamReader::FromFile(testing::ShippedConfig("roles.yaml"));
  RoleAssigner::Params p;
  p.goal_distance_margin = 0;
  ReadParams(reader, &p);
  reader.Finish();
  EXPECT_DOUBLE_EQ(p.goal_distance_margin, 0.10);
  try {
    ParamReader r = ParamReader::FromString("goal_distance_margin: -0.1", "roles.yaml");
    ReadParams(r, &p);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("roles.yaml: goal_distance_margin"), std::string::npos);
  }
  try {
    ParamReader r = ParamReader::FromString("goalie_player: 5", "roles.yaml");
    RoleAssigner::Params q;
    ReadParams(r, &q);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("roles.yaml: goalie_player"), std::string::npos);
  }
}

}  // namespace
}  // namespace uchile::strategy
