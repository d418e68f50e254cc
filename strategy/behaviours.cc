#include "strategy/behaviours.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "strategy/low_level.h"
#include "strategy/params_check.h"

namespace uchile::strategy {

namespace {

using motion::MotionRequest;

double Wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }
double Clamp(double v, double limit) { return std::clamp(v, -limit, limit); }
double Heading(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }

Eigen::Matrix2d Rotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}
Eigen::Vector2d Unit(const Eigen::Vector2d& d, const Eigen::Vector2d& fallback) {
  const double n = d.norm();
  return n > 1e-9 ? Eigen::Vector2d(d / n) : fallback;
}

constexpr double kBallKnownAge = 3.0;  // [s] as the state machines' ball_known_age (decision 0009)

}  // namespace

std::vector<KickOption> KickOptions(const motion::ItineraryLibrary& library) {
  std::vector<KickOption> kicks;
  for (const motion::Itinerary& it : library.all()) {
    if (it.kind == motion::Itinerary::Kind::kKick && it.kick) {
      kicks.push_back({it.kick->direction, it.kick->ball_R, it.kick->distance});
    }
  }
  return kicks;
}

const char* Behaviours::ActivityName(Activity activity) {
  switch (activity) {
    case Activity::kStanding: return "standing";
    case Activity::kWalking: return "walking to an objective";
    case Activity::kArrived: return "at the objective";
    case Activity::kApproaching: return "approaching the ball";
    case Activity::kLiningUp: return "lining the kick up";
    case Activity::kSettling: return "stopping to check the kick";
    case Activity::kAiming: return "looking at the target before the kick";
    case Activity::kKicking: return "kicking";
    case Activity::kPushing: return "pushing the ball";
    case Activity::kSearchTurning: return "turning to search";
    case Activity::kSearchWalking: return "walking to search";
  }
  return "?";
}

Behaviours::Behaviours(const Params& params, const FieldSpec& field, std::vector<KickOption> kicks)
    : params_(params), field_(field), kicks_(std::move(kicks)),
      arrive_distance_(params.arrive_distance), leave_distance_(params.leave_distance) {
  path_.reserve(static_cast<std::size_t>(params_.path_steps) + 1);
}

void Behaviours::Reset() {
  arrived_ = false;
  stage_ = Stage::kApproach;
  kick_ = nullptr;
  saw_kicking_ = false;
  search_phase_ = 0;
  started_ = false;
}

// ---- fields ---------------------------------------------------------------

void Behaviours::AddBorders(PotentialField* f, bool run_on) const {
  // Positioning, each line runs on beyond the corners: near the end of a line
  // its force points along it, to the end, and two lines ending at a corner
  // would hold a robot there (decision 0009). Going to the ball or a place,
  // the field's own lines: the ball draws the robot out of a corner.
  const double x = field_.length / 2, y = field_.width / 2, w = params_.border_weight;
  const double e = run_on ? params_.border_extension : 0.0;
  f->segments.push_back({{-x - e, -y}, {x + e, -y}, w});
  f->segments.push_back({{-x - e, y}, {x + e, y}, w});
  f->segments.push_back({{-x, -y - e}, {-x, y + e}, w});
  f->segments.push_back({{x, -y - e}, {x, y + e}, w});
}

void Behaviours::AddTeammates(const WorldModel& world, PotentialField* f) const {
  for (const TeammateInfo& t : world.teammates) {
    if (t.message_age < 1.0) f->points.push_back({t.x_W.head<2>(), params_.teammate_weight, params_.teammate_reach});
  }
}

void Behaviours::AddOwnArea(PotentialField* f) const {
  const double x = -field_.length / 2, h = field_.penalty_area_width / 2;
  f->rectangles.push_back({{x, -h}, {x + field_.penalty_area_depth, h}, params_.area_weight});
}

PotentialField Behaviours::ObjectiveField(const WorldModel& world, const Eigen::Vector2d& p_W_objective) const {
  PotentialField f;
  AddBorders(&f, false);
  AddTeammates(world, &f);
  f.points.push_back({p_W_objective, params_.goal_weight});
  return f;
}

PotentialField Behaviours::GoalieField(const WorldModel&, const Eigen::Vector2d& p_W_objective) const {
  // §5.3.3 "Goalie Position": a strong attractive point and the field border.
  PotentialField f;
  AddBorders(&f, false);
  f.points.push_back({p_W_objective, params_.goal_weight});
  return f;
}

