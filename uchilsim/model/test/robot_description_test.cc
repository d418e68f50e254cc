// Unit tests of the shipped robot descriptions, models/ers7/ers7.urdf and
// models/ers210/ers210.urdf, loaded through uchilsim/model/load_urdf.h: every joint with Sony's
// limits (and the same ones RobotModel reads), masses, uniform-density inertias, the joint signs
// docs/models.md states, the standing geometry, the camera frame and the meshes.
//
// Frames: B is the body (root link) frame, +x forward, +y left, +z up; C the camera's optical
// frame. Lengths in m, angles in rad.
#include <gtest/gtest.h>

#include "common/testing/assertions.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

#include "common/config.h"
#include "common/robot_model.h"
#include "uchilsim/model/description.h"
#include "uchilsim/model/load_urdf.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(UCHILE_SOURCE_ROOT) / "models";
constexpr double kDeg = std::numbers::pi / 180.0;

using ::uchile::testing::Contains;

const Description& Ers7() {
  static const Description d = LoadUrdf(kModels / "ers7" / "ers7.urdf");
  return d;
}
const Description& Ers210() {
  static const Description d = LoadUrdf(kModels / "ers210" / "ers210.urdf");
  return d;
}

struct Robot {
  const char* name;  // RobotModel name
  const Description& (*get)();
  double stand_knee;  // the knee angle of Sony's drawn reference pose
};
const std::array<Robot, 2> kRobots = {{{"ERS-7", Ers7, 30 * kDeg}, {"ERS-210", Ers210, 35 * kDeg}}};

const std::array<const char*, 4> kLegs = {"front_left", "front_right", "rear_left", "rear_right"};

const Collision& Paw(const Description& d, const std::string& leg) {
  const Link* lower = d.FindLink(leg + "_lower_leg");
  for (const Collision& c : lower->collisions) {
    if (c.geometry.type == Geometry::Type::kSphere) return c;
  }
  throw std::runtime_error(leg + ": no paw sphere");
}

Eigen::Vector3d PawCentre(const Description& d, const std::string& leg,
                          const JointArray<double>& q) {
  return LinkPose(d, leg + "_lower_leg", q) * Paw(d, leg).X_LG.translation();
}

Eigen::Vector3d Point(const Description& d, const std::string& link, const JointArray<double>& q,
                      const Eigen::Vector3d& p_L = Eigen::Vector3d::Zero()) {
  return LinkPose(d, link, q) * p_L;
}

// The ground the four paw balls stand on: unit normal n (up, in B) and the body origin's height h
// above it. Checks that the four lowest points are coplanar.
struct Ground {
  Eigen::Vector3d n;
  double body_height;
};
Ground GroundUnder(const Description& d, const JointArray<double>& q) {
  std::array<Eigen::Vector3d, 4> c;
  for (std::size_t i = 0; i < 4; ++i) c[i] = PawCentre(d, kLegs[i], q);
  Eigen::Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]).normalized();
  if (n.z() < 0) n = -n;
  EXPECT_NEAR(n.dot(c[3] - c[0]), 0.0, 1e-9) << d.name << ": paw balls not in a plane";
  const double radius = Paw(d, kLegs[0]).geometry.radius;
  for (const char* leg : kLegs) EXPECT_DOUBLE_EQ(Paw(d, leg).geometry.radius, radius) << leg;
  return {n, n.dot(Eigen::Vector3d::Zero() - c[0]) + radius};
}

JointArray<double> StandPose(double knee) {
  JointArray<double> q;
  for (Joint j : {Joint::kFrontLeftKnee, Joint::kFrontRightKnee, Joint::kRearLeftKnee,
                  Joint::kRearRightKnee}) {
    q[j] = knee;
  }
  return q;
}

// ------------------------------------------------------------ joints

TEST(RobotDescription, BothRobotsLoadWithAllEighteenJoints) {
  for (const Robot& robot : kRobots) {
    const Description& d = robot.get();
    EXPECT_EQ(d.name, robot.name);
    EXPECT_EQ(d.root_link, "body");
    EXPECT_NO_THROW(CheckRobotJoints(d)) << robot.name;
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const JointDescription* joint = d.FindJoint(JointAt(i));
      ASSERT_NE(joint, nullptr) << robot.name << " " << JointName(JointAt(i));
      EXPECT_EQ(joint->name, JointName(JointAt(i)));
      EXPECT_EQ(joint->type, JointDescription::Type::kRevolute);
    }
  }
}

