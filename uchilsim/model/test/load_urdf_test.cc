// Unit tests of uchilsim/model/load_urdf.h and description.h on tiny models written into a
// temporary folder: what the loader reads, forward kinematics, uniform inertias, and broken files
// giving ConfigErrors that name the file and the element.
#include "uchilsim/model/load_urdf.h"

#include <gtest/gtest.h>

#include "common/testing/assertions.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "common/config.h"
#include "uchilsim/model/description.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

using ::uchile::testing::Contains;

// A valid OBJ: one triangle.
const char* const kTriangleObj = "o t\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";

// A two-link arm: base (static root? no: it has mass) -> arm over a revolute joint named
// head_pan, plus a fixed, massless, collision-free frame `tip`.
struct TinyModel {
  std::string inertial_origin = R"(<origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>)";
  std::string arm_mass = "2";
  std::string arm_inertia = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>)";
  std::string joint_type = "revolute";
  std::string limit = R"(<limit lower="-1" upper="1" effort="2.5" velocity="3"/>)";
  std::string axis = R"(<axis xyz="0 0 2"/>)";
  std::string mesh = "meshes/arm.obj";
  std::string arm_material = R"(<material name="orange"><color rgba="1 0.5 0 1"/></material>)";
  std::string tip_link = R"(<link name="tip"/>)";
  std::string tail = "</robot>\n";

  std::string Text() const {
    return std::string(R"(<?xml version="1.0"?>
<robot name="tiny">
  <material name="green"><color rgba="0 0.6 0 1"/></material>
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision name="block"><origin xyz="0 0 0.5"/><geometry><box size="1 2 3"/></geometry></collision>
    <visual name="skin"><geometry><box size="1 2 3"/></geometry><material name="green"/></visual>
  </link>
  <joint name="head_pan" type=")") +
           joint_type + R"(">
    <parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    )" + axis +
           limit + R"(
  </joint>
  <link name="arm">
    <inertial>)" +
           inertial_origin + R"(<mass value=")" + arm_mass + R"("/>)" + arm_inertia + R"(</inertial>
    <collision name="ball"><geometry><sphere radius="0.25"/></geometry></collision>
    <collision name="rod"><origin xyz="0 0 1" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.4"/></geometry></collision>
    <visual name="shell"><geometry><mesh filename=")" +
           mesh + R"(" scale="2 2 2"/></geometry>)" + arm_material + R"(</visual>
  </link>
  <joint name="tip_frame" type="fixed">
    <parent link="arm"/><child link="tip"/><origin xyz="0 0 2"/>
  </joint>
  )" + tip_link +
           "\n" + tail;
  }
};

class LoadUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::path(::testing::TempDir()) / "uchile_load_urdf_test" / info->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_ / "meshes");
    std::ofstream(folder_ / "meshes" / "arm.obj") << kTriangleObj;
    file_ = folder_ / "tiny.urdf";
  }
  void TearDown() override { fs::remove_all(folder_); }

  Description Load(const TinyModel& model) const {
    std::ofstream(file_) << model.Text();
    return uchile::sim::LoadUrdf(file_);
  }
  std::string ErrorOf(const TinyModel& model) const {
    std::ofstream(file_) << model.Text();
    return ErrorOfLoading(file_);
  }
  static std::string ErrorOfLoading(const fs::path& file) {
    try {
      uchile::sim::LoadUrdf(file);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a ConfigError loading " << file;
    return "";
  }

  fs::path folder_;
  fs::path file_;
};

TEST_F(LoadUrdf, ReadsLinksInTreeOrderAndTheRoot) {
  const Description d = Load(TinyModel());
  EXPECT_EQ(d.name, "tiny");
  EXPECT_EQ(d.source, file_.string());
  EXPECT_EQ(d.root_link, "base");
  ASSERT_EQ(d.links.size(), 3u);
  EXPECT_EQ(d.links[0].name, "base");
  EXPECT_EQ(d.links[1].name, "arm");
  EXPECT_EQ(d.links[2].name, "tip");
  ASSERT_EQ(d.joints.size(), 2u);
  EXPECT_EQ(d.joints[0].name, "head_pan");
  EXPECT_EQ(d.joints[1].name, "tip_frame");
  EXPECT_EQ(d.ParentJoint("arm"), &d.joints[0]);
  EXPECT_EQ(d.ParentJoint("base"), nullptr);
}

