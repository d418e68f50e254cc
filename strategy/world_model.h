#pragma once
// WorldModel: what the strategy state machines (goalie.h, field_player.h) and
// the role rules (roles.h) decide on, gathered by the engine each strategy tick
// from localization, the ball tracker, motion and the team inbox.
//
// Frames and units: W is the team's field frame (+x toward the opponent goal,
// origin at the centre spot, docs/frames.md), metres, radians, seconds.
// Ages are seconds before `time`. Nothing here is read from a clock: the
// caller stamps `time`.

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace uchile::strategy {

/// Roles of report §5.4; the values are team_message_t's ROLE_ constants.
enum class Role : std::int8_t {
  kNone = 0,
  kGoalie = 1,
  kDefender = 2,
  kSupportingAttacker = 3,
  kAttacker = 4,
};
const char* RoleName(Role role);

/// One teammate, as its last team message told it.
struct TeammateInfo {
  int player = 0;                                 ///< 1..4
  Eigen::Vector3d x_W = Eigen::Vector3d::Zero();  ///< [m, m, rad] pose (x, y, theta) in W
  Role role = Role::kNone;
  std::int8_t strategy_state = 0;  ///< its machine's state (GoalieState or FieldPlayerState value)
  bool going_to_ball = false;      ///< its state is "going to ball"
  bool kicked = false;             ///< it reported a kick in a message not seen before this tick
  Eigen::Vector2d p_W_kick_target = Eigen::Vector2d::Zero();  ///< [m] its last kick's target
  Eigen::Vector2d p_W_ball = Eigen::Vector2d::Zero();         ///< [m] its ball estimate
  double ball_age = 1e9;     ///< [s] since it saw the ball itself, when it sent
  double message_age = 1e9;  ///< [s] since its message was sent
};

/// A robot vision saw (report §2.5.1: a jacket region).
struct RobotSighting {
  Eigen::Vector2d p_R = Eigen::Vector2d::Zero();  ///< [m] its nearest jacket point in R, carried by odometry
  double age = 1e9;                                ///< [s] since the frame
};

struct WorldModel {
  double time = 0;                                       ///< [s] of this tick
  int player = 0;                                        ///< own number, 1..4
  Role role = Role::kNone;                               ///< own current role
  Eigen::Vector3d x_W = Eigen::Vector3d::Zero();         ///< [m, m, rad] own pose in W
  Eigen::Vector3d pose_sigma = Eigen::Vector3d::Zero();  ///< [m, m, rad] standard deviations of x_W
  Eigen::Vector2d p_W_ball = Eigen::Vector2d::Zero();    ///< [m] own ball estimate
  Eigen::Vector2d v_W_ball = Eigen::Vector2d::Zero();    ///< [m/s]
  double ball_age = 1e9;   ///< [s] since the robot saw the ball itself
  bool ball_seen = false;  ///< the robot sees the ball in this tick
  /// [m] the ball in R as the robot's own vision tracks it (vision_percepts_t.ball),
  /// carried to this tick by odometry; meaningful when ball_R_age is small.
  Eigen::Vector2d p_R_ball = Eigen::Vector2d::Zero();
  double ball_R_age = 1e9;  ///< [s] since vision's tracker last accepted a ball candidate
  /// [m] the opponent goal's mouth centre in R as vision last saw it, carried
  /// to this tick by odometry: near the goal it is a better aim than the pose.
  Eigen::Vector2d p_R_opponent_goal = Eigen::Vector2d::Zero();
  double opponent_goal_age = 1e9;  ///< [s] since vision saw the opponent goal
  /// The robots (either jacket) vision found in its recent frames, newest first.
  std::vector<RobotSighting> robots;
  bool standing = false;   ///< the body is still: the walk stands, no stride or itinerary under way
  bool kicking = false;    ///< a kick of its own is under way (motion reports it)
  bool kicked = false;     ///< a kick of its own finished in this tick
  Eigen::Vector2d p_W_kick_target = Eigen::Vector2d::Zero();  ///< [m] target of that kick
  std::vector<TeammateInfo> teammates;                        ///< the others, one entry each
};

/// The teammate's ball age now: its age when sent plus the message's age.
inline double TeammateBallAge(const TeammateInfo& t) { return t.ball_age + t.message_age; }

/// A place in W seen from R at pose x_W (x, y, theta), and back.
inline Eigen::Vector2d ToR(const Eigen::Vector3d& x_W, const Eigen::Vector2d& p_W) {
  const double c = std::cos(x_W.z()), s = std::sin(x_W.z());
  const Eigen::Vector2d d = p_W - x_W.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}
inline Eigen::Vector2d ToW(const Eigen::Vector3d& x_W, const Eigen::Vector2d& p_R) {
  const double c = std::cos(x_W.z()), s = std::sin(x_W.z());
  return x_W.head<2>() + Eigen::Vector2d(c * p_R.x() - s * p_R.y(), s * p_R.x() + c * p_R.y());
}

}  // namespace uchile::strategy

namespace uchile::strategy {

/// What a robot knows of the ball, from itself and its teammates.
struct BallKnowledge {
  bool seen = false;               ///< the robot sees it now
  bool known_by_self = false;      ///< own estimate no older than the limit
  bool found_by_teammate = false;  ///< a teammate (fresh message) saw it within the limit
  bool lost = true;                ///< nobody knows where it is
  Eigen::Vector2d p_W_ball =
      Eigen::Vector2d::Zero();  ///< [m] own estimate if known, else the freshest teammate's
};

/// `known_age` [s]: the oldest sighting that still counts as knowing where the
/// ball is; `teammate_timeout` [s]: older messages are ignored.
BallKnowledge AssessBall(const WorldModel& world, double known_age, double teammate_timeout);

}  // namespace uchile::strategy
