// Behaviours (strategy/behaviours.h) on a kinematic robot: the request's walk
// integrated as the robot's motion (the walk's calibration makes the executed
// command the achieved velocity, docs/motion.md), so a behaviour's decision
// tree can be followed to its end without physics. UCHILSIM's scenarios
// (tests/integration/strategy_test.py) test them with physics and vision.
#include "strategy/behaviours.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/config.h"
#include "strategy/low_level.h"
#include "strategy/test/strategy_test_util.h"

namespace uchile::strategy {
namespace {

using motion::MotionRequest;

FieldSpec Field() { return FieldSpec::Load(std::string(UCHILE_SOURCE_ROOT) + "/models/field/field_2005.yaml"); }

Behaviours::Params ShippedParams() {
  ParamReader reader = ParamReader::FromFile(testing::ShippedConfig("behaviours.yaml"));
  Behaviours::Params p;
  ReadParams(reader, &p);
  reader.Finish();
  return p;
}

std::vector<KickOption> Kicks() {
  return {{0.0, {0.20, 0.0}, 1.7}, {std::numbers::pi / 2, {0.185, 0.03}, 1.85}, {-std::numbers::pi / 2, {0.185, -0.03}, 1.8}};
}

// The robot moves as its walk request says; vision sees the ball perfectly.
struct KinematicRobot {
  WorldModel world;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  void See() {
    const double c = std::cos(world.x_W.z()), s = std::sin(world.x_W.z());
    const Eigen::Vector2d d = ball - world.x_W.head<2>();
    world.p_R_ball = {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
    world.p_W_ball = ball;
    world.ball_R_age = 0;
    world.ball_age = 0;
    world.ball_seen = true;
  }
  void Move(const MotionRequest& r, double dt) {
    world.time += dt;
    world.standing = r.body == MotionRequest::Body::kStand;
    if (r.body != MotionRequest::Body::kWalk && r.body != MotionRequest::Body::kTurn) return;
    const double c = std::cos(world.x_W.z()), s = std::sin(world.x_W.z());
    world.x_W.x() += dt * (c * r.walk.forward - s * r.walk.left);
    world.x_W.y() += dt * (s * r.walk.forward + c * r.walk.left);
    world.x_W.z() = std::remainder(world.x_W.z() + dt * r.walk.turn, 2 * std::numbers::pi);
  }
};

TEST(BehavioursTest, ShippedParametersRead) {
  const Behaviours::Params p = ShippedParams();
  EXPECT_DOUBLE_EQ(p.max_forward, 0.30);
  EXPECT_EQ(p.path_steps, 40);
  EXPECT_DOUBLE_EQ(p.search_point_b.x(), 0.9);
}

// A ball at the goal line, in the mouth beside its middle, is kicked straight
// into the goal (at the back behind it), not across the mouth toward the middle.
TEST(BehavioursTest, ABallAtTheGoalLineIsKickedStraightIn) {
  const FieldSpec field = Field();
  const Eigen::Vector2d target(field.length / 2, 0);
  Behaviours behaviours(ShippedParams(), field, Kicks());
  KinematicRobot robot;
  robot.ball = {field.length / 2 - 0.01, 0.25};
  robot.world.x_W = {field.length / 2 - 0.8, 0.25, 0.0};
  MotionRequest r;
  for (int i = 0; i < 30 * 125 && r.body != MotionRequest::Body::kKick; ++i) {
    robot.See();
    behaviours.GoToBallAndKick(robot.world, target, true, &r);
    robot.Move(r, 0.008);
  }
  ASSERT_EQ(r.body, MotionRequest::Body::kKick) << "ended at " << robot.world.x_W.transpose();
  const double way = robot.world.x_W.z() + behaviours.kick()->direction;
  EXPECT_LT(std::abs(way), 0.35) << "toward the back's middle it would be 1.0 rad";
}

// Holding off (a closer teammate plays the ball): from every side the robot
// comes to hold_off behind the ball on its way to the target and lines up no
// kick; told to play it again, it kicks.
TEST(BehavioursTest, HoldingOffComesBehindTheBallAndKicksNot) {
  const FieldSpec field = Field();
  const Eigen::Vector2d target(field.length / 2, 0), ball(0.5, 0.3);
  const Eigen::Vector2d place = ball - 0.6 * (target - ball).normalized();
  for (int a = 0; a < 8; ++a) {
    const double angle = a * std::numbers::pi / 4;
    Behaviours behaviours(ShippedParams(), field, Kicks());
    KinematicRobot robot;
    robot.ball = ball;
    robot.world.x_W = {ball.x() + 0.9 * std::cos(angle), ball.y() + 0.9 * std::sin(angle), angle + 2.0};
    MotionRequest r;
    double closest = 1e9;
    for (int i = 0; i < 20 * 125; ++i) {
      robot.See();
      behaviours.GoToBallAndKick(robot.world, target, true, &r, 0.6);
      ASSERT_NE(r.body, MotionRequest::Body::kKick) << "start angle " << angle;
      robot.Move(r, 0.008);
      closest = std::min(closest, (robot.world.x_W.head<2>() - ball).norm());
    }
    EXPECT_LT((robot.world.x_W.head<2>() - place).norm(), 0.15)
        << "start angle " << angle << ": ended at " << robot.world.x_W.transpose();
    EXPECT_GT(closest, 0.25) << "start angle " << angle;
    for (int i = 0; i < 20 * 125 && r.body != MotionRequest::Body::kKick; ++i) {
      robot.See();
      behaviours.GoToBallAndKick(robot.world, target, true, &r);
      robot.Move(r, 0.008);
    }
    EXPECT_EQ(r.body, MotionRequest::Body::kKick) << "start angle " << angle << ": no kick once it plays";
  }
}

// From anywhere around the ball the approach ends with the kick lined up and
// asked for, aimed at the target, never having walked through the ball.
TEST(BehavioursTest, GoToBallAndKickReachesAKickFromEverySide) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  const Eigen::Vector2d target(field.length / 2, 0);
  int reached = 0, starts = 0;
  for (const Eigen::Vector2d& ball : {Eigen::Vector2d(0, 0), Eigen::Vector2d(-1.5, -1.2), Eigen::Vector2d(1.6, 0.5),
                                      Eigen::Vector2d(2.0, -0.6)}) {
    for (int a = 0; a < 12; ++a) {
      const double angle = a * std::numbers::pi / 6;
      Behaviours behaviours(params, field, Kicks());
      KinematicRobot robot;
      robot.ball = ball;
      robot.world.x_W = Eigen::Vector3d(ball.x() + 1.0 * std::cos(angle), ball.y() + 1.0 * std::sin(angle),
                                        angle + 2.0);  // facing somewhere else
      ++starts;
      double closest = 1e9;
      bool done = false;
      MotionRequest r;
      for (int i = 0; i < 30 * 125 && !done; ++i) {
        robot.See();
        behaviours.GoToBallAndKick(robot.world, target, true, &r);
        done = r.body == MotionRequest::Body::kKick;
        robot.Move(r, 0.008);
        closest = std::min(closest, (robot.world.x_W.head<2>() - ball).norm());
      }
      const std::string where = "ball " + std::to_string(ball.x()) + ", " + std::to_string(ball.y()) +
                                ", start angle " + std::to_string(angle);
      ASSERT_TRUE(done) << where << ": ended at " << robot.world.x_W.transpose() << ", "
                        << Behaviours::ActivityName(behaviours.activity());
      EXPECT_GT(closest, 0.12) << where << ": walked into the ball";
      ++reached;
      const Eigen::Vector2d to_target = target - ball;
      const double target_heading = std::atan2(to_target.y(), to_target.x());
      ASSERT_EQ(r.body, MotionRequest::Body::kKick) << where;
      const double way = robot.world.x_W.z() + behaviours.kick()->direction;
      // Far from the target the kick only has to go forward (far_heading_tolerance).
      const double tolerance = to_target.norm() > params.far_distance ? params.far_heading_tolerance : 0.15;
      EXPECT_LT(std::abs(std::remainder(way - target_heading, 2 * std::numbers::pi)), tolerance) << where;
      EXPECT_LT((robot.world.p_R_ball - behaviours.kick()->ball_R).norm(), params.kick_position_tolerance) << where;
    }
  }
  EXPECT_EQ(reached, starts);
}

// Aiming (standing, looking at the goal) is for kicks near the goal; far
// from it the checked kick goes at once.
TEST(BehavioursTest, OnlyKicksNearTheTargetAreAimed) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  const Eigen::Vector2d target(field.length / 2, 0);
  for (const double ball_x : {-1.0, 2.0}) {
    Behaviours behaviours(params, field, Kicks());
    KinematicRobot robot;
    robot.ball = {ball_x, 0.1};
    robot.world.x_W = {ball_x - 0.6, 0.3, 0};
    bool aimed = false, kicked = false;
    MotionRequest r;
    for (int i = 0; i < 30 * 125 && !kicked; ++i) {
      robot.See();
      behaviours.GoToBallAndKick(robot.world, target, true, &r);
      aimed = aimed || behaviours.activity() == Behaviours::Activity::kAiming;
      kicked = r.body == MotionRequest::Body::kKick;
      robot.Move(r, 0.008);
    }
    ASSERT_TRUE(kicked) << "ball at x " << ball_x;
    const bool far = (target - robot.ball).norm() > params.far_distance;
    EXPECT_EQ(aimed, !far) << "ball at x " << ball_x;
  }
}

// A kick that leaves the ball where it was (here the ball never moves: a
// robot beyond it) is followed by side kicks only, for blocked_time.
TEST(BehavioursTest, AfterABlockedKickOnlySideKicksAreLinedUp) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  const Eigen::Vector2d target(field.length / 2, 0);
  // The kinematic ball never moves: every kick is blocked, by a robot vision
  // sees beside the ball (not in the kick's way), or missed, with nobody near.
  for (const bool robot_near : {true, false}) {
    Behaviours behaviours(params, field, Kicks());
    KinematicRobot robot;
    robot.ball = {0.5, 0.0};
    robot.world.x_W = {0.0, 0.0, 0.0};
    const Eigen::Vector2d p_W_other(0.6, 0.35);
    std::vector<double> kicks;  // directions of the kicks asked for
    MotionRequest r;
    int kicking_frames = 0;  // a kick plays 0.8 s, then the robot stands again
    bool pushed = false;
    for (int i = 0; i < 40 * 125 && kicks.size() < 2; ++i) {
      robot.See();
      robot.world.robots.clear();
      if (robot_near) robot.world.robots.push_back({ToR(robot.world.x_W, p_W_other), 0.0});
      robot.world.kicking = kicking_frames > 0;
      const bool was_kick = r.body == MotionRequest::Body::kKick;
      behaviours.GoToBallAndKick(robot.world, target, true, &r);
      if (r.body == MotionRequest::Body::kKick && !was_kick) {
        kicks.push_back(behaviours.kick()->direction);
        kicking_frames = 100;
      }
      pushed = pushed || behaviours.activity() == Behaviours::Activity::kPushing;
      if (kicking_frames > 0) --kicking_frames;
      robot.Move(r, 0.008);
      if (!robot_near && pushed) break;
    }
    ASSERT_GE(kicks.size(), 1u);
    EXPECT_LT(std::abs(kicks[0]), params.side_kick_angle) << "the first kick goes at the goal";
    if (robot_near) {
      ASSERT_EQ(kicks.size(), 2u);
      EXPECT_GE(std::abs(kicks[1]), params.side_kick_angle) << "after it was blocked, a side kick";
      EXPECT_FALSE(pushed);
    } else {
      EXPECT_TRUE(pushed) << "after a miss the ball is pushed on";
      EXPECT_EQ(kicks.size(), 1u);
    }
  }
}