TEST(RobotDescription, JointLimitsAndSpeedsAreTheOnesRobotModelReads) {
  for (const Robot& robot : kRobots) {
    const RobotModel model = RobotModel::Load(kModels, robot.name);
    const Description& d = robot.get();
    EXPECT_TRUE(fs::equivalent(model.description, d.source)) << model.description;
    for (std::size_t i = 0; i < kNumJoints; ++i) {
      const JointDescription& joint = *d.FindJoint(JointAt(i));
      const JointLimits& limits = model.joints.values[i];
      EXPECT_EQ(joint.lower, limits.min_position) << robot.name << " " << joint.name;
      EXPECT_EQ(joint.upper, limits.max_position) << robot.name << " " << joint.name;
      EXPECT_EQ(joint.max_velocity, limits.max_speed) << robot.name << " " << joint.name;
      EXPECT_DOUBLE_EQ(joint.max_effort, 5.4542) << robot.name << " " << joint.name;  // [WB-PROTO]
    }
  }
}

TEST(RobotDescription, Ers7FrontAndRearRotatorLimitsAreSplitFrontRear) {
  // SONY7 2.1.1 read front/rear: front J1 -115..130, rear -130..115.
  for (Joint j : {Joint::kFrontLeftRotator, Joint::kFrontRightRotator}) {
    EXPECT_NEAR(Ers7().FindJoint(j)->lower, -115 * kDeg, 1e-12);
    EXPECT_NEAR(Ers7().FindJoint(j)->upper, 130 * kDeg, 1e-12);
  }
  for (Joint j : {Joint::kRearLeftRotator, Joint::kRearRightRotator}) {
    EXPECT_NEAR(Ers7().FindJoint(j)->lower, -130 * kDeg, 1e-12);
    EXPECT_NEAR(Ers7().FindJoint(j)->upper, 115 * kDeg, 1e-12);
  }
}

// The signs docs/models.md and the URDF headers state, checked by moving each joint.
TEST(RobotDescription, PositiveLegAnglesSwingLegsAwayFromTheBodyCentre) {
  for (const Robot& robot : kRobots) {
    const Description& d = robot.get();
    const JointArray<double> zero;
    for (const std::string leg : kLegs) {
      const double fore = leg.starts_with("front") ? 1 : -1;  // away from the centre along x
      const double side = leg.ends_with("left") ? 1 : -1;     // away from the centre along y
      const Eigen::Vector3d p0 = PawCentre(d, leg, zero);
      JointArray<double> q;
      q[*JointFromName(leg + "_rotator")] = 0.2;
      EXPECT_GT(fore * (PawCentre(d, leg, q) - p0).x(), 0.01)
          << robot.name << " " << leg << " rotator";
      q = zero;
      q[*JointFromName(leg + "_abductor")] = 0.2;
      EXPECT_GT(side * (PawCentre(d, leg, q) - p0).y(), 0.01)
          << robot.name << " " << leg << " abductor";
      q = zero;
      q[*JointFromName(leg + "_knee")] = 0.2;
      EXPECT_GT(fore * (PawCentre(d, leg, q) - p0).x(), 0.005)
          << robot.name << " " << leg << " knee";
    }
  }
}

TEST(RobotDescription, HeadSigns) {
  for (const Robot& robot : kRobots) {
    const Description& d = robot.get();
    const JointArray<double> zero;
    const Eigen::Vector3d optical_axis0 = LinkPose(d, "camera", zero).linear().col(2);
    EXPECT_TRUE(optical_axis0.isApprox(Eigen::Vector3d::UnitX(), 1e-12)) << robot.name;
    JointArray<double> q;
    q[Joint::kHeadPan] = 0.3;  // looks left
    EXPECT_GT(LinkPose(d, "camera", q).linear().col(2).y(), 0.2) << robot.name;
    q = zero;
    q[Joint::kHeadTilt] = -0.3;  // looks down
    EXPECT_LT(LinkPose(d, "camera", q).linear().col(2).z(), -0.2) << robot.name;
    q = zero;
    q[Joint::kMouth] = -0.5;  // opens: the jaw's front drops
    const Eigen::Vector3d tip(0.03, 0, 0);
    EXPECT_LT(Point(d, "jaw", q, tip).z(), Point(d, "jaw", zero, tip).z() - 0.005) << robot.name;
  }
  // ERS-7 nod: positive pitches the head nose up.
  JointArray<double> q;
  q[Joint::kHeadNod] = 0.3;
  EXPECT_GT(LinkPose(Ers7(), "camera", q).linear().col(2).z(), 0.2);
  // ERS-210 roll: positive moves the top of the head to the right (-y).
  EXPECT_LT(LinkPose(Ers210(), "head", q).linear().col(2).y(), -0.2);
}