PotentialField Behaviours::PositioningField(const WorldModel& world, Role role,
                                            const Eigen::Vector2d& p_W_ball) const {
  // §5.3.3 "Position in the Field" and Figure 14: away from the border, the
  // teammates and the own area; toward the ball and the role's positioning object.
  PotentialField f;
  AddBorders(&f, true);
  AddTeammates(world, &f);
  AddOwnArea(&f);
  f.points.push_back({p_W_ball, params_.ball_weight});
  const Eigen::Vector2d own_goal(-field_.length / 2, 0), opponent_goal(field_.length / 2, 0);
  switch (role) {
    case Role::kDefender: {  // the defensive line: between the own goal and the ball, out of the area
      const Eigen::Vector2d u = Unit(p_W_ball - own_goal, {1, 0});
      const double out_of_area = field_.penalty_area_depth + params_.area_clearance;
      const double length = std::max(out_of_area + 0.05, params_.defender_line_fraction * (p_W_ball - own_goal).norm());
      // The line pulls as a whole (its weight per metre spread over it): a
      // ball near the goal makes it short, not weak.
      const double weight = params_.position_object_weight / std::max(length - out_of_area, 0.2);
      f.segments.push_back({own_goal + out_of_area * u, own_goal + length * u, weight});
      break;
    }
    case Role::kSupportingAttacker: {  // the player balancer: behind the ball, on the other wing
      const double side = p_W_ball.y() >= 0 ? -1.0 : 1.0;
      const Eigen::Vector2d p(std::clamp(p_W_ball.x() - params_.support_behind, -field_.length / 2 + 1.0,
                                         field_.length / 2 - 0.5),
                              side * params_.support_side);
      f.points.push_back({p, params_.position_object_weight});
      break;
    }
    case Role::kAttacker: {  // ball-goal alignment: behind the ball on its line to the goal
      const Eigen::Vector2d u = Unit(opponent_goal - p_W_ball, {1, 0});
      f.segments.push_back({p_W_ball - 0.2 * u, p_W_ball - params_.attacker_line_length * u,
                            params_.position_object_weight});
      break;
    }
    default:
      break;
  }
  return f;
}

PotentialField Behaviours::ApproachField(const WorldModel& world, const Eigen::Vector2d& p_W_ball,
                                         const Eigen::Vector2d& p_W_target, bool avoid_area, double behind) const {
  // Figure 15: the place behind the ball, on its line to the target, attracts,
  // and so does the line behind the ball that aligns the approach; the line
  // from the ball to the target and the ball itself repel (the robot goes
  // round the ball, not through it); the border and the own area repel. A
  // robot on the target's side of the ball is drawn round it by one more
  // attractive point beside the ball, on the robot's side.
  PotentialField f;
  AddBorders(&f, false);
  AddTeammates(world, &f);
  if (avoid_area) AddOwnArea(&f);
  const Eigen::Vector2d u = Unit(p_W_target - p_W_ball, {1, 0}), n(-u.y(), u.x());
  const double b = behind;
  // The place behind the ball stays on the field (a ball at a line is played from inside).
  const Eigen::Vector2d inside(field_.length / 2 - params_.line_clearance, field_.width / 2 - params_.line_clearance);
  const Eigen::Vector2d place = (p_W_ball - b * u).cwiseMax(-inside).cwiseMin(inside);
  f.points.push_back({place, params_.goal_weight});
  f.points.push_back({p_W_ball, params_.approach_ball_weight});
  // The line behind keeps its length (approach_line_length - approach_distance) from the place on.
  const double line_end = params_.approach_line_length + (b - params_.approach_distance);
  f.segments.push_back({p_W_ball - b * u, p_W_ball - line_end * u, params_.approach_line_weight});
  f.segments.push_back({p_W_ball + 0.10 * u, p_W_ball + params_.approach_block_length * u,
                        params_.approach_block_weight});
  const Eigen::Vector2d from_ball = world.x_W.head<2>() - p_W_ball;
  if (from_ball.dot(u) > -0.5 * b) {
    const double side = from_ball.dot(n) >= 0 ? 1.0 : -1.0;
    f.points.push_back({p_W_ball - b * u + side * params_.approach_detour * n, params_.approach_detour_weight});
  }
  return f;
}

Eigen::Vector2d Behaviours::Destination(const PotentialField& field, const Eigen::Vector2d& start) const {
  field.Path(start, params_.path_step, params_.path_steps, &path_);
  const std::size_t n = std::min<std::size_t>(8, path_.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = path_.size() - n; i < path_.size(); ++i) mean += path_[i];
  return mean / static_cast<double>(n);
}

void Behaviours::KeepIn(const WorldModel& world, bool field_player, MotionRequest* out) const {
  if (out->body != MotionRequest::Body::kWalk) return;
  const Eigen::Matrix2d R_W = Rotation(world.x_W.z());
  Eigen::Vector2d v_W = R_W * Eigen::Vector2d(out->walk.forward, out->walk.left);
  const Eigen::Vector2d p = world.x_W.head<2>();
  // The lines: nothing further out beyond line_keep_in inside them.
  const Eigen::Vector2d inside(field_.length / 2 - params_.line_keep_in, field_.width / 2 - params_.line_keep_in);
  for (int i = 0; i < 2; ++i) {
    if (std::abs(p[i]) > inside[i] && v_W[i] * p[i] > 0) v_W[i] = 0;
  }
  // The own area (at -x in W), grown by area_keep_out: no deeper; inside it
  // proper (a penalty is near), out the nearer way.
  if (field_player) {
    const double front = -field_.length / 2 + field_.penalty_area_depth;
    const double side = field_.penalty_area_width / 2;
    // The penalty is judged on the true pose, the margin on the estimate: an
    // uncertain robot keeps farther out (decision 0009).
    const double m = std::clamp(params_.area_keep_out + params_.area_keep_out_sigma * world.pose_sigma.head<2>().norm(),
                                params_.area_keep_out, std::max(params_.area_keep_out, params_.area_keep_out_max));
    const double out_front = front + m - p.x(), out_side = side + m - std::abs(p.y());
    if (out_front > 0 && out_side > 0) {
      const bool by_front = out_front < out_side;
      const Eigen::Vector2d exit = by_front ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, p.y() >= 0 ? 1 : -1);
      const double deeper = -v_W.dot(exit);
      if (deeper > 0) v_W += deeper * exit;
      if ((by_front ? out_front : out_side) > m) v_W += params_.align_max_speed * exit;
    }
  }
  const Eigen::Vector2d v_R = R_W.transpose() * v_W;
  out->walk.forward = v_R.x();
  out->walk.left = v_R.y();
}

