#pragma once
// ObjectDetector: rule-based object perception (UChile1 2005 technical report
// §2.5.1) on the regions of RegionExtractor, with distances, azimuths and
// projections on the field plane (§2.6) from CameraGeometry.
//
// Rules (every threshold is a Params field, config/defaults/object_detector.yaml):
//   ball     the largest orange region with mass >= ball.min_mass_px and
//            density >= ball.min_density; a circle is fitted (algebraic least
//            squares, Kasa) to the region's boundary points that do not lie on
//            the image border, so a ball cut by the border or partly occluded
//            keeps its true centre and radius (§2.6).
//   beacon   a pink region and a yellow or cyan region, each >= beacon.min_band_mass_px,
//            overlapping along the horizon by >= beacon.min_overlap of the narrower,
//            separated along "up" (CameraGeometry::ImageUp) by at most
//            beacon.max_gap_fraction of the taller band, with masses within a factor
//            beacon.max_mass_ratio; the order along "up" names it (pink over yellow, ...).
//   goal     the largest yellow (cyan) region not used by a beacon with mass >= goal.min_mass_px.
//   robot    red or blue regions with mass >= robot.min_mass_px, up to robot.max_per_colour each.
// Distances (field plane, from R's origin):
//   ball     inverse-variance blend of (a) the size: D = r_ball / sin(atan(r_px / f)) along the
//            centre ray, and (b) the centre ray met with the plane z = r_ball;
//   beacon   the size: the two bands' extent along "up" is 2 band heights;
//   goal     the bottom centre of the region met with the plane z = 0;
//   robot    the bottom centre met with the plane z = robot.bottom_height.
// Confidences: detection from how far the rule's measures are past their
// thresholds; distance 1 - sigma_d / d from the distance's own error model;
// azimuth azimuth_confidence_whole or _cut (the report's 2 deg vs 18 deg, §3.1.1).
// Allocation: none per frame (the output holds at most kMaxObjects).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "common/config.h"
#include "perception/camera_geometry.h"
#include "perception/region_extractor.h"

namespace uchile::perception {

/// The object kinds, numbered as object_percept_t's KIND_ constants.
enum class ObjectKind : std::int8_t {
  kBall = 0,
  kBeaconPinkOverYellow = 1,
  kBeaconYellowOverPink = 2,
  kBeaconPinkOverSkyblue = 3,
  kBeaconSkyblueOverPink = 4,
  kGoalYellow = 5,
  kGoalSkyblue = 6,
  kRobotRed = 7,
  kRobotBlue = 8,
};

struct ObjectPercept {
  ObjectKind kind = ObjectKind::kBall;
  double distance = 0;                            ///< [m] on the field plane from R's origin
  double azimuth = 0;                             ///< [rad] about +z of R, positive left
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();  ///< [m] the point measured, in R
  double distance_confidence = 0, azimuth_confidence = 0, detection_confidence = 0;  ///< 0..1
  bool wholly_in_image = true;
  int left = 0, top = 0, right = 0, bottom = 0;  ///< [px] bounding box, inclusive
  /// [px] ball only: the fitted circle (continuous image coordinates, pixel centre at +0.5)
  double circle_u = 0, circle_v = 0, circle_radius = 0;
  int region = -1;  ///< index in RegionExtractor::Output::regions (the first one for beacons)
};

class ObjectDetector {
 public:
  static constexpr int kMaxObjects = 16;

  struct Params {
    struct Ball {
      int min_mass_px = 5;           ///< [px]
      double min_density = 0.3;      ///< mass / bbox area
      double radius = 0.042;         ///< [m] (models/field/field_2005.yaml ball.radius)
      int min_fit_points = 6;        ///< boundary points for the circle fit, else the bbox
      double radius_sigma_px = 0.5;  ///< [px] radius error of the fit, for the blend
      double centre_sigma_px = 0.7;  ///< [px] centre error, for the blend
      double radius_bias_px = 0.0;   ///< [px] added to the fitted radius (segmentation bias)
    } ball;
    struct Beacon {
      int min_band_mass_px = 4;       ///< [px]
      double min_overlap = 0.4;       ///< along the horizon, of the narrower band
      double max_gap_fraction = 0.6;  ///< gap along "up", of the taller band
      double max_mass_ratio = 4.0;
      double band_height = 0.10;    ///< [m] each colour band
      double centre_height = 0.30;  ///< [m] between the two bands, above the ground
      double radius = 0.05;         ///< [m] the bands are seen at their front, the axis is this far behind
      double span_bias_px = 0.0;    ///< [px] taken off the bands' extent (segmentation grows edges)
    } beacon;
    struct Goal {
      int min_mass_px = 25;  ///< [px]
    } goal;
    struct Robot {
      int min_mass_px = 20;  ///< [px]
      int max_per_colour = 4;
      double bottom_height = 0.08;  ///< [m] lowest jacket point above the ground
    } robot;
    double azimuth_confidence_whole = 0.9;
    double azimuth_confidence_cut = 0.3;
  };

  struct Output {
    int num_objects = 0;
    std::array<ObjectPercept, kMaxObjects> objects{};
  };

  explicit ObjectDetector(const Params& params) : params_(params) {}

  void Update(const RegionExtractor::Output& regions, const CameraGeometry& camera,
              Output* output) const;

  const Params& params() const { return params_; }

 private:
  bool FitBall(const RegionExtractor::Output& in, const Region& region,
               const CameraGeometry& camera, ObjectPercept* ball) const;
  Params params_;
};

/// Reads config/defaults/object_detector.yaml; throws ConfigError naming the file and key.
void ReadParams(ParamReader& reader, ObjectDetector::Params* params);

}  // namespace uchile::perception