TEST_F(LoadUrdf, ReadsRevoluteJointOriginAxisLimitsAndRobotJoint) {
  const Description d = Load(TinyModel());
  const JointDescription* joint = d.FindJoint("head_pan");
  ASSERT_NE(joint, nullptr);
  EXPECT_EQ(joint->type, JointDescription::Type::kRevolute);
  EXPECT_EQ(joint->parent, "base");
  EXPECT_EQ(joint->child, "arm");
  EXPECT_TRUE(joint->X_PJ.translation().isApprox(Eigen::Vector3d(1, 0, 0)));
  // rpy yaw 90 deg: the joint frame's x is the parent's y.
  EXPECT_TRUE(
      (joint->X_PJ.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(joint->axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalized from (0 0 2)
  EXPECT_DOUBLE_EQ(joint->lower, -1);
  EXPECT_DOUBLE_EQ(joint->upper, 1);
  EXPECT_DOUBLE_EQ(joint->max_effort, 2.5);
  EXPECT_DOUBLE_EQ(joint->max_velocity, 3);
  ASSERT_TRUE(joint->robot_joint.has_value());
  EXPECT_EQ(*joint->robot_joint, Joint::kHeadPan);
  EXPECT_EQ(d.FindJoint(Joint::kHeadPan), joint);
  EXPECT_EQ(d.FindJoint(Joint::kMouth), nullptr);
  EXPECT_EQ(d.FindJoint("tip_frame")->type, JointDescription::Type::kFixed);
  EXPECT_FALSE(d.FindJoint("tip_frame")->robot_joint.has_value());
}

TEST_F(LoadUrdf, TurnsTheInertiaIntoLinkAxesByTheInertialOriginRotation) {
  const Description d = Load(TinyModel());
  const Inertial& inertial = d.FindLink("arm")->inertial;
  EXPECT_DOUBLE_EQ(inertial.mass, 2);
  EXPECT_TRUE(inertial.p_LCm.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  // Principal moments (1, 2, 3) along the inertial frame, which is turned 90 deg about z: in
  // link axes the x and y moments swap.
  const Eigen::Matrix3d expected = Eigen::Vector3d(2, 1, 3).asDiagonal();
  EXPECT_TRUE(inertial.I_Cm.isApprox(expected, 1e-12)) << inertial.I_Cm;
  EXPECT_DOUBLE_EQ(d.TotalMass(), 3);
}

TEST_F(LoadUrdf, ReadsCollisionsWithTheirPoses) {
  const Description d = Load(TinyModel());
  const Link* arm = d.FindLink("arm");
  ASSERT_EQ(arm->collisions.size(), 2u);
  EXPECT_EQ(arm->collisions[0].name, "ball");
  EXPECT_EQ(arm->collisions[0].geometry.type, Geometry::Type::kSphere);
  EXPECT_DOUBLE_EQ(arm->collisions[0].geometry.radius, 0.25);
  EXPECT_EQ(arm->collisions[1].geometry.type, Geometry::Type::kCylinder);
  EXPECT_DOUBLE_EQ(arm->collisions[1].geometry.radius, 0.1);
  EXPECT_DOUBLE_EQ(arm->collisions[1].geometry.length, 0.4);
  EXPECT_TRUE(arm->collisions[1].X_LG.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
  // roll 90 deg: the cylinder's z axis lies along -y of the link.
  EXPECT_TRUE((arm->collisions[1].X_LG.linear() * Eigen::Vector3d::UnitZ())
                  .isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  const Link* base = d.FindLink("base");
  ASSERT_EQ(base->collisions.size(), 1u);
  EXPECT_TRUE(base->collisions[0].geometry.box_size.isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST_F(LoadUrdf, ResolvesMeshPathsAgainstTheUrdfFolderAndReadsMaterials) {
  const Description d = Load(TinyModel());
  const Visual& shell = d.FindLink("arm")->visuals.at(0);
  EXPECT_EQ(shell.name, "shell");
  EXPECT_EQ(shell.geometry.type, Geometry::Type::kMesh);
  EXPECT_TRUE(fs::path(shell.geometry.mesh_file).is_absolute());
  EXPECT_TRUE(fs::equivalent(shell.geometry.mesh_file, folder_ / "meshes" / "arm.obj"));
  EXPECT_TRUE(shell.geometry.mesh_scale.isApprox(Eigen::Vector3d(2, 2, 2)));
  // A material given in the visual.
  EXPECT_EQ(shell.material, "orange");
  EXPECT_TRUE(shell.rgba.isApprox(Eigen::Vector4d(1, 0.5, 0, 1)));
  EXPECT_EQ(shell.color_class, ColorClass::kOrange);
  // A material defined at robot level and named in the visual.
  const Visual& skin = d.FindLink("base")->visuals.at(0);
  EXPECT_EQ(skin.material, "green");
  EXPECT_TRUE(skin.rgba.isApprox(Eigen::Vector4d(0, 0.6, 0, 1), 1e-6));  // urdfdom keeps floats
  EXPECT_EQ(skin.color_class, ColorClass::kGreen);
}

TEST_F(LoadUrdf, AcceptsAbsoluteAndFileUriMeshPaths) {
  TinyModel model;
  model.mesh = (folder_ / "meshes" / "arm.obj").string();
  EXPECT_EQ(Load(model).FindLink("arm")->visuals[0].geometry.mesh_file, model.mesh);
  model.mesh = "file://" + (folder_ / "meshes" / "arm.obj").string();
  EXPECT_EQ(Load(model).FindLink("arm")->visuals[0].geometry.mesh_file,
            (folder_ / "meshes" / "arm.obj").string());
}

TEST_F(LoadUrdf, AMasslessCollisionFreeFrameOnAFixedJointIsAllowed) {
  const Description d = Load(TinyModel());
  EXPECT_EQ(d.FindLink("tip")->inertial.mass, 0);
}

TEST_F(LoadUrdf, AStaticModelMayBeMasslessThroughout) {
  std::ofstream(file_) << R"(<robot name="field">
  <link name="ground"><collision><geometry><box size="6 4 0.01"/></geometry></collision></link>
  <joint name="goal_joint" type="fixed"><parent link="ground"/><child link="goal"/><origin xyz="3 0 0"/></joint>
  <link name="goal"><collision><geometry><box size="0.3 0.8 0.3"/></geometry></collision>
    <visual><geometry><box size="0.3 0.8 0.3"/></geometry>
      <material name="yellow"><color rgba="1 1 0 1"/></material></visual></link>
</robot>)";
  const Description d = uchile::sim::LoadUrdf(file_);
  EXPECT_EQ(d.TotalMass(), 0);
  EXPECT_EQ(d.FindLink("goal")->visuals.at(0).color_class, ColorClass::kYellow);
}

// ------------------------------------------------------------------- errors

TEST_F(LoadUrdf, MissingFileNamesTheFile) {
  const std::string message = ErrorOfLoading(folder_ / "none.urdf");
  EXPECT_TRUE(Contains(message, (folder_ / "none.urdf").string()));
}

TEST_F(LoadUrdf, BadXmlNamesTheFile) {
  TinyModel model;
  model.tail = "</robt>\n";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(Contains(message, file_.string() + ": "));
  EXPECT_TRUE(Contains(message, "not a valid URDF"));
}

TEST_F(LoadUrdf, RevoluteJointWithoutLimitsNamesFileAndJoint) {
  TinyModel model;
  model.limit = "";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(Contains(message, file_.string() + ": joint 'head_pan': "));
  EXPECT_TRUE(Contains(message, "limits"));
}

TEST_F(LoadUrdf, LimitsInTheWrongOrderNameFileAndJoint) {
  TinyModel model;
  model.limit = R"(<limit lower="1" upper="-1" effort="2.5" velocity="3"/>)";
  EXPECT_TRUE(Contains(ErrorOf(model), file_.string() + ": joint 'head_pan': limit: lower"));
}

TEST_F(LoadUrdf, ZeroEffortNamesFileAndJoint) {
  TinyModel model;
  model.limit = R"(<limit lower="-1" upper="1" effort="0" velocity="3"/>)";
  EXPECT_TRUE(Contains(ErrorOf(model), file_.string() + ": joint 'head_pan': limit: effort"));
}

TEST_F(LoadUrdf, ZeroAxisNamesFileAndJoint) {
  TinyModel model;
  model.axis = R"(<axis xyz="0 0 0"/>)";
  EXPECT_TRUE(Contains(ErrorOf(model), file_.string() + ": joint 'head_pan': axis"));
}

TEST_F(LoadUrdf, ContinuousJointIsNotSupported) {
  TinyModel model;
  model.joint_type = "continuous";
  EXPECT_TRUE(Contains(ErrorOf(model), file_.string() + ": joint 'head_pan': type continuous"));
}

TEST_F(LoadUrdf, MissingMeshNamesFileLinkVisualAndMesh) {
  TinyModel model;
  model.mesh = "meshes/gone.obj";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(
      Contains(message, file_.string() + ": link 'arm': visual 'shell': mesh 'meshes/gone.obj'"));
  EXPECT_TRUE(Contains(message, (folder_ / "meshes" / "gone.obj").string()));
}

TEST_F(LoadUrdf, MeshAssimpCannotReadNamesFileLinkAndMesh) {
  std::ofstream(folder_ / "meshes" / "junk.stl") << "this is not a mesh\n";
  TinyModel model;
  model.mesh = "meshes/junk.stl";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(
      Contains(message, file_.string() + ": link 'arm': visual 'shell': mesh 'meshes/junk.stl'"));
  EXPECT_TRUE(Contains(message, "assimp cannot read"));
}

TEST_F(LoadUrdf, PackageUrisAreRefused) {
  TinyModel model;
  model.mesh = "package://aibo/meshes/arm.obj";
  EXPECT_TRUE(Contains(ErrorOf(model), "package://"));
}

TEST_F(LoadUrdf, UndefinedMaterialNamesFileLinkAndMaterial) {
  TinyModel model;
  model.arm_material = R"(<material name="chrome"/>)";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(
      Contains(message, file_.string() + ": link 'arm': visual 'shell': material 'chrome'"));
}

TEST_F(LoadUrdf, NegativeMassNamesFileAndLink) {
  TinyModel model;
  model.arm_mass = "-2";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(Contains(message, file_.string() + ": link 'arm': inertial: mass must be positive"));
}

TEST_F(LoadUrdf, ZeroMassOnAMovingLinkNamesFileAndLink) {
  TinyModel model;
  model.arm_mass = "0";
  EXPECT_TRUE(
      Contains(ErrorOf(model), file_.string() + ": link 'arm': inertial: mass must be positive"));
}

TEST_F(LoadUrdf, AMasslessFrameWithACollisionIsRefused) {
  TinyModel model;
  model.tip_link =
      R"(<link name="tip"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>)";
  EXPECT_TRUE(
      Contains(ErrorOf(model), file_.string() + ": link 'tip': inertial: mass must be positive"));
}

TEST_F(LoadUrdf, NonPositiveDefiniteInertiaNamesFileAndLink) {
  TinyModel model;
  model.arm_inertia = R"(<inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/>)";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(Contains(
      message, file_.string() + ": link 'arm': inertial: inertia is not positive definite"));
}

TEST_F(LoadUrdf, UnparsableMassNamesFileAndLink) {
  TinyModel model;
  model.arm_mass = "heavy";
  const std::string message = ErrorOf(model);
  EXPECT_TRUE(Contains(message, file_.string() + ": link 'arm': "));
  EXPECT_TRUE(Contains(message, "heavy"));
}

TEST_F(LoadUrdf, CheckRobotJointsNamesTheSourceAndTheFirstMissingJoint) {
  const Description d = Load(TinyModel());  // has head_pan only
  try {
    CheckRobotJoints(d);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), file_.string() + ": joint 'head_tilt': missing"));
  }
}

TEST_F(LoadUrdf, CheckRobotJointsRefusesAFixedRobotJoint) {
  TinyModel model;
  model.joint_type = "fixed";
  Description d = Load(model);
  // Give it every other joint so that head_pan is the one that fails.
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (JointAt(i) == Joint::kHeadPan) continue;
    JointDescription joint;
    joint.name = std::string(JointName(JointAt(i)));
    joint.type = JointDescription::Type::kRevolute;
    d.joints.push_back(joint);
  }
  try {
    CheckRobotJoints(d);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), file_.string() + ": joint 'head_pan': must be revolute"));
  }
}