// ---- complex behaviours (§5.3.2) -------------------------------------------

bool Behaviours::GoToObjective(const WorldModel& world, const PotentialField& field,
                               const Eigen::Vector2d& p_W_face, MotionRequest* out) {
  const Eigen::Vector2d start = world.x_W.head<2>();
  // A line repels on both sides: a path that got out would go on out. Plans stay on the field.
  const Eigen::Vector2d inside(field_.length / 2 - params_.line_clearance, field_.width / 2 - params_.line_clearance);
  const auto on_field = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(p.cwiseMax(-inside).cwiseMin(inside)); };
  const Eigen::Vector2d destination = on_field(Destination(field, start));  // fills path_
  destination_ = destination;
  has_destination_ = true;
  const double to_go = (destination - start).norm();
  arrived_ = to_go < (arrived_ ? leave_distance_ : arrive_distance_);
  // Head for the path a lookahead on (it bends round what repels).
  Eigen::Vector2d aim = destination;
  if (to_go > params_.lookahead) {
    for (const Eigen::Vector2d& p : path_) {
      if ((p - start).norm() >= params_.lookahead) {
        aim = on_field(p);
        break;
      }
    }
  }
  const double face = to_go > params_.face_travel_distance ? Heading(aim - start) : Heading(p_W_face - start);
  const double turn_error = Wrap(face - world.x_W.z());
  const double turn = Clamp(params_.turn_gain * turn_error, params_.max_turn);
  if (arrived_) {
    if (std::abs(turn_error) < 0.15) {
      low_level::StandStill(out);
    } else {
      low_level::Walk({0, 0, turn}, out);
    }
    activity_ = Activity::kArrived;
    return true;
  }
  const double speed = std::min(params_.position_gain * to_go, params_.max_forward);
  Eigen::Vector2d v_R = Rotation(-world.x_W.z()) * Unit(aim - start, {1, 0}) * speed;
  // One scale for both axes keeps the direction.
  const double over = std::max({1.0, v_R.x() / params_.max_forward, -v_R.x() / params_.max_forward,
                                std::abs(v_R.y()) / params_.max_left});
  v_R /= over;
  if (std::abs(turn_error) > 1.0) v_R *= 0.5;  // turn first, mostly
  low_level::Walk({v_R.x(), v_R.y(), turn}, out);
  activity_ = Activity::kWalking;
  return false;
}

void Behaviours::BallTracking(const WorldModel& world, MotionRequest* out) const {
  const double r = field_.ball_radius;
  if (world.ball_R_age < params_.vision_ball_age) {
    low_level::LookAt({world.p_R_ball.x(), world.p_R_ball.y(), r}, out, params_.tracking_head_speed);
    return;
  }
  bool known = world.ball_age < kBallKnownAge;
  for (const TeammateInfo& t : world.teammates) known = known || TeammateBallAge(t) < kBallKnownAge;
  if (known) {
    const Eigen::Vector2d p_R = ToR(world.x_W, world.p_W_ball);
    low_level::LookAt({p_R.x(), p_R.y(), r}, out);
  } else {
    low_level::MoveHead({0.0, 0.0, 0.0}, out);  // straight ahead until someone finds it
  }
}

void Behaviours::LocalizationHelp(const WorldModel& world, const TeamFrame& frame, MotionRequest* out) const {
  if (world.pose_sigma.head<2>().norm() > params_.lost_sigma) {
    low_level::Ellipse(out);  // too lost to know where a landmark is: search for them
    return;
  }
  double best = 1.4;  // [rad] a landmark farther round than this is out of the head's reach
  Eigen::Vector3d target;
  bool found = false;
  for (int l = static_cast<int>(Landmark::kBeaconPinkOverYellow); l <= static_cast<int>(Landmark::kGoalSkyblue); ++l) {
    const bool goal = l >= static_cast<int>(Landmark::kGoalYellow);
    const Eigen::Vector2d p_W = frame.Map(LandmarkPosition(field_, static_cast<Landmark>(l)));
    const Eigen::Vector2d p_R = ToR(world.x_W, p_W);
    const double bearing = std::abs(Heading(p_R));
    if (bearing < best) {
      best = bearing;
      const double z = goal ? field_.goal_height / 2 : field_.beacon_white_height + field_.beacon_band_height;
      target = Eigen::Vector3d(p_R.x(), p_R.y(), z);
      found = true;
    }
  }
  if (found) {
    low_level::LookAt(target, out);
  } else {
    low_level::Ellipse(out);
  }
}

Eigen::Vector2d Behaviours::GoalAim(const Eigen::Vector2d& ball, const Eigen::Vector2d& mouth,
                                    const Eigen::Vector2d& into) const {
  // A kick at the opponent goal aims at its back, not at its mouth, and the
  // nearer the ball is to the goal line, the more at the back straight behind
  // the ball: a ball at the line is played into the goal, not across the
  // mouth toward its middle.
  const Eigen::Vector2d along(-into.y(), into.x());
  const double out = (mouth - ball).dot(into);  // [m] the ball before the goal line
  const double straight = std::clamp(1.0 - out / params_.goal_straight_distance, 0.0, 1.0);
  const double reach = std::max(0.0, field_.goal_width / 2 - params_.goal_margin);
  const double lateral = straight * std::clamp((ball - mouth).dot(along), -reach, reach);
  return mouth + field_.goal_depth / 2 * into + lateral * along;
}