// A robot vision sees just beyond the ball closes the kick that would hit
// it: the first kick goes sideways, past it; with nobody there it goes ahead.
TEST(BehavioursTest, ARobotSeenBeyondTheBallClosesTheKickIntoIt) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  const Eigen::Vector2d target(field.length / 2, 0);
  for (const bool robot_there : {false, true}) {
    Behaviours behaviours(params, field, Kicks());
    KinematicRobot robot;
    robot.ball = {0.5, 0.0};
    robot.world.x_W = {0.0, 0.05, 0.0};
    const Eigen::Vector2d p_W_other(0.8, 0.0);  // its nearest jacket point, 0.3 m beyond the ball
    MotionRequest r;
    for (int i = 0; i < 30 * 125 && r.body != MotionRequest::Body::kKick; ++i) {
      robot.See();
      robot.world.robots.clear();
      if (robot_there) robot.world.robots.push_back({ToR(robot.world.x_W, p_W_other), 0.05});
      behaviours.GoToBallAndKick(robot.world, target, true, &r);
      robot.Move(r, 0.008);
    }
    ASSERT_EQ(r.body, MotionRequest::Body::kKick) << (robot_there ? "robot there" : "nobody there");
    ASSERT_NE(behaviours.kick(), nullptr);
    if (robot_there) {
      EXPECT_GE(std::abs(behaviours.kick()->direction), params.side_kick_angle) << "past the robot";
    } else {
      EXPECT_LT(std::abs(behaviours.kick()->direction), params.side_kick_angle) << "at the goal";
    }
  }
}

