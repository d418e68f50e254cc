#pragma once
// CameraPipeline: the robots' cameras (and the overview video) rendered on a
// thread of their own, one tick behind the physics. At tick T the simulator
// hands over a snapshot of the world (Submit) and goes on publishing joint
// states, ticking the robot processes and stepping the physics of T+1 while
// the frames exposed at T are rendered; at T+1 it collects them (Collect) and
// publishes them stamped with their exposure time T. A robot thus sees its
// camera 8 ms late, as a real camera delivers a frame after its exposure;
// what a frame shows depends only on the world at T and the camera model's
// own seeded generator, so runs stay bit for bit reproducible.
//
// Why a thread: rendering is a third of a 4 v 4 match's CPU, and the physics
// thread is otherwise idle while the robot processes compute (docs/simulator.md).
//
// Threads: the OSMesa context lives on the render thread (a Renderer must be
// used from one thread); Submit and Collect are called from one other thread,
// alternately, Collect first from the second tick on. Set-up errors (a mesh
// that cannot be read) and render errors are rethrown by the constructor and
// by Collect.

#include <Eigen/Geometry>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "common/robot_model.h"
#include "uchile_msgs/camera_frame_t.hpp"
#include "uchilsim/model/description.h"
#include "uchilsim/render/camera_model.h"
#include "uchilsim/render/image.h"
#include "uchilsim/render/renderer.h"

namespace uchile::sim {

class VideoWriter;

struct CameraPipelineSetup {
  Description field, ball, robot;
  struct Robot {
    std::string name;
    Eigen::Vector4d tint;
  };
  std::vector<Robot> robots;
  std::size_t camera_link = 0;  ///< index of the camera link in `robot`
  CameraSpec camera;
  CameraModelParams camera_model;
  uint64_t seed = 0;  ///< of the camera model's noise
  /// PNG dumps of every n-th raw frame per robot into `dump_dir` (0: none):
  /// <robot>_<frame_index>.png (before the camera model) and its ground truth
  /// <robot>_<frame_index>_classes.png (ColorClass ids, colour-trainer's label images).
  int dump_every = 0;
  std::filesystem::path dump_dir;
  /// The overview video; empty: none.
  std::filesystem::path video_path;
  int video_width_px = 640, video_height_px = 480;
  double video_frames_per_second = 25;
};

/// The world at one tick, as the render thread needs it.
struct WorldSnapshot {
  Eigen::Isometry3d X_FBall = Eigen::Isometry3d::Identity();
  struct Robot {
    std::vector<Eigen::Isometry3d> X_FL;  ///< one per link
    bool exposes = false;                  ///< its camera takes a frame at this tick
    /// utime, frame_index, exposure, head and body angles of the frame; the
    /// pipeline fills the image.
    uchile_msgs::camera_frame_t frame{};
  };
  std::vector<Robot> robots;  ///< CameraPipelineSetup::robots order
  bool video_frame = false;   ///< append an overview frame to the video
};

class CameraPipeline {
 public:
  explicit CameraPipeline(CameraPipelineSetup setup);
  ~CameraPipeline();
  CameraPipeline(const CameraPipeline&) = delete;
  CameraPipeline& operator=(const CameraPipeline&) = delete;

  /// Starts rendering `snapshot` (swapped with an old one: no copy, no
  /// allocation once the vectors have their size) and returns at once.
  void Submit(WorldSnapshot* snapshot);
  /// Waits for the last submitted snapshot; swaps each frame it exposed into
  /// `frames[robot]` and says which robots exposed. Rethrows a render error.
  void Collect(std::vector<uchile_msgs::camera_frame_t>* frames, std::vector<bool>* exposed);
  /// Finishes the video (also done by the destructor).
  void Close();
  /// Starts over with another camera model and noise seed, keeping the scene
  /// (the renderer and its bodies): frames rendered after it are those of a
  /// pipeline made with them. Call between frames (after Collect). Allocates.
  void Restart(const CameraModelParams& camera_model, uint64_t seed);
  /// [s] wall time the render thread has spent rendering so far (camera
  /// frames, the camera model, YUV, video frames): a figure, not simulated time.
  double render_seconds();

 private:
  void Loop();
  void Render();

  CameraPipelineSetup setup_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool busy_ = false, stop_ = false, ready_ = false;
  double render_seconds_ = 0;  // guarded by mutex_
  std::exception_ptr error_;
  WorldSnapshot job_;
  // Render thread only:
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoWriter> video_;
  std::unique_ptr<CameraModel> camera_model_;
  std::mt19937_64 rng_;
  std::vector<BodyId> robot_bodies_;
  BodyId ball_body_;
  RgbImage rgb_, overview_;
  ClassImage classes_;
};

}  // namespace uchile::sim
