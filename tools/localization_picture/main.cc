// localization-picture: a robot's true path against where it believed it was,
// from a match's LCM log (uchile-match --output DIR: DIR/match.lcm), drawn on
// the field with MCL's particle cloud at a few moments. The estimate drawn is
// the perceptual process's own (<robot>/localization); the clouds come from
// running the same Localization (localization/localization.h, same seed and
// config) again on the percepts and odometry of the log, since the particles
// are not on the wire.

#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/field.h"
#include "common/kinematics.h"
#include "common/robot_model.h"
#include "localization/localization.h"
#include "perception/camera_geometry.h"
#include "perception/vision.h"
#include "platform/channels.h"
#include "uchile_msgs/ground_truth_t.hpp"
#include "uchile_msgs/localization_t.hpp"
#include "uchile_msgs/odometry_t.hpp"
#include "uchile_msgs/vision_percepts_t.hpp"

namespace {

using namespace uchile;
namespace fs = std::filesystem;

const char* kUsage = R"USAGE(localization-picture: a robot's true path, its estimate and MCL's particles,
from a match's LCM log, as a PNG.

Usage: localization-picture --log MATCH.lcm --out FILE.png [options]
  --robot NAME      the robot (default blue1)
  --at T1,T2,...    simulated seconds to draw the particle cloud at (default 15,45,75,105)
  --seed N          the match's seed (default 1), for the re-run's particles
  --scenario NAME   the match's scenario, for the re-run's config (default none)
  --root DIR        folder with config/ and models/ (default: the source tree)
  --help            this text

Truth (ground_truth) in green, the perceptual process's estimate in orange,
particles in blue with the re-run's estimate as a white cross; field frame F.
Exit status 0, 2 for bad options or an unreadable log.
)USAGE";

struct Options {
  std::string log, out, robot = "blue1", scenario;
  std::vector<double> at = {15, 45, 75, 105};
  std::uint64_t seed = 1;
  fs::path root = UCHILE_SOURCE_ROOT;
};

Options Parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (i + 1 >= argc) throw ConfigError(arg + ": needs a value (see --help)");
    const std::string value = argv[++i];
    if (arg == "--log") o.log = value;
    else if (arg == "--out") o.out = value;
    else if (arg == "--robot") o.robot = value;
    else if (arg == "--scenario") o.scenario = value;
    else if (arg == "--root") o.root = value;
    else if (arg == "--seed") o.seed = std::stoull(value);
    else if (arg == "--at") {
      o.at.clear();
      std::size_t from = 0;
      while (from <= value.size()) {
        const std::size_t comma = std::min(value.find(',', from), value.size());
        o.at.push_back(std::stod(value.substr(from, comma - from)));
        from = comma + 1;
      }
    } else {
      throw ConfigError("unknown option '" + arg + "' (see --help)");
    }
  }
  if (o.log.empty() || o.out.empty()) throw ConfigError("--log and --out are needed (see --help)");
  return o;
}

// The field, drawn at kScale px per metre with F's origin at the image centre.
constexpr double kScale = 140;
struct Canvas {
  cv::Mat image;
  cv::Point At(double x, double y) const {
    return {static_cast<int>(std::lround(image.cols / 2.0 + kScale * x)),
            static_cast<int>(std::lround(image.rows / 2.0 - kScale * y))};
  }
};

