#pragma once
// RoleAssigner: the role rules of report §5.4 (Figure 11), as a deterministic
// function from the team's state to each player's next role. Every robot runs
// it on its own view of the team (its pose and its teammates' messages).
//
// Requires: every player's pose in W, current role and whether it is going to
//   the ball; whether the player takes part (its messages are fresh, it is not
//   penalised).
// Provides: each player's next role and the rule that changed it.
// Parameters: RoleAssigner::Params, shipped in config/strategy/roles.yaml.
// Frames: W, +x toward the opponent goal; own goal mouth centre
//   (-length/2, 0), opponent's (+length/2, 0). Metres.
// Throws: ReadParams throws ConfigError naming the file and key. Update does
//   not throw.
//
// The goalie is fixed: player `goalie_player` is always the goalie and nobody
// else ever is (a field player claiming the role is repaired). The rules for
// the field players change roles by exchanging two, or by a move into a role
// nobody holds, so no two field players ever share a role (decision 0009):
//   1. supporting attacker -> attacker, when it goes for the ball while being
//      the nearest to the opponent goal; the attacker, whose role the other
//      player took, becomes supporting attacker.
//   2. (if 1 did not fire) supporting attacker -> defender, when it is the
//      nearest to its own goal; the defender, no longer the last player,
//      becomes supporting attacker. With nobody in the supporting role, a
//      defender that is no longer the last becomes supporting attacker.
//   Defender <-> attacker never happens directly. At most one rule per Update.
//   Repair: if the field players' roles are not distinct field roles (start
//   of play, a player returned), they are assigned afresh: the nearest to the
//   own goal defends, the nearest of the rest to the opponent goal attacks,
//   the rest support (kRepair).
// "Nearest" compares distances to the goal mouth centre and needs a lead of
// `goal_distance_margin` over every other field player (hysteresis).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "common/config.h"
#include "common/field.h"
#include "strategy/world_model.h"

namespace uchile::strategy {

struct TeamPlayer {
  int player = 0;                                 ///< 1..4
  bool active = true;                             ///< takes part in the role rules
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m] position in W
  Role role = Role::kNone;                        ///< current role
  bool going_to_ball = false;                     ///< its state is "going to ball"
};

enum class RoleRule : std::int8_t {
  kSupporterGoesForBall,     ///< rule 1: supporting attacker -> attacker (attacker -> supporting
                             ///< attacker)
  kSupporterNearestOwnGoal,  ///< rule 2: supporting attacker -> defender (defender -> supporting
                             ///< attacker)
  kDefenderNoLongerLast,  ///< rule 2 with the supporting role free: defender -> supporting attacker
  kRepair,                ///< roles assigned afresh
  kGoalieFixed,           ///< the goalie player is set to goalie
};
const char* RoleRuleName(RoleRule rule);

struct RoleChange {
  int player = 0;
  Role from = Role::kNone;
  Role to = Role::kNone;
  RoleRule rule = RoleRule::kRepair;
};

class RoleAssigner {
 public:
  struct Params {
    double goal_distance_margin =
        0.10;               ///< [m] lead needed to count as nearer a goal than the others
    int goalie_player = 1;  ///< the player number of the goalie (fixed)
  };

  RoleAssigner(const Params& params, const FieldSpec& field);

  /// The next role of each player of `team` (same order) into `roles`; the
  /// changes made go into `changes` (cleared first). Inactive field players
  /// keep their roles and take no part; the goalie is always the goalie.
  void Update(const std::vector<TeamPlayer>& team, std::vector<Role>* roles,
              std::vector<RoleChange>* changes) const;

 private:
  Params params_;
  Eigen::Vector2d p_W_own_goal_;
  Eigen::Vector2d p_W_opponent_goal_;
};

void ReadParams(ParamReader& reader, RoleAssigner::Params* params);

}  // namespace uchile::strategy