TEST(RobotDescription, TailSigns) {
  for (const Robot& robot : kRobots) {
    const Description& d = robot.get();
    const JointArray<double> zero;
    const Eigen::Vector3d tip = d.FindLink("tail")->collisions.at(0).X_LG.translation();
    JointArray<double> q;
    q[Joint::kTailPan] = 0.3;  // tip to the right
    EXPECT_LT(Point(d, "tail", q, tip).y(), Point(d, "tail", zero, tip).y() - 0.005) << robot.name;
  }
  JointArray<double> q;
  q[Joint::kTailTilt] = 0.3;
  const Eigen::Vector3d tip7 = Ers7().FindLink("tail")->collisions.at(0).X_LG.translation();
  EXPECT_GT(Point(Ers7(), "tail", q, tip7).x(),
            Point(Ers7(), "tail", {}, tip7).x() + 0.005);  // forward
  const Eigen::Vector3d tip210 = Ers210().FindLink("tail")->collisions.at(0).X_LG.translation();
  EXPECT_GT(Point(Ers210(), "tail", q, tip210).z(),
            Point(Ers210(), "tail", {}, tip210).z() + 0.003);  // up
}

// ------------------------------------------------------------ masses and inertias

TEST(RobotDescription, TotalMassIsTheWebotsSum) {
  // WB-PROTO link masses sum to 1.628 kg (ears folded into the head, the jaw taken out of it).
  EXPECT_NEAR(Ers7().TotalMass(), 1.628, 1e-9);
  EXPECT_NEAR(Ers210().TotalMass(), 1.628, 1e-9);
}

std::string InertialXml(const Inertial& inertial) {
  std::ostringstream out;
  out.precision(6);
  const Eigen::Matrix3d& I = inertial.I_Cm;
  out << "<origin xyz=\"" << inertial.p_LCm.x() << " " << inertial.p_LCm.y() << " "
      << inertial.p_LCm.z() << "\" rpy=\"0 0 0\"/> <inertia ixx=\"" << I(0, 0) << "\" ixy=\""
      << I(0, 1) << "\" ixz=\"" << I(0, 2) << "\" iyy=\"" << I(1, 1) << "\" iyz=\"" << I(1, 2)
      << "\" izz=\"" << I(2, 2) << "\"/>";
  return out.str();
}

TEST(RobotDescription, InertialsAreTheMassSpreadUniformlyOverTheCollisions) {
  for (const Robot& robot : kRobots) {
    for (const Link& link : robot.get().links) {
      if (link.inertial.mass == 0) {
        EXPECT_EQ(link.name, "camera") << robot.name << ": only the camera frame is massless";
        continue;
      }
      const Inertial expected = UniformInertial(link.collisions, link.inertial.mass);
      const double tensor_error =
          (link.inertial.I_Cm - expected.I_Cm).norm() / expected.I_Cm.norm();
      const double com_error = (link.inertial.p_LCm - expected.p_LCm).norm();
      EXPECT_LT(tensor_error, 0.01)
          << robot.name << " link '" << link.name << "': run tools/urdf_inertials, or write "
          << InertialXml(expected);
      EXPECT_LT(com_error, 1e-5) << robot.name << " link '" << link.name << "': write "
                                 << InertialXml(expected);
    }
  }
}

// ------------------------------------------------------------ standing geometry

void ExpectStandsOnItsPaws(const Robot& robot, const JointArray<double>& q, const char* pose) {
  const Ground ground = GroundUnder(robot.get(), q);
  std::cout << robot.name << " " << pose << ": body origin " << ground.body_height * 1000
            << " mm above the ground plane, body pitch "
            << -std::atan2(ground.n.x(), ground.n.z()) / kDeg << " deg nose down\n";
  EXPECT_GT(ground.body_height, 0.12) << robot.name << " " << pose;
  EXPECT_LT(ground.body_height, 0.16) << robot.name << " " << pose;
  // Standing on its paws: nothing else of the robot reaches below the ground plane.
  for (const Link& link : robot.get().links) {
    const Eigen::Isometry3d X_BL = LinkPose(robot.get(), link.name, q);
    for (const Collision& c : link.collisions) {
      if (c.geometry.type != Geometry::Type::kBox) continue;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                                (corner & 4) ? 0.5 : -0.5);
        const Eigen::Vector3d p = X_BL * (c.X_LG * s.cwiseProduct(c.geometry.box_size));
        EXPECT_GT(ground.n.dot(p) + ground.body_height, 0.005)
            << robot.name << " " << pose << " " << link.name;
      }
    }
  }
}

