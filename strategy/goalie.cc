#include "strategy/goalie.h"

#include <cmath>
#include <limits>

#include "strategy/params_check.h"

namespace uchile::strategy {

const char* GoalieStateName(GoalieState state) {
  switch (state) {
    case GoalieState::kSearchingBall:
      return "searching the ball";
    case GoalieState::kDefendingBallSeen:
      return "defending goal, ball seen";
    case GoalieState::kDefendingBallNotSeen:
      return "defending goal, ball not seen";
    case GoalieState::kGoingToBall:
      return "going to ball";
    case GoalieState::kLookingToObjective:
      return "looking to objective";
  }
  return "?";
}

Goalie::Goalie(const Params& params, const FieldSpec& field)
    : params_(params),
      p_W_goal_(-field.length / 2, 0),
      area_depth_(field.penalty_area_depth),
      area_half_width_(field.penalty_area_width / 2) {
  trace_.reserve(64);
}

void Goalie::Enter(GoalieState to, Condition condition, double time) {
  trace_.push_back(
      {time, static_cast<std::int8_t>(state_), static_cast<std::int8_t>(to), condition});
  state_ = to;
  entered_time_ = time;
}

bool Goalie::BallReachable(const WorldModel& world, const BallKnowledge& ball) const {
  // Only what the goalie sees itself counts (§5.5.1: "if the goalie sees the ball").
  if (!ball.seen) return false;
  const Eigen::Vector2d& p = world.p_W_ball;
  // First way: in the penalty area or within area_margin of it. The area
  // runs from the goal line (x = p_W_goal_.x) area_depth_ into the field.
  const double m = params_.area_margin;
  const bool near_area = p.x() >= p_W_goal_.x() - m && p.x() <= p_W_goal_.x() + area_depth_ + m &&
                         std::abs(p.y()) <= area_half_width_ + m;
  if (near_area) return true;
  // Second way: out of the area, but near the goal and clearly the closest.
  if ((p - p_W_goal_).norm() > params_.leave_area_goal_distance) return false;
  const double own = (p - world.x_W.head<2>()).norm();
  double others = std::numeric_limits<double>::infinity();
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age > params_.teammate_timeout) continue;
    others = std::min(others, (p - t.x_W.head<2>()).norm());
  }
  return own + params_.closer_margin <= others;
}

Eigen::Vector2d Goalie::DefendPoint(const Eigen::Vector2d& p_W_ball, double distance) const {
  const Eigen::Vector2d d = p_W_ball - p_W_goal_;
  const double n = d.norm();
  // A ball on the goal mouth centre gives no line: stand straight out.
  const Eigen::Vector2d u = n > 1e-6 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(1, 0);
  return p_W_goal_ + distance * u;
}