bool Behaviours::RobotNear(const WorldModel& world, const Eigen::Vector2d& ball_R, double distance) const {
  for (const RobotSighting& r : world.robots) {
    if (r.age > params_.robot_sight_age) break;  // newest first
    if ((r.p_R - ball_R).norm() < distance) return true;
  }
  return false;
}

bool Behaviours::RobotInKickPath(const WorldModel& world, const Eigen::Vector2d& ball_R, double direction,
                                 double length) const {
  const Eigen::Vector2d way(std::cos(direction), std::sin(direction));
  for (const RobotSighting& r : world.robots) {
    if (r.age > params_.robot_sight_age) break;  // newest first
    const Eigen::Vector2d d = r.p_R - ball_R;
    const double along = d.dot(way), across = std::abs(way.x() * d.y() - way.y() * d.x());
    if (along > 0 && along < length && across < params_.robot_path_width) return true;
  }
  return false;
}

double Behaviours::DetourSide(const WorldModel& world, const Eigen::Vector2d& ball_R, double way) {
  // A robot vision sees on the ball's way (the other team comes to the ball
  // from there): kick past it, to the side that is free and nearer the
  // robot's heading, and keep to that side for a while.
  const double now = world.time;
  if (params_.detour_angle > 0 && RobotInKickPath(world, ball_R, way, params_.detour_length)) {
    if (now >= detour_until_) {
      // The side nearer the robot's heading (the forward kick's way, 0 in R) first.
      const double a = params_.detour_angle;
      const double nearer = std::abs(Wrap(way + a)) < std::abs(Wrap(way - a)) ? 1.0 : -1.0;
      detour_side_ = 0;
      for (const double side : {nearer, -nearer}) {
        if (!RobotInKickPath(world, ball_R, way + side * a, params_.detour_length)) {
          detour_side_ = side;
          break;
        }
      }
    }
    if (detour_side_ != 0) detour_until_ = now + params_.detour_time;
  }
  return now < detour_until_ ? detour_side_ : 0.0;
}

