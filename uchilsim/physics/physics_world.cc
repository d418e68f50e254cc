#include "uchilsim/physics/physics_world.h"

#include <ode/ode.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>
#include <string_view>
#include <unordered_map>
#include <utility>

namespace uchile::sim {

namespace {

constexpr int kStaticOwner = -1;
constexpr int kBallOwner = -2;
constexpr int kMaxContacts = 16;  // ContactParams::max_contacts_per_pair upper bound
// The quadtree of moving things: a 12 m square round the centre spot (the
// carpet is 6 x 4 m), 5 levels: cells down to 0.75 m, about a robot.
constexpr dReal kQuadTreeExtent = 12.0;
constexpr int kQuadTreeDepth = 5;
// [m/s] contact-point speed below which the ball counts as rolling without slipping.
constexpr double kRollingSlip = 0.005;

enum class Surface { kCarpet, kObstacle, kBall, kPaw, kRobotBody };

// Stored as each geometry's user data (dGeomSetData).
struct GeomInfo {
  int owner = kStaticOwner;  // robot index, kStaticOwner or kBallOwner
  Surface surface = Surface::kObstacle;
  int leg = -1;  // paw of this leg (Leg), or -1
};

void InitOdeForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

// ---- conversions between Eigen and ODE (dMatrix3 is 3x4 row-major) ----

Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d RotationToEigen(const dReal* R) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = R[i * 4 + j];
  }
  return out;
}

void RotationToOde(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i * 4 + j] = R(i, j);
    out[i * 4 + 3] = 0;
  }
}

Eigen::Isometry3d BodyPose(dBodyID body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = RotationToEigen(dBodyGetRotation(body));
  X.translation() = ToEigen(dBodyGetPosition(body));
  return X;
}

void SetBodyPose(dBodyID body, const Eigen::Isometry3d& X) {
  dMatrix3 R;
  RotationToOde(X.linear(), R);
  dBodySetPosition(body, X.translation().x(), X.translation().y(), X.translation().z());
  dBodySetRotation(body, R);
}

bool NameHas(const std::string& name, std::initializer_list<std::string_view> parts) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (std::string_view part : parts) {
    if (lower.find(part) != std::string::npos) return true;
  }
  return false;
}

// Sets a universal joint's world axes. Every set call rebuilds ODE's
// reference frame from both current axes (dRFrom2Axes), so the order must never
// make the two momentarily parallel.
void SetUniversalAxes(dJointID joint, const Eigen::Vector3d& axis1, const Eigen::Vector3d& axis2) {
  dVector3 current1, current2;
  dJointGetUniversalAxis1(joint, current1);
  dJointGetUniversalAxis2(joint, current2);
  const auto parallel = [](const Eigen::Vector3d& u, const dReal* v) { return u.cross(ToEigen(v)).norm() < 1e-6; };
  const auto set1 = [&](const Eigen::Vector3d& a) { dJointSetUniversalAxis1(joint, a.x(), a.y(), a.z()); };
  const auto set2 = [&](const Eigen::Vector3d& a) { dJointSetUniversalAxis2(joint, a.x(), a.y(), a.z()); };
  if (!parallel(axis1, current2)) {
    set1(axis1);
    set2(axis2);
  } else if (!parallel(axis2, current1)) {
    set2(axis2);
    set1(axis1);
  } else {
    set1(axis1.cross(axis2));  // perpendicular to both
    set2(axis2);
    set1(axis1);
  }
}

// ---- the tree of a Description ----

struct Tree {
  int root = -1;
  std::vector<int> parent_joint;               // per link: joint index, -1 at the root
  std::vector<std::vector<int>> child_joints;  // per link
  std::vector<int> order;                      // links, parents before children
  std::vector<int> joint_parent, joint_child;  // per joint: link indices
};

Tree BuildTree(const Description& d) {
  const std::string where = (d.source.empty() ? d.name : d.source) + ": ";
  Tree tree;
  const int num_links = static_cast<int>(d.links.size());
  if (num_links == 0) throw ConfigError(where + "the description has no links");
  std::unordered_map<std::string, int> index;
  for (int i = 0; i < num_links; ++i) {
    if (!index.emplace(d.links[i].name, i).second) {
      throw ConfigError(where + "link '" + d.links[i].name + "' is defined twice");
    }
  }
  tree.parent_joint.assign(num_links, -1);
  tree.child_joints.assign(num_links, {});
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const JointDescription& joint = d.joints[j];
    const auto parent = index.find(joint.parent);
    const auto child = index.find(joint.child);
    if (parent == index.end() || child == index.end()) {
      throw ConfigError(where + "joint '" + joint.name + "' joins unknown link '" +
                        (parent == index.end() ? joint.parent : joint.child) + "'");
    }
    if (tree.parent_joint[child->second] >= 0) {
      throw ConfigError(where + "link '" + joint.child + "' is the child of two joints");
    }
    if (joint.type == JointDescription::Type::kRevolute && std::abs(joint.axis.norm() - 1) > 1e-6) {
      throw ConfigError(where + "joint '" + joint.name + "': axis must be a unit vector");
    }
    tree.parent_joint[child->second] = static_cast<int>(j);
    tree.child_joints[parent->second].push_back(static_cast<int>(j));
    tree.joint_parent.push_back(parent->second);
    tree.joint_child.push_back(child->second);
  }
  if (!d.root_link.empty()) {
    const auto root = index.find(d.root_link);
    if (root == index.end()) throw ConfigError(where + "root link '" + d.root_link + "' does not exist");
    tree.root = root->second;
  } else {
    for (int i = 0; i < num_links; ++i) {
      if (tree.parent_joint[i] < 0) {
        tree.root = i;
        break;
      }
    }
  }
  if (tree.root < 0 || tree.parent_joint[tree.root] >= 0) {
    throw ConfigError(where + "the root link must not be the child of a joint");
  }
  tree.order.push_back(tree.root);
  for (std::size_t k = 0; k < tree.order.size(); ++k) {
    for (int j : tree.child_joints[tree.order[k]]) tree.order.push_back(tree.joint_child[j]);
  }
  if (static_cast<int>(tree.order.size()) != num_links) {
    throw ConfigError(where + "some links are not connected to the root link '" +
                      d.links[tree.root].name + "'");
  }
  return tree;
}

bool IsRobotRevolute(const JointDescription& joint) {
  return joint.type == JointDescription::Type::kRevolute && joint.robot_joint.has_value();
}

// X_PC(q) of a joint: the child frame is the joint frame turned by q about the axis.
Eigen::Isometry3d JointTransform(const JointDescription& joint, double q) {
  if (joint.type != JointDescription::Type::kRevolute || q == 0) return joint.X_PJ;
  return joint.X_PJ * Eigen::AngleAxisd(q, joint.axis);
}

double JointAngle(const JointDescription& joint, const JointArray<double>& q) {
  return IsRobotRevolute(joint) ? q[*joint.robot_joint] : 0.0;
}

// Forward kinematics of every link at q into `X_WL` (sized by the caller).
void ForwardKinematics(const Description& d, const Tree& tree, const Eigen::Isometry3d& X_WB,
                       const JointArray<double>& q, std::vector<Eigen::Isometry3d>* X_WL) {
  (*X_WL)[tree.root] = X_WB;
  for (std::size_t k = 1; k < tree.order.size(); ++k) {
    const int link = tree.order[k];
    const int j = tree.parent_joint[link];
    const JointDescription& joint = d.joints[j];
    (*X_WL)[link] = (*X_WL)[tree.joint_parent[j]] * JointTransform(joint, JointAngle(joint, q));
  }
}

