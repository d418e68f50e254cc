#include "uchilsim/trial/trial.h"

#include <cmath>
#include <filesystem>

#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"

namespace uchile::sim {

namespace fs = std::filesystem;

namespace {

/// A carpet with nothing on it ("carpet" in its name gives it the paws' friction).
Description OpenCarpet() {
  Description carpet;
  carpet.name = carpet.source = carpet.root_link = "open_carpet";
  Link link;
  link.name = "open_carpet";
  Collision slab;
  slab.name = "carpet";
  slab.X_LG.translation() = Eigen::Vector3d(0, 0, -0.005);
  slab.geometry.type = Geometry::Type::kBox;
  slab.geometry.box_size = Eigen::Vector3d(200, 200, 0.01);
  link.collisions.push_back(slab);
  carpet.links.push_back(link);
  return carpet;
}

}  // namespace

Trial::Trial(const TrialSetup& setup)
    : config_(fs::path(setup.root) / "config", "", setup.scenario),
      model_(RobotModel::Load(fs::path(setup.root) / "models", setup.model)) {
  const FieldSpec field = FieldSpec::Load(fs::path(setup.root) / "models/field/field_2005.yaml");
  physics_ = std::make_unique<PhysicsWorld>(setup.physics ? *setup.physics
                                                           : LoadParams<PhysicsParams>(config_, "physics", nullptr));
  physics_->AddStatic(setup.ground == TrialSetup::Ground::kField2005 ? BuildFieldDescription(field) : OpenCarpet());
  // Without a ball asked for, it waits where no robot goes: behind a goal.
  const Eigen::Vector2d ball = setup.ball.value_or(Eigen::Vector2d(field.length / 2 + 0.28, field.width / 2 + 0.18));
  physics_->AddBall(BuildBallDescription(field), Eigen::Vector3d(ball.x(), ball.y(), field.ball_radius));
  if (!(setup.robot_mass_scale > 0)) throw ConfigError("TrialSetup: robot_mass_scale must be > 0");
  Description robot = LoadUrdf(model_.description);
  for (Link& link : robot.links) {
    link.inertial.mass *= setup.robot_mass_scale;
    link.inertial.I_Cm *= setup.robot_mass_scale;
  }
  robot_ = physics_->AddRobot(robot, "blue1", Eigen::Isometry3d::Identity(), setup.posture);
  physics_->SetRobotPoseOnCarpet(robot_, setup.x, setup.y, setup.yaw, setup.posture);
  physics_->ReadRobot(robot_, &sensors_);
}

Trial::~Trial() = default;

void Trial::Command(const JointArray<double>& q, const JointArray<double>& p_gain, const JointArray<double>& i_gain,
                    const JointArray<double>& d_gain) {
  physics_->SetJointTargets(robot_, q, p_gain, i_gain, d_gain);
}

void Trial::Frame() {
  physics_->Advance(kFramePeriod);
  physics_->ReadRobot(robot_, &sensors_);
  ++frames_;
}

double Trial::yaw() const {
  const Eigen::Vector3d x = sensors_.X_WB.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double Trial::up_z() const { return sensors_.X_WB.linear()(2, 2); }

BallState Trial::ball() const { return physics_->ReadBall(); }

}  // namespace uchile::sim