// A robot vision sees on the ball's way to the goal, farther than the kicks'
// own check (robot_path_length): the kick goes detour_angle past it, to the
// side no other robot stands on; with detour_angle 0 it goes at the goal.
TEST(BehavioursTest, ARobotOnTheWayToTheGoalIsKickedPast) {
  const FieldSpec field = Field();
  const Eigen::Vector2d target(field.length / 2, 0);
  const Eigen::Vector2d goal_back(field.length / 2 + field.goal_depth / 2, 0);  // kicks at the goal aim there
  for (const double detour : {0.0, ShippedParams().detour_angle}) {
    for (const double side : {1.0, -1.0}) {
      Behaviours::Params params = ShippedParams();
      params.detour_angle = detour;
      Behaviours behaviours(params, field, Kicks());
      KinematicRobot robot;
      robot.ball = {0.5, 0.0};
      robot.world.x_W = {0.0, side * 0.05, 0.0};
      // One robot on the way to the goal 0.7 m beyond the ball, another on the way past it on `side`.
      const Eigen::Vector2d p_W_other(1.2, 0.0), p_W_beside(1.1, side * 0.38);
      MotionRequest r;
      for (int i = 0; i < 30 * 125 && r.body != MotionRequest::Body::kKick; ++i) {
        robot.See();
        robot.world.robots.clear();
        robot.world.robots.push_back({ToR(robot.world.x_W, p_W_other), 0.05});
        robot.world.robots.push_back({ToR(robot.world.x_W, p_W_beside), 0.05});
        behaviours.GoToBallAndKick(robot.world, target, true, &r);
        robot.Move(r, 0.008);
      }
      const std::string what = "detour " + std::to_string(detour) + ", side " + std::to_string(side);
      ASSERT_EQ(r.body, MotionRequest::Body::kKick) << what;
      ASSERT_NE(behaviours.kick(), nullptr);
      const double way = std::remainder(robot.world.x_W.z() + behaviours.kick()->direction, 2 * std::numbers::pi);
      const Eigen::Vector2d to_goal = goal_back - robot.ball;
      const double off = std::remainder(way - std::atan2(to_goal.y(), to_goal.x()), 2 * std::numbers::pi);
      std::printf("%s: kicked %.2f rad off the goal's way after %.1f s\n", what.c_str(), off, robot.world.time);
      if (detour == 0) {
        EXPECT_LT(std::abs(off), 0.15) << what << ": at the goal";
      } else {
        EXPECT_NEAR(off, -side * detour, params.far_heading_tolerance) << what << ": past the robot, on the free side";
      }
    }
  }
}