void Behaviours::GoToBallAndKick(const WorldModel& world, const Eigen::Vector2d& p_W_kick_target, bool avoid_area,
                                 MotionRequest* out, double hold_off) {
  const double now = world.time;
  const bool at_goal = (p_W_kick_target - Eigen::Vector2d(field_.length / 2, 0)).norm() < 1e-6;
  // Vision's ball, carried by odometry, stays better than the pose's for a
  // while (the heading is the least sure part of the pose near the ball);
  // only a fresh sighting is lined up on.
  const bool fresh = world.ball_R_age < params_.vision_ball_age;
  const bool recent = world.ball_R_age < params_.ball_memory;
  const Eigen::Vector2d ball_R = recent ? world.p_R_ball : ToR(world.x_W, world.p_W_ball);
  const Eigen::Vector2d ball_W = recent ? ToW(world.x_W, world.p_R_ball) : world.p_W_ball;
  const Eigen::Vector2d p_W_target =
      at_goal ? GoalAim(ball_W, {field_.length / 2, 0}, {1, 0}) : p_W_kick_target;
  const Eigen::Vector2d u = Unit(p_W_target - ball_W, {1, 0});
  const double distance = ball_R.norm();
  const Eigen::Vector2d robot_to_ball = ball_W - world.x_W.head<2>();
  const double behind = std::acos(std::clamp(Unit(robot_to_ball, u).dot(u), -1.0, 1.0));
  // Pushing the ball on: walking into it, facing the target, the ball before the chest.
  const double target_heading = Heading(p_W_target - ball_W);
  const bool pushable = std::abs(Wrap(target_heading - world.x_W.z())) < params_.push_cone &&
                        std::abs(ball_R.y()) < params_.push_width && ball_R.x() > 0 && ball_R.x() < 0.35;
  auto enter = [&](Stage s) {
    stage_ = s;
    stage_since_ = now;
    saw_kicking_ = false;
  };
  auto kick = [&] {
    enter(Stage::kKick);
    kick_ball_W_ = ball_W;
    // Armed now: the field player's "ball kicked" may end this behaviour
    // before the kick's stage does.
    checking_kick_ = true;
    kick_end_time_ = now;
    low_level::Kick(kick_->direction, out);
    activity_ = Activity::kKicking;
  };

  // A kick that left the ball where it was hit a robot on the far side: the
  // next kicks go sideways, out of the press (vision does not see every robot).
  // Judged blocked_check_time after the kick, or before it is lined up again.
  // With no robot seen near the ball the kick missed it (its lunge slipped):
  // the ball is walked on instead for as long.
  if (checking_kick_ && fresh && stage_ != Stage::kKick &&
      (now - kick_end_time_ > params_.blocked_check_time || stage_ != Stage::kApproach)) {
    checking_kick_ = false;
    if ((ball_W - kick_ball_W_).norm() < params_.blocked_distance) {
      (RobotNear(world, ball_R, params_.miss_distance) ? blocked_until_ : missed_until_) = now + params_.blocked_time;
    }
  }
  const bool blocked = now < blocked_until_;
  if (now < missed_until_ && pushable && stage_ != Stage::kKick && stage_ != Stage::kPush) enter(Stage::kPush);
  // Holding off, a teammate plays the ball: two lining up on it block each
  // other (decision 0009). A kick under way goes on.
  if (hold_off > 0 && stage_ != Stage::kKick && stage_ != Stage::kApproach) enter(Stage::kApproach);

  switch (stage_) {
    case Stage::kKick:
      saw_kicking_ = saw_kicking_ || world.kicking;
      if (world.kicked || (saw_kicking_ && !world.kicking) || now - stage_since_ > 3.0) {
        kick_end_time_ = now;
        enter(Stage::kApproach);
      }
      break;
    case Stage::kPush:
      if (now - stage_since_ > params_.push_time || !pushable) enter(Stage::kApproach);
      break;
    case Stage::kAim:
    case Stage::kSettle:
    case Stage::kLineUp:
      if (distance > params_.near_distance + 0.15 && stage_ != Stage::kAim) {
        enter(Stage::kApproach);
      } else if (now - stage_since_ > params_.align_timeout) {
        enter(Stage::kPush);
      }
      break;
    case Stage::kApproach: {
      // Behind the ball a forward kick is lined up; beside it a side kick, there
      // and then, without walking round the ball first (§5.3.1 "Kick": the kick
      // chosen to approach the ball with).
      const bool beside = std::abs(behind - std::numbers::pi / 2) < params_.side_cone &&
                          std::any_of(kicks_.begin(), kicks_.end(), [&](const KickOption& k) {
                            return std::abs(k.direction) >= params_.side_kick_angle;
                          });
      if (hold_off <= 0 && distance < params_.near_distance && (behind < params_.align_cone || beside)) {
        enter(Stage::kLineUp);
      }
      break;
    }
  }

  switch (stage_) {
    case Stage::kApproach: {
      const PotentialField f =
          ApproachField(world, ball_W, p_W_target, avoid_area, hold_off > 0 ? hold_off : params_.approach_distance);
      GoToObjective(world, f, ball_W, out);
      BallTracking(world, out);
      activity_ = Activity::kApproaching;
      return;
    }
    case Stage::kKick:
      low_level::Kick(kick_ ? kick_->direction : 0.0, out);
      BallTracking(world, out);
      activity_ = Activity::kKicking;
      return;
    case Stage::kPush: {
      // Walk into the ball, facing the target, the ball kept in front of the chest.
      const double turn_error = Wrap(target_heading - world.x_W.z());
      low_level::Walk({params_.push_speed, Clamp(params_.align_gain * ball_R.y(), params_.align_max_speed),
                       Clamp(params_.turn_gain * turn_error, 1.0)},
                      out);
      BallTracking(world, out);
      activity_ = Activity::kPushing;
      return;
    }
    case Stage::kLineUp:
    case Stage::kSettle:
    case Stage::kAim:
      break;
  }

  // Lining up (§5.3.1 "Kick": the best kick to bring the ball to the objective):
  // the kick that needs the least turn, its ball point onto vision's ball.
  // At the opponent goal, aim where vision sees it, when it does: near the
  // goal the pose's heading is the least sure of all (goals give azimuths only).
  // (The goal's axis in R comes from the pose's heading: over the goal's
  // depth its error hardly moves the aim.)
  const Eigen::Vector2d target_R =
      at_goal && world.opponent_goal_age < params_.goal_sight_age
          ? GoalAim(ball_R, world.p_R_opponent_goal, Rotation(-world.x_W.z()) * Eigen::Vector2d(1, 0))
          : ToR(world.x_W, p_W_target);
  const double to_target_way = Heading(target_R - ball_R);  // the way the ball must go, in R
  const double detour_side = DetourSide(world, ball_R, to_target_way);
  const bool detouring = detour_side != 0;
  const double wanted = to_target_way + detour_side * params_.detour_angle;
  // Closed: after a blocked kick every kick but the side kicks (not into the
  // press again), and any kick a robot vision sees stands in the way of;
  // when robots stand in the way of every kick, that does not close any.
  const auto robot_in_path = [&](const KickOption& k) {
    return RobotInKickPath(world, ball_R, k.direction, params_.robot_path_length);
  };
  const bool robots_everywhere = std::all_of(kicks_.begin(), kicks_.end(), robot_in_path);
  const auto closed = [&](const KickOption& k) {
    return (blocked && std::abs(k.direction) < params_.side_kick_angle) || (!robots_everywhere && robot_in_path(k));
  };
  const bool forward_closed = std::any_of(kicks_.begin(), kicks_.end(), [&](const KickOption& k) {
    return std::abs(k.direction) < params_.side_kick_angle && closed(k);
  });
  const KickOption* best = kick_;
  double best_error = best ? std::abs(Wrap(wanted - best->direction)) - 0.4 : 1e9;  // hysteresis
  if (best && closed(*best)) best_error = 1e9;
  for (const KickOption& k : kicks_) {
    if (closed(k)) continue;
    const double e = std::abs(Wrap(wanted - k.direction));
    if (e < best_error) {
      best = &k;
      best_error = e;
    }
  }
  if (!best) best = kick_;
  kick_ = best;
  low_level::LookAt({ball_R.x(), ball_R.y(), field_.ball_radius}, out);
  activity_ = Activity::kLiningUp;
  if (!kick_) {  // a robot without kicks pushes
    enter(Stage::kPush);
    return;
  }
  const double heading_error = Wrap(wanted - kick_->direction);
  const Eigen::Vector2d offset = ball_R - kick_->ball_R;
  // A kick at the goal may go anywhere into its mouth (less a margin); far
  // from the target only forward counts, and a crowd seldom waits for an aim.
  const double to_target = (target_R - ball_R).norm();
  const bool far = to_target > params_.far_distance;
  const bool escaping = forward_closed && std::abs(kick_->direction) >= params_.side_kick_angle;
  const double tolerance =
      escaping             ? std::numbers::pi / 2
      : far || detouring   ? params_.far_heading_tolerance
      : at_goal            ? std::max(params_.kick_heading_tolerance,
                                      std::atan2(std::max(0.0, field_.goal_width / 2 - params_.goal_margin), to_target))
                           : params_.kick_heading_tolerance;
  const bool aimed = std::abs(heading_error) < tolerance;
  if (stage_ == Stage::kAim) {
    // Standing, the ball checked: a last look at the target (vision's goal
    // beats the pose's heading), then kick, or turn again.
    if (now - stage_since_ < params_.aim_time) {
      low_level::StandStill(out);
      low_level::LookAt({target_R.x(), target_R.y(), at_goal ? field_.goal_height / 2 : 0.0}, out);
      activity_ = Activity::kAiming;
      return;
    }
    if (std::abs(Wrap(Heading(target_R - kick_ball_R_) - kick_->direction)) < tolerance) {
      kick();
      return;
    }
    enter(Stage::kLineUp);
    low_level::StandStill(out);
    return;
  }
  if (stage_ == Stage::kSettle) {
    // Stopping moves the robot a little: go on only if the ball is still on
    // the kick's point once the body stands and vision has seen it again.
    const bool checked = world.standing && now - stage_since_ >= params_.settle_time && world.ball_R_age < 0.1;
    if (checked && offset.norm() < params_.kick_position_tolerance) {
      kick_ball_R_ = ball_R;
      if ((far || escaping || detouring) && aimed) {
        kick();
        return;
      }
      enter(Stage::kAim);
      low_level::StandStill(out);
      activity_ = Activity::kAiming;
      return;
    }
    if (checked || now - stage_since_ > 2.0) {
      kick_ball_R_ = ball_R;  // where the check found it
      enter(Stage::kLineUp);
    } else {
      low_level::StandStill(out);
      activity_ = Activity::kSettling;
      return;
    }
  }
  if (fresh && aimed && offset.norm() < params_.line_up_tolerance) {
    enter(Stage::kSettle);
    low_level::StandStill(out);
    activity_ = Activity::kSettling;
    return;
  }
  low_level::Walk({Clamp(params_.align_gain * offset.x(), params_.align_max_speed),
                   Clamp(params_.align_gain * offset.y(), params_.align_max_speed),
                   Clamp(params_.turn_gain * heading_error, 1.0)},
                  out);
}

