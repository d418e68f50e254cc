#include "uchilsim/model/description.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace uchile::sim {

ColorClass ColorClassFromMaterial(const std::string& material_name) {
  static const std::pair<const char*, ColorClass> kClasses[] = {
      {"pink", ColorClass::kPink},     {"yellow", ColorClass::kYellow},
      {"green", ColorClass::kGreen},   {"cyan", ColorClass::kCyan},
      {"blue", ColorClass::kBlue},     {"red", ColorClass::kRed},
      {"orange", ColorClass::kOrange}, {"white", ColorClass::kWhite},
  };
  for (const auto& [name, color_class] : kClasses) {
    if (material_name == name) return color_class;
  }
  return ColorClass::kBackground;
}

const Link* Description::FindLink(const std::string& link_name) const {
  for (const Link& link : links) {
    if (link.name == link_name) return &link;
  }
  return nullptr;
}

const JointDescription* Description::FindJoint(const std::string& joint_name) const {
  for (const JointDescription& joint : joints) {
    if (joint.name == joint_name) return &joint;
  }
  return nullptr;
}

const JointDescription* Description::FindJoint(Joint robot_joint) const {
  for (const JointDescription& joint : joints) {
    if (joint.robot_joint == robot_joint) return &joint;
  }
  return nullptr;
}

const JointDescription* Description::ParentJoint(const std::string& link) const {
  for (const JointDescription& joint : joints) {
    if (joint.child == link) return &joint;
  }
  return nullptr;
}

double Description::TotalMass() const {
  double mass = 0;
  for (const Link& link : links) mass += link.inertial.mass;
  return mass;
}

Eigen::Isometry3d LinkPose(const Description& description, const std::string& link,
                           const JointArray<double>& q) {
  if (!description.FindLink(link)) {
    throw std::invalid_argument("LinkPose: " + description.source + " has no link '" + link + "'");
  }
  // Walk up to the root, composing from the link outward: X_RL = X_R1 * X_12 * ... * X_nL.
  Eigen::Isometry3d X_RL = Eigen::Isometry3d::Identity();
  std::string current = link;
  for (std::size_t depth = 0; current != description.root_link; ++depth) {
    const JointDescription* joint = description.ParentJoint(current);
    if (!joint || depth > description.joints.size()) {
      throw std::invalid_argument("LinkPose: link '" + current + "' of " + description.source +
                                  " does not hang from the root '" + description.root_link + "'");
    }
    Eigen::Isometry3d X_PC = joint->X_PJ;
    if (joint->type == JointDescription::Type::kRevolute && joint->robot_joint) {
      X_PC.rotate(Eigen::AngleAxisd(q[*joint->robot_joint], joint->axis));
    }
    X_RL = X_PC * X_RL;
    current = joint->parent;
  }
  return X_RL;
}

Inertial UniformInertial(const std::vector<Collision>& collisions, double mass) {
  if (collisions.empty()) throw std::invalid_argument("UniformInertial: no collision geometry");
  struct Part {
    Eigen::Isometry3d X_LG;
    double volume;
    Eigen::Vector3d unit_moments;  // principal moments per unit mass, geometry axes
  };
  std::vector<Part> parts;
  double total_volume = 0;
  for (const Collision& collision : collisions) {
    const Geometry& g = collision.geometry;
    Part part{collision.X_LG, 0, Eigen::Vector3d::Zero()};
    switch (g.type) {
      case Geometry::Type::kBox: {
        const Eigen::Vector3d s2 = g.box_size.cwiseProduct(g.box_size);
        part.volume = g.box_size.prod();
        part.unit_moments =
            Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()) / 12.0;
        break;
      }
      case Geometry::Type::kSphere:
        part.volume = 4.0 / 3.0 * std::numbers::pi * std::pow(g.radius, 3);
        part.unit_moments = Eigen::Vector3d::Constant(0.4 * g.radius * g.radius);
        break;
      case Geometry::Type::kCylinder: {
        const double side = (3 * g.radius * g.radius + g.length * g.length) / 12.0;
        part.volume = std::numbers::pi * g.radius * g.radius * g.length;
        part.unit_moments = Eigen::Vector3d(side, side, 0.5 * g.radius * g.radius);
        break;
      }
      case Geometry::Type::kMesh:
        throw std::invalid_argument("UniformInertial: collision '" + collision.name +
                                    "' is a mesh; only boxes, spheres and cylinders carry mass");
    }
    total_volume += part.volume;
    parts.push_back(part);
  }
  Inertial inertial;
  inertial.mass = mass;
  for (const Part& part : parts)
    inertial.p_LCm += part.volume / total_volume * part.X_LG.translation();
  for (const Part& part : parts) {
    const double m = mass * part.volume / total_volume;
    const Eigen::Matrix3d R = part.X_LG.linear();
    const Eigen::Vector3d d = part.X_LG.translation() - inertial.p_LCm;
    inertial.I_Cm += m * (R * part.unit_moments.asDiagonal() * R.transpose());
    inertial.I_Cm += m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return inertial;
}

}  // namespace uchile::sim
