#pragma once
// Player: one robot's whole strategy (report §5), one call per strategy tick in
// the engine process. It obeys the game controller's phases, assigns roles
// (§5.4), runs the role's state machine (§5.5) and turns the state's high-level
// behaviour (§5.3) into the motion request.
//
//   Initial, Finished   stand still, head ahead
//   Ready               walk to the team's ready pose (kicking or other team),
//                       looking at landmarks on the way
//   Set                 stand still, look at the ball
//   Playing             play; a penalised robot stands still; after the other
//                       team's kick-off the field players wait outside the centre
//                       circle until the ball moves or `kickoff_wait` passes
//
// Modes: `team` (the report's strategy), `baseline` (every player, the
// goalie too, chases the ball and kicks it at the opponent goal, no roles:
// the opponent matches are measured against) and `script` (no strategy: the
// engine plays motion_script.yaml, for tests and demos).
//
// Requires: the WorldModel (role is the Player's own, it fills it in), the
//   game (GameInfo), the team's frame. Provides: the motion request and what
//   the team message carries (role, state, going to ball, kicks, kick target),
//   the traces of state and role changes.
// Parameters: Player::Params in config/defaults/strategy.yaml; the machines'
//   and behaviours' in goalie.yaml, field_player.yaml, roles.yaml, behaviours.yaml
//   (all on the layered config path, so a scenario or a team can change them).
// Frames: W; metres, radians, seconds.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/field.h"
#include "motion/motion_engine.h"
#include "strategy/behaviours.h"
#include "strategy/field_player.h"
#include "strategy/goalie.h"
#include "strategy/roles.h"
#include "strategy/world_model.h"

namespace uchile::strategy {

/// What the game controller says, as one robot needs it.
struct GameInfo {
  /// The values of game_state_t's PHASE_ constants.
  enum class Phase : std::int8_t { kInitial = 0, kReady = 1, kSet = 2, kPlaying = 3, kFinished = 4 };
  Phase phase = Phase::kPlaying;  ///< a robot with no game controller plays
  bool our_kickoff = true;        ///< the robot's team kicks off (next, or did last)
  bool penalised = false;         ///< the robot itself is penalised (off the field)
};

class Player {
 public:
  enum class Mode : std::int8_t { kTeam, kBaseline, kScript };

  struct Params {
    Mode mode = Mode::kTeam;
    /// Ready poses in W (x, y, theta) for players 1..4.
    std::array<Eigen::Vector3d, 4> ready_kicking{Eigen::Vector3d(-2.3, 0, 0), Eigen::Vector3d(-0.35, 0, 0),
                                                 Eigen::Vector3d(-0.7, 0.9, 0), Eigen::Vector3d(-1.4, -0.6, 0)};
    std::array<Eigen::Vector3d, 4> ready_other{Eigen::Vector3d(-2.3, 0, 0), Eigen::Vector3d(-0.8, 0, 0),
                                               Eigen::Vector3d(-1.2, 0.8, 0), Eigen::Vector3d(-1.4, -0.6, 0)};
    double kickoff_wait = 10.0;       ///< [s] the other team's kick-off: the field players wait this long
    double kickoff_ball_moved = 0.1;  ///< [m] ... or until the ball is this far from the centre spot
  };

  struct Models {  // every parameter set the player is made of
    Params player;
    Goalie::Params goalie;
    FieldPlayer::Params field_player;
    RoleAssigner::Params roles;
    Behaviours::Params behaviours;
  };

  struct Output {
    motion::MotionRequest request;
    Role role = Role::kNone;
    std::int8_t strategy_state = 0;  ///< the machine's state (GoalieState / FieldPlayerState value)
    bool going_to_ball = false;
    HighLevelBehaviour behaviour = HighLevelBehaviour::kFieldSearchBall;  ///< while playing
    std::int16_t kicks = 0;          ///< kicks finished so far
    Eigen::Vector2d p_W_kick_target = Eigen::Vector2d::Zero();  ///< of the last kick
  };

  Player(const Models& models, const FieldSpec& field, std::vector<KickOption> kicks, int player);

  /// One strategy tick.
  void Update(WorldModel world, const GameInfo& game, const TeamFrame& frame, Output* out);

  /// Lines for the robot's log since the last call ("12.345 s goalie: searching
  /// ball -> defending goal, ball seen (ball seen)"), state and role changes.
  std::vector<std::string> TakeTrace();

  const Behaviours& behaviours() const { return behaviours_; }
  Role role() const { return role_; }
  bool goalie() const { return player_ == models_.roles.goalie_player; }

 private:
  void Play(WorldModel& world, const GameInfo& game, const TeamFrame& frame, Output* out);
  void Baseline(const WorldModel& world, const TeamFrame& frame, Output* out);
  void AssignRole(const WorldModel& world);

  Models models_;
  FieldSpec field_;
  int player_;
  Behaviours behaviours_;
  Goalie goalie_;
  FieldPlayer field_player_;
  RoleAssigner roles_;
  Role role_ = Role::kNone;
  GameInfo::Phase phase_ = GameInfo::Phase::kInitial;
  double phase_since_ = 0;
  bool phase_known_ = false;
  std::int16_t kicks_ = 0;
  Behaviours::Activity activity_ = Behaviours::Activity::kStanding;
  Eigen::Vector2d p_W_kick_target_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_W_aim_ = Eigen::Vector2d::Zero();  // the kick target being played for
  std::vector<std::string> trace_;
  std::vector<TeamPlayer> team_;  // reused
  std::vector<Role> next_roles_;
  std::vector<RoleChange> role_changes_;
};

void ReadParams(ParamReader& reader, Player::Params* params);
/// Reads all of a player's parameter sets along `path` (module names strategy,
/// goalie, field_player, roles, behaviours), recording where each came from.
Player::Models LoadPlayerModels(const ConfigPath& path, std::vector<ParamOrigin>* origins);

}  // namespace uchile::strategy