TEST(RobotDescription, StandsWithTheBodyAbout14CmUpAtTheZeroPose) {
  for (const Robot& robot : kRobots) ExpectStandsOnItsPaws(robot, {}, "all-zero pose");
}

TEST(RobotDescription, StandsWithTheBodyAbout14CmUpInSonysReferencePose) {
  for (const Robot& robot : kRobots)
    ExpectStandsOnItsPaws(robot, StandPose(robot.stand_knee), "reference pose");
}

TEST(RobotDescription, Ers7ReferencePoseMatchesSonysDrawing) {
  // SONY7 p.4, lower legs at 30 deg: J1 axes about 141 (front) and 146 (rear) mm above the paw
  // bottoms, paws 37.3 mm ahead of the front J1 line and 30.3 mm behind the rear one.
  const JointArray<double> q = StandPose(30 * kDeg);
  const double r = Paw(Ers7(), "front_left").geometry.radius;
  const Eigen::Vector3d front = PawCentre(Ers7(), "front_left", q);
  const Eigen::Vector3d rear = PawCentre(Ers7(), "rear_left", q);
  EXPECT_NEAR(-(front.z() - r), 0.141, 0.0015);
  EXPECT_NEAR(-(rear.z() - r), 0.146, 0.0015);
  EXPECT_NEAR(front.x() - 0.065, 0.0373, 0.001);
  EXPECT_NEAR(-0.065 - rear.x(), 0.0303, 0.001);
  // Paws 134.4 mm apart laterally (front view) [SONY7].
  EXPECT_NEAR(front.y() - PawCentre(Ers7(), "front_right", q).y(), 0.1344, 1e-9);
}

TEST(RobotDescription, Ers210ReferencePoseMatchesSonysDrawing) {
  // SONY210: knee to ground 64.9 (front, paw 22.4 ahead of the knee) and 74.9 mm (rear, 16.6
  // behind); upper leg 64 mm with the knee 12.8 mm off the J1 line.
  const JointArray<double> q = StandPose(35 * kDeg);
  const double r = Paw(Ers210(), "front_left").geometry.radius;
  const Eigen::Vector3d front = PawCentre(Ers210(), "front_left", q);
  const Eigen::Vector3d rear = PawCentre(Ers210(), "rear_left", q);
  EXPECT_NEAR(-(front.z() - r), 0.064 + 0.0649, 1e-6);
  EXPECT_NEAR(-(rear.z() - r), 0.064 + 0.0749, 1e-6);
  EXPECT_NEAR(front.x() - 0.0595, 0.0128 + 0.0224, 1e-6);
  EXPECT_NEAR(-0.0595 - rear.x(), 0.0128 + 0.0166, 1e-6);
}

// ------------------------------------------------------------ camera

void ExpectOpticalFrame(const Eigen::Matrix3d& R_BC, const std::string& what) {
  EXPECT_TRUE(R_BC.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-12)) << what << ": x_C is right";
  EXPECT_TRUE(R_BC.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12)) << what << ": y_C is down";
  EXPECT_TRUE(R_BC.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12)) << what << ": z_C is forward";
}

TEST(RobotDescription, Ers7CameraIs81MmAheadOfAndBelowTheNodAxis) {
  const JointDescription* camera = Ers7().FindJoint("camera");
  ASSERT_NE(camera, nullptr);
  EXPECT_EQ(camera->parent, "head");
  EXPECT_EQ(camera->type, JointDescription::Type::kFixed);
  // SONY7 p.4, TK-KIN: 81.06 mm ahead of the tilt2 axis, 14.6 mm below it.
  EXPECT_TRUE(camera->X_PJ.translation().isApprox(Eigen::Vector3d(0.08106, 0, -0.0146), 1e-12));
  ExpectOpticalFrame(camera->X_PJ.linear(), "ERS-7 camera in the head");
  // At the zero pose: tilt1 axis (67.5, 0, 19.5) mm, tilt2 80 mm above it.
  const Eigen::Isometry3d X_BC = LinkPose(Ers7(), "camera", {});
  EXPECT_TRUE(X_BC.translation().isApprox(
      Eigen::Vector3d(0.0675 + 0.08106, 0, 0.0195 + 0.080 - 0.0146), 1e-12));
  ExpectOpticalFrame(X_BC.linear(), "ERS-7 camera at the zero pose");
}

