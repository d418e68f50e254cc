#pragma once
// CameraGeometry: image rays, distances, azimuths and projections on the field
// plane (UChile1 2005 technical report §2.6) from the camera pose at exposure.
//
// Frames (docs/frames.md): C the optical frame (+z out of the lens, +x right,
// +y down); B the body; R the robot on the ground, here with its origin on the
// ground straight below B's origin (+x forward, +y left, +z up).
//   X_RB = Translation(0, 0, body_height) * Ry(body_pitch) * Rx(body_roll)
//   X_BC = RobotKinematics::CameraPose(head angles)         (the URDF chain)
//   X_RC = X_RB * X_BC
// Pixels: the renderer's ideal pinhole (uchilsim/render/renderer.h), principal
// point at the image centre, fx = (W/2) / tan(hfov/2), fy = (H/2) / tan(vfov/2);
// pixel (i, j) covers [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).
// Image coordinates below are continuous in that convention.
// Requires: the model's CameraSpec and RobotKinematics; per frame SetPose().
// Allocation: none.

#include <Eigen/Geometry>
#include <optional>

#include "common/kinematics.h"
#include "common/robot_model.h"

namespace uchile::perception {

struct CameraPoseInputs {
  HeadAngles head{0, 0, 0};  ///< [rad] tilt, pan, nod (ERS-210: roll), at exposure
  double body_roll = 0;      ///< [rad] B about +x of R, left side up positive
  double body_pitch = 0;     ///< [rad] B about +y of R, nose down positive
  double body_height = 0;    ///< [m] B's origin above the ground
};

class CameraGeometry {
 public:
  CameraGeometry(const CameraSpec& camera, const RobotKinematics& kinematics);

  void SetPose(const CameraPoseInputs& pose);

  /// Unit ray through image point (u, v) [px], in C.
  Eigen::Vector3d RayC(double u, double v) const {
    return Eigen::Vector3d((u - cx_) / fx_, (v - cy_) / fy_, 1.0).normalized();
  }
  /// The same ray expressed in R.
  Eigen::Vector3d RayR(double u, double v) const { return X_RC_.linear() * RayC(u, v); }
  /// Image point of p_R, or nullopt when it is behind the camera.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_R) const;
  /// Where the ray through (u, v) meets the horizontal plane z = height [m]
  /// in R; nullopt when it points at or above the plane's horizon.
  std::optional<Eigen::Vector3d> IntersectPlane(double u, double v, double height) const;
  /// [rad] angle of the ray through (u, v) below the horizontal plane of R.
  double Depression(double u, double v) const;
  /// Unit image direction (du, dv) of "up" (+z of R) at the image centre: the
  /// horizon is perpendicular to it; (0, -1) for a level camera.
  Eigen::Vector2d ImageUp() const { return image_up_; }

  const Eigen::Isometry3d& X_RC() const { return X_RC_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const RobotKinematics& kinematics_;
  int width_, height_;
  double fx_, fy_, cx_, cy_;
  Eigen::Isometry3d X_RC_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_CR_ = Eigen::Isometry3d::Identity();
  Eigen::Vector2d image_up_{0, -1};
};

}  // namespace uchile::perception
