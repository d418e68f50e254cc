#pragma once
// Loading a multibody description (robot, field, ball) from a URDF file with urdfdom.
//
// What is read: links with their <inertial> (the inertial origin's rotation is applied, so I_Cm is
// in link axes), <collision> and <visual> elements (box, sphere, cylinder, mesh; mesh paths
// relative to the URDF file's folder, or absolute, or file://), visual materials and their rgba,
// also when the material is defined at robot level; revolute and fixed joints with their origin,
// axis and <limit>. Every mesh is opened with assimp at load, so a bad mesh fails here and not in
// the renderer. Conventions and the model files: docs/models.md.
//
// Errors (ConfigError) name the file and the element, e.g.
//   "models/ers7/ers7.urdf: joint 'front_left_knee': ... does not specify limits"
//   "models/ers7/ers7.urdf: link 'head': visual 'face': mesh 'meshes/head_face.obj': no file ..."
// for: an unreadable file, XML or URDF errors (urdfdom's messages are captured and quoted), a
// joint type other than revolute or fixed, a revolute joint without limits or with lower >= upper,
// velocity or effort <= 0, a zero axis, a mesh that does not exist or that assimp cannot read, an
// undefined material, a negative mass, a massless link that is neither the root of a static model,
// nor fixed to one, nor a collision-free frame on a fixed joint (like `camera`), and an inertia
// that is not positive definite.

#include <filesystem>

#include "uchilsim/model/description.h"

namespace uchile::sim {

/// Loads `file`. Throws ConfigError naming the file and the element.
Description LoadUrdf(const std::filesystem::path& file);

/// Checks that `description` is a robot: every joint of common/joints.h is a revolute joint of
/// it. Throws ConfigError "<source>: joint '<name>': ..." for the first one that is not.
void CheckRobotJoints(const Description& description);

}  // namespace uchile::sim
