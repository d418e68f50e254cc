#pragma once
// Vision: the perception step of one camera frame (UChile1 2005 technical
// report §2), in this fixed order: segmentation, run-length encoding,
// labelling and regions (RegionExtractor, §2.1-2.4), objects with their
// distances and azimuths (ObjectDetector, §2.5.1 and §2.6), then line points
// by visual sonar (LineDetector, §2.5.2).
//
// Requires (Inputs): the YUV image and the camera pose at exposure (head
// angles, body roll and pitch from the frame; body height from odometry, or
// Params::default_body_height when odometry does not know it, i.e. reports 0).
// Provides (Output): the segmented image, runs and regions, and the objects.
// Parameters: config/defaults/vision.yaml (this struct), object_detector.yaml
// and line_detector.yaml.
// Allocation: none per frame once the output has held one frame of this size
// (test VisionAllocation).

#include <filesystem>
#include <string>

#include "common/config.h"
#include "perception/camera_geometry.h"
#include "perception/colour_table.h"
#include "perception/line_detector.h"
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
  };
  struct Inputs {
    const YuvImage* image = nullptr;
    CameraPoseInputs pose;
  };
  struct Output {
    RegionExtractor::Output regions;
    ObjectDetector::Output objects;
    LineDetector::Output lines;
  };

  Vision(const Params& params, ColourTable table, const ObjectDetector::Params& objects,
         const CameraSpec& camera, const RobotKinematics& kinematics,
         const LineDetector::Params& lines = LineDetector::Params{});

  void Update(const Inputs& inputs, Output* output);

  const CameraGeometry& camera() const { return camera_; }
  const ColourTable& table() const { return table_; }

 private:
  Params params_;
  ColourTable table_;
  RegionExtractor regions_;
  ObjectDetector objects_;
  LineDetector lines_;
  CameraGeometry camera_;
};

/// Reads config/defaults/vision.yaml; throws ConfigError naming the file and key.
void ReadParams(ParamReader& reader, Vision::Params* params);

}  // namespace uchile::perception