Canvas DrawField(const FieldSpec& f) {
  const double carpet_x = f.length / 2 + f.carpet_beyond_goal_line + 0.1, carpet_y = f.width / 2 + f.carpet_beyond_sideline + 0.25;
  Canvas c{cv::Mat(static_cast<int>(2 * carpet_y * kScale), static_cast<int>(2 * carpet_x * kScale), CV_8UC3,
                   cv::Scalar(40, 110, 30))};
  const cv::Scalar white(235, 235, 235);
  const double hx = f.length / 2, hy = f.width / 2;
  cv::rectangle(c.image, c.At(-hx, hy), c.At(hx, -hy), white, 2);
  cv::line(c.image, c.At(0, hy), c.At(0, -hy), white, 2);
  cv::circle(c.image, c.At(0, 0), static_cast<int>(kScale * f.centre_circle_diameter / 2), white, 2);
  for (const double side : {-1.0, 1.0}) {
    const double px = side * (hx - f.penalty_area_depth), py = f.penalty_area_width / 2;
    cv::rectangle(c.image, c.At(side * hx, py), c.At(px, -py), white, 2);
    const cv::Scalar goal = side < 0 ? cv::Scalar(30, 210, 240) : cv::Scalar(230, 170, 60);  // BGR: yellow, sky-blue
    cv::rectangle(c.image, c.At(side * hx, f.goal_width / 2), c.At(side * (hx + f.goal_depth), -f.goal_width / 2), goal, -1);
  }
  for (const Landmark b : {Landmark::kBeaconPinkOverYellow, Landmark::kBeaconYellowOverPink,
                           Landmark::kBeaconPinkOverSkyblue, Landmark::kBeaconSkyblueOverPink}) {
    const Eigen::Vector2d p = LandmarkPosition(f, b);
    cv::circle(c.image, c.At(p.x(), p.y()), static_cast<int>(kScale * f.beacon_radius) + 2, cv::Scalar(180, 105, 255), -1);
  }
  return c;
}