// Creates one ODE geometry; nullptr for meshes (not collided, decision 0005).
dGeomID CreateGeom(dSpaceID space, const Geometry& g) {
  switch (g.type) {
    case Geometry::Type::kBox:
      return dCreateBox(space, g.box_size.x(), g.box_size.y(), g.box_size.z());
    case Geometry::Type::kSphere:
      return dCreateSphere(space, g.radius);
    case Geometry::Type::kCylinder:
      return dCreateCylinder(space, g.radius, g.length);
    case Geometry::Type::kMesh:
      return nullptr;
  }
  return nullptr;
}

void CheckGeometry(const std::string& where, const std::string& link, const Geometry& g) {
  const bool ok = g.type == Geometry::Type::kMesh ||
                  (g.type == Geometry::Type::kBox && (g.box_size.array() > 0).all()) ||
                  (g.type == Geometry::Type::kSphere && g.radius > 0) ||
                  (g.type == Geometry::Type::kCylinder && g.radius > 0 && g.length > 0);
  if (!ok) throw ConfigError(where + "link '" + link + "': collision geometry with a size <= 0");
}

// Whether geometry `g` posed X_WG is unchanged (a sphere or a coaxial cylinder) or nearly so (a
// box with a square section about the axis) by rotation about the line p + s axis.
bool SymmetricAbout(const Geometry& g, const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& p,
                    const Eigen::Vector3d& axis) {
  const Eigen::Vector3d r = X_WG.translation() - p;
  if ((r - r.dot(axis) * axis).norm() > 1e-6) return false;  // centre off the axis
  const auto parallel = [&](int k) { return std::abs(X_WG.linear().col(k).dot(axis)) > 1 - 1e-9; };
  switch (g.type) {
    case Geometry::Type::kSphere:
      return true;
    case Geometry::Type::kCylinder:
      return parallel(2);
    case Geometry::Type::kBox:
      for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        if (parallel(k) && std::abs(g.box_size[a] - g.box_size[b]) < 1e-9) return true;
      }
      return false;
    case Geometry::Type::kMesh:
      return false;
  }
  return false;
}

// Joint group of a robot joint, for its servo parameters.
const ServoGroupParams& GroupOf(const ServoParams& servos, Joint joint) {
  switch (joint) {
    case Joint::kHeadTilt:
    case Joint::kHeadPan:
    case Joint::kHeadNod:
      return servos.head;
    case Joint::kFrontLeftRotator:
    case Joint::kFrontRightRotator:
    case Joint::kRearLeftRotator:
    case Joint::kRearRightRotator:
      return servos.leg_rotator;
    case Joint::kFrontLeftAbductor:
    case Joint::kFrontRightAbductor:
    case Joint::kRearLeftAbductor:
    case Joint::kRearRightAbductor:
      return servos.leg_abductor;
    case Joint::kFrontLeftKnee:
    case Joint::kFrontRightKnee:
    case Joint::kRearLeftKnee:
    case Joint::kRearRightKnee:
      return servos.leg_knee;
    case Joint::kTailTilt:
    case Joint::kTailPan:
      return servos.tail;
    case Joint::kMouth:
      return servos.mouth;
  }
  return servos.head;
}

constexpr std::array<Joint, kNumLegs> kKnees = {Joint::kFrontLeftKnee, Joint::kFrontRightKnee,
                                               Joint::kRearLeftKnee, Joint::kRearRightKnee};

enum class ServoKind { kNone, kHinge, kUniversal1, kUniversal2 };

struct Servo {
  ServoKind kind = ServoKind::kNone;
  dJointID joint = nullptr;
  dJointFeedback* feedback = nullptr;
  double urdf_effort = 0, urdf_velocity = 0;  // from the description
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double max_torque = 0, max_speed = 0;  // in use
  double q_ref = 0, kp = 0, ki = 0, kd = 0;
  double integral = 0;  // [rad s]
  double torque = 0;    // [N m] applied in the last step
  // Geometry at the start of the step, where ODE's joint feedback applies.
  Eigen::Vector3d lever = Eigen::Vector3d::Zero();  // outer body centre - anchor
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();   // joint axis in W
};

// Mass, centre and inertia of one ODE body, in the frame of its first link.
struct LumpedMass {
  double mass = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // sum m_i c_i
  struct Part {
    double mass;
    Eigen::Vector3d c;
    Eigen::Matrix3d I;
  };
  std::vector<Part> parts;

  void Add(const Inertial& inertial, const Eigen::Isometry3d& X_GL) {
    if (inertial.mass <= 0) return;
    const Eigen::Matrix3d R = X_GL.linear();
    parts.push_back({inertial.mass, X_GL * inertial.p_LCm, R * inertial.I_Cm * R.transpose()});
    mass += inertial.mass;
    first_moment += inertial.mass * parts.back().c;
  }
};

}  // namespace

// ---------------------------------------------------------------------------

struct PhysicsWorld::Impl {
  struct Link {
    int body = -1;  // index into Robot::bodies; -1: pose from its parent and joint angle
    Eigen::Isometry3d X_BodyL = Eigen::Isometry3d::Identity();
  };

  struct Robot {
    std::string name;
    Description description;
    Tree tree;
    std::vector<dBodyID> bodies;
    std::vector<int> body_first_link;                // per body: the link whose axes it uses
    std::vector<Eigen::Vector3d> body_centre;        // per body: centre of mass in that link
    std::vector<double> body_mass;                   // per body [kg]
    std::vector<Eigen::Matrix3d> body_inertia;       // per body, about the centre, links only
    struct Armature {
      int body;
      Joint joint;
      Eigen::Vector3d axis;  // in the body frame
    };
    std::vector<Armature> armatures;
    std::vector<Link> links;
    std::vector<dJointID> ode_joints;
    std::deque<dJointFeedback> feedback;
    JointArray<Servo> servos;
    JointArray<bool> has_joint{};
    dSpaceID space = nullptr;
    dBodyID root_body = nullptr;
    Eigen::Isometry3d X_BodyB = Eigen::Isometry3d::Identity();
    dJointID hold = nullptr;
    bool commanded = false;  // SetJointTargets called since the last pose reset
    std::array<bool, kNumLegs> paw_contact{};
    std::array<bool, kNumLegs> paw_contact_step{};
    struct PawAnchor {
      bool active = false;
      bool touched = false;  // in contact with the carpet this step
      Eigen::Vector3d p_W = Eigen::Vector3d::Zero();     // where the paw point touched down
      Eigen::Vector3d p_Body = Eigen::Vector3d::Zero();  // that paw point in its body
    };
    std::array<PawAnchor, kNumLegs> anchors{};
    Eigen::Vector3d v_start = Eigen::Vector3d::Zero();
    Eigen::Vector3d acceleration_B = Eigen::Vector3d::Zero();
    std::vector<Eigen::Isometry3d> link_poses;  // LinkPoses output
    std::vector<Eigen::Isometry3d> fk;          // scratch for SetRobotPose
  };

  PhysicsParams params;
  dWorldID world = nullptr;
  dSpaceID dynamic_space = nullptr;  // quadtree: robot sub-spaces and the ball
  dSpaceID static_space = nullptr;   // the field
  dJointGroupID contact_group = nullptr;
  std::deque<GeomInfo> geom_info;
  std::deque<Robot> robots;  // deque: stable addresses
  std::array<dContact, kMaxContacts> contacts{};
  unsigned long random_seed = 0;
  double time = 0;
  std::int64_t steps = 0;
  int contact_count = 0;

  dBodyID ball = nullptr;
  double ball_radius = 0;
  double ball_description_mass = 0;            // [kg] from the ball's description
  double ball_description_inertia_factor = 0;  // I / (m r^2) from it

  // PhysicsParams::ball overrides the description where it is > 0.
  double BallMass() const { return params.ball.mass > 0 ? params.ball.mass : ball_description_mass; }
  double BallInertiaFactor() const {
    return params.ball.inertia_factor > 0 ? params.ball.inertia_factor : ball_description_inertia_factor;
  }
  bool ball_on_carpet = false;
  Eigen::Vector3d p_WBallContact = Eigen::Vector3d::Zero();  // on the carpet, this step

