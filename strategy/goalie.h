#pragma once
// Goalie: the goalie's five-state machine of report §5.5.1 (Figure 12).
//
// Requires: a WorldModel per strategy tick (own pose and ball in W, teammates
//   from the team inbox) and the field (common/field.h) for the goal and the
//   penalty area.
// Provides: the state, the high-level behaviour of §5.3.3 that it runs, with
//   its target, and a trace of state changes (Transition) to read and log.
// Parameters: Goalie::Params, shipped in config/strategy/goalie.yaml.
// Frames: W, +x toward the opponent goal; the own goal mouth centre is
//   (-length/2, 0). Metres, seconds.
// Throws: ReadParams throws ConfigError naming the file and key. Update does
//   not throw.
//
// States and transitions (one per Update at most, checked in this order):
//   searching ball   --ball seen--> defending, ball seen
//                    --ball found--> defending, ball not seen
//   defending, seen  --ball reachable--> going to ball
//                    --ball lost--> searching ball
//                    --ball not seen--> defending, ball not seen   (decision 0009)
//   defending, not s.--ball seen--> defending, ball seen
//                    --ball lost--> searching ball
//   going to ball    --ball kicked--> looking to objective
//                    --ball unreachable (never during a kick)--> defending, seen or not seen
//   looking to obj.  --after short time--> searching ball

#include <cstdint>
#include <vector>

#include "common/config.h"
#include "common/field.h"
#include "strategy/behaviour.h"
#include "strategy/world_model.h"

namespace uchile::strategy {

enum class GoalieState : std::int8_t {
  kSearchingBall = 0,
  kDefendingBallSeen = 1,
  kDefendingBallNotSeen = 2,
  kGoingToBall = 3,
  kLookingToObjective = 4,
};
const char* GoalieStateName(GoalieState state);

class Goalie {
 public:
  struct Params {
    double defend_distance =
        0.70;  ///< [m] from the goal mouth centre on the goal-ball line, ball seen
    double defend_distance_not_seen =
        0.35;                   ///< [m] the same, ball not seen ("nearer the goal"; decision 0009)
    double area_margin = 0.10;  ///< [m] the ball counts as reachable this far outside the area
    double closer_margin =
        0.50;  ///< [m] out of the area: at least this much closer than any other player
    double leave_area_goal_distance =
        1.30;                ///< [m] out of the area: ball at most this far from the goal
    double look_time = 2.0;  ///< [s] looking to objective before searching ("about two seconds")
    double lead_time = 0.5;  ///< [s] defending, ball seen: the line to where the ball will be this much later
    double ball_known_age = 3.0;    ///< [s] a sighting this old still counts as knowing the ball
    double teammate_timeout = 1.0;  ///< [s] older team messages are ignored
  };

  struct Output {
    GoalieState state = GoalieState::kSearchingBall;
    BehaviourCommand command;
  };

  Goalie(const Params& params, const FieldSpec& field);

  /// One strategy tick. Fills `out`; appends to the trace if the state changes.
  void Update(const WorldModel& world, Output* out);

  GoalieState state() const { return state_; }
  /// Every state change so far, oldest first.
  const std::vector<Transition>& trace() const { return trace_; }
  void ClearTrace() { trace_.clear(); }

  /// The condition "ball reachable" of §5.5.1 for this world (exposed for tests).
  bool BallReachable(const WorldModel& world, const BallKnowledge& ball) const;

 private:
  void Enter(GoalieState to, Condition condition, double time);
  Eigen::Vector2d DefendPoint(const Eigen::Vector2d& p_W_ball, double distance) const;

  Params params_;
  Eigen::Vector2d p_W_goal_;  // own goal mouth centre
  double area_depth_ = 0;     // penalty area, from the goal line
  double area_half_width_ = 0;
  GoalieState state_ = GoalieState::kSearchingBall;
  double entered_time_ = 0;
  bool entered_time_set_ = false;
  Eigen::Vector2d p_W_kick_target_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_W_last_ball_ = Eigen::Vector2d::Zero();
  std::vector<Transition> trace_;
};

void ReadParams(ParamReader& reader, Goalie::Params* params);

}  // namespace uchile::strategy
