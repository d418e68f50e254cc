#pragma once
// What a strategy state machine hands on each tick (report §5.3.3: each state
// runs one high-level behaviour), and the trace of its state changes.
//
// Frames: W (docs/frames.md), metres, seconds.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace uchile::strategy {

/// The high-level behaviours of report §5.3.3.
enum class HighLevelBehaviour : std::int8_t {
  kGoToBallAndKick,   ///< "High-Level Go to Ball and Kick"
  kLookKickTarget,    ///< "Look Kick Target"
  kPositionInField,   ///< "Position in the Field"
  kGoaliePosition,    ///< "Goalie Position"
  kFieldSearchBall,   ///< "Field Search Ball"
  kGoalieSearchBall,  ///< "Goalie Search Ball"
};
const char* BehaviourName(HighLevelBehaviour behaviour);

/// The behaviour to run and where.
struct BehaviourCommand {
  HighLevelBehaviour behaviour = HighLevelBehaviour::kFieldSearchBall;
  bool has_target = false;
  /// [m] in W: the walk target (defend point, middle of the goal, ball) or,
  /// for kLookKickTarget, the place to look at.
  Eigen::Vector2d p_W_target = Eigen::Vector2d::Zero();
  /// [m] in W: where kGoToBallAndKick kicks to; zero otherwise.
  Eigen::Vector2d p_W_kick_target = Eigen::Vector2d::Zero();
  /// [m] kGoToBallAndKick with a teammate closer to the ball playing it: come
  /// this far behind the ball on its way to the target and line up no kick
  /// (take the rebound); 0: play it.
  double hold_off = 0;
  /// The robot should help its localization (report §5.1.2: its pose
  /// uncertainty is too high and it is not kicking).
  bool localize = false;
};

/// The conditions of report §5.5.1 and §5.5.2 that fire transitions.
enum class Condition : std::int8_t {
  kBallLost,         ///< nobody in the team knows where the ball is
  kBallFound,        ///< a teammate sees the ball
  kBallKicked,       ///< a kick just ended (own; for field players anyone's)
  kBallSeen,         ///< the robot itself sees the ball
  kBallNotSeen,      ///< the robot no longer sees it, a teammate still knows (decision 0009)
  kAfterShortTime,   ///< the state's time is up
  kBallReachable,    ///< goalie: in or next to the area, or clearly closest near the goal
  kBallUnreachable,  ///< goalie: the previous one is false and no kick is under way
  kCanGoToBall,      ///< field player: clearly closest, or closest and nobody else goes
  kAnotherPlayerGoesToBall,  ///< field player: the previous one is false and no kick is under way
  kBallStillNear,    ///< field player looking to the objective: it sees the ball still near (the kick was stopped)
};
const char* ConditionName(Condition condition);

/// One state change: at `time`, from `from` to `to` because `condition` held.
/// `from`/`to` are the machine's state values.
struct Transition {
  double time = 0;  ///< [s]
  std::int8_t from = 0;
  std::int8_t to = 0;
  Condition condition = Condition::kBallLost;
};

}  // namespace uchile::strategy
