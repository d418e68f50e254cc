#pragma once
// TrialCameras: the robot's head camera during a learning-interface trial
// ("cameras": true, docs/learning-protocol.md). After every 8 ms motion frame
// of a Trial, AfterFrame hands the world to the match's camera pipeline
// (uchilsim/app/camera_pipeline.h: the OSMesa renderer, the camera model, RGB
// -> planar YUV, on the pipeline's own thread) every `period_ticks` frames,
// and folds each finished frame into the measures (a digest of its bytes, its
// luminance). Frames are not kept; one frame's buffers are reused.
//
// Exposures: after frames period_ticks, 2 period_ticks, ... of the trial (its
// first frame is 1): a trial of N frames takes floor(N / period_ticks) images.
// As in a match, a frame is rendered while the physics steps on and is
// collected at the next exposure (or by Finish).
//
// Scene (frames: F = W, the field frame): the 2005 field's visuals
// (models/field/field_2005.yaml: carpet, lines, goals, beacons), the ball and
// the robot, hidden from its own camera. A walk trial's physics runs on the
// open carpet, whose centre is the field's centre spot; the picture is the
// field's wherever the robot walks (beyond it, the background).
//
// The pipeline (its OSMesa context and the scene, about 0.1 s to make) is made
// once by MakeTrialCameraPipeline and kept by the caller for every camera
// trial; each TrialCameras restarts it with the trial's camera model and seed.
//
// Determinism: a frame depends on the world at its exposure and on the camera
// model's generator, seeded from `seed`: one trial gives one digest, whether
// the pipeline is new or has rendered other trials.
// Errors: MakeTrialCameraPipeline throws ConfigError or std::runtime_error (a
// file or mesh that cannot be read, OSMesa failing); AfterFrame and Finish
// rethrow a render error.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "common/robot_model.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchilsim/app/camera_pipeline.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/trial/trial.h"

namespace uchile::sim {

struct CameraMeasures {
  std::int64_t frames = 0;  ///< images rendered and collected
  int width_px = 0, height_px = 0;
  /// FNV-1a (64 bit) over every frame's Y, then U, then V plane, row by row,
  /// frames in order: equal digests, equal images (to the hash's odds).
  std::uint64_t digest = 14695981039346656037ULL;
  double mean_luminance = 0;  ///< mean Y [0..255] over every pixel of every frame
  double render_seconds = 0;  ///< [s] wall time on the pipeline's thread
};

/// The camera pipeline for one robot of `model` (its URDF, camera link and
/// CameraSpec) on the 2005 field; `root` the source tree.
std::unique_ptr<CameraPipeline> MakeTrialCameraPipeline(const std::filesystem::path& root,
                                                        const RobotModel& model);

class TrialCameras {
 public:
  /// Restarts `pipeline` (from MakeTrialCameraPipeline for `model`) with
  /// `camera_model` and a noise stream drawn from `seed`.
  TrialCameras(CameraPipeline& pipeline, const RobotModel& model,
               const CameraModelParams& camera_model, int period_ticks, std::uint64_t seed);
  /// Collects a frame still being rendered (a trial abandoned mid-way), so the
  /// pipeline is ready for the next trial.
  ~TrialCameras();
  TrialCameras(const TrialCameras&) = delete;
  TrialCameras& operator=(const TrialCameras&) = delete;

  /// After each motion frame of `trial`: exposes a frame on every period_ticks-th.
  void AfterFrame(Trial& trial);
  /// Collects the last frame and returns the measures (call once, at the end).
  CameraMeasures Finish();

 private:
  void Collect();

  int period_ticks_;
  std::int64_t ticks_ = 0;
  bool pending_ = false;
  double exposure_time_ = 0;
  double luminance_sum_ = 0;
  double render_seconds_at_start_ = 0;
  CameraMeasures measures_;
  CameraPipeline& pipeline_;
  WorldSnapshot snapshot_;
  std::vector<uchile_msgs::camera_frame_t> frames_;
  std::vector<bool> exposed_;
};

}  // namespace uchile::sim