void Goalie::Update(const WorldModel& world, Output* out) {
  if (!entered_time_set_) {
    entered_time_ = world.time;
    entered_time_set_ = true;
  }
  const BallKnowledge ball = AssessBall(world, params_.ball_known_age, params_.teammate_timeout);
  if (!ball.lost) p_W_last_ball_ = ball.p_W_ball;

  switch (state_) {
    case GoalieState::kSearchingBall:
      if (ball.seen) {
        Enter(GoalieState::kDefendingBallSeen, Condition::kBallSeen, world.time);
      } else if (ball.found_by_teammate) {
        Enter(GoalieState::kDefendingBallNotSeen, Condition::kBallFound, world.time);
      }
      break;
    case GoalieState::kDefendingBallSeen:
      if (BallReachable(world, ball)) {
        Enter(GoalieState::kGoingToBall, Condition::kBallReachable, world.time);
      } else if (ball.lost) {
        Enter(GoalieState::kSearchingBall, Condition::kBallLost, world.time);
      } else if (!ball.seen) {
        Enter(GoalieState::kDefendingBallNotSeen, Condition::kBallNotSeen, world.time);
      }
      break;
    case GoalieState::kDefendingBallNotSeen:
      if (ball.seen) {
        Enter(GoalieState::kDefendingBallSeen, Condition::kBallSeen, world.time);
      } else if (ball.lost) {
        Enter(GoalieState::kSearchingBall, Condition::kBallLost, world.time);
      }
      break;
    case GoalieState::kGoingToBall:
      if (world.kicked) {
        p_W_kick_target_ = world.p_W_kick_target;
        Enter(GoalieState::kLookingToObjective, Condition::kBallKicked, world.time);
      } else if (!world.kicking && !BallReachable(world, ball)) {
        // "Ball unreachable" cannot interrupt a kick under way.
        Enter(ball.seen ? GoalieState::kDefendingBallSeen : GoalieState::kDefendingBallNotSeen,
              Condition::kBallUnreachable, world.time);
      }
      break;
    case GoalieState::kLookingToObjective:
      if (world.time - entered_time_ >= params_.look_time) {
        Enter(GoalieState::kSearchingBall, Condition::kAfterShortTime, world.time);
      }
      break;
  }

  out->state = state_;
  BehaviourCommand& c = out->command;
  c = BehaviourCommand{};
  c.has_target = true;
  switch (state_) {
    case GoalieState::kSearchingBall:
      c.behaviour = HighLevelBehaviour::kGoalieSearchBall;
      c.p_W_target = p_W_goal_;  // the middle of the goal
      break;
    case GoalieState::kDefendingBallSeen:
      c.behaviour = HighLevelBehaviour::kGoaliePosition;
      // Where the ball will be a moment on: the goalie walks slower than a ball rolls.
      c.p_W_target = DefendPoint(world.p_W_ball + params_.lead_time * world.v_W_ball, params_.defend_distance);
      break;
    case GoalieState::kDefendingBallNotSeen:
      c.behaviour = HighLevelBehaviour::kGoaliePosition;
      c.p_W_target = DefendPoint(p_W_last_ball_, params_.defend_distance_not_seen);
      break;
    case GoalieState::kGoingToBall:
      c.behaviour = HighLevelBehaviour::kGoToBallAndKick;
      c.p_W_target = world.p_W_ball;
      // "Aims directly ahead of where the ball is": straight along +x of W,
      // to the opponent goal line (decision 0009).
      c.p_W_kick_target = Eigen::Vector2d(-p_W_goal_.x(), world.p_W_ball.y());
      break;
    case GoalieState::kLookingToObjective:
      c.behaviour = HighLevelBehaviour::kLookKickTarget;
      c.p_W_target = p_W_kick_target_;
      break;
  }
}

void ReadParams(ParamReader& reader, Goalie::Params* params) {
  ReadInRange(reader, "defend_distance", 0.0, 2.0, "m", &params->defend_distance);
  ReadInRange(reader, "defend_distance_not_seen", 0.0, 2.0, "m", &params->defend_distance_not_seen);
  if (params->defend_distance_not_seen > params->defend_distance) {
    throw ConfigError(
        reader.Where("defend_distance_not_seen") +
        ": expected no more than defend_distance (the goalie stands nearer the goal)");
  }
  ReadInRange(reader, "area_margin", 0.0, 1.0, "m", &params->area_margin);
  ReadInRange(reader, "closer_margin", 0.0, 3.0, "m", &params->closer_margin);
  ReadInRange(reader, "leave_area_goal_distance", 0.0, 5.4, "m", &params->leave_area_goal_distance);
  ReadInRange(reader, "look_time", 0.0, 30.0, "s", &params->look_time);
  ReadInRange(reader, "lead_time", 0.0, 5.0, "s", &params->lead_time);
  ReadInRange(reader, "ball_known_age", 0.0, 60.0, "s", &params->ball_known_age);
  ReadInRange(reader, "teammate_timeout", 0.0, 60.0, "s", &params->teammate_timeout);
}

}  // namespace uchile::strategy