// Beside the ball (a quarter turn from behind it), facing it: the side kick
// that sends it at the target is lined up there and then; with side_cone 0
// the robot first walks round toward behind the ball, and kicks later.
TEST(BehavioursTest, BesideTheBallASideKickIsLinedUpWithoutWalkingRound) {
  const FieldSpec field = Field();
  const Eigen::Vector2d target(field.length / 2, 0);
  struct Run {
    double took = 0, farthest = 0, kick_direction = 0, way = 0;
  };
  const auto run = [&](double side, double cone) {
    Behaviours::Params params = ShippedParams();
    params.side_cone = cone;
    Behaviours behaviours(params, field, Kicks());
    KinematicRobot robot;
    robot.ball = {0.5, 0.0};
    const Eigen::Vector2d start(0.5, side * 0.3);
    robot.world.x_W = {start.x(), start.y(), -side * std::numbers::pi / 2};  // facing the ball
    MotionRequest r;
    Run out;
    for (int i = 0; i < 30 * 125 && r.body != MotionRequest::Body::kKick; ++i) {
      robot.See();
      behaviours.GoToBallAndKick(robot.world, target, true, &r);
      robot.Move(r, 0.008);
      out.farthest = std::max(out.farthest, (robot.world.x_W.head<2>() - start).norm());
    }
    EXPECT_EQ(r.body, MotionRequest::Body::kKick);
    out.took = robot.world.time;
    out.kick_direction = behaviours.kick() ? behaviours.kick()->direction : 0.0;
    out.way = std::remainder(robot.world.x_W.z() + out.kick_direction, 2 * std::numbers::pi);
    return out;
  };
  const Behaviours::Params params = ShippedParams();
  for (const double side : {1.0, -1.0}) {
    const Run beside = run(side, params.side_cone), round = run(side, 0.0);
    const std::string where = "from side " + std::to_string(side);
    EXPECT_GE(std::abs(beside.kick_direction), params.side_kick_angle) << where << ": a side kick";
    EXPECT_LT(std::abs(beside.way), params.kick_heading_tolerance) << where << ": at the goal";
    EXPECT_LT(beside.farthest, 0.15) << where << ": lined up where it stood";
    EXPECT_GT(round.farthest, 0.2) << where << ": with side_cone 0 it walked round the ball";
    EXPECT_LT(beside.took, round.took - 1.0) << where;
    std::printf("%s: kicked after %.1f s, %.2f m from where it stood (walking round: %.1f s, %.2f m)\n",
                where.c_str(), beside.took, beside.farthest, round.took, round.farthest);
  }
}

