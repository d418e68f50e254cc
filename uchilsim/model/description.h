#pragma once
// The simulator's constant description of a multibody: a robot (ERS-7,
// ERS-210), the field or the ball, loaded from a URDF file in models/ (see
// load_urdf.h). Physics (ODE), rendering (OSMesa) and the kinematics all read
// this one description: no second copy of any number.
//
// Frames follow docs/frames.md. Poses are X_parent_child (the child frame
// expressed in the parent), lengths in metres, masses in kg, angles in rad.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "common/joints.h"

namespace uchile::sim {

/// The colour class a surface belongs to, for ground-truth class images and
/// colour-table training. Taken from the URDF material name.
enum class ColorClass : int {
  kBackground = 0, kPink, kYellow, kGreen, kCyan, kBlue, kRed, kOrange, kWhite,
};
/// "pink", "yellow", "green", "cyan" (sky-blue), "blue", "red", "orange", "white";
/// any other material name is background.
ColorClass ColorClassFromMaterial(const std::string& material_name);

struct Geometry {
  enum class Type { kBox, kSphere, kCylinder, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< [m] full extents (box)
  double radius = 0;                                   ///< [m] sphere, cylinder
  double length = 0;                                   ///< [m] cylinder, along its z axis
  std::string mesh_file;                               ///< absolute path (mesh)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

struct Collision {
  std::string name;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< geometry in its link
  Geometry geometry;
};

struct Visual {
  std::string name;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  Geometry geometry;
  std::string material;                                     ///< URDF material name
  Eigen::Vector4d rgba = Eigen::Vector4d(0.5, 0.5, 0.5, 1);  ///< linear RGB in 0..1, alpha
  ColorClass color_class = ColorClass::kBackground;
};

struct Inertial {
  double mass = 0;                                          ///< [kg]; 0 for a static body
  Eigen::Vector3d p_LCm = Eigen::Vector3d::Zero();          ///< centre of mass in the link
  Eigen::Matrix3d I_Cm = Eigen::Matrix3d::Zero();           ///< [kg m^2] about Cm, link axes
};

struct Link {
  std::string name;
  Inertial inertial;
  std::vector<Collision> collisions;
  std::vector<Visual> visuals;
};

struct JointDescription {
  enum class Type { kRevolute, kFixed };
  std::string name;
  Type type = Type::kFixed;
  std::string parent;                                       ///< link names
  std::string child;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          ///< unit, in the joint frame
  double lower = 0, upper = 0;                              ///< [rad] limits
  double max_effort = 0;                                    ///< [N m]
  double max_velocity = 0;                                  ///< [rad/s]
  std::optional<Joint> robot_joint;                         ///< when the name is one of common/joints.h
};

/// A multibody as a tree of links joined by joints, rooted at `root_link`. LoadUrdf lists the links
/// depth first from the root and each joint before the links below it, so a parent always comes
/// before its children. A massless root makes the model static (the field, goals): physics
/// fixes it to the world.
struct Description {
  std::string name;     ///< the URDF robot name
  std::string source;   ///< file it was loaded from
  std::string root_link;
  std::vector<Link> links;
  std::vector<JointDescription> joints;

  const Link* FindLink(const std::string& name) const;
  const JointDescription* FindJoint(const std::string& name) const;
  /// The joint driving a robot joint, or nullptr.
  const JointDescription* FindJoint(Joint joint) const;
  /// The joint whose child is `link`, or nullptr (the root, an unknown name).
  const JointDescription* ParentJoint(const std::string& link) const;
  double TotalMass() const;
};

/// Forward kinematics: the pose X_RL of `link` in the root link R (for a robot, the body frame B)
/// with the robot joints at `q` [rad]; revolute joints that are not robot joints stay at 0. Each
/// joint moves its child to X_PJ * rotation(axis, q). Throws std::invalid_argument for a link the
/// description does not have.
Eigen::Isometry3d LinkPose(const Description& description, const std::string& link,
                           const JointArray<double>& q);

/// `mass` [kg] spread uniformly over `collisions` (boxes, spheres, cylinders, mass split by
/// volume, overlaps counted twice), as UCHILSIM models every rigid body (report section 6.2):
/// the centre of mass and the inertia about it in link axes. The model files' inertials are this
/// (tools/urdf_inertials writes them). Throws std::invalid_argument for a mesh or no collision.
Inertial UniformInertial(const std::vector<Collision>& collisions, double mass);

}  // namespace uchile::sim