  // Per step: contact softness from stiffness and damping.
  double contact_erp = 0.2, contact_cfm = 1e-5;

  explicit Impl(const PhysicsParams& p);
  ~Impl();

  void ApplyWorldParams();
  void ApplyBallMass();
  void ApplyServoLimits(Robot& robot);
  void ApplyBodyMasses(Robot& robot);
  void ResetServos(Robot& robot);
  void SetRobotPose(Robot& robot, const Eigen::Isometry3d& X_WB, const JointArray<double>& q);
  void UpdateServo(Servo& servo, double h);
  void ReadJoint(const Servo& servo, double* q, double* v) const;
  void CaptureServoGeometry(Servo& servo) const;
  double ServoTorque(const Servo& servo) const;
  void Collide(dGeomID o1, dGeomID o2);
  void StepOnce();
  int RunSteps(int n);
  static void NearCallback(void* data, dGeomID o1, dGeomID o2);
};

PhysicsWorld::Impl::Impl(const PhysicsParams& p) : params(p) {
  InitOdeForThisThread();
  world = dWorldCreate();
  // A quadtree over the field (anything outside still collides, in the root
  // block): ODE 0.16's hash space allocates on every collide, the quadtree not.
  const dVector3 centre = {0, 0, 0, 0};
  const dVector3 extents = {kQuadTreeExtent, kQuadTreeExtent, kQuadTreeExtent, 0};
  dynamic_space = dQuadTreeSpaceCreate(nullptr, centre, extents, kQuadTreeDepth);
  static_space = dSimpleSpaceCreate(nullptr);
  contact_group = dJointGroupCreate(0);
  dWorldSetAutoDisableFlag(world, 0);
  // Reserve ODE's step memory once, generously, so the step does not allocate.
  dWorldStepReserveInfo reserve{};
  reserve.struct_size = sizeof(reserve);
  reserve.reserve_factor = 1.5f;
  reserve.reserve_minimum = 4u << 20;
  dWorldSetStepMemoryReservationPolicy(world, &reserve);
  for (dContact& c : contacts) c = dContact{};
  ApplyWorldParams();
}

PhysicsWorld::Impl::~Impl() {
  dJointGroupDestroy(contact_group);
  dSpaceDestroy(dynamic_space);  // destroys the robot spaces and all their geometries
  dSpaceDestroy(static_space);
  dWorldDestroy(world);          // destroys bodies and joints
}

void PhysicsWorld::Impl::ApplyWorldParams() {
  const double h = params.step_size;
  dWorldSetGravity(world, params.gravity.x(), params.gravity.y(), params.gravity.z());
  dWorldSetERP(world, params.erp);
  dWorldSetCFM(world, params.cfm);
  dWorldSetQuickStepNumIterations(world, params.solver_iterations);
  dWorldSetQuickStepW(world, params.solver_sor);
  dWorldSetContactMaxCorrectingVel(world, params.contact.max_correcting_velocity);
  dWorldSetContactSurfaceLayer(world, params.contact.surface_layer);
  // Spring-damper equivalence of the ODE manual: ERP = hk/(hk+c), CFM = 1/(hk+c).
  const double hk_c = h * params.contact.stiffness + params.contact.damping;
  contact_erp = h * params.contact.stiffness / hk_c;
  contact_cfm = 1.0 / hk_c;
}

void PhysicsWorld::Impl::ApplyBallMass() {
  if (!ball) return;
  const double m = BallMass();
  const double inertia = BallInertiaFactor() * m * ball_radius * ball_radius;
  dMass mass;
  dMassSetParameters(&mass, m, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(ball, &mass);
}

void PhysicsWorld::Impl::ApplyServoLimits(Robot& robot) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    Servo& s = robot.servos.values[i];
    if (s.kind == ServoKind::kNone) continue;
    const ServoGroupParams& group = GroupOf(params.servos, JointAt(i));
    s.max_torque = group.max_torque > 0   ? group.max_torque
                   : s.urdf_effort > 0    ? s.urdf_effort
                                          : params.servos.fallback_max_torque;
    s.max_speed = group.max_speed > 0     ? group.max_speed
                  : s.urdf_velocity > 0   ? s.urdf_velocity
                                          : params.servos.fallback_max_speed;
  }
}

// Link inertia plus each servo's armature about its axis, on the driven body.
void PhysicsWorld::Impl::ApplyBodyMasses(Robot& robot) {
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    Eigen::Matrix3d I = robot.body_inertia[b];
    for (const Robot::Armature& arm : robot.armatures) {
      if (arm.body == static_cast<int>(b)) {
        I += GroupOf(params.servos, arm.joint).armature * arm.axis * arm.axis.transpose();
      }
    }
    dMass mass;
    dMassSetParameters(&mass, robot.body_mass[b], 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(robot.bodies[b], &mass);
  }
}

void PhysicsWorld::Impl::ResetServos(Robot& robot) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    Servo& s = robot.servos.values[i];
    const ServoGroupParams& group = GroupOf(params.servos, JointAt(i));
    s.kp = group.p_gain;
    s.ki = group.i_gain;
    s.kd = group.d_gain;
    s.integral = 0;
    s.torque = 0;
  }
  robot.commanded = false;
}

void PhysicsWorld::Impl::SetRobotPose(Robot& robot, const Eigen::Isometry3d& X_WB,
                                      const JointArray<double>& q) {
  JointArray<double> q_clamped = q;
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    Servo& s = robot.servos.values[i];
    if (s.kind == ServoKind::kNone) {
      q_clamped.values[i] = 0;
      continue;
    }
    q_clamped.values[i] = std::clamp(q.values[i], s.lower, s.upper);
    s.q_ref = q_clamped.values[i];
  }
  ForwardKinematics(robot.description, robot.tree, X_WB, q_clamped, &robot.fk);
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    const dBodyID body = robot.bodies[b];
    SetBodyPose(body, robot.fk[robot.body_first_link[b]] * Eigen::Translation3d(robot.body_centre[b]));
    dBodySetLinearVel(body, 0, 0, 0);
    dBodySetAngularVel(body, 0, 0, 0);
    dBodySetForce(body, 0, 0, 0);
    dBodySetTorque(body, 0, 0, 0);
    dBodyEnable(body);
  }
  if (robot.hold) dJointSetFixed(robot.hold);  // hold it where it now is
  ResetServos(robot);
  robot.v_start.setZero();
  robot.acceleration_B = X_WB.linear().transpose() * -params.gravity;
  robot.paw_contact = {};
  robot.anchors = {};
}

void PhysicsWorld::Impl::ReadJoint(const Servo& s, double* q, double* v) const {
  switch (s.kind) {
    case ServoKind::kHinge:
      *q = dJointGetHingeAngle(s.joint);
      *v = dJointGetHingeAngleRate(s.joint);
      return;
    case ServoKind::kUniversal1:
      *q = dJointGetUniversalAngle1(s.joint);
      *v = dJointGetUniversalAngle1Rate(s.joint);
      return;
    case ServoKind::kUniversal2:
      *q = dJointGetUniversalAngle2(s.joint);
      *v = dJointGetUniversalAngle2Rate(s.joint);
      return;
    case ServoKind::kNone:
      break;
  }
  *q = 0;
  *v = 0;
}

