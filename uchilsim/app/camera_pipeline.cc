#include "uchilsim/app/camera_pipeline.h"

#include <chrono>
#include <cstdlib>
#include <utility>

#include "uchilsim/render/image_io.h"
#include "uchilsim/render/yuv.h"

namespace uchile::sim {

CameraPipeline::CameraPipeline(CameraPipelineSetup setup) : setup_(std::move(setup)), rng_(setup_.seed) {
  // The pipeline is the renderer's thread: llvmpipe's own rasteriser threads
  // would only add hand-offs between them (measured: 4 v 4 match 1.6x -> 2.1x
  // real time). Read by Mesa when the first context is made; a user's setting wins.
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  thread_ = std::thread([this] { Loop(); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return ready_; });
  if (error_) {
    stop_ = true;
    lock.unlock();
    changed_.notify_all();
    thread_.join();
    std::rethrow_exception(error_);
  }
}

CameraPipeline::~CameraPipeline() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void CameraPipeline::Submit(WorldSnapshot* snapshot) {
  {
    std::lock_guard lock(mutex_);
    std::swap(job_, *snapshot);
    busy_ = true;
  }
  changed_.notify_all();
}

void CameraPipeline::Collect(std::vector<uchile_msgs::camera_frame_t>* frames, std::vector<bool>* exposed) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  frames->resize(job_.robots.size());
  exposed->assign(job_.robots.size(), false);
  for (std::size_t i = 0; i < job_.robots.size(); ++i) {
    if (!job_.robots[i].exposes) continue;
    std::swap((*frames)[i], job_.robots[i].frame);
    (*exposed)[i] = true;
  }
}

void CameraPipeline::Close() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_; });
  if (video_) video_->Close();
}

void CameraPipeline::Restart(const CameraModelParams& camera_model, uint64_t seed) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_; });
  // The render thread waits for busy_ under the mutex: these are not touched meanwhile.
  setup_.camera_model = camera_model;
  setup_.seed = seed;
  camera_model_ = std::make_unique<CameraModel>(camera_model);
  rng_.seed(seed);
}

double CameraPipeline::render_seconds() {
  std::lock_guard lock(mutex_);
  return render_seconds_;
}

void CameraPipeline::Loop() {
  try {
    RendererOptions options;
    options.width_px = setup_.camera.width_px;
    options.height_px = setup_.camera.height_px;
    renderer_ = std::make_unique<Renderer>(options);
    renderer_->AddBody(setup_.field, "field");
    ball_body_ = renderer_->AddBody(setup_.ball, "ball");
    for (const auto& robot : setup_.robots) robot_bodies_.push_back(renderer_->AddBody(setup_.robot, robot.name, robot.tint));
    camera_model_ = std::make_unique<CameraModel>(setup_.camera_model);
    if (!setup_.video_path.empty()) {
      video_ = std::make_unique<VideoWriter>(setup_.video_path, setup_.video_width_px, setup_.video_height_px,
                                             setup_.video_frames_per_second);
    }
  } catch (...) {
    error_ = std::current_exception();
  }
  std::unique_lock lock(mutex_);
  ready_ = true;
  changed_.notify_all();
  if (error_) {
    changed_.wait(lock, [this] { return stop_; });
    video_.reset();
    renderer_.reset();
    return;
  }
  for (;;) {
    changed_.wait(lock, [this] { return busy_ || stop_; });
    if (stop_) break;
    lock.unlock();
    std::exception_ptr error;
    const auto start = std::chrono::steady_clock::now();
    try {
      Render();
    } catch (...) {
      error = std::current_exception();
    }
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    lock.lock();
    render_seconds_ += spent.count();
    error_ = error;
    busy_ = false;
    changed_.notify_all();
  }
  // Mesa's context goes with the thread that made it.
  video_.reset();
  renderer_.reset();
}

void CameraPipeline::Render() {
  renderer_->SetLinkPoses(ball_body_, {job_.X_FBall});
  for (std::size_t i = 0; i < job_.robots.size(); ++i) renderer_->SetLinkPoses(robot_bodies_[i], job_.robots[i].X_FL);
  for (std::size_t i = 0; i < job_.robots.size(); ++i) {
    WorldSnapshot::Robot& robot = job_.robots[i];
    if (!robot.exposes) continue;
    renderer_->SetVisible(robot_bodies_[i], false);  // a robot does not see its own head from inside
    renderer_->RenderCamera(robot.X_FL[setup_.camera_link], setup_.camera, &rgb_);
    const bool dump = setup_.dump_every > 0 && robot.frame.frame_index % setup_.dump_every == 0;
    if (dump) {
      const std::string stem = setup_.robots[i].name + "_" + std::to_string(robot.frame.frame_index);
      WritePng(rgb_, setup_.dump_dir / (stem + ".png"));
      // Ground truth for the same view, the annotation of this frame in the
      // log (colour-trainer train --train match.lcm --labels DIR/frames).
      renderer_->RenderClasses(robot.X_FL[setup_.camera_link], setup_.camera, &classes_);
      WriteClassPng(classes_, setup_.dump_dir / (stem + "_classes.png"));
    }
    renderer_->SetVisible(robot_bodies_[i], true);
    camera_model_->Apply(&rgb_, rng_);
    RgbToYuvPlanar(rgb_, &robot.frame);
  }
  if (job_.video_frame && video_) {
    static const Eigen::Isometry3d X_FC = LookAt({0, -4.6, 3.4}, {0, 0, 0});
    renderer_->RenderCamera(X_FC, OverviewCamera(setup_.video_width_px, setup_.video_height_px, 1.2), &overview_);
    video_->Write(overview_);
  }
}

}  // namespace uchile::sim