TEST(RobotDescription, Ers210CameraIs66MmAheadOfTheRollAxis) {
  const JointDescription* camera = Ers210().FindJoint("camera");
  ASSERT_NE(camera, nullptr);
  EXPECT_TRUE(camera->X_PJ.translation().isApprox(Eigen::Vector3d(0.0666, 0, 0), 1e-12));
  const Eigen::Isometry3d X_BC = LinkPose(Ers210(), "camera", {});
  EXPECT_TRUE(
      X_BC.translation().isApprox(Eigen::Vector3d(0.075 + 0.0666, 0, 0.050 + 0.048), 1e-12));
  ExpectOpticalFrame(X_BC.linear(), "ERS-210 camera at the zero pose");
}

TEST(RobotDescription, TheCameraLooksOutOfTheHead) {
  // No visual or collision of the head reaches in front of the camera's centre.
  for (const Robot& robot : kRobots) {
    const Description& d = robot.get();
    const double camera_x = d.FindJoint("camera")->X_PJ.translation().x();
    for (const Collision& c : d.FindLink("head")->collisions) {
      EXPECT_LT(c.X_LG.translation().x() + c.geometry.box_size.x() / 2, camera_x) << robot.name;
    }
  }
}

// ------------------------------------------------------------ collisions and visuals

// Axis-aligned bounds of a collision in B at pose q.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds(const Eigen::Isometry3d& X_BG,
                                                   const Geometry& g) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d R = X_BG.linear();
  switch (g.type) {
    case Geometry::Type::kBox:
      half = R.cwiseAbs() * (g.box_size / 2);
      break;
    case Geometry::Type::kSphere:
      half = Eigen::Vector3d::Constant(g.radius);
      break;
    case Geometry::Type::kCylinder: {
      const Eigen::Vector3d axis = R.col(2);
      for (int i = 0; i < 3; ++i) {
        half[i] = std::abs(axis[i]) * g.length / 2 +
                  g.radius * std::sqrt(std::max(0.0, 1 - axis[i] * axis[i]));
      }
      break;
    }
    case Geometry::Type::kMesh:
      half = Eigen::Vector3d::Constant(1e9);
      break;
  }
  return {X_BG.translation() - half, X_BG.translation() + half};
}

TEST(RobotDescription, CollisionsOfLinksNotJoinedDoNotOverlapAtTheZeroPose) {
  for (const Robot& robot : kRobots) {
    const Description& d = robot.get();
    auto joined = [&](const std::string& a, const std::string& b) {
      for (const JointDescription& j : d.joints) {
        if ((j.parent == a && j.child == b) || (j.parent == b && j.child == a)) return true;
      }
      return false;
    };
    for (std::size_t i = 0; i < d.links.size(); ++i) {
      for (std::size_t k = i + 1; k < d.links.size(); ++k) {
        const Link& a = d.links[i];
        const Link& b = d.links[k];
        if (joined(a.name, b.name)) continue;
        for (const Collision& ca : a.collisions) {
          for (const Collision& cb : b.collisions) {
            const auto [lo_a, hi_a] = Bounds(LinkPose(d, a.name, {}) * ca.X_LG, ca.geometry);
            const auto [lo_b, hi_b] = Bounds(LinkPose(d, b.name, {}) * cb.X_LG, cb.geometry);
            const Eigen::Vector3d depth = hi_a.cwiseMin(hi_b) - lo_a.cwiseMax(lo_b);
            EXPECT_LT(depth.minCoeff(), 0.0)
                << robot.name << ": " << a.name << " '" << ca.name << "' and " << b.name << " '"
                << cb.name << "' overlap";
          }
        }
      }
    }
  }
}

