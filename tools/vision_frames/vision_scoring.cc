#include "tools/vision_frames/vision_scoring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "common/config.h"
#include "perception/vision.h"
#include "tools/vision_frames/vision_scene.h"

namespace uchile::tools {

using perception::ObjectKind;
using perception::ObjectPercept;

double VisionScore::Rms(int b) const { return count[b] ? std::sqrt(sq_error[b] / count[b]) : 0; }

void VisionScore::Print() const {
  std::printf("frames %d\nball recall %d/%d = %.1f%%\nfalse balls %d = %.2f%% of frames\n", frames,
              ball_found, ball_eligible, 100.0 * ball_found / std::max(ball_eligible, 1),
              false_balls, 100.0 * false_balls / std::max(frames, 1));
  std::printf("beacon identity %d/%d = %.1f%%\ngoals %d/%d = %.1f%%\n", beacons_right, beacons,
              100.0 * beacons_right / std::max(beacons, 1), goals_found, goals_eligible,
              100.0 * goals_found / std::max(goals_eligible, 1));
  std::printf("line points within 5 cm of a true line %d/%d = %.1f%%\n", line_points_near,
              line_points, 100.0 * line_points_near / std::max(line_points, 1));
  std::printf(
      "ball distance [m]: n, rms and mean error [cm] with distance_confidence >= 0.5; "
      "n, rms over all; Table 1 [cm]\n");
  for (int b = 0; b < 9; ++b) {
    std::printf("  %.1f  %3d  %6.1f  %6.1f   %3d  %6.1f   %4.0f\n", 0.5 * (b + 1), count[b],
                100 * Rms(b), count[b] ? 100 * sum_error[b] / count[b] : 0.0, count_all[b],
                count_all[b] ? 100 * std::sqrt(sq_error_all[b] / count_all[b]) : 0.0,
                kTable1BallCm[b]);
  }
}

namespace {

bool BoxHolds(const sim::ClassImage& classes, const ObjectPercept& o, int grow, sim::ColorClass c) {
  for (int y = std::max(0, o.top - grow); y <= std::min(classes.height - 1, o.bottom + grow); ++y) {
    for (int x = std::max(0, o.left - grow); x <= std::min(classes.width - 1, o.right + grow);
         ++x) {
      if (classes.At(x, y) == c) return true;
    }
  }
  return false;
}

std::optional<Eigen::Vector2d> ProjectF(const tools::VisionSceneFrame& frame,
                                        const perception::CameraGeometry& camera,
                                        const Eigen::Vector3d& p_F) {
  return camera.Project(frame.X_FR.inverse() * p_F);
}

// Share of points spread over a goal's walls and roof that project into the image.
double GoalVisibleShare(const tools::VisionSceneFrame& frame,
                        const perception::CameraGeometry& camera, const sim::FieldSpec& f,
                        double side) {
  int inside = 0, total = 0;
  const double x_mouth = side * f.length / 2, x_back = side * (f.length / 2 + f.goal_depth);
  auto sample = [&](const Eigen::Vector3d& p_F) {
    ++total;
    const auto px = ProjectF(frame, camera, p_F);
    if (px && px->x() >= 0 && px->y() >= 0 && px->x() < camera.width() &&
        px->y() < camera.height()) {
      ++inside;
    }
  };
  for (int i = 0; i <= 8; ++i) {
    const double y = -f.goal_width / 2 + f.goal_width * i / 8;
    for (int k = 0; k <= 4; ++k) sample({x_back, y, f.goal_height * k / 4});  // back wall
    for (int k = 0; k <= 3; ++k) sample({x_mouth + (x_back - x_mouth) * k / 3, y, f.goal_height});
  }
  for (const double y : {-f.goal_width / 2, f.goal_width / 2}) {
    for (int j = 0; j <= 3; ++j) {
      for (int k = 0; k <= 4; ++k) {
        sample({x_mouth + (x_back - x_mouth) * j / 3, y, f.goal_height * k / 4});
      }
    }
  }
  return static_cast<double>(inside) / total;
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// [m] from p_F to the nearest painted line (centre lines, as in uchilsim/model/field.cc).
double FieldLineDistance(const Eigen::Vector2d& p, const sim::FieldSpec& f) {
  const double hx = f.length / 2, hy = f.width / 2;
  double d = std::abs(p.norm() - f.centre_circle_diameter / 2);
  auto segment = [&](double x0, double y0, double x1, double y1) {
    d = std::min(d, SegmentDistance(p, {x0, y0}, {x1, y1}));
  };
  segment(-hx, -hy, -hx, hy);
  segment(hx, -hy, hx, hy);
  segment(-hx, hy, hx, hy);
  segment(-hx, -hy, hx, -hy);
  segment(0, -hy, 0, hy);
  for (const double side : {-1.0, 1.0}) {
    const double x_front = side * (hx - f.penalty_area_depth), py = f.penalty_area_width / 2;
    segment(x_front, -py, x_front, py);
    segment(side * hx, py, x_front, py);
    segment(side * hx, -py, x_front, -py);
  }
  // A line is line_width wide: a point on its paint is on the line.
  return std::max(0.0, d - f.line_width / 2);
}

// [m] from p_F to the foot of a goal's walls, inside (side -1 yellow, +1 sky blue).
double GoalFootDistance(const Eigen::Vector2d& p, const sim::FieldSpec& f, double side) {
  const double x_mouth = side * f.length / 2, x_back = side * (f.length / 2 + f.goal_depth);
  const double half = f.goal_width / 2;
  return std::min({SegmentDistance(p, {x_back, -half}, {x_back, half}),
                   SegmentDistance(p, {x_mouth, half}, {x_back, half}),
                   SegmentDistance(p, {x_mouth, -half}, {x_back, -half})});
}

ObjectKind BeaconKind(const sim::Beacon& b) {
  const bool yellow = b.top == sim::ColorClass::kYellow || b.bottom == sim::ColorClass::kYellow;
  const bool pink_on_top = b.top == sim::ColorClass::kPink;
  return yellow
             ? (pink_on_top ? ObjectKind::kBeaconPinkOverYellow : ObjectKind::kBeaconYellowOverPink)
             : (pink_on_top ? ObjectKind::kBeaconPinkOverSkyblue
                            : ObjectKind::kBeaconSkyblueOverPink);
}

bool IsBeacon(ObjectKind k) {
  return k == ObjectKind::kBeaconPinkOverYellow || k == ObjectKind::kBeaconYellowOverPink ||
         k == ObjectKind::kBeaconPinkOverSkyblue || k == ObjectKind::kBeaconSkyblueOverPink;
}

}  // namespace

VisionScore ScoreVision(const std::filesystem::path& root, int num_frames, unsigned long seed,
                        const std::optional<perception::ColourTable>& table) {
  VisionScene scene({root, "ERS-7", 4, true});
  const ConfigPath config(root / "config", "", "");
  const auto params = perception::Vision::LoadConfig(config, nullptr);
  perception::Vision vision(
      params,
      table ? *table : perception::ColourTable::Load(root / "config" / params.vision.colour_table),
      scene.model().camera, scene.kinematics());
  perception::Vision::Output out;
  VisionSceneFrame frame;
  std::mt19937_64 rng(seed);
  const auto beacons = sim::Beacons(scene.field());
  VisionScore s;
  for (int f = 0; f < num_frames; ++f) {
    scene.RandomFrame(rng, &frame);
    vision.Update({&frame.image, frame.pose}, &out);
    ++s.frames;
    int ball_pixels = 0;
    for (const std::uint8_t c : frame.classes.pixels) {
      ball_pixels += c == static_cast<std::uint8_t>(sim::ColorClass::kOrange);
    }
    const ObjectPercept* ball = nullptr;
    bool goal_seen[2] = {false, false};
    for (int i = 0; i < out.objects.num_objects; ++i) {
      const ObjectPercept& o = out.objects.objects[i];
      if (o.kind == ObjectKind::kBall) ball = &o;
      if (o.kind == ObjectKind::kGoalYellow) goal_seen[0] = true;
      if (o.kind == ObjectKind::kGoalSkyblue) goal_seen[1] = true;
      if (!IsBeacon(o.kind)) continue;
      ++s.beacons;
      for (const sim::Beacon& b : beacons) {
        if (BeaconKind(b) != o.kind) continue;
        const auto px = ProjectF(frame, vision.camera(), {b.p_F.x(), b.p_F.y(), 0.30});
        if (px && px->x() >= o.left - 3 && px->x() <= o.right + 4 && px->y() >= o.top - 3 &&
            px->y() <= o.bottom + 4) {
          ++s.beacons_right;
        }
      }
    }
    const bool ball_right =
        ball != nullptr && BoxHolds(frame.classes, *ball, 0, sim::ColorClass::kOrange);
    if (ball != nullptr && !BoxHolds(frame.classes, *ball, 2, sim::ColorClass::kOrange)) {
      ++s.false_balls;
    }
    if (ball_pixels >= 30) {
      ++s.ball_eligible;
      s.ball_found += ball_right;
    }
    if (ball_right && ball_pixels >= 10) {
      const Eigen::Vector3d p_R = frame.X_FR.inverse() * frame.p_FBall;
      const double truth = std::hypot(p_R.x(), p_R.y());
      const int bucket = static_cast<int>(std::lround(truth / 0.5)) - 1;
      if (bucket >= 0 && bucket < 9) {
        const double e = ball->distance - truth;
        if (std::getenv("UCHILE_VISION_SCORING_VERBOSE") != nullptr &&
            std::abs(e) > 0.01) {  // NOLINT
          std::printf(
              "frame %d: ball at %.3f m seen at %.3f m (confidence %.2f), %d px, box %d..%d x "
              "%d..%d, r %.1f px\n",
              f, truth, ball->distance, ball->distance_confidence, ball_pixels, ball->left,
              ball->right, ball->top, ball->bottom, ball->circle_radius);
        }
        s.sq_error_all[bucket] += e * e;
        ++s.count_all[bucket];
        if (ball->distance_confidence >= 0.5) {
          s.sq_error[bucket] += e * e;
          s.sum_error[bucket] += e;
          ++s.count[bucket];
        }
      }
    }
    for (int i = 0; i < out.lines.num_points; ++i) {
      const perception::LinePoint& p = out.lines.points[i];
      const Eigen::Vector2d p_F = (frame.X_FR * p.p_R).head<2>();
      const double d =
          p.line_class == perception::LineClass::kField
              ? FieldLineDistance(p_F, scene.field())
              : GoalFootDistance(p_F, scene.field(),
                                 p.line_class == perception::LineClass::kYellowGoal ? -1 : 1);
      ++s.line_points;
      s.line_points_near += d <= 0.05;
    }
    for (int g = 0; g < 2; ++g) {
      if (GoalVisibleShare(frame, vision.camera(), scene.field(), g == 0 ? -1 : 1) >= 0.25) {
        ++s.goals_eligible;
        s.goals_found += goal_seen[g];
      }
    }
  }
  s.default_body_height = params.vision.default_body_height;
  s.rendered_body_height = frame.pose.body_height;
  return s;
}

}  // namespace uchile::tools
