#include "perception/camera_geometry.h"

#include <cmath>

namespace uchile::perception {

CameraGeometry::CameraGeometry(const CameraSpec& camera, const RobotKinematics& kinematics)
    : kinematics_(kinematics),
      width_(camera.width_px),
      height_(camera.height_px),
      fx_(0.5 * camera.width_px / std::tan(0.5 * camera.horizontal_fov)),
      fy_(0.5 * camera.height_px / std::tan(0.5 * camera.vertical_fov)),
      cx_(0.5 * camera.width_px),
      cy_(0.5 * camera.height_px) {}

void CameraGeometry::SetPose(const CameraPoseInputs& pose) {
  Eigen::Isometry3d X_RB = Eigen::Isometry3d::Identity();
  X_RB.translation() = Eigen::Vector3d(0, 0, pose.body_height);
  X_RB.linear() = (Eigen::AngleAxisd(pose.body_pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(pose.body_roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_RC_ = X_RB * kinematics_.CameraPose(pose.head);
  X_CR_ = X_RC_.inverse();
  // "Up" seen from the image centre: project a point a little above the
  // optical axis' point at 1 m.
  const Eigen::Vector3d p_R = X_RC_ * Eigen::Vector3d(0, 0, 1);
  const auto centre = Project(p_R);
  const auto above = Project(p_R + Eigen::Vector3d(0, 0, 0.05));
  if (centre && above && (*above - *centre).norm() > 1e-9) {
    image_up_ = (*above - *centre).normalized();
  } else {
    image_up_ = {0, -1};
  }
}

std::optional<Eigen::Vector2d> CameraGeometry::Project(const Eigen::Vector3d& p_R) const {
  const Eigen::Vector3d p_C = X_CR_ * p_R;
  if (p_C.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d(cx_ + fx_ * p_C.x() / p_C.z(), cy_ + fy_ * p_C.y() / p_C.z());
}

std::optional<Eigen::Vector3d> CameraGeometry::IntersectPlane(double u, double v,
                                                              double height) const {
  const Eigen::Vector3d ray = RayR(u, v);
  const Eigen::Vector3d& eye = X_RC_.translation();
  const double drop = eye.z() - height;  // > 0 when the camera is above the plane
  if (ray.z() >= -1e-6 || drop <= 0) return std::nullopt;
  return Eigen::Vector3d(eye + ray * (drop / -ray.z()));
}

double CameraGeometry::Depression(double u, double v) const {
  const Eigen::Vector3d ray = RayR(u, v);
  return std::atan2(-ray.z(), std::hypot(ray.x(), ray.y()));
}

}  // namespace uchile::perception