// ---- high-level behaviours (§5.3.3) ---------------------------------------

void Behaviours::FieldSearchBall(const WorldModel& world, MotionRequest* out) {
  // Turn 360 degrees here, then walk between two places, turning 360 at each.
  if (!started_) {
    started_ = true;
    search_phase_ = 0;
    search_since_ = world.time;
  }
  const double turn_time = params_.search_turns * 2 * std::numbers::pi / params_.search_turn_rate;
  const bool turning = search_phase_ % 2 == 0;
  if (turning) {
    if (world.time - search_since_ >= turn_time) {
      search_phase_ = search_phase_ == 2 ? 3 : 1;
      search_since_ = world.time;
      arrived_ = false;
    } else {
      low_level::TurnContinuously(params_.search_turn_rate, out);
      activity_ = Activity::kSearchTurning;
      return;
    }
  }
  const Eigen::Vector2d place = search_phase_ == 1 ? params_.search_point_a : params_.search_point_b;
  if (GoToObjective(world, ObjectiveField(world, place), place, out)) {
    search_phase_ = search_phase_ == 1 ? 2 : 4;
    search_since_ = world.time;
    if (search_phase_ == 4) search_phase_ = 0;  // turning at b, then to a again
  }
  low_level::ModifiedEllipse(out);
  activity_ = Activity::kSearchWalking;
}

void Behaviours::Run(const BehaviourCommand& command, const WorldModel& world, Role role, const TeamFrame& frame,
                     MotionRequest* out) {
  if (!started_ || command.behaviour != running_) {
    Reset();
    running_ = command.behaviour;
    behaviour_since_ = world.time;
    started_ = command.behaviour != HighLevelBehaviour::kFieldSearchBall;  // the search starts itself
  }
  out->dribble = false;
  // The goalie keeps closer to its place than a field player to its own.
  const bool goalie_place = command.behaviour == HighLevelBehaviour::kGoaliePosition;
  arrive_distance_ = goalie_place ? params_.goalie_arrive_distance : params_.arrive_distance;
  leave_distance_ = goalie_place ? params_.goalie_leave_distance : params_.leave_distance;
  RunBehaviour(command, world, role, frame, out);
  KeepIn(world, role != Role::kGoalie, out);
}

