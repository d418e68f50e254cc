#include "common/kinematics.h"

#include <cmath>

#include "common/config.h"
#include "common/urdf_file.h"

namespace uchile {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

class ChainReader {
 public:
  explicit ChainReader(const fs::path& file) : file_(file.string()), urdf_(ParseUrdfFile(file)) {}

  /// The revolute joint `name`, checked to hang on `parent_link`.
  urdf::JointConstSharedPtr Revolute(const std::string& name, const std::string& parent_link,
                                     KinematicJoint* out) const {
    const urdf::JointConstSharedPtr joint = urdf_->getJoint(name);
    if (!joint) throw Error("joint '" + name + "'", "missing");
    if (joint->type != urdf::Joint::REVOLUTE || !joint->limits) {
      throw Error("joint '" + name + "'", "must be a revolute joint with a <limit>");
    }
    if (joint->parent_link_name != parent_link) {
      throw Error("joint '" + name + "'", "its parent must be link '" + parent_link + "', not '" +
                                              joint->parent_link_name + "'");
    }
    out->X_PJ = ToIsometry(joint->parent_to_joint_origin_transform);
    out->axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
    out->limits = {joint->limits->lower, joint->limits->upper, joint->limits->velocity};
    return joint;
  }

  /// +1 or -1 when `axis` lies along +-`direction`, else a ConfigError.
  double AxisSign(const std::string& joint, const KinematicJoint& kj, const Eigen::Vector3d& direction,
                  const char* what) const {
    const double along = kj.axis.dot(direction);
    if (std::abs(std::abs(along) - 1) > 1e-9) {
      throw Error("joint '" + joint + "'", std::string("axis must lie along ") + what);
    }
    return along > 0 ? 1.0 : -1.0;
  }

  void NoRotation(const std::string& joint, const KinematicJoint& kj) const {
    if (!kj.X_PJ.linear().isIdentity(1e-12)) {
      throw Error("joint '" + joint + "'", "origin must have rpy 0 (frames parallel to the body frame)");
    }
  }

  LegChain Leg(uchile::Leg leg) const {
    const std::string prefix(LegName(leg));
    LegChain chain;
    const auto rotator = Revolute(prefix + "_rotator", "body", &chain.rotator);
    const auto abductor = Revolute(prefix + "_abductor", rotator->child_link_name, &chain.abductor);
    const auto knee = Revolute(prefix + "_knee", abductor->child_link_name, &chain.knee);
    chain.rotator_sign = AxisSign(rotator->name, chain.rotator, Eigen::Vector3d::UnitY(), "+-y");
    chain.abductor_sign = AxisSign(abductor->name, chain.abductor, Eigen::Vector3d::UnitX(), "+-x");
    chain.knee_sign = AxisSign(knee->name, chain.knee, Eigen::Vector3d::UnitY(), "+-y");
    for (const auto& [joint, kj] : {std::pair{rotator, &chain.rotator}, {abductor, &chain.abductor}, {knee, &chain.knee}}) {
      NoRotation(joint->name, *kj);
    }
    if (!chain.abductor.X_PJ.translation().isZero(1e-12)) {
      throw Error("joint '" + abductor->name + "'", "origin must be at the rotator's (xyz 0 0 0)");
    }
    const urdf::LinkConstSharedPtr lower = urdf_->getLink(knee->child_link_name);
    for (const auto& collision : lower->collision_array) {
      if (collision->name != "paw" || !collision->geometry) continue;
      if (collision->geometry->type != urdf::Geometry::SPHERE) {
        throw Error("link '" + lower->name + "'", "collision 'paw' must be a sphere");
      }
      chain.p_LPaw = ToIsometry(collision->origin).translation();
      chain.paw_radius = static_cast<const urdf::Sphere&>(*collision->geometry).radius;
      return chain;
    }
    throw Error("link '" + lower->name + "'", "no sphere collision named 'paw'");
  }

  HeadChain Head() const {
    HeadChain head;
    const auto tilt = Revolute("head_tilt", "body", &head.tilt);
    const auto pan = Revolute("head_pan", tilt->child_link_name, &head.pan);
    const auto third = Revolute("head_nod", pan->child_link_name, &head.third);
    const double along_y = std::abs(head.third.axis.y()), along_x = std::abs(head.third.axis.x());
    if (std::abs(along_y - 1) > 1e-9 && std::abs(along_x - 1) > 1e-9) {
      throw Error("joint 'head_nod'", "axis must lie along +-y (a nod) or +-x (a roll)");
    }
    head.third_is_pitch = std::abs(along_y - 1) <= 1e-9;
    // The camera link below the third joint's child, through fixed joints only.
    const urdf::JointConstSharedPtr camera = urdf_->getJoint("camera");
    if (!camera || camera->type != urdf::Joint::FIXED) throw Error("joint 'camera'", "missing or not fixed");
    Eigen::Isometry3d X_HC = ToIsometry(camera->parent_to_joint_origin_transform);
    std::string link = camera->parent_link_name;
    while (link != third->child_link_name) {
      const urdf::LinkConstSharedPtr entry = urdf_->getLink(link);
      const urdf::JointConstSharedPtr up = entry ? entry->parent_joint : nullptr;
      if (!up || up->type != urdf::Joint::FIXED) {
        throw Error("joint 'camera'", "must hang from link '" + third->child_link_name + "' through fixed joints");
      }
      X_HC = ToIsometry(up->parent_to_joint_origin_transform) * X_HC;
      link = up->parent_link_name;
    }
    head.X_HC = X_HC;
    return head;
  }

 private:
  ConfigError Error(const std::string& element, const std::string& message) const {
    return ConfigError(file_ + ": " + element + ": " + message + " (common/kinematics.h)");
  }

  std::string file_;
  urdf::ModelInterfaceSharedPtr urdf_;
};

}  // namespace

RobotKinematics RobotKinematics::Load(const fs::path& urdf_file) {
  const ChainReader reader(urdf_file);
  RobotKinematics kinematics;
  kinematics.source_ = urdf_file.string();
  for (Leg leg : kLegs) kinematics.legs_[Index(leg)] = reader.Leg(leg);
  kinematics.head_ = reader.Head();
  return kinematics;
}

Eigen::Vector3d RobotKinematics::PawPosition(Leg leg, const LegAngles& q) const {
  const LegChain& c = legs_[Index(leg)];
  return c.rotator.Transform(q[0]) * c.abductor.Transform(q[1]) * c.knee.Transform(q[2]) * c.p_LPaw;
}

Eigen::Isometry3d RobotKinematics::CameraPose(const HeadAngles& q) const {
  return head_.tilt.Transform(q[0]) * head_.pan.Transform(q[1]) * head_.third.Transform(q[2]) * head_.X_HC;
}

}  // namespace uchile
