#pragma once
// VisionScene: UCHILSIM camera frames from random poses, with simulator ground
// truth, for the colour-table generator, the vision scoring test, the
// benchmark and the picture tool. A robot (the observer, hidden in its own
// view) stands at a random place and heading on the 2005 field with random
// head angles and a small random body roll and pitch; the ball and a few red
// and blue robots are placed at random, the ball mostly in front of the camera.
//
// Frames: F the simulator's field frame (uchilsim/model/field.h); R the
// observer on the ground below its body origin (perception/camera_geometry.h),
// so X_FB = X_FR * X_RB exactly as vision assumes.
// Each frame: the RGB image after the camera model (noise on unless
// disabled), its YUV planes, and the ground-truth class image.

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/kinematics.h"
#include "common/robot_model.h"
#include "perception/camera_geometry.h"
#include "perception/yuv_image.h"
#include "uchilsim/model/description.h"
#include "uchilsim/model/field.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/image.h"
#include "uchilsim/render/renderer.h"

namespace uchile::tools {

struct VisionSceneFrame {
  sim::RgbImage rgb;
  sim::ClassImage classes;
  perception::YuvImage image;
  perception::CameraPoseInputs pose;  ///< head angles, body roll, pitch and height: exact
  Eigen::Isometry3d X_FR = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_FC = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_FBall = Eigen::Vector3d::Zero();  ///< [m] ball centre in F
};

class VisionScene {
 public:
  struct Options {
    std::filesystem::path source_root;
    std::string model = "ERS-7";
    int num_other_robots = 4;  ///< alternately red and blue
    bool camera_model = true;  ///< config/defaults/camera_model.yaml; false: clean frames
  };
  explicit VisionScene(const Options& options);
  ~VisionScene();

  /// Draws a new random scene and renders it into `frame`.
  void RandomFrame(std::mt19937_64& rng, VisionSceneFrame* frame);
  /// Renders the observer at X_FR with head angles `head`, body roll/pitch, ball at p_FBall.
  void Render(const Eigen::Isometry3d& X_FR, const HeadAngles& head, double body_roll,
              double body_pitch, const Eigen::Vector3d& p_FBall, std::mt19937_64& rng,
              VisionSceneFrame* frame);
  /// Places the other robots; each at (x, y, yaw) in F.
  void PlaceOthers(const std::vector<Eigen::Vector3d>& x_y_yaw);

  const sim::FieldSpec& field() const { return field_; }
  const RobotModel& model() const { return model_; }
  const RobotKinematics& kinematics() const { return kinematics_; }
  sim::Renderer& renderer() { return *renderer_; }

 private:
  Options options_;
  sim::FieldSpec field_;
  RobotModel model_;
  RobotKinematics kinematics_;
  sim::Description robot_description_;
  JointArray<double> posture_{};
  double standing_height_ = 0;  // [m] of B above the ground in the posture, level
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<sim::CameraModel> camera_model_;
  sim::BodyId ball_, observer_;
  std::vector<sim::BodyId> others_;
};

/// The YUV planes of `rgb` (the conversion of uchilsim/render/yuv.h).
void RgbToYuvImage(const sim::RgbImage& rgb, perception::YuvImage* image);

}  // namespace uchile::tools
