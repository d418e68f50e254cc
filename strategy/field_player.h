#pragma once
// FieldPlayer: the field players' four-state machine of report §5.5.2
// (Figure 13). Attackers, supporting attackers and defenders share it (§5.4);
// the role changes only where "Position in the Field" places the robot.
//
// Requires: a WorldModel per strategy tick.
// Provides: the state, the high-level behaviour of §5.3.3 that it runs, with
//   its target, whether to help localization (§5.1.2), and a trace of state
//   changes (Transition) to read and log.
// Parameters: FieldPlayer::Params, shipped in config/strategy/field_player.yaml.
// Frames: W, +x toward the opponent goal; metres, radians, seconds.
// Throws: ReadParams throws ConfigError naming the file and key. Update does
//   not throw.
//
// States and transitions (one per Update at most, checked in this order):
//   searching ball  --ball kicked--> looking to objective
//                   --can go to ball--> going to ball
//                   --ball seen--> positioning
//                   --ball found--> positioning
//   positioning     --ball kicked--> looking to objective
//                   --can go to ball--> going to ball
//                   --ball lost--> searching ball
//   going to ball   --ball kicked--> looking to objective
//                   --another player goes to ball (a closer one goes, or one is
//                     clearly closer, or the ball is in the own penalty area and
//                     the goalie plays it; never during a kick)--> positioning
//   looking to obj. --after short time--> searching ball
// "Ball kicked" is anyone's kick, the goalie's too (§5.5.2).

#include <cstdint>
#include <vector>

#include "common/config.h"
#include "common/field.h"
#include "strategy/behaviour.h"
#include "strategy/world_model.h"

namespace uchile::strategy {

enum class FieldPlayerState : std::int8_t {
  kSearchingBall = 0,
  kPositioning = 1,
  kGoingToBall = 2,
  kLookingToObjective = 3,
};
const char* FieldPlayerStateName(FieldPlayerState state);

class FieldPlayer {
 public:
  struct Params {
    double closer_margin =
        0.50;  ///< [m] this much closer than the next field player: go regardless
    double going_margin =
        0.20;  ///< [m] a teammate going too must be this much closer to stop this one (no dithering)
    int press_players = 1;        ///< field players at the ball at once, the closest ones (1: the report's one at a time)
    double press_distance = 1.0;  ///< [m] ... the others only this near it
    double press_distance_ahead = 0.0;  ///< [m] ... or this near in the opponent half (not the defender)
    bool press_defender = false;  ///< the defender presses too (else it keeps its line)
    double press_hold_off = 0;  ///< [m] pressing with a closer teammate going: this far behind the ball, no kick (0: kick too)
    bool leave_area_to_goalie = false;  ///< a ball in the own penalty area is the goalie's (while it plays)
    double angle_weight =
        0.20;  ///< [m/rad] cost of the ball's bearing in the distance measure (§5.1.2)
    double look_time = 2.0;  ///< [s] looking to objective before searching ("about two seconds")
    double still_near_time = 0.5;      ///< [s] looking this long, a fresh own sighting (0.2 s) ...
    double still_near_distance = 0.5;  ///< [m] ... of the ball this near ends the look
    double ball_known_age = 3.0;    ///< [s] a sighting this old still counts as knowing the ball
    double teammate_timeout = 1.0;  ///< [s] older team messages are ignored
    double localize_sigma =
        0.30;  ///< [m] own position standard deviation above which to help localization
  };

  struct Output {
    FieldPlayerState state = FieldPlayerState::kSearchingBall;
    BehaviourCommand command;
  };

  FieldPlayer(const Params& params, const FieldSpec& field);

  void Update(const WorldModel& world, Output* out);

  FieldPlayerState state() const { return state_; }
  const std::vector<Transition>& trace() const { return trace_; }
  void ClearTrace() { trace_.clear(); }

  /// The condition "can go to ball" of §5.5.2 (exposed for tests); with
  /// press_players > 1, also one of that many closest within press_distance.
  bool CanGoToBall(const WorldModel& world, const BallKnowledge& ball) const;
  /// While going to the ball: false ("another player goes to ball") when a
  /// closer field player goes too, or one is clearly (closer_margin) closer,
  /// unless it presses (as above).
  bool KeepsGoingToBall(const WorldModel& world, const BallKnowledge& ball) const;
  /// The distance measure of §5.1.2 from pose x_W (x, y, theta) to the ball:
  /// |ball - p| + angle_weight |bearing of the ball from the heading|.
  double BallCost(const Eigen::Vector3d& x_W, const Eigen::Vector2d& p_W_ball) const;

 private:
  void Enter(FieldPlayerState to, Condition condition, double time);
  /// Field teammates whose cost to the ball is less than `own` by more than `margin`.
  int CloserTeammates(const WorldModel& world, const Eigen::Vector2d& p_W_ball, double own, double margin) const;
  bool Presses(const WorldModel& world, const BallKnowledge& ball, double own, double margin) const;
  /// A field teammate going to the ball is closer to it by going_margin: this
  /// one only presses.
  bool CloserTeammateGoes(const WorldModel& world, const BallKnowledge& ball) const;
  /// The ball is in the own penalty area, by the robot's estimate or by the
  /// goalie's fresh sighting, and a goalie with a fresh message is there to
  /// play it (leave_area_to_goalie).
  bool GoaliesBall(const WorldModel& world, const BallKnowledge& ball) const;

  Params params_;
  Eigen::Vector2d p_W_opponent_goal_;
  double own_goal_line_x_;   ///< [m] in W
  double area_depth_;        ///< [m] of the penalty area, from the goal line
  double area_half_width_;   ///< [m]
  FieldPlayerState state_ = FieldPlayerState::kSearchingBall;
  double entered_time_ = 0;
  bool entered_time_set_ = false;
  Eigen::Vector2d p_W_kick_target_ = Eigen::Vector2d::Zero();
  std::vector<Transition> trace_;
};

void ReadParams(ParamReader& reader, FieldPlayer::Params* params);

}  // namespace uchile::strategy