// The implicit PID of the class comment, on the joint's motor row.
void PhysicsWorld::Impl::UpdateServo(Servo& s, double h) {
  double q = 0, v = 0;
  ReadJoint(s, &q, &v);
  double fmax = 0, velocity = 0, cfm = params.cfm;
  if (s.kp > 0) {
    const double error = s.q_ref - q;
    if (s.ki > 0) {
      const double limit = s.max_torque / s.ki;  // anti-windup: |ki I| <= max_torque
      s.integral = std::clamp(s.integral + error * h, -limit, limit);
    } else {
      s.integral = 0;
    }
    const double gain = h * s.kp + s.kd;  // [N m s/rad]
    velocity = (s.kp * error + s.ki * s.integral) / gain;
    cfm = 1.0 / gain;
    // Saturation: the motor at full voltage gives at most the torque of its
    // torque-speed line, D (+-v_max - qdot) with D = torque limit / speed limit
    // (stall torque at rest, none at the speed limit). Where the PD torque at
    // the present speed asks for more, the row becomes that line; the two lines
    // cross at the switch, so the torque stays continuous.
    const double motor_damping = s.max_torque / s.max_speed;  // [N m s/rad]
    const double pd_torque = gain * (velocity - v);
    const double limit_velocity = std::copysign(s.max_speed, pd_torque);
    const double available_torque = motor_damping * (limit_velocity - v);
    if (std::abs(pd_torque) > std::abs(available_torque) || pd_torque * available_torque < 0) {
      velocity = limit_velocity;
      cfm = 1.0 / motor_damping;
    }
    fmax = s.max_torque;
  } else {
    s.integral = 0;
  }
  switch (s.kind) {
    case ServoKind::kHinge:
      dJointSetHingeParam(s.joint, dParamFMax, fmax);
      dJointSetHingeParam(s.joint, dParamCFM, cfm);
      dJointSetHingeParam(s.joint, dParamVel, velocity);
      break;
    case ServoKind::kUniversal1:
      dJointSetUniversalParam(s.joint, dParamFMax1, fmax);
      dJointSetUniversalParam(s.joint, dParamCFM1, cfm);
      dJointSetUniversalParam(s.joint, dParamVel1, velocity);
      break;
    case ServoKind::kUniversal2:
      dJointSetUniversalParam(s.joint, dParamFMax2, fmax);
      dJointSetUniversalParam(s.joint, dParamCFM2, cfm);
      dJointSetUniversalParam(s.joint, dParamVel2, velocity);
      break;
    case ServoKind::kNone:
      break;
  }
}

// Torque about the joint axis on the outer body, from ODE's joint feedback:
// the constraint wrench on that body, taken about the joint's anchor, along the
// axis (the other rows of the joint act perpendicular to it or at the anchor).
// The feedback belongs to the geometry at the start of the step, captured here.
void PhysicsWorld::Impl::CaptureServoGeometry(Servo& s) const {
  dVector3 anchor, axis;
  dBodyID outer = nullptr;
  switch (s.kind) {
    case ServoKind::kHinge:  // body 1 is the child
      dJointGetHingeAnchor(s.joint, anchor);
      dJointGetHingeAxis(s.joint, axis);
      outer = dJointGetBody(s.joint, 0);
      s.axis = ToEigen(axis);
      break;
    case ServoKind::kUniversal1:
    case ServoKind::kUniversal2:  // body 2 is the child; ODE's axes are the negated joint axes
      dJointGetUniversalAnchor(s.joint, anchor);
      if (s.kind == ServoKind::kUniversal1) {
        dJointGetUniversalAxis1(s.joint, axis);
      } else {
        dJointGetUniversalAxis2(s.joint, axis);
      }
      outer = dJointGetBody(s.joint, 1);
      s.axis = -ToEigen(axis);
      break;
    case ServoKind::kNone:
      return;
  }
  s.lever = ToEigen(dBodyGetPosition(outer)) - ToEigen(anchor);
}

double PhysicsWorld::Impl::ServoTorque(const Servo& s) const {
  const bool hinge = s.kind == ServoKind::kHinge;
  const Eigen::Vector3d force = ToEigen(hinge ? s.feedback->f1 : s.feedback->f2);
  const Eigen::Vector3d torque = ToEigen(hinge ? s.feedback->t1 : s.feedback->t2);
  return (torque + s.lever.cross(force)).dot(s.axis);
}

void PhysicsWorld::Impl::NearCallback(void* data, dGeomID o1, dGeomID o2) {
  if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
    dSpaceCollide2(o1, o2, data, &Impl::NearCallback);
    return;
  }
  static_cast<Impl*>(data)->Collide(o1, o2);
}

