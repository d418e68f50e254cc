// Ball localization (report §3.2): a ball percept moves the ball, never the
// robot (H's robot entries zeroed); teammates' estimates alone locate a ball
// the robot does not see; the ball follows odometry-free as the robot walks.
#include "localization/ball_ekf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace uchile::localization {
namespace {

BallObservation SeeBall(const Pose2& robot, const Eigen::Vector2d& ball) {
  const Eigen::Vector2d z = PoseEkf::Measure(robot, ball);
  return {z.x(), z.y(), true};
}

TEST(BallEkfTest, ABallPerceptMovesTheBallNotTheRobot) {
  const Pose2 robot{0.5, -0.2, 0.3};
  BallEkf ekf({}, robot);
  const Eigen::Vector2d ball(1.5, 0.4);
  for (int k = 0; k < 30; ++k) {
    const BallObservation seen = SeeBall(robot, ball);
    ekf.Correct({}, &seen, {});
  }
  EXPECT_NEAR(ekf.ball().x(), ball.x(), 0.02);
  EXPECT_NEAR(ekf.ball().y(), ball.y(), 0.02);
  EXPECT_DOUBLE_EQ(ekf.pose().x, robot.x);  // exactly: no gain from the ball rows to the pose
  EXPECT_DOUBLE_EQ(ekf.pose().y, robot.y);
  EXPECT_DOUBLE_EQ(ekf.pose().theta, robot.theta);
}

TEST(BallEkfTest, ABallPutElsewhereIsPlacedAfreshAfterAFewSightings) {
  const Pose2 robot{0, 0, 0};
  BallEkf ekf({}, robot);
  const Eigen::Vector2d here(1.0, -0.5), there(1.2, 0.8);  // 1.3 m apart: picked up and put down
  for (int k = 0; k < 60; ++k) {
    const BallObservation seen = SeeBall(robot, here);
    ekf.Predict({0, 0, 0}, 0.033);
    ekf.Correct({}, &seen, {});
  }
  const BallObservation once = SeeBall(robot, there);  // one stray sighting moves it, but not there
  ekf.Correct({}, &once, {});
  EXPECT_GT((ekf.ball() - there).norm(), 0.6);
  const BallObservation back = SeeBall(robot, here);
  ekf.Correct({}, &back, {});
  for (int k = 0; k < BallEkf::Params{}.jump_frames; ++k) {  // then sightings frame after frame
    const BallObservation seen = SeeBall(robot, there);
    ekf.Correct({}, &seen, {});
  }
  EXPECT_LT((ekf.ball() - there).norm(), 0.05) << ekf.ball().transpose();
}

TEST(BallEkfTest, TeammatesLocateABallTheRobotDoesNotSee) {
  BallEkf ekf({}, {0, 0, 0});
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit;
  const Eigen::Vector2d ball(-1.2, 0.9);
  for (int k = 0; k < 20; ++k) {
    ekf.Predict({0.01, 0, 0}, 0.033);
    TeammateBall mate;
    mate.p_W = ball + 0.1 * Eigen::Vector2d(unit(rng), unit(rng));
    mate.covariance = 0.01 * Eigen::Matrix2d::Identity();
    mate.age = 0.2;
    const TeammateBall mates[] = {mate};
    ekf.Correct({}, nullptr, mates);
  }
  EXPECT_LT((ekf.ball() - ball).norm(), 0.1);
  // An estimate too old is ignored.
  BallEkf other({}, {0, 0, 0});
  TeammateBall stale;
  stale.p_W = ball;
  stale.age = 10;
  const TeammateBall stale_mates[] = {stale};
  other.Correct({}, nullptr, stale_mates);
  EXPECT_LT(other.ball().norm(), 1e-12);
}

TEST(BallEkfTest, TheBallStaysPutWhileTheRobotWalks) {
  Pose2 robot{0, 0, 0};
  BallEkf ekf({}, robot);
  const Eigen::Vector2d ball(1.0, 0.0);
  for (int k = 0; k < 20; ++k) {
    const BallObservation seen = SeeBall(robot, ball);
    ekf.Correct({}, &seen, {});
  }
  const Pose2 u{0.02, 0.0, 0.02};
  for (int k = 0; k < 25; ++k) {  // walk a curve, the ball out of sight
    robot = Compose(robot, u);
    ekf.Predict(u, 0.033);
  }
  EXPECT_NEAR(ekf.ball().x(), 1.0, 0.03);
  EXPECT_NEAR(ekf.pose().x, robot.x, 1e-9);
  EXPECT_GT(ekf.ball_covariance()(0, 0), 0);
}

}  // namespace
}  // namespace uchile::localization
