#pragma once
// Vision: the perception step of one camera frame (UChile1 2005 technical
// report §2), in this fixed order: segmentation, run-length encoding,
// labelling and regions (RegionExtractor, §2.1-2.4), objects with their
// distances and azimuths (ObjectDetector, §2.5.1 and §2.6), line points by
// visual sonar (LineDetector, §2.5.2), then the motion-based ball tracking of
// §2.5.3: moving blobs on the stabilised background (MotionDetector) and the
// colour ball are the candidates of the ball's Kalman filter (BallTracker).
//
// Requires (Inputs): the YUV image and the camera pose at exposure (head
// angles, body roll and pitch from the frame; body height from odometry, or
// Params::default_body_height when odometry does not know it, i.e. reports 0),
// the exposure time and the odometry pose (for the stabilisation and for
// carrying the ball's track along with the robot).
// Provides (Output): the segmented image, runs and regions, the objects, the
// line points, the moving blobs and the tracked ball (in R at exposure).
// Parameters: config/defaults/vision.yaml (Params), object_detector.yaml,
// line_detector.yaml, motion_detector.yaml and ball_tracker.yaml (Config).
// Allocation: none per frame once the output has held one frame of this size
// (test VisionAllocation).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "common/config.h"
#include "perception/camera_geometry.h"
#include "perception/colour_table.h"
#include "perception/ball_tracker.h"
#include "perception/line_detector.h"
#include "perception/motion_detector.h"
#include "perception/object_detector.h"
#include "perception/region_extractor.h"

namespace uchile::perception {

class Vision {
 public:
  struct Params {
    /// The colour table file, relative to the config/ folder.
    std::string colour_table = "vision/colour_table_uchilsim.txt";
    /// [m] B's height above the ground used when odometry reports 0 (the
    /// ERS-7 standing in the engine's safe posture).
    double default_body_height = 0.144;
    /// A moving blob as a ball candidate: its box must be a ball's size at
    /// the distance its centre projects to, and that position is good across
    /// the line of sight (the blob's azimuth) but poor along it (a ball's
    /// shaded lower half hardly differs from the carpet in luma).
    struct MotionCandidate {
      double across_sigma_px = 2.0;  ///< [px] of the blob centre, across the line of sight
      double radial_sigma = 0.25;    ///< [m per m of distance] along it
      double min_size = 0.4;         ///< box width and height, of the ball's image diameter there
      double max_size = 4.0;         ///< box width and height, of the ball's image diameter there
    } motion_candidate;
  };
  /// Every module's parameters.
  struct Config {
    Params vision;
    ObjectDetector::Params objects;
    LineDetector::Params lines;
    MotionDetector::Params motion;
    BallTracker::Params ball_tracker;
  };
  /// Loads every module's parameters along `path`, recording where from.
  static Config LoadConfig(const ConfigPath& path, std::vector<ParamOrigin>* origins);

  struct Inputs {
    const YuvImage* image = nullptr;
    CameraPoseInputs pose;
    double time = 0;  ///< [s] exposure
    /// (x [m], y [m], theta [rad]) of R in the odometry frame O at exposure.
    Eigen::Vector3d odometry = Eigen::Vector3d::Zero();
  };
  struct Output {
    RegionExtractor::Output regions;
    ObjectDetector::Output objects;
    LineDetector::Output lines;
    MotionDetector::Output motion;
    BallTracker::Output ball;  ///< the tracked ball, in R at exposure
    /// Where ball.accepted_candidate came from, when it is >= 0.
    BallTracker::Source ball_source = BallTracker::Source::kColour;
  };

  Vision(const Config& config, ColourTable table, const CameraSpec& camera,
         const RobotKinematics& kinematics);

  void Update(const Inputs& inputs, Output* output);

  const CameraGeometry& camera() const { return camera_; }
  const ColourTable& table() const { return table_; }

 private:
  Config config_;
  ColourTable table_;
  RegionExtractor regions_;
  ObjectDetector objects_;
  LineDetector lines_;
  CameraGeometry camera_;
  MotionDetector motion_;
  BallTracker ball_tracker_;
  std::array<BallTracker::Candidate, 1 + MotionDetector::kMaxBlobs> candidates_{};
  double last_time_ = 0;
  Eigen::Vector3d last_odometry_ = Eigen::Vector3d::Zero();
  bool has_last_ = false;
};

/// Reads config/defaults/vision.yaml; throws ConfigError naming the file and key.
void ReadParams(ParamReader& reader, Vision::Params* params);

}  // namespace uchile::perception