void PhysicsWorld::Impl::Collide(dGeomID o1, dGeomID o2) {
  const auto* a = static_cast<const GeomInfo*>(dGeomGetData(o1));
  const auto* b = static_cast<const GeomInfo*>(dGeomGetData(o2));
  if (a->owner == b->owner) return;  // no self-collision; static-static never collides
  // Order the pair: static first, then ball, then robots.
  if (b->owner == kStaticOwner || (b->owner == kBallOwner && a->owner >= 0)) {
    std::swap(a, b);
    std::swap(o1, o2);
  }
  const FrictionParams& f = params.friction;
  const BallParams& bp = params.ball;
  double mu = 0, bounce = 0;
  const bool b_is_robot = b->owner >= 0;
  if (a->owner == kStaticOwner) {
    const bool carpet = a->surface == Surface::kCarpet;
    if (b->owner == kBallOwner) {
      mu = carpet ? f.ball_carpet : f.ball_obstacle;
      bounce = carpet ? bp.restitution_carpet : bp.restitution_obstacle;
    } else {
      mu = !carpet ? f.robot_obstacle : b->surface == Surface::kPaw ? f.paw_carpet : f.body_carpet;
    }
  } else if (a->owner == kBallOwner) {
    mu = f.ball_robot;
    bounce = bp.restitution_robot;
  } else {
    mu = f.robot_robot;
  }
  // b (always moving) first, so that body 1 of the contact joints is never
  // static: the normal then pushes body 1 out and friction rows measure body 1.
  const dGeomID first = o2, second = o1;
  const int max_contacts = std::min(params.contact.max_contacts_per_pair, kMaxContacts);
  const int n = dCollide(first, second, max_contacts, &contacts[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const dBodyID body1 = dGeomGetBody(first);
  const dBodyID body2 = dGeomGetBody(second);
  // A standing paw: correct the tangential drift of the paw point that touched down.
  Eigen::Vector3d anchor_velocity = Eigen::Vector3d::Zero();
  const bool paw_on_carpet = a->owner == kStaticOwner && a->surface == Surface::kCarpet &&
                             b->surface == Surface::kPaw;
  if (paw_on_carpet && params.contact.anchor_erp > 0) {
    Robot::PawAnchor& anchor = robots[b->owner].anchors[b->leg];
    const Eigen::Isometry3d X_WBody = BodyPose(body1);
    const Eigen::Vector3d p_contact = ToEigen(contacts[0].geom.pos);
    const Eigen::Vector3d normal = ToEigen(contacts[0].geom.normal);
    anchor.touched = true;
    Eigen::Vector3d drift = Eigen::Vector3d::Zero();
    if (anchor.active) {
      drift = X_WBody * anchor.p_Body - anchor.p_W;
      drift -= drift.dot(normal) * normal;
    }
    if (!anchor.active || drift.norm() > params.contact.anchor_release_distance) {
      anchor.active = true;
      anchor.p_W = p_contact;
      anchor.p_Body = X_WBody.inverse() * p_contact;
    } else {
      anchor_velocity = -params.contact.anchor_erp / params.step_size * drift;
      const double speed = anchor_velocity.norm();
      if (speed > params.contact.anchor_max_velocity) anchor_velocity *= params.contact.anchor_max_velocity / speed;
    }
  }
  const double anchor_speed = anchor_velocity.norm();
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contacts[i].surface;
    s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    s.mu = mu;
    s.soft_erp = contact_erp;
    s.soft_cfm = contact_cfm;
    if (bounce > 0) {
      s.mode |= dContactBounce;
      s.bounce = bounce;
      s.bounce_vel = bp.bounce_min_velocity;
    }
    if (anchor_speed > 0) {
      // Friction direction 1 along the correction: body 1's contact point is driven at it.
      const Eigen::Vector3d normal = ToEigen(contacts[i].geom.normal);
      Eigen::Vector3d t1 = anchor_velocity - anchor_velocity.dot(normal) * normal;
      if (t1.norm() > 1e-12) {
        const double along = t1.norm();
        t1 /= along;
        s.mode |= dContactFDir1 | dContactMotion1;
        s.motion1 = along;
        contacts[i].fdir1[0] = t1.x();
        contacts[i].fdir1[1] = t1.y();
        contacts[i].fdir1[2] = t1.z();
      }
    }
    const dJointID joint = dJointCreateContact(world, contact_group, &contacts[i]);
    dJointAttach(joint, body1, body2);
  }
  contact_count += n;
  // Sensors: paw switches (anything but its own robot), ball on the carpet.
  if (b_is_robot && b->surface == Surface::kPaw) robots[b->owner].paw_contact_step[b->leg] = true;
  if (a->owner >= 0 && a->surface == Surface::kPaw) robots[a->owner].paw_contact_step[a->leg] = true;
  if (a->owner == kStaticOwner && a->surface == Surface::kCarpet && b->owner == kBallOwner) {
    ball_on_carpet = true;
    p_WBallContact = ToEigen(contacts[0].geom.pos);
  }
}

void PhysicsWorld::Impl::StepOnce() {
  const double h = params.step_size;
  for (Robot& robot : robots) {
    for (Servo& s : robot.servos.values) {
      if (s.kind == ServoKind::kNone) continue;
      UpdateServo(s, h);
      CaptureServoGeometry(s);
    }
    robot.paw_contact_step = {};
  }
  contact_count = 0;
  ball_on_carpet = false;
  for (Robot& robot : robots) {
    for (Robot::PawAnchor& anchor : robot.anchors) anchor.touched = false;
  }
  dSpaceCollide(dynamic_space, this, &Impl::NearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(dynamic_space), reinterpret_cast<dGeomID>(static_space), this,
                 &Impl::NearCallback);
  for (Robot& robot : robots) {  // a paw that lifted off lets go of its anchor
    for (Robot::PawAnchor& anchor : robot.anchors) anchor.active = anchor.active && anchor.touched;
  }

  // Ball rolling resistance, while it rolls on the carpet without slipping
  // (sliding friction does the rest): c_rr m g against the horizontal velocity.
  // When that would reverse the velocity within this step the ball stops.
  if (ball && ball_on_carpet && params.ball.rolling_resistance > 0) {
    const double g = params.gravity.norm();
    const Eigen::Vector3d up = g > 0 ? Eigen::Vector3d(-params.gravity / g) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(ball));
    const Eigen::Vector3d w = ToEigen(dBodyGetAngularVel(ball));
    const Eigen::Vector3d v_horizontal = v - v.dot(up) * up;
    // Velocity of the ball's point at the contact (the soft contact lets it sink a little).
    const Eigen::Vector3d slip = v + w.cross(p_WBallContact - ToEigen(dBodyGetPosition(ball))) -
                                 (v.dot(up)) * up;
    const double speed = v_horizontal.norm();
    const double deceleration = params.ball.rolling_resistance * g / (1 + BallInertiaFactor());
    if (slip.norm() <= kRollingSlip) {
      if (speed <= deceleration * h) {
        const Eigen::Vector3d v_vertical = v.dot(up) * up;
        const Eigen::Vector3d w_vertical = w.dot(up) * up;
        dBodySetLinearVel(ball, v_vertical.x(), v_vertical.y(), v_vertical.z());
        dBodySetAngularVel(ball, w_vertical.x(), w_vertical.y(), w_vertical.z());
      } else {
        const Eigen::Vector3d force =
            -params.ball.rolling_resistance * BallMass() * g / speed * v_horizontal;
        dBodyAddForce(ball, force.x(), force.y(), force.z());
      }
    }
  }

  // QuickStep reorders constraints with ODE's global random generator: give
  // every world its own sequence so that worlds do not disturb each other.
  dRandSetSeed(random_seed);
  dWorldQuickStep(world, h);
  random_seed = dRandGetSeed();
  dJointGroupEmpty(contact_group);

  for (Robot& robot : robots) {
    for (Servo& s : robot.servos.values) {
      if (s.kind != ServoKind::kNone) s.torque = ServoTorque(s);
    }
    for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
      robot.paw_contact[leg] = robot.paw_contact[leg] || robot.paw_contact_step[leg];
    }
  }
  time += h;
  ++steps;
}

int PhysicsWorld::Impl::RunSteps(int n) {
  for (Robot& robot : robots) {
    robot.v_start = ToEigen(dBodyGetLinearVel(robot.root_body));
    robot.paw_contact = {};
  }
  for (int i = 0; i < n; ++i) StepOnce();
  const double duration = n * params.step_size;
  for (Robot& robot : robots) {
    const Eigen::Vector3d a_W = (ToEigen(dBodyGetLinearVel(robot.root_body)) - robot.v_start) / duration;
    const Eigen::Matrix3d R_WB = RotationToEigen(dBodyGetRotation(robot.root_body)) * robot.X_BodyB.linear();
    robot.acceleration_B = R_WB.transpose() * (a_W - params.gravity);
  }
  return n;
}

// ---------------------------------------------------------------------------