// ------------------------------------------------------------ description.h

TEST(ColorClassFromMaterial, NamesTheEightClassesAndEverythingElseIsBackground) {
  EXPECT_EQ(ColorClassFromMaterial("pink"), ColorClass::kPink);
  EXPECT_EQ(ColorClassFromMaterial("yellow"), ColorClass::kYellow);
  EXPECT_EQ(ColorClassFromMaterial("green"), ColorClass::kGreen);
  EXPECT_EQ(ColorClassFromMaterial("cyan"), ColorClass::kCyan);
  EXPECT_EQ(ColorClassFromMaterial("blue"), ColorClass::kBlue);
  EXPECT_EQ(ColorClassFromMaterial("red"), ColorClass::kRed);
  EXPECT_EQ(ColorClassFromMaterial("orange"), ColorClass::kOrange);
  EXPECT_EQ(ColorClassFromMaterial("white"), ColorClass::kWhite);
  EXPECT_EQ(ColorClassFromMaterial("robot_body"), ColorClass::kBackground);
  EXPECT_EQ(ColorClassFromMaterial(""), ColorClass::kBackground);
  EXPECT_EQ(ColorClassFromMaterial("Orange"), ColorClass::kBackground);
}

TEST_F(LoadUrdf, LinkPoseComposesJointOriginsAndRotations) {
  const Description d = Load(TinyModel());
  JointArray<double> q;
  // At zero: arm at (1, 0, 0), turned 90 deg about z; tip 2 m up from the arm.
  Eigen::Isometry3d X_BT = LinkPose(d, "tip", q);
  EXPECT_TRUE(X_BT.translation().isApprox(Eigen::Vector3d(1, 0, 2), 1e-12));
  // head_pan turns the arm a further 90 deg about z: arm x now along -x of the base.
  q[Joint::kHeadPan] = kPi / 2;
  const Eigen::Isometry3d X_BA = LinkPose(d, "arm", q);
  EXPECT_TRUE(
      (X_BA.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(LinkPose(d, "base", q).isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_THROW(LinkPose(d, "nose", q), std::invalid_argument);
}

TEST(UniformInertial, OneBoxHasTheTextbookMoments) {
  Collision box{"b", Eigen::Isometry3d::Identity(), {}};
  box.geometry.type = Geometry::Type::kBox;
  box.geometry.box_size = Eigen::Vector3d(1, 2, 3);
  box.X_LG.translation() = Eigen::Vector3d(0.5, 0, 0);
  const Inertial inertial = UniformInertial({box}, 12);
  EXPECT_TRUE(inertial.p_LCm.isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(
      inertial.I_Cm.isApprox(Eigen::Matrix3d(Eigen::Vector3d(13, 10, 5).asDiagonal()), 1e-12));
}

TEST(UniformInertial, SplitsMassByVolumeAndAddsTheParallelAxisTerms) {
  // Two equal unit spheres at x = +-1: each 1 kg, moments 0.4 each, plus 1 m^2 kg about y and z.
  Collision a{"a", Eigen::Isometry3d::Identity(), {}};
  a.geometry.type = Geometry::Type::kSphere;
  a.geometry.radius = 1;
  Collision b = a;
  a.X_LG.translation() = Eigen::Vector3d(1, 0, 0);
  b.X_LG.translation() = Eigen::Vector3d(-1, 0, 0);
  const Inertial inertial = UniformInertial({a, b}, 2);
  EXPECT_TRUE(inertial.p_LCm.isZero(1e-15));
  EXPECT_TRUE(
      inertial.I_Cm.isApprox(Eigen::Matrix3d(Eigen::Vector3d(0.8, 2.8, 2.8).asDiagonal()), 1e-12));
}

TEST(UniformInertial, TurnsACylinderByItsPose) {
  // Cylinder r 1, length 2 along z, turned to lie along x.
  Collision c{"c", Eigen::Isometry3d::Identity(), {}};
  c.geometry.type = Geometry::Type::kCylinder;
  c.geometry.radius = 1;
  c.geometry.length = 2;
  c.X_LG.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Inertial inertial = UniformInertial({c}, 12);
  // Axial 0.5 m r^2 = 6; across (3 r^2 + l^2) m / 12 = 7.
  EXPECT_TRUE(
      inertial.I_Cm.isApprox(Eigen::Matrix3d(Eigen::Vector3d(6, 7, 7).asDiagonal()), 1e-12));
}

TEST(UniformInertial, RefusesMeshesAndNothing) {
  Collision mesh{"m", Eigen::Isometry3d::Identity(), {}};
  mesh.geometry.type = Geometry::Type::kMesh;
  EXPECT_THROW(UniformInertial({mesh}, 1), std::invalid_argument);
  EXPECT_THROW(UniformInertial({}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace uchile::sim
