#pragma once
// Tiny inline Descriptions for the physics tests and benchmark: a field with a
// carpet and a post, a ball, a two-link arm and an ERS-7-like quadruped (the
// numbers of robot-and-field-data.md §1, rounded; not the real model, which is
// models/ers7/ers7.urdf).
//
// Frames: W origin on the carpet surface (z = 0); robot B at the body centre in
// the J1 plane, +x forward, +y left, +z up.

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "common/joints.h"
#include "uchilsim/model/description.h"

namespace uchile::sim::test {

inline Geometry Box(double x, double y, double z) {
  Geometry g;
  g.type = Geometry::Type::kBox;
  g.box_size = Eigen::Vector3d(x, y, z);
  return g;
}
inline Geometry Sphere(double r) {
  Geometry g;
  g.type = Geometry::Type::kSphere;
  g.radius = r;
  return g;
}
inline Geometry Cylinder(double r, double length) {
  Geometry g;
  g.type = Geometry::Type::kCylinder;
  g.radius = r;
  g.length = length;
  return g;
}
inline Eigen::Isometry3d At(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
inline Eigen::Isometry3d AtRotated(double x, double y, double z, const Eigen::Vector3d& axis, double angle) {
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(angle, axis);
}

/// A link with the inertia of a uniform box of the given size (or a point-like
/// small sphere when size is zero), its centre at p_LCm.
inline Link MakeLink(const std::string& name, double mass, const Eigen::Vector3d& p_LCm = Eigen::Vector3d::Zero(),
                     const Eigen::Vector3d& box = Eigen::Vector3d::Zero()) {
  Link link;
  link.name = name;
  link.inertial.mass = mass;
  link.inertial.p_LCm = p_LCm;
  const Eigen::Vector3d s = box.cwiseMax(0.01);
  link.inertial.I_Cm = Eigen::Vector3d(mass / 12 * (s.y() * s.y() + s.z() * s.z()),
                                       mass / 12 * (s.x() * s.x() + s.z() * s.z()),
                                       mass / 12 * (s.x() * s.x() + s.y() * s.y()))
                           .asDiagonal();
  return link;
}
inline void AddCollision(Link* link, const std::string& name, const Geometry& g,
                         const Eigen::Isometry3d& X_LG = Eigen::Isometry3d::Identity()) {
  Collision c;
  c.name = name;
  c.geometry = g;
  c.X_LG = X_LG;
  link->collisions.push_back(c);
}
inline JointDescription Revolute(const std::string& name, const std::string& parent, const std::string& child,
                                 const Eigen::Isometry3d& X_PJ, const Eigen::Vector3d& axis, double lower,
                                 double upper, double max_velocity, std::optional<Joint> robot_joint) {
  JointDescription j;
  j.name = name;
  j.type = JointDescription::Type::kRevolute;
  j.parent = parent;
  j.child = child;
  j.X_PJ = X_PJ;
  j.axis = axis.normalized();
  j.lower = lower;
  j.upper = upper;
  j.max_effort = 5.4542;
  j.max_velocity = max_velocity;
  j.robot_joint = robot_joint;
  return j;
}
inline JointDescription Fixed(const std::string& name, const std::string& parent, const std::string& child,
                              const Eigen::Isometry3d& X_PJ) {
  JointDescription j;
  j.name = name;
  j.type = JointDescription::Type::kFixed;
  j.parent = parent;
  j.child = child;
  j.X_PJ = X_PJ;
  return j;
}

/// Static field: a 6 x 4 m carpet (top at z = 0), a goal post (cylinder r 5 cm,
/// 30 cm high) at post_xy and a wall box (2 cm thick, normal -x) at x = wall_x.
inline Description TestField(const Eigen::Vector2d& post_xy = Eigen::Vector2d(1.5, 0.0), double wall_x = 2.5) {
  Description d;
  d.name = "test_field";
  d.source = "test_field (inline)";
  d.root_link = "field";
  Link field = MakeLink("field", 0);
  Link carpet = MakeLink("carpet", 0);
  AddCollision(&carpet, "carpet", Box(6.0, 4.0, 0.02), At(0, 0, -0.01));
  Link post = MakeLink("goal_post", 0);
  AddCollision(&post, "post", Cylinder(0.05, 0.3), At(0, 0, 0.15));
  Link wall = MakeLink("goal_wall", 0);
  AddCollision(&wall, "wall", Box(0.02, 1.0, 0.3), At(0.01, 0, 0.15));
  d.links = {field, carpet, post, wall};
  d.joints = {Fixed("carpet_joint", "field", "carpet", At(0, 0, 0)),
              Fixed("post_joint", "field", "goal_post", At(post_xy.x(), post_xy.y(), 0)),
              Fixed("wall_joint", "field", "goal_wall", At(wall_x, 0, 0))};
  return d;
}

/// A uniform solid ball of 50 g (as models/field/field_2005.yaml).
inline Description TestBall(double radius = 0.042) {
  Description d;
  d.name = "ball";
  d.source = "test_ball (inline)";
  d.root_link = "ball";
  Link ball = MakeLink("ball", 0.05);
  ball.inertial.I_Cm = Eigen::Matrix3d::Identity() * 0.4 * 0.05 * radius * radius;
  AddCollision(&ball, "ball", Sphere(radius));
  d.links = {ball};
  return d;
}

/// A 1 kg base box and a 20 g, 10 cm arm on a revolute joint about base +y
/// driven as `joint`, speed limit `max_speed`. The arm points along +x at q = 0.
inline Description TwoLinkArm(Joint joint = Joint::kHeadPan, double max_speed = 5.0, double arm_mass = 0.02) {
  Description d;
  d.name = "two_link_arm";
  d.source = "two_link_arm (inline)";
  d.root_link = "base";
  Link base = MakeLink("base", 1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.1, 0.1));
  AddCollision(&base, "base", Box(0.1, 0.1, 0.1));
  Link arm = MakeLink("arm", arm_mass, Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(0.1, 0.01, 0.01));
  AddCollision(&arm, "arm", Box(0.1, 0.01, 0.01), At(0.05, 0, 0));
  d.links = {base, arm};
  d.joints = {Revolute("arm_joint", "base", "arm", At(0.06, 0, 0), Eigen::Vector3d::UnitY(), -2.0, 2.0, max_speed,
                       joint)};
  return d;
}

/// An ERS-7-like quadruped with all 18 joints (1.6 kg). Universal-mergeable
/// shoulders (light rotator links), neck (light neck link) and tail.
inline Description TestQuadruped() {
  using Eigen::Vector3d;
  const double kDeg = M_PI / 180;
  Description d;
  d.name = "test_quadruped";
  d.source = "test_quadruped (inline)";
  d.root_link = "body";
  Link body = MakeLink("body", 0.613, Vector3d(0, 0, 0.0), Vector3d(0.2, 0.1, 0.09));
  AddCollision(&body, "torso", Box(0.2, 0.1, 0.09), At(0, 0, 0.01));
  d.links.push_back(body);

  struct LegSpec {
    const char* prefix;
    Joint rotator;
    double x, y, rotator_axis_y, abductor_axis_x, knee_axis_y;
  };
  const LegSpec legs[] = {
      {"front_left", Joint::kFrontLeftRotator, 0.065, 0.0625, -1, 1, -1},
      {"front_right", Joint::kFrontRightRotator, 0.065, -0.0625, -1, -1, -1},
      {"rear_left", Joint::kRearLeftRotator, -0.065, 0.0625, 1, 1, 1},
      {"rear_right", Joint::kRearRightRotator, -0.065, -0.0625, 1, -1, 1},
  };
  for (const LegSpec& leg : legs) {
    const std::string p = leg.prefix;
    const bool front = leg.x > 0;
    Link rotator = MakeLink(p + "_rotator_link", 0.05, Vector3d::Zero(), Vector3d(0.064, 0.01, 0.064));
    AddCollision(&rotator, "hub", Cylinder(0.02, 0.01), AtRotated(0, 0, 0, Vector3d::UnitX(), M_PI / 2));
    Link thigh = MakeLink(p + "_thigh", 0.073, Vector3d(0, 0, -0.04), Vector3d(0.028, 0.033, 0.065));
    AddCollision(&thigh, "thigh", Box(0.028, 0.033, 0.06), At(0, 0, -0.035));
    Link shin = MakeLink(p + "_shin", 0.073, Vector3d(0, 0, -0.04), Vector3d(0.03, 0.035, 0.06));
    AddCollision(&shin, "shin", Box(0.03, 0.035, 0.05), At(0, 0, -0.03));
    AddCollision(&shin, "paw", Sphere(0.012), At(0, 0, -0.065));
    const int base = static_cast<int>(Index(leg.rotator));
    d.links.push_back(rotator);
    d.links.push_back(thigh);
    d.links.push_back(shin);
    d.joints.push_back(Revolute(p + "_rotator", "body", p + "_rotator_link", At(leg.x, leg.y, 0),
                                Vector3d(0, leg.rotator_axis_y, 0), front ? -115 * kDeg : -130 * kDeg,
                                front ? 130 * kDeg : 115 * kDeg, 4.865, JointAt(base)));
    d.joints.push_back(Revolute(p + "_abductor", p + "_rotator_link", p + "_thigh", At(0, 0, 0),
                                Vector3d(leg.abductor_axis_x, 0, 0), -10 * kDeg, 88 * kDeg, 5.28,
                                JointAt(base + 1)));
    d.joints.push_back(Revolute(p + "_knee", p + "_thigh", p + "_shin", At(front ? 0.009 : -0.009, 0, -0.0695),
                                Vector3d(0, leg.knee_axis_y, 0), -25 * kDeg, 122 * kDeg, 5.28, JointAt(base + 2)));
  }

  Link neck = MakeLink("neck", 0.015, Vector3d(0, 0, 0.04), Vector3d(0.02, 0.02, 0.08));
  AddCollision(&neck, "neck", Cylinder(0.0117, 0.06), At(0, 0, 0.04));
  Link head_base = MakeLink("head_base", 0.01);
  Link head = MakeLink("head", 0.19, Vector3d(0.04, 0, 0), Vector3d(0.09, 0.07, 0.07));
  AddCollision(&head, "head", Box(0.09, 0.07, 0.07), At(0.03, 0, 0));
  Link mouth = MakeLink("mouth", 0.01, Vector3d(0.02, 0, 0), Vector3d(0.04, 0.03, 0.01));
  AddCollision(&mouth, "jaw", Box(0.04, 0.03, 0.01), At(0.02, 0, -0.005));
  d.links.push_back(neck);
  d.links.push_back(head_base);
  d.links.push_back(head);
  d.links.push_back(mouth);
  d.joints.push_back(Revolute("head_tilt", "body", "neck", At(0.0675, 0, 0.0195), Vector3d(0, 1, 0), -75 * kDeg, 0,
                              3.185, Joint::kHeadTilt));
  d.joints.push_back(Revolute("head_pan", "neck", "head_base", At(0, 0, 0), Vector3d(0, 0, 1), -88 * kDeg, 88 * kDeg,
                              10.057, Joint::kHeadPan));
  d.joints.push_back(Revolute("head_nod", "head_base", "head", At(0, 0, 0.08), Vector3d(0, 1, 0), -15 * kDeg,
                              45 * kDeg, 5.781, Joint::kHeadNod));
  d.joints.push_back(Revolute("mouth", "head", "mouth", At(0.04, 0, -0.0175), Vector3d(0, 1, 0), -55 * kDeg,
                              -3 * kDeg, 10.14, Joint::kMouth));

  Link tail_base = MakeLink("tail_base", 0.001);
  Link tail = MakeLink("tail", 0.005, Vector3d(-0.04, 0, 0), Vector3d(0.08, 0.01, 0.01));
  AddCollision(&tail, "tail", Box(0.08, 0.01, 0.01), At(-0.04, 0, 0));
  d.links.push_back(tail_base);
  d.links.push_back(tail);
  d.joints.push_back(Revolute("tail_tilt", "body", "tail_base", At(-0.102, 0, 0.033), Vector3d(0, 1, 0), 5 * kDeg,
                              60 * kDeg, 15.16, Joint::kTailTilt));
  d.joints.push_back(Revolute("tail_pan", "tail_base", "tail", At(0, 0, 0), Vector3d(0, 0, 1), -45 * kDeg, 45 * kDeg,
                              15.16, Joint::kTailPan));
  return d;
}

/// A stand posture for TestQuadruped [rad].
inline JointArray<double> QuadrupedStand() {
  const double kDeg = M_PI / 180;
  JointArray<double> q{};
  for (Joint j : {Joint::kFrontLeftRotator, Joint::kFrontRightRotator}) q[j] = -15 * kDeg;
  for (Joint j : {Joint::kRearLeftRotator, Joint::kRearRightRotator}) q[j] = -15 * kDeg;
  for (Joint j : {Joint::kFrontLeftAbductor, Joint::kFrontRightAbductor, Joint::kRearLeftAbductor,
                  Joint::kRearRightAbductor}) {
    q[j] = 5 * kDeg;
  }
  for (Joint j : {Joint::kFrontLeftKnee, Joint::kFrontRightKnee, Joint::kRearLeftKnee, Joint::kRearRightKnee}) {
    q[j] = 30 * kDeg;
  }
  q[Joint::kHeadTilt] = -20 * kDeg;
  q[Joint::kTailTilt] = 20 * kDeg;
  q[Joint::kMouth] = -10 * kDeg;
  return q;
}

}  // namespace uchile::sim::test