PhysicsWorld::PhysicsWorld(const PhysicsParams& params) {
  ValidatePhysicsParams(params, "PhysicsWorld");
  impl_ = std::make_unique<Impl>(params);
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::AddStatic(const Description& field, const Eigen::Isometry3d& X_WF) {
  const Tree tree = BuildTree(field);
  const std::string where = (field.source.empty() ? field.name : field.source) + ": ";
  std::vector<Eigen::Isometry3d> X_WL(field.links.size());
  ForwardKinematics(field, tree, X_WF, JointArray<double>{}, &X_WL);
  for (std::size_t i = 0; i < field.links.size(); ++i) {
    const Link& link = field.links[i];
    for (const Collision& collision : link.collisions) {
      CheckGeometry(where, link.name, collision.geometry);
      const dGeomID geom = CreateGeom(impl_->static_space, collision.geometry);
      if (!geom) continue;
      const Eigen::Isometry3d X_WG = X_WL[i] * collision.X_LG;
      dMatrix3 R;
      RotationToOde(X_WG.linear(), R);
      dGeomSetPosition(geom, X_WG.translation().x(), X_WG.translation().y(), X_WG.translation().z());
      dGeomSetRotation(geom, R);
      GeomInfo& info = impl_->geom_info.emplace_back();
      info.owner = kStaticOwner;
      // The collision's name says what it is (the 2005 field is one link); unnamed, the link's.
      const std::string& name = collision.name.empty() ? link.name : collision.name;
      const bool carpet = NameHas(name, {"carpet", "ground", "floor", "line"});
      info.surface = carpet ? Surface::kCarpet : Surface::kObstacle;
      dGeomSetData(geom, &info);
    }
  }
}

void PhysicsWorld::AddBall(const Description& ball, const Eigen::Vector3d& p_WBall) {
  const std::string where = (ball.source.empty() ? ball.name : ball.source) + ": ";
  if (impl_->ball) throw ConfigError(where + "the world already has a ball");
  const Tree tree = BuildTree(ball);
  double radius = 0;
  for (const Collision& collision : ball.links[tree.root].collisions) {
    if (collision.geometry.type == Geometry::Type::kSphere) {
      radius = collision.geometry.radius;
      break;
    }
  }
  if (!(radius > 0)) {
    throw ConfigError(where + "the ball's root link '" + ball.links[tree.root].name +
                      "' needs a sphere collision with a radius > 0");
  }
  const Inertial& inertial = ball.links[tree.root].inertial;
  if (!(impl_->params.ball.mass > 0) && !(inertial.mass > 0)) {
    throw ConfigError(where + "the ball has no mass: give its root link one, or physics ball.mass");
  }
  impl_->ball_radius = radius;
  impl_->ball_description_mass = inertial.mass;
  impl_->ball_description_inertia_factor =
      inertial.mass > 0 ? inertial.I_Cm.trace() / 3 / (inertial.mass * radius * radius) : 0.4;
  if (!(impl_->params.ball.inertia_factor > 0) &&
      !(impl_->ball_description_inertia_factor > 0 && impl_->ball_description_inertia_factor <= 1)) {
    throw ConfigError(where + "the ball's inertia must be in (0, m r^2]: give it one, or physics ball.inertia_factor");
  }
  impl_->ball = dBodyCreate(impl_->world);
  impl_->ApplyBallMass();
  const dGeomID geom = dCreateSphere(impl_->dynamic_space, radius);
  dGeomSetBody(geom, impl_->ball);
  GeomInfo& info = impl_->geom_info.emplace_back();
  info.owner = kBallOwner;
  info.surface = Surface::kBall;
  dGeomSetData(geom, &info);
  SetBallState(p_WBall, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

int PhysicsWorld::AddRobot(const Description& description, const std::string& name,
                           const Eigen::Isometry3d& X_WB, const JointArray<double>& q) {
  Impl& w = *impl_;
  const int robot_index = static_cast<int>(w.robots.size());
  const std::string where = (description.source.empty() ? description.name : description.source) + ": ";
  if (FindRobot(name) >= 0) throw ConfigError("AddRobot: a robot named '" + name + "' exists already");
  Impl::Robot robot;
  robot.name = name;
  robot.description = description;
  robot.tree = BuildTree(description);
  const Description& d = robot.description;
  const Tree& tree = robot.tree;
  const std::size_t num_links = d.links.size();
  const JointModelParams& jp = w.params.joints;

  for (const JointDescription& joint : d.joints) {
    if (!IsRobotRevolute(joint)) continue;
    Servo& s = robot.servos[*joint.robot_joint];
    if (s.kind != ServoKind::kNone) {
      throw ConfigError(where + "joint '" + joint.name + "': robot joint '" +
                        std::string(JointName(*joint.robot_joint)) + "' is driven by two joints");
    }
    s.kind = ServoKind::kHinge;  // refined below
  }
  for (std::size_t i = 0; i < num_links; ++i) {
    for (const Collision& c : d.links[i].collisions) CheckGeometry(where, d.links[i].name, c.geometry);
  }

  // Link poses at q = 0: ODE reads every joint angle as 0 where it was attached.
  std::vector<Eigen::Isometry3d> X_WL0(num_links);
  ForwardKinematics(d, tree, X_WB, JointArray<double>{}, &X_WL0);

  // Universal joints: joint a (P -> A), light A, one joint b (A -> C), axes
  // meeting at a right angle.
  std::vector<int> universal_second(d.joints.size(), -1);  // joint a -> joint b
  std::vector<bool> is_second(d.joints.size(), false);
  std::vector<bool> kinematic(num_links, false);            // link A
  std::vector<Eigen::Vector3d> universal_anchor(d.joints.size());
  if (jp.merge_universal) {
    for (int link : tree.order) {
      const int ja = tree.parent_joint[link];
      if (ja < 0 || !IsRobotRevolute(d.joints[ja]) || is_second[ja]) continue;
      if (tree.child_joints[link].size() != 1) continue;
      const int jb = tree.child_joints[link][0];
      if (!IsRobotRevolute(d.joints[jb])) continue;
      if (d.links[link].inertial.mass > jp.universal_max_link_mass) continue;
      const Eigen::Isometry3d& X_WA = X_WL0[link];  // joint a's frame = A's frame
      const Eigen::Isometry3d X_WJb = X_WA * d.joints[jb].X_PJ;
      const Eigen::Vector3d a1 = X_WA.linear() * d.joints[ja].axis;
      const Eigen::Vector3d a2 = X_WJb.linear() * d.joints[jb].axis;
      if (std::abs(a1.dot(a2)) > 1e-6) continue;
      // Closest points of the two axis lines p1 + s a1, p2 + t a2 (a1 _|_ a2).
      const Eigen::Vector3d p1 = X_WA.translation(), p2 = X_WJb.translation();
      const Eigen::Vector3d r = p2 - p1;
      const Eigen::Vector3d q1 = p1 + r.dot(a1) * a1, q2 = p2 - r.dot(a2) * a2;
      if ((q1 - q2).norm() > 1e-4) continue;
      universal_second[ja] = jb;
      is_second[jb] = true;
      kinematic[link] = true;
      universal_anchor[ja] = 0.5 * (q1 + q2);
    }
  }

  // Rigid groups -> bodies. A group starts at the root and below every robot
  // joint (except at a merged-away link, whose pose follows its joint).
  std::vector<int> group(num_links, -1);
  for (int link : tree.order) {
    if (kinematic[link]) continue;
    const int pj = tree.parent_joint[link];
    if (pj < 0 || IsRobotRevolute(d.joints[pj])) {
      group[link] = static_cast<int>(robot.body_first_link.size());
      robot.body_first_link.push_back(link);
    } else {
      group[link] = group[tree.joint_parent[pj]];
    }
  }
  const std::size_t num_bodies = robot.body_first_link.size();
  std::vector<LumpedMass> masses(num_bodies);
  for (std::size_t i = 0; i < num_links; ++i) {
    int g = group[i];
    if (kinematic[i]) {  // a merged link's mass goes to the outer body, posed at q = 0
      g = group[tree.joint_child[tree.child_joints[i][0]]];
    }
    const Eigen::Isometry3d X_GL = X_WL0[robot.body_first_link[g]].inverse() * X_WL0[i];
    masses[g].Add(d.links[i].inertial, X_GL);
  }
  robot.space = dSimpleSpaceCreate(w.dynamic_space);
  for (std::size_t b = 0; b < num_bodies; ++b) {
    const LumpedMass& lumped = masses[b];
    double m = lumped.mass;
    Eigen::Vector3d c = m > 0 ? Eigen::Vector3d(lumped.first_moment / m) : Eigen::Vector3d::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const LumpedMass::Part& part : lumped.parts) {
      const Eigen::Vector3d r = part.c - c;
      I += part.I + part.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    m = std::max(m, jp.min_body_mass);
    // At least the inertia of a solid sphere of min_inertia_radius (light or point masses).
    const double I_min = 0.4 * m * jp.min_inertia_radius * jp.min_inertia_radius;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (I + I.transpose()));
    const Eigen::Vector3d values = eigen.eigenvalues().cwiseMax(I_min);
    I = eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
    robot.body_centre.push_back(c);
    robot.body_mass.push_back(m);
    robot.body_inertia.push_back(I);
    const dBodyID body = dBodyCreate(w.world);
    SetBodyPose(body, X_WL0[robot.body_first_link[b]] * Eigen::Translation3d(c));
    robot.bodies.push_back(body);
  }
  robot.root_body = robot.bodies[group[tree.root]];
  robot.X_BodyB = Eigen::Translation3d(-robot.body_centre[group[tree.root]]) * Eigen::Isometry3d::Identity();
  robot.links.resize(num_links);
  for (std::size_t i = 0; i < num_links; ++i) {
    if (group[i] < 0) continue;
    const int b = group[i];
    robot.links[i].body = b;
    robot.links[i].X_BodyL = Eigen::Translation3d(-robot.body_centre[b]) *
                             (X_WL0[robot.body_first_link[b]].inverse() * X_WL0[i]);
  }

  // Paws: per leg, a sphere on the lower leg (the knee's child body): one
  // named "paw" if any, else the one farthest from the knee axis origin.
  std::vector<std::pair<int, int>> paw(kNumLegs, {-1, -1});  // (link, collision)
  for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
    int knee_child = -1;
    Eigen::Vector3d knee_origin = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < d.joints.size(); ++j) {
      if (IsRobotRevolute(d.joints[j]) && *d.joints[j].robot_joint == kKnees[leg]) {
        knee_child = tree.joint_child[j];
        knee_origin = X_WL0[knee_child].translation();
      }
    }
    if (knee_child < 0 || group[knee_child] < 0) continue;
    double best = -1;
    bool best_named = false;
    for (std::size_t i = 0; i < num_links; ++i) {
      if (group[i] != group[knee_child]) continue;
      for (std::size_t c = 0; c < d.links[i].collisions.size(); ++c) {
        const Collision& collision = d.links[i].collisions[c];
        if (collision.geometry.type != Geometry::Type::kSphere) continue;
        const bool named = NameHas(collision.name, {"paw", "foot"}) || NameHas(d.links[i].name, {"paw", "foot"});
        const double distance = ((X_WL0[i] * collision.X_LG).translation() - knee_origin).norm();
        if ((named && !best_named) || (named == best_named && distance > best)) {
          best = distance;
          best_named = named;
          paw[leg] = {static_cast<int>(i), static_cast<int>(c)};
        }
      }
    }
  }

  // Geometries, in the robot's own space (never collided with itself).
  for (std::size_t i = 0; i < num_links; ++i) {
    for (std::size_t c = 0; c < d.links[i].collisions.size(); ++c) {
      const Collision& collision = d.links[i].collisions[c];
      int g = group[i];
      if (kinematic[i]) {
        // A merged link turns with the inner body about axis 1 and with the outer one about
        // axis 2: its geometry rides on the inner body when symmetric about axis 1 (a J1 rotor
        // disc), else on the outer one (a neck strut).
        const int ja = tree.parent_joint[i];
        const Eigen::Vector3d a1 = X_WL0[i].linear() * d.joints[ja].axis;
        const bool inner = SymmetricAbout(collision.geometry, X_WL0[i] * collision.X_LG, universal_anchor[ja], a1);
        g = inner ? group[tree.joint_parent[ja]] : group[tree.joint_child[tree.child_joints[i][0]]];
      }
      const Eigen::Isometry3d X_WBody =
          X_WL0[robot.body_first_link[g]] * Eigen::Translation3d(robot.body_centre[g]);
      const dGeomID geom = CreateGeom(robot.space, collision.geometry);
      if (!geom) continue;
      dGeomSetBody(geom, robot.bodies[g]);
      const Eigen::Isometry3d X_BodyG = X_WBody.inverse() * X_WL0[i] * collision.X_LG;
      dMatrix3 R;
      RotationToOde(X_BodyG.linear(), R);
      dGeomSetOffsetPosition(geom, X_BodyG.translation().x(), X_BodyG.translation().y(),
                             X_BodyG.translation().z());
      dGeomSetOffsetRotation(geom, R);
      GeomInfo& info = w.geom_info.emplace_back();
      info.owner = robot_index;
      info.surface = Surface::kRobotBody;
      for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
        if (paw[leg] == std::pair<int, int>(static_cast<int>(i), static_cast<int>(c))) {
          info.surface = Surface::kPaw;
          info.leg = static_cast<int>(leg);
        }
      }
      dGeomSetData(geom, &info);
    }
  }

  // Joints, attached at q = 0.
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const JointDescription& joint = d.joints[j];
    if (!IsRobotRevolute(joint) || is_second[j]) continue;
    const int child = tree.joint_child[j];
    const int parent_body = group[tree.joint_parent[j]];
    dJointFeedback* feedback = &robot.feedback.emplace_back();
    dJointID ode_joint = nullptr;
    if (universal_second[j] >= 0) {
      const JointDescription& second = d.joints[universal_second[j]];
      const int outer = tree.joint_child[universal_second[j]];
      const Eigen::Vector3d a1 = X_WL0[child].linear() * joint.axis;
      const Eigen::Vector3d a2 = X_WL0[outer].linear() * second.axis;
      const Eigen::Vector3d& p = universal_anchor[j];
      ode_joint = dJointCreateUniversal(w.world, nullptr);
      // Body 1 carries axis 1. ODE's angles and rates are those of body 1
      // relative to body 2, hence the negated axes.
      dJointAttach(ode_joint, robot.bodies[parent_body], robot.bodies[group[outer]]);
      dJointSetUniversalAnchor(ode_joint, p.x(), p.y(), p.z());
      SetUniversalAxes(ode_joint, -a1, -a2);
      const Eigen::Matrix3d R_BodyW = X_WL0[robot.body_first_link[group[outer]]].linear().transpose();
      robot.armatures.push_back({group[outer], *joint.robot_joint, R_BodyW * a1});
      robot.armatures.push_back({group[outer], *second.robot_joint, R_BodyW * a2});
      robot.servos[*joint.robot_joint].kind = ServoKind::kUniversal1;
      robot.servos[*second.robot_joint].kind = ServoKind::kUniversal2;
      for (const JointDescription* part : {&joint, &second}) {
        Servo& s = robot.servos[*part->robot_joint];
        s.joint = ode_joint;
        s.feedback = feedback;
      }
    } else {
      // Body 1 is the child: ODE's angle and rate are then the joint's q and qdot.
      const Eigen::Vector3d axis = X_WL0[child].linear() * joint.axis;
      const Eigen::Vector3d& p = X_WL0[child].translation();
      ode_joint = dJointCreateHinge(w.world, nullptr);
      dJointAttach(ode_joint, robot.bodies[group[child]], robot.bodies[parent_body]);
      dJointSetHingeAnchor(ode_joint, p.x(), p.y(), p.z());
      dJointSetHingeAxis(ode_joint, axis.x(), axis.y(), axis.z());
      const Eigen::Matrix3d R_BodyW = X_WL0[robot.body_first_link[group[child]]].linear().transpose();
      robot.armatures.push_back({group[child], *joint.robot_joint, R_BodyW * axis});
      Servo& s = robot.servos[*joint.robot_joint];
      s.kind = ServoKind::kHinge;
      s.joint = ode_joint;
      s.feedback = feedback;
    }
    dJointSetFeedback(ode_joint, feedback);
    robot.ode_joints.push_back(ode_joint);
  }
  for (const JointDescription& joint : d.joints) {
    if (!IsRobotRevolute(joint)) continue;
    Servo& s = robot.servos[*joint.robot_joint];
    s.urdf_effort = joint.max_effort;
    s.urdf_velocity = joint.max_velocity;
    if (joint.lower < joint.upper) {
      s.lower = joint.lower;
      s.upper = joint.upper;
    }
    robot.has_joint[*joint.robot_joint] = true;
  }
  w.ApplyServoLimits(robot);
  w.ApplyBodyMasses(robot);
  robot.link_poses.resize(num_links);
  robot.fk.resize(num_links);
  Impl::Robot& added = w.robots.emplace_back(std::move(robot));
  w.SetRobotPose(added, X_WB, q);
  return robot_index;
}