int Run(const Options& o) {
  lcm::LogFile log(o.log, "r");
  if (!log.good()) throw ConfigError(o.log + ": cannot be read as an LCM log");
  const FieldSpec field = FieldSpec::Load(FieldFile(o.root / "models"));
  const RobotModel model = RobotModel::Load(o.root / "models", "ERS-7");
  const RobotKinematics kinematics = RobotKinematics::Load(model);
  const ConfigPath config(o.root / "config", o.robot, o.scenario);
  perception::CameraGeometry camera(model.camera, kinematics);
  // The perceptual process's generator (apps/perceptual_main.cc).
  std::mt19937_64 rng(o.seed ^ (std::hash<std::string>{}(o.robot) | 1));
  localization::Localization localization(LoadParams<localization::Localization::Params>(config, "localization", nullptr),
                                          field, &rng);
  const double default_body_height = LoadParams<perception::Vision::Params>(config, "vision", nullptr).default_body_height;
  const TeamFrame team{platform::TeamIndexOf(o.robot) == 0};  // as in the scenarios here: blue defends the sky-blue goal

  std::vector<cv::Point2d> truth, believed;
  struct Cloud {
    double t;
    std::vector<localization::MonteCarloLocalizer::Particle> particles;
    localization::Pose2 estimate;
  };
  std::vector<Cloud> clouds;
  std::size_t next_moment = 0;
  uchile_msgs::odometry_t odometry{};
  std::array<localization::LandmarkPercept, 16> landmarks{};
  std::array<localization::LineObservation, localization::MonteCarloLocalizer::kMaxLinePoints> lines{};
  localization::Localization::Output estimate;
  std::vector<double> moments = o.at;
  std::sort(moments.begin(), moments.end());
  const std::string percepts_channel = o.robot + "/percepts", odometry_channel = o.robot + "/odometry",
                    localization_channel = o.robot + "/localization";
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    const auto decode = [&](auto* message) { return message->decode(event->data, 0, static_cast<int>(event->datalen)) >= 0; };
    if (event->channel == "ground_truth") {
      uchile_msgs::ground_truth_t t;
      if (!decode(&t)) continue;
      for (const auto& body : t.bodies) {
        if (body.name == o.robot && t.utime % 32000 == 0) truth.emplace_back(body.position[0], body.position[1]);
      }
    } else if (event->channel == odometry_channel) {
      decode(&odometry);
    } else if (event->channel == localization_channel) {
      uchile_msgs::localization_t l{};
      if (!decode(&l)) continue;
      const Eigen::Vector2d p = team.Map(Eigen::Vector2d(l.x, l.y));  // W to F
      believed.emplace_back(p.x(), p.y());
    } else if (event->channel == percepts_channel) {
      uchile_msgs::vision_percepts_t p;
      if (!decode(&p)) continue;
      const double now = static_cast<double>(p.utime) * 1e-6;
      int n = 0;
      for (const auto& object : p.objects) {
        if (object.kind < 1 || object.kind > 6 || !(object.distance > 0) || n == 16) continue;
        landmarks[static_cast<std::size_t>(n++)] = {static_cast<Landmark>(object.kind), object.distance, object.azimuth,
                                                    object.wholly_in_image != 0};
      }
      const int m = std::min<int>(p.num_line_points, static_cast<int>(lines.size()));
      for (int i = 0; i < m; ++i) {
        const auto& point = p.line_points[static_cast<std::size_t>(i * p.num_line_points / m)];
        lines[static_cast<std::size_t>(i)] = {static_cast<localization::LineClass>(point.line_class), point.alpha, point.beta};
      }
      camera.SetPose({{p.head_tilt, p.head_pan, p.head_nod}, p.body_roll, p.body_pitch,
                      odometry.body_height > 0 ? odometry.body_height : default_body_height});
      localization::Localization::Inputs in;
      in.time = now;
      in.odometry = {odometry.x, odometry.y, odometry.theta};
      in.landmarks = std::span(landmarks.data(), static_cast<std::size_t>(n));
      in.lines = std::span(lines.data(), static_cast<std::size_t>(m));
      in.p_RC = camera.X_RC().translation();
      localization.Update(in, &estimate);
      if (next_moment < moments.size() && now >= moments[next_moment]) {
        clouds.push_back({now, localization.self().mcl().particles(), estimate.pose});
        ++next_moment;
      }
    }
  }
  if (truth.empty() || believed.empty()) {
    throw ConfigError(o.log + ": no ground truth or no " + localization_channel + " in it");
  }

  Canvas c = DrawField(field);
  for (const Cloud& cloud : clouds) {
    for (const auto& particle : cloud.particles) {
      const cv::Point at = c.At(particle.pose.x, particle.pose.y);
      const cv::Point tip = c.At(particle.pose.x + 0.12 * std::cos(particle.pose.theta),
                                 particle.pose.y + 0.12 * std::sin(particle.pose.theta));
      cv::line(c.image, at, tip, cv::Scalar(255, 120, 40), 1, cv::LINE_AA);
      cv::circle(c.image, at, 2, cv::Scalar(255, 160, 60), -1, cv::LINE_AA);
    }
    const cv::Point e = c.At(cloud.estimate.x, cloud.estimate.y);
    cv::drawMarker(c.image, e, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 14, 2);
    char label[32];
    std::snprintf(label, sizeof label, "%.0f s", cloud.t);
    cv::putText(c.image, label, e + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  auto polyline = [&](const std::vector<cv::Point2d>& path, const cv::Scalar& colour, int width) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      cv::line(c.image, c.At(path[i - 1].x, path[i - 1].y), c.At(path[i].x, path[i].y), colour, width, cv::LINE_AA);
    }
  };
  polyline(truth, cv::Scalar(60, 200, 60), 3);
  polyline(believed, cv::Scalar(0, 140, 255), 2);
  cv::putText(c.image, o.robot + ": truth (green), estimate (orange), particles (blue) at " + std::to_string(clouds.size()) + " moments",
              {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  if (!cv::imwrite(o.out, c.image)) throw ConfigError(o.out + ": cannot be written");
  std::printf("wrote %s: %zu true poses, %zu estimates, %zu particle clouds\n", o.out.c_str(), truth.size(),
              believed.size(), clouds.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(Parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "localization-picture: " << e.what() << "\n";
    return 2;
  }
}