// A player far from the ball, its teammates round the ball: their repulsion
// fades within teammate_reach, so it walks toward the ball, not away from it
// into the far corner (three teammates' eq. (25) outweighed the ball there).
TEST(BehavioursTest, TeammatesAtTheBallDoNotPushAFarPlayerAway) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  ASSERT_GT(params.teammate_reach, 0.0);
  Behaviours behaviours(params, field, Kicks());
  WorldModel world;
  world.x_W = {2.44, -1.54, 3.05};
  const Eigen::Vector2d p_W_ball(-1.87, -0.30);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-2.12, -0.37), Eigen::Vector2d(-1.07, 0.59), Eigen::Vector2d(-1.19, -1.08)}) {
    TeammateInfo t;
    t.x_W = {p.x(), p.y(), 0};
    t.message_age = 0.1;
    world.teammates.push_back(t);
  }
  for (const Role role : {Role::kAttacker, Role::kSupportingAttacker, Role::kDefender}) {
    const PotentialField f = behaviours.PositioningField(world, role, p_W_ball);
    EXPECT_LT(f.Force(world.x_W.head<2>()).x(), 0.0) << RoleName(role);
    EXPECT_LT(behaviours.Destination(f, world.x_W.head<2>()).x(), world.x_W.x() - 1.0) << RoleName(role);
  }
}

// How near its own goal line (the least x) a robot in `role` comes in 20 s,
// led there by a strong pull to the goal's middle, its position this unsure.
double DeepestTowardItsGoal(const Behaviours::Params& params, const FieldSpec& field, Role role, double sigma) {
  Behaviours behaviours(params, field, Kicks());
  KinematicRobot robot;
  robot.world.x_W = {-1.2, 0.2, std::numbers::pi};
  robot.world.pose_sigma = {sigma / std::sqrt(2.0), sigma / std::sqrt(2.0), 0.1};
  BehaviourCommand command;
  command.behaviour = HighLevelBehaviour::kGoaliePosition;
  command.has_target = true;
  command.p_W_target = {-field.length / 2 + 0.15, 0};
  MotionRequest r;
  double deepest = 1e9;
  for (int i = 0; i < 20 * 125; ++i) {
    robot.See();
    behaviours.NewTick();
    behaviours.Run(command, robot.world, role, TeamFrame{}, &r);
    robot.Move(r, 0.008);
    deepest = std::min(deepest, robot.world.x_W.x());
  }
  return deepest;
}

// However it is led, a field player walks no deeper than area_keep_out into
// its own penalty area's surroundings; the goalie may go in.
TEST(BehavioursTest, WalksKeepFieldPlayersOutOfTheirOwnArea) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  const double front = -field.length / 2 + field.penalty_area_depth;
  ASSERT_GT(params.area_keep_out, 0.05);
  EXPECT_LT(DeepestTowardItsGoal(params, field, Role::kGoalie, 0.0), front - 0.3) << "the goalie reaches its place";
  EXPECT_GT(DeepestTowardItsGoal(params, field, Role::kDefender, 0.0), front + params.area_keep_out - 0.01)
      << "the defender stays out of the area";
}

// The keep-out grows with the position's uncertainty (area_keep_out_sigma), up
// to area_keep_out_max: the penalty is judged on the true pose.
TEST(BehavioursTest, AnUncertainFieldPlayerKeepsFartherFromItsOwnArea) {
  const FieldSpec field = Field();
  const Behaviours::Params params = ShippedParams();
  const double front = -field.length / 2 + field.penalty_area_depth;
  ASSERT_GT(params.area_keep_out_sigma, 0.0);
  for (const double sigma : {0.0, 0.1, 1.0}) {
    const double deepest = DeepestTowardItsGoal(params, field, Role::kDefender, sigma);
    const double margin =
        std::min(params.area_keep_out + params.area_keep_out_sigma * sigma, params.area_keep_out_max);
    EXPECT_GT(deepest, front + margin - 0.01) << "sigma " << sigma;
    EXPECT_LT(deepest, front + margin + 0.05) << "sigma " << sigma << ": it comes that near";
  }
}

}  // namespace
}  // namespace uchile::strategy