TEST(RobotDescription, EveryMassiveLinkHasBoxesOrSpheresAndAMeshVisual) {
  for (const Robot& robot : kRobots) {
    for (const Link& link : robot.get().links) {
      if (link.name == "camera") {
        EXPECT_TRUE(link.collisions.empty() && link.visuals.empty());
        continue;
      }
      EXPECT_FALSE(link.collisions.empty()) << robot.name << " " << link.name;
      ASSERT_FALSE(link.visuals.empty()) << robot.name << " " << link.name;
      for (const Visual& visual : link.visuals) {
        EXPECT_EQ(visual.geometry.type, Geometry::Type::kMesh) << link.name;
        EXPECT_TRUE(fs::path(visual.geometry.mesh_file).is_absolute()) << visual.geometry.mesh_file;
        EXPECT_TRUE(fs::is_regular_file(visual.geometry.mesh_file)) << visual.geometry.mesh_file;
        EXPECT_EQ(fs::path(visual.geometry.mesh_file).parent_path(),
                  fs::path(robot.get().source).parent_path() / "meshes");
        EXPECT_EQ(visual.color_class, ColorClass::kBackground) << link.name;
        const std::string& m = visual.material;
        EXPECT_TRUE(m == "robot_body" || m == "robot_gray" || m == "robot_dark")
            << link.name << " " << m;
        EXPECT_EQ(m == "robot_body", link.name == "body")
            << link.name << ": only the body wears the jacket";
      }
    }
  }
}

// ------------------------------------------------------------ broken copies of the ERS-7

// models/ers7 copied to a temporary folder, then broken in one place.
class BrokenErs7 : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::path(::testing::TempDir()) / "uchile_robot_description_test" / info->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_.parent_path());
    fs::copy(kModels / "ers7", folder_, fs::copy_options::recursive);
    file_ = folder_ / "ers7.urdf";
    std::ifstream in(file_);
    text_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void TearDown() override { fs::remove_all(folder_); }

  void Replace(const std::string& from, const std::string& to) {
    const auto at = text_.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text_.replace(at, from.size(), to);
    std::ofstream(file_) << text_;
  }
  std::string ErrorOf(bool check_robot_joints = false) const {
    try {
      const Description d = LoadUrdf(file_);
      if (check_robot_joints) CheckRobotJoints(d);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a ConfigError";
    return "";
  }

  fs::path folder_;
  fs::path file_;
  std::string text_;
};

TEST_F(BrokenErs7, TheUnbrokenCopyLoads) {
  const Description d = LoadUrdf(file_);
  EXPECT_NO_THROW(CheckRobotJoints(d));
  EXPECT_EQ(fs::path(d.FindLink("body")->visuals.at(0).geometry.mesh_file),
            folder_ / "meshes" / "body.obj");
}

TEST_F(BrokenErs7, AMissingRobotJointNamesFileAndJoint) {
  Replace(R"(<joint name="front_left_knee")", R"(<joint name="front_left_elbow")");
  const std::string message = ErrorOf(/*check_robot_joints=*/true);
  EXPECT_TRUE(Contains(message, file_.string() + ": joint 'front_left_knee': missing"));
}

TEST_F(BrokenErs7, BadXmlNamesTheFile) {
  Replace("</robot>", "</robt>");
  EXPECT_TRUE(Contains(ErrorOf(), file_.string() + ": not a valid URDF"));
}

TEST_F(BrokenErs7, AKneeWithoutLimitsNamesFileAndJoint) {
  Replace(
      R"(<limit lower="-0.4363323129985824" upper="2.129301687433082" effort="5.4542" velocity="5.280"/>)",
      "");
  // The first knee in the file is the front left one.
  EXPECT_TRUE(Contains(ErrorOf(), file_.string() + ": joint 'front_left_knee': "));
}

TEST_F(BrokenErs7, AMissingMeshNamesFileLinkVisualAndMesh) {
  fs::remove(folder_ / "meshes" / "head_face.obj");
  const std::string message = ErrorOf();
  EXPECT_TRUE(Contains(
      message, file_.string() + ": link 'head': visual 'face': mesh 'meshes/head_face.obj'"));
}

TEST_F(BrokenErs7, ANegativeMassNamesFileAndLink) {
  Replace(R"(<mass value="0.613"/>)", R"(<mass value="-0.613"/>)");
  EXPECT_TRUE(
      Contains(ErrorOf(), file_.string() + ": link 'body': inertial: mass must be positive"));
}

TEST_F(BrokenErs7, RobotModelNamesTheUrdfWhenAJointIsMissing) {
  Replace(R"(<joint name="tail_pan")", R"(<joint name="tail_roll")");
  try {
    RobotModel::LoadFile(folder_ / "interface.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), file_.string() + ": joint 'tail_pan': missing"));
  }
}

}  // namespace
}  // namespace uchile::sim