void Behaviours::RunBehaviour(const BehaviourCommand& command, const WorldModel& world, Role role,
                              const TeamFrame& frame, MotionRequest* out) {
  switch (command.behaviour) {
    case HighLevelBehaviour::kGoToBallAndKick:
      GoToBallAndKick(world, command.p_W_kick_target, role != Role::kGoalie, out, command.hold_off);
      return;  // no localization help while attempting a kick (§5.1.2)
    case HighLevelBehaviour::kLookKickTarget: {
      // The target, until vision sees the ball on its way there, or for
      // look_target_time; then where vision last saw the ball (a kick that
      // missed left it at the feet, below the view: "ball still near").
      low_level::StandStill(out);
      if (world.ball_R_age < params_.vision_ball_age || world.time - behaviour_since_ > params_.look_target_time) {
        low_level::LookAt({world.p_R_ball.x(), world.p_R_ball.y(), field_.ball_radius}, out, params_.tracking_head_speed);
      } else {
        const Eigen::Vector2d p_R = ToR(world.x_W, command.p_W_target);
        low_level::LookAt({p_R.x(), p_R.y(), 0.0}, out);
      }
      activity_ = Activity::kStanding;
      break;
    }
    case HighLevelBehaviour::kPositionInField:
      GoToObjective(world, PositioningField(world, role, command.p_W_target), command.p_W_target, out);
      BallTracking(world, out);
      break;
    case HighLevelBehaviour::kGoaliePosition:
      GoToObjective(world, GoalieField(world, command.p_W_target), world.p_W_ball, out);
      BallTracking(world, out);
      break;
    case HighLevelBehaviour::kFieldSearchBall:
      FieldSearchBall(world, out);
      return;  // the search moves the head itself
    case HighLevelBehaviour::kGoalieSearchBall:
      // To the middle of the goal facing the field; there only the head moves.
      GoToObjective(world, GoalieField(world, command.p_W_target), command.p_W_target + Eigen::Vector2d(1, 0), out);
      low_level::ModifiedEllipse(out);
      return;
  }
  if (command.localize) LocalizationHelp(world, frame, out);
}