void PhysicsWorld::SetParams(const PhysicsParams& params) {
  ValidatePhysicsParams(params, "SetParams");
  Impl& w = *impl_;
  w.params = params;
  w.ApplyWorldParams();
  w.ApplyBallMass();
  for (Impl::Robot& robot : w.robots) {
    w.ApplyServoLimits(robot);
    w.ApplyBodyMasses(robot);
    if (!robot.commanded) {  // still holding with the hold gains: take the new ones
      for (std::size_t i = 0; i < kNumJoints; ++i) {
        Servo& s = robot.servos.values[i];
        const ServoGroupParams& group = GroupOf(w.params.servos, JointAt(i));
        s.kp = group.p_gain;
        s.ki = group.i_gain;
        s.kd = group.d_gain;
      }
    }
  }
}

const PhysicsParams& PhysicsWorld::params() const { return impl_->params; }

void PhysicsWorld::HoldRobot(int robot, bool held) {
  if (robot < 0 || robot >= num_robots()) return;
  Impl::Robot& r = impl_->robots[robot];
  if (held && !r.hold) {
    r.hold = dJointCreateFixed(impl_->world, nullptr);
    dJointAttach(r.hold, r.root_body, nullptr);
    dJointSetFixed(r.hold);
  } else if (!held && r.hold) {
    dJointDestroy(r.hold);
    r.hold = nullptr;
  }
}

