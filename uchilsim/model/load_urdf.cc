#include "uchilsim/model/load_urdf.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "common/config.h"
#include "common/urdf_file.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

std::string Quoted(const std::string& name) { return "'" + name + "'"; }

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class Loader {
 public:
  explicit Loader(const fs::path& file) : file_(file), folder_(fs::absolute(file).parent_path()) {}

  Description Load() {
    const urdf::ModelInterfaceSharedPtr model = ParseUrdfFile(file_);
    model_ = model.get();
    Description description;
    description.name = model->getName();
    description.source = file_.string();
    const urdf::LinkConstSharedPtr root = model->getRoot();
    if (!root) throw Error("the URDF has no root link");
    description.root_link = root->name;
    AddTree(*root, &description);
    CheckMasses(description);
    return description;
  }

 private:
  ConfigError Error(const std::string& what) const {
    return ConfigError(file_.string() + ": " + what);
  }

  // Depth first, so that every parent link and joint comes before its children.
  void AddTree(const urdf::Link& link, Description* description) {
    description->links.push_back(ConvertLink(link));
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      description->joints.push_back(ConvertJoint(*joint));
      const urdf::LinkConstSharedPtr child = model_->getLink(joint->child_link_name);
      if (!child) throw Error("joint " + Quoted(joint->name) + ": no child link");
      AddTree(*child, description);
    }
  }

  Link ConvertLink(const urdf::Link& source) {
    const std::string where = "link " + Quoted(source.name);
    Link link;
    link.name = source.name;
    if (source.inertial) {
      const urdf::Inertial& in = *source.inertial;
      link.inertial.mass = in.mass;
      const Eigen::Isometry3d X_LI = ToIsometry(in.origin);
      link.inertial.p_LCm = X_LI.translation();
      Eigen::Matrix3d I_I;
      I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      // The tensor is given in the inertial frame's axes; the description keeps link axes.
      link.inertial.I_Cm = X_LI.linear() * I_I * X_LI.linear().transpose();
    }
    for (std::size_t i = 0; i < source.collision_array.size(); ++i) {
      const urdf::Collision& in = *source.collision_array[i];
      const std::string at =
          where + ": collision " + (in.name.empty() ? std::to_string(i) : Quoted(in.name));
      link.collisions.push_back({in.name, ToIsometry(in.origin), ConvertGeometry(in.geometry, at)});
    }
    for (std::size_t i = 0; i < source.visual_array.size(); ++i) {
      const urdf::Visual& in = *source.visual_array[i];
      const std::string at =
          where + ": visual " + (in.name.empty() ? std::to_string(i) : Quoted(in.name));
      Visual visual;
      visual.name = in.name;
      visual.X_LG = ToIsometry(in.origin);
      visual.geometry = ConvertGeometry(in.geometry, at);
      visual.material = in.material_name;
      urdf::MaterialConstSharedPtr material = in.material;
      if (!material && !in.material_name.empty()) material = model_->getMaterial(in.material_name);
      if (!in.material_name.empty() && !material) {
        throw Error(at + ": material " + Quoted(in.material_name) +
                    " is not defined (give it a <color>, or define it at robot level)");
      }
      if (material) {
        visual.material = material->name.empty() ? in.material_name : material->name;
        visual.rgba = Eigen::Vector4d(material->color.r, material->color.g, material->color.b,
                                      material->color.a);
      }
      visual.color_class = ColorClassFromMaterial(visual.material);
      link.visuals.push_back(visual);
    }
    return link;
  }

  Geometry ConvertGeometry(const urdf::GeometrySharedPtr& source, const std::string& at) {
    if (!source) throw Error(at + ": no geometry");
    Geometry geometry;
    switch (source->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*source);
        geometry.type = Geometry::Type::kBox;
        geometry.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        if (!(geometry.box_size.minCoeff() > 0)) throw Error(at + ": box sizes must be positive");
        break;
      }
      case urdf::Geometry::SPHERE:
        geometry.type = Geometry::Type::kSphere;
        geometry.radius = static_cast<const urdf::Sphere&>(*source).radius;
        if (!(geometry.radius > 0)) throw Error(at + ": sphere radius must be positive");
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(*source);
        geometry.type = Geometry::Type::kCylinder;
        geometry.radius = cylinder.radius;
        geometry.length = cylinder.length;
        if (!(geometry.radius > 0 && geometry.length > 0)) {
          throw Error(at + ": cylinder radius and length must be positive");
        }
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(*source);
        geometry.type = Geometry::Type::kMesh;
        geometry.mesh_file = ResolveMesh(mesh.filename, at).string();
        geometry.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        break;
      }
    }
    return geometry;
  }

  // Relative paths are relative to the URDF file's folder; file:// and absolute paths are taken
  // as they are. The mesh must be a file assimp can read.
  fs::path ResolveMesh(const std::string& filename, const std::string& at) {
    const std::string where = at + ": mesh " + Quoted(filename);
    std::string name = filename;
    if (name.starts_with("package://")) {
      throw Error(where +
                  ": package:// paths are not supported; give a path relative to the URDF file");
    }
    if (name.starts_with("file://")) name = name.substr(7);
    if (name.empty()) throw Error(where + ": empty file name");
    const fs::path path =
        (fs::path(name).is_absolute() ? fs::path(name) : folder_ / name).lexically_normal();
    if (checked_meshes_.contains(path.string())) return path;
    std::error_code error;
    if (!fs::is_regular_file(path, error)) throw Error(where + ": no file " + path.string());
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
    if (!scene || !scene->HasMeshes()) {
      const std::string why = importer.GetErrorString();
      throw Error(where + ": assimp cannot read " + path.string() +
                  (why.empty() ? std::string(": no mesh in it") : ": " + why));
    }
    checked_meshes_.emplace(path.string(), true);
    return path;
  }

  JointDescription ConvertJoint(const urdf::Joint& source) {
    const std::string where = "joint " + Quoted(source.name);
    JointDescription joint;
    joint.name = source.name;
    joint.parent = source.parent_link_name;
    joint.child = source.child_link_name;
    joint.X_PJ = ToIsometry(source.parent_to_joint_origin_transform);
    joint.robot_joint = JointFromName(source.name);
    switch (source.type) {
      case urdf::Joint::FIXED:
        joint.type = JointDescription::Type::kFixed;
        return joint;
      case urdf::Joint::REVOLUTE:
        joint.type = JointDescription::Type::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        throw Error(where + ": type continuous is not supported (revolute with limits, or fixed)");
      case urdf::Joint::PRISMATIC:
        throw Error(where + ": type prismatic is not supported (revolute or fixed)");
      case urdf::Joint::FLOATING:
        throw Error(where + ": type floating is not supported (revolute or fixed)");
      case urdf::Joint::PLANAR:
        throw Error(where + ": type planar is not supported (revolute or fixed)");
      case urdf::Joint::UNKNOWN:
        throw Error(where + ": unknown joint type (revolute or fixed)");
    }
    const Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
    if (!(axis.norm() > 1e-9)) throw Error(where + ": axis must not be zero");
    joint.axis = axis.normalized();
    if (!source.limits) throw Error(where + ": a revolute joint needs a <limit>");
    const urdf::JointLimits& limit = *source.limits;
    joint.lower = limit.lower;
    joint.upper = limit.upper;
    joint.max_effort = limit.effort;
    joint.max_velocity = limit.velocity;
    if (!(limit.lower < limit.upper)) {
      throw Error(where + ": limit: lower (" + Number(limit.lower) + ") must be below upper (" +
                  Number(limit.upper) + ") [rad]");
    }
    if (!(limit.velocity > 0)) throw Error(where + ": limit: velocity must be positive [rad/s]");
    if (!(limit.effort > 0)) throw Error(where + ": limit: effort must be positive [N m]");
    return joint;
  }

  void CheckMasses(const Description& description) const {
    // Links are in tree order, so a link's parent has been classified before it.
    std::map<std::string, bool> is_static;  // massless and fixed to a massless root
    for (const Link& link : description.links) {
      const std::string where = "link " + Quoted(link.name) + ": inertial: ";
      const double mass = link.inertial.mass;
      const JointDescription* parent = description.ParentJoint(link.name);
      if (!std::isfinite(mass) || mass < 0)
        throw Error(where + "mass must be positive, got " + Number(mass));
      if (mass == 0) {
        const bool fixed = parent && parent->type == JointDescription::Type::kFixed;
        is_static[link.name] = !parent || (fixed && is_static[parent->parent]);
        const bool frame = fixed && link.collisions.empty();
        if (!is_static[link.name] && !frame) {
          throw Error(where +
                      "mass must be positive (only the root of a static model, links fixed to it "
                      "and collision-free frames on fixed joints may be massless)");
        }
        continue;
      }
      is_static[link.name] = false;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(link.inertial.I_Cm);
      const Eigen::Vector3d moments = solver.eigenvalues();
      if (!link.inertial.I_Cm.allFinite() || !(moments.minCoeff() > 0)) {
        throw Error(where + "inertia is not positive definite (principal moments " +
                    Number(moments.x()) + ", " + Number(moments.y()) + ", " + Number(moments.z()) +
                    " kg m^2)");
      }
    }
  }

  fs::path file_;
  fs::path folder_;
  const urdf::ModelInterface* model_ = nullptr;
  std::map<std::string, bool> checked_meshes_;
};

}  // namespace

Description LoadUrdf(const std::filesystem::path& file) { return Loader(file).Load(); }

void CheckRobotJoints(const Description& description) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const std::string name(JointName(JointAt(i)));
    const std::string where = description.source + ": joint '" + name + "'";
    const JointDescription* joint = description.FindJoint(name);
    if (!joint) {
      throw ConfigError(where + ": missing (a robot has every joint of common/joints.h)");
    }
    if (joint->type != JointDescription::Type::kRevolute) {
      throw ConfigError(where + ": must be revolute (a joint of common/joints.h)");
    }
  }
}

}  // namespace uchile::sim