void ReadParams(ParamReader& reader, Behaviours::Params* p) {
  ParamReader& walk = reader.Child("walk");
  ReadInRange(walk, "max_forward", 0.0, 1.0, "m/s", &p->max_forward);
  ReadInRange(walk, "max_left", 0.0, 1.0, "m/s", &p->max_left);
  ReadInRange(walk, "max_turn", 0.0, 6.0, "rad/s", &p->max_turn);
  ReadInRange(walk, "position_gain", 0.0, 20.0, "1/s", &p->position_gain);
  ReadInRange(walk, "turn_gain", 0.0, 20.0, "1/s", &p->turn_gain);
  ReadInRange(walk, "arrive_distance", 0.0, 1.0, "m", &p->arrive_distance);
  ReadInRange(walk, "leave_distance", p->arrive_distance, 2.0, "m", &p->leave_distance);
  ReadInRange(walk, "goalie_arrive_distance", 0.0, 1.0, "m", &p->goalie_arrive_distance);
  ReadInRange(walk, "goalie_leave_distance", p->goalie_arrive_distance, 2.0, "m", &p->goalie_leave_distance);
  ReadInRange(walk, "face_travel_distance", 0.0, 10.0, "m", &p->face_travel_distance);
  ReadInRange(walk, "path_step", 0.005, 0.5, "m", &p->path_step);
  walk.Read("path_steps", &p->path_steps);
  if (p->path_steps < 1 || p->path_steps > 1000) {
    throw ConfigError(walk.Where("path_steps") + ": expected 1 .. 1000, got " + std::to_string(p->path_steps));
  }
  ReadInRange(walk, "lookahead", 0.0, 2.0, "m", &p->lookahead);
  ReadInRange(walk, "line_keep_in", -0.5, 1.0, "m", &p->line_keep_in);
  ReadInRange(walk, "area_keep_out", -0.5, 1.0, "m", &p->area_keep_out);
  ReadInRange(walk, "area_keep_out_sigma", 0.0, 5.0, "", &p->area_keep_out_sigma);
  ReadInRange(walk, "area_keep_out_max", -0.5, 2.0, "m", &p->area_keep_out_max);

  ParamReader& fields = reader.Child("fields");
  ReadInRange(fields, "border_weight", 0.0, 10.0, "", &p->border_weight);
  ReadInRange(fields, "border_extension", 0.0, 50.0, "m", &p->border_extension);
  ReadInRange(fields, "teammate_weight", 0.0, 10.0, "", &p->teammate_weight);
  ReadInRange(fields, "teammate_reach", 0.0, 20.0, "m", &p->teammate_reach);
  ReadInRange(fields, "area_weight", 0.0, 10.0, "", &p->area_weight);
  ReadInRange(fields, "ball_weight", -10.0, 0.0, "", &p->ball_weight);
  ReadInRange(fields, "goal_weight", -100.0, 0.0, "", &p->goal_weight);
  ReadInRange(fields, "position_object_weight", -10.0, 0.0, "", &p->position_object_weight);
  ReadInRange(fields, "approach_ball_weight", 0.0, 10.0, "", &p->approach_ball_weight);
  ReadInRange(fields, "approach_detour_weight", -10.0, 0.0, "", &p->approach_detour_weight);
  ReadInRange(fields, "approach_distance", 0.1, 1.0, "m", &p->approach_distance);
  ReadInRange(fields, "approach_detour", 0.1, 1.0, "m", &p->approach_detour);
  ReadInRange(fields, "approach_line_weight", -10.0, 0.0, "", &p->approach_line_weight);
  ReadInRange(fields, "approach_block_weight", 0.0, 10.0, "", &p->approach_block_weight);
  ReadInRange(fields, "approach_line_length", 0.05, 3.0, "m", &p->approach_line_length);
  ReadInRange(fields, "approach_block_length", 0.1, 5.0, "m", &p->approach_block_length);
  ReadInRange(fields, "defender_line_fraction", 0.0, 1.0, "", &p->defender_line_fraction);
  ReadInRange(fields, "area_clearance", 0.0, 2.0, "m", &p->area_clearance);
  ReadInRange(fields, "line_clearance", 0.0, 1.0, "m", &p->line_clearance);
  ReadInRange(fields, "support_behind", -3.0, 5.0, "m", &p->support_behind);
  ReadInRange(fields, "support_side", 0.0, 2.0, "m", &p->support_side);
  ReadInRange(fields, "attacker_line_length", 0.2, 3.0, "m", &p->attacker_line_length);

  ParamReader& kick = reader.Child("kick");
  ReadInRange(kick, "near_distance", 0.1, 2.0, "m", &p->near_distance);
  ReadInRange(kick, "align_cone", 0.0, 3.2, "rad", &p->align_cone);
  ReadInRange(kick, "side_cone", 0.0, 1.5, "rad", &p->side_cone);
  ReadInRange(kick, "position_tolerance", 0.001, 0.2, "m", &p->kick_position_tolerance);
  ReadInRange(kick, "line_up_tolerance", 0.001, 0.2, "m", &p->line_up_tolerance);
  ReadInRange(kick, "heading_tolerance", 0.001, 1.0, "rad", &p->kick_heading_tolerance);
  ReadInRange(kick, "settle_time", 0.0, 5.0, "s", &p->settle_time);
  ReadInRange(kick, "aim_time", 0.0, 5.0, "s", &p->aim_time);
  ReadInRange(kick, "look_target_time", 0.0, 10.0, "s", &p->look_target_time);
  ReadInRange(kick, "blocked_check_time", 0.0, 5.0, "s", &p->blocked_check_time);
  ReadInRange(kick, "blocked_distance", 0.0, 2.0, "m", &p->blocked_distance);
  ReadInRange(kick, "miss_distance", 0.0, 5.0, "m", &p->miss_distance);
  ReadInRange(kick, "blocked_time", 0.0, 60.0, "s", &p->blocked_time);
  ReadInRange(kick, "side_kick_angle", 0.0, 3.2, "rad", &p->side_kick_angle);
  ReadInRange(kick, "robot_sight_age", 0.0, 5.0, "s", &p->robot_sight_age);
  ReadInRange(kick, "robot_path_length", 0.0, 3.0, "m", &p->robot_path_length);
  ReadInRange(kick, "robot_path_width", 0.0, 1.0, "m", &p->robot_path_width);
  ReadInRange(kick, "detour_length", 0.0, 5.0, "m", &p->detour_length);
  ReadInRange(kick, "detour_angle", 0.0, 1.5, "rad", &p->detour_angle);
  ReadInRange(kick, "detour_time", 0.0, 10.0, "s", &p->detour_time);
  ReadInRange(kick, "far_distance", 0.0, 20.0, "m", &p->far_distance);
  ReadInRange(kick, "far_heading_tolerance", 0.001, 1.5, "rad", &p->far_heading_tolerance);
  ReadInRange(kick, "goal_margin", 0.0, 1.0, "m", &p->goal_margin);
  ReadInRange(kick, "goal_straight_distance", 0.01, 5.0, "m", &p->goal_straight_distance);
  ReadInRange(kick, "align_gain", 0.0, 20.0, "1/s", &p->align_gain);
  ReadInRange(kick, "align_max_speed", 0.0, 1.0, "m/s", &p->align_max_speed);
  ReadInRange(kick, "align_timeout", 0.0, 60.0, "s", &p->align_timeout);
  ReadInRange(kick, "push_time", 0.0, 60.0, "s", &p->push_time);
  ReadInRange(kick, "push_speed", 0.0, 1.0, "m/s", &p->push_speed);
  ReadInRange(kick, "push_cone", 0.0, 3.2, "rad", &p->push_cone);
  ReadInRange(kick, "push_width", 0.0, 0.5, "m", &p->push_width);
  ReadInRange(kick, "vision_ball_age", 0.0, 5.0, "s", &p->vision_ball_age);
  ReadInRange(kick, "tracking_head_speed", 0.05, 1.0, "", &p->tracking_head_speed);
  ReadInRange(kick, "goal_sight_age", 0.0, 10.0, "s", &p->goal_sight_age);
  ReadInRange(kick, "ball_memory", p->vision_ball_age, 10.0, "s", &p->ball_memory);

  ParamReader& search = reader.Child("search");
  ReadInRange(search, "turn_rate", 0.1, 6.0, "rad/s", &p->search_turn_rate);
  ReadInRange(search, "turns", 0.0, 10.0, "", &p->search_turns);
  ReadPoint(search, "point_a", &p->search_point_a);
  ReadPoint(search, "point_b", &p->search_point_b);
  ReadInRange(search, "lost_sigma", 0.0, 10.0, "m", &p->lost_sigma);
}

}  // namespace uchile::strategy