void PhysicsWorld::SetJointTargets(int robot, const JointArray<double>& q_ref, const JointArray<double>& p_gain,
                                   const JointArray<double>& i_gain, const JointArray<double>& d_gain) {
  if (robot < 0 || robot >= num_robots()) return;
  Impl::Robot& r = impl_->robots[robot];
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    Servo& s = r.servos.values[i];
    if (s.kind == ServoKind::kNone) continue;
    const double q = std::isfinite(q_ref.values[i]) ? q_ref.values[i] : s.q_ref;
    s.q_ref = std::clamp(q, s.lower, s.upper);
    const auto gain = [](double g) { return std::isfinite(g) && g > 0 ? g : 0.0; };
    s.kp = gain(p_gain.values[i]);
    s.ki = gain(i_gain.values[i]);
    s.kd = gain(d_gain.values[i]);
  }
  r.commanded = true;
}

void PhysicsWorld::SetRobotPose(int robot, const Eigen::Isometry3d& X_WB, const JointArray<double>& q) {
  if (robot < 0 || robot >= num_robots()) return;
  impl_->SetRobotPose(impl_->robots[robot], X_WB, q);
}

void PhysicsWorld::SetRobotPoseOnCarpet(int robot, double x, double y, double yaw, const JointArray<double>& q,
                                        double carpet_z) {
  if (robot < 0 || robot >= num_robots()) return;
  Eigen::Isometry3d X_WB = Eigen::Translation3d(x, y, 0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  impl_->SetRobotPose(impl_->robots[robot], X_WB, q);
  X_WB.translation().z() += carpet_z - RobotLowestZ(robot);
  impl_->SetRobotPose(impl_->robots[robot], X_WB, q);
}

void PhysicsWorld::SetBallState(const Eigen::Vector3d& p_WBall, const Eigen::Vector3d& v_WBall_W) {
  const Eigen::Vector3d w = impl_->ball_radius > 0 ? Eigen::Vector3d(Eigen::Vector3d::UnitZ().cross(v_WBall_W) /
                                                                     impl_->ball_radius)
                                                   : Eigen::Vector3d::Zero();
  SetBallState(p_WBall, v_WBall_W, w);
}

void PhysicsWorld::SetBallState(const Eigen::Vector3d& p_WBall, const Eigen::Vector3d& v_WBall_W,
                                const Eigen::Vector3d& w_WBall_W) {
  const dBodyID ball = impl_->ball;
  if (!ball) return;
  dBodySetPosition(ball, p_WBall.x(), p_WBall.y(), p_WBall.z());
  dBodySetLinearVel(ball, v_WBall_W.x(), v_WBall_W.y(), v_WBall_W.z());
  dBodySetAngularVel(ball, w_WBall_W.x(), w_WBall_W.y(), w_WBall_W.z());
  dBodySetForce(ball, 0, 0, 0);
  dBodySetTorque(ball, 0, 0, 0);
  dBodyEnable(ball);
}

void PhysicsWorld::Step() { impl_->RunSteps(1); }

int PhysicsWorld::Advance(double period) {
  const long n = std::lround(period / impl_->params.step_size);
  return impl_->RunSteps(static_cast<int>(std::max(1L, n)));
}

void PhysicsWorld::ReadRobot(int robot, RobotSensors* sensors) const {
  if (robot < 0 || robot >= num_robots()) return;
  const Impl::Robot& r = impl_->robots[robot];
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const Servo& s = r.servos.values[i];
    impl_->ReadJoint(s, &sensors->position.values[i], &sensors->velocity.values[i]);
    sensors->torque.values[i] = s.torque;
  }
  sensors->acceleration_B = r.acceleration_B;
  sensors->paw_contact = r.paw_contact;
  sensors->X_WB = BodyPose(r.root_body) * r.X_BodyB;
  dVector3 v;
  const Eigen::Vector3d& p = sensors->X_WB.translation();
  dBodyGetPointVel(r.root_body, p.x(), p.y(), p.z(), v);
  sensors->v_WB_W = ToEigen(v);
  sensors->w_WB_W = ToEigen(dBodyGetAngularVel(r.root_body));
}

BallState PhysicsWorld::ReadBall() const {
  BallState state;
  const dBodyID ball = impl_->ball;
  if (!ball) return state;
  state.p_WBall = ToEigen(dBodyGetPosition(ball));
  state.v_WBall_W = ToEigen(dBodyGetLinearVel(ball));
  state.w_WBall_W = ToEigen(dBodyGetAngularVel(ball));
  state.on_carpet = impl_->ball_on_carpet;
  return state;
}

const std::vector<Eigen::Isometry3d>& PhysicsWorld::LinkPoses(int robot) {
  static const std::vector<Eigen::Isometry3d> kNone;
  if (robot < 0 || robot >= num_robots()) return kNone;
  Impl::Robot& r = impl_->robots[robot];
  for (int link : r.tree.order) {
    const Impl::Link& l = r.links[link];
    if (l.body >= 0) {
      r.link_poses[link] = BodyPose(r.bodies[l.body]) * l.X_BodyL;
    } else {  // a merged-away link: from its parent and its joint's measured angle
      const int j = r.tree.parent_joint[link];
      const JointDescription& joint = r.description.joints[j];
      double q = 0, v = 0;
      impl_->ReadJoint(r.servos[*joint.robot_joint], &q, &v);
      r.link_poses[link] = r.link_poses[r.tree.joint_parent[j]] * JointTransform(joint, q);
    }
  }
  return r.link_poses;
}

Eigen::Isometry3d PhysicsWorld::RobotPose(int robot) const {
  if (robot < 0 || robot >= num_robots()) return Eigen::Isometry3d::Identity();
  const Impl::Robot& r = impl_->robots[robot];
  return BodyPose(r.root_body) * r.X_BodyB;
}

int PhysicsWorld::num_robots() const { return static_cast<int>(impl_->robots.size()); }
bool PhysicsWorld::has_ball() const { return impl_->ball != nullptr; }
const std::string& PhysicsWorld::robot_name(int robot) const { return impl_->robots.at(robot).name; }

int PhysicsWorld::FindRobot(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->robots.size(); ++i) {
    if (impl_->robots[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const Description& PhysicsWorld::robot_description(int robot) const {
  return impl_->robots.at(robot).description;
}
const JointArray<bool>& PhysicsWorld::robot_has_joint(int robot) const {
  return impl_->robots.at(robot).has_joint;
}
int PhysicsWorld::robot_body_count(int robot) const {
  return static_cast<int>(impl_->robots.at(robot).bodies.size());
}
int PhysicsWorld::robot_joint_count(int robot) const {
  return static_cast<int>(impl_->robots.at(robot).ode_joints.size());
}

double PhysicsWorld::RobotLowestZ(int robot) const {
  const dSpaceID space = impl_->robots.at(robot).space;
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < dSpaceGetNumGeoms(space); ++i) {
    dReal aabb[6];
    dGeomGetAABB(dSpaceGetGeom(space, i), aabb);
    lowest = std::min(lowest, aabb[4]);
  }
  return lowest;
}

double PhysicsWorld::time() const { return impl_->time; }
std::int64_t PhysicsWorld::steps() const { return impl_->steps; }
int PhysicsWorld::contact_count() const { return impl_->contact_count; }

}  // namespace uchile::sim
