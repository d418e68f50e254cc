// walk-probe: walks a gait in UCHILSIM's physics through the engine's motion
// loop (uchilsim/trial/motion_trial.h, no processes) and prints the velocity
// achieved (ground truth) against the one commanded: one command, or a sweep
// over each axis's range with a plot. What the shipped gaits' calibration was
// measured with (docs/motion.md).

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "common/config.h"
#include "motion/gait.h"
#include "uchilsim/trial/motion_trial.h"

namespace {

using namespace uchile;

const char* kUsage = R"USAGE(walk-probe: walk a gait in UCHILSIM's physics (no processes) and print the
velocity achieved (ground truth, in the robot's frame) against the one commanded.

Usage: walk-probe [options] [FORWARD LEFT TURN]
  FORWARD LEFT TURN   one command: m/s, m/s, rad/s (default 0.2 0 0)
  --model MODEL       ERS-7 or ERS-210 (default ERS-7)
  --gait FILE         a gait file (default: the model's, config/gaits/<model>.yaml)
  --seconds S         measured for S simulated seconds (default 10) after 2 s of settling
  --sweep             commanded against achieved over each axis's range (forward, left, turn)
  --plot FILE.png     with --sweep: draw it
  --root DIR          folder with models/ and config/ (default: the source tree)
  --help              this text

Prints one line per command: "cmd F L T  achieved fwd F left L turn T  (z Z up U)",
or "FELL at S s". Exit status 0, 1 if the robot fell, 2 for bad options or files.
)USAGE";

struct Result {
  double forward = 0, left = 0, turn = 0, z = 0, up = 1;
  bool fell = false;
  double fell_at = 0;
};

Result Probe(const std::string& root, const std::string& model, const motion::Gait* gait,
             const motion::WalkCommand& command, double seconds) {
  sim::MotionTrial rig(root, model);
  if (gait) rig.SetGait(*gait);
  const motion::MotionRequest request = sim::WalkRequest(command.forward, command.left, command.turn);
  rig.Run(motion::MotionRequest{}, 0.5);
  rig.Run(request, 2.0);
  Result r;
  double forward = 0, left = 0;
  const double turned0 = rig.turned();
  Eigen::Vector3d last = rig.trial().X_WB().translation();
  const auto frames = static_cast<int>(seconds / sim::Trial::kFramePeriod + 0.5);
  for (int i = 0; i < frames; ++i) {
    rig.Frame(request);
    const Eigen::Vector3d p = rig.trial().X_WB().translation();
    const double yaw = rig.trial().yaw(), c = std::cos(yaw), s = std::sin(yaw);
    forward += c * (p.x() - last.x()) + s * (p.y() - last.y());
    left += -s * (p.x() - last.x()) + c * (p.y() - last.y());
    last = p;
    r.up = std::min(r.up, rig.trial().up_z());
    if (rig.trial().up_z() < 0.5) {
      r.fell = true;
      r.fell_at = rig.trial().time();
      return r;
    }
  }
  r.forward = forward / seconds;
  r.left = left / seconds;
  r.turn = (rig.turned() - turned0) / seconds;
  r.z = rig.trial().X_WB().translation().z();
  return r;
}

void Print(const motion::WalkCommand& c, const Result& r) {
  if (r.fell) {
    std::printf("cmd %.3f %.3f %.3f  FELL at %.2f s\n", c.forward, c.left, c.turn, r.fell_at);
    return;
  }
  std::printf("cmd %.3f %.3f %.3f  achieved fwd %.3f left %.3f turn %.3f  (z %.3f up %.3f)\n", c.forward, c.left,
              c.turn, r.forward, r.left, r.turn, r.z, r.up);
  std::fflush(stdout);
}

/// Three panels, commanded (x) against achieved (y) per axis, the ideal line and its +-15 % band.
void Plot(const std::string& file, const std::vector<std::pair<motion::WalkCommand, Result>>& runs,
          const motion::Gait& gait) {
  constexpr int kPanel = 320, kMargin = 50;
  cv::Mat image(kPanel + 2 * kMargin, 3 * (kPanel + kMargin) + kMargin, CV_8UC3, cv::Scalar(255, 255, 255));
  const char* titles[] = {"forward [m/s]", "sideways [m/s]", "turn [rad/s]"};
  const double ranges[] = {gait.max_speed.forward, gait.max_speed.left, gait.max_speed.turn};
  for (int axis = 0; axis < 3; ++axis) {
    const double range = ranges[axis] * 1.15;
    const int x0 = kMargin + axis * (kPanel + kMargin), y0 = kMargin + kPanel;
    auto at = [&](double commanded, double achieved) {
      return cv::Point(x0 + static_cast<int>((commanded + range) / (2 * range) * kPanel),
                       y0 - static_cast<int>((achieved + range) / (2 * range) * kPanel));
    };
    cv::rectangle(image, {x0, kMargin}, {x0 + kPanel, y0}, cv::Scalar(0, 0, 0));
    std::vector<cv::Point> band = {at(-range, -range * 1.15), at(range, range * 1.15), at(range, range * 0.85),
                                   at(-range, -range * 0.85)};
    cv::fillConvexPoly(image, band, cv::Scalar(225, 235, 225));
    cv::line(image, at(-range, -range), at(range, range), cv::Scalar(0, 140, 0), 1, cv::LINE_AA);
    cv::line(image, at(-range, 0), at(range, 0), cv::Scalar(200, 200, 200));
    cv::line(image, at(0, -range), at(0, range), cv::Scalar(200, 200, 200));
    for (const auto& [c, r] : runs) {
      const double commanded = axis == 0 ? c.forward : axis == 1 ? c.left : c.turn;
      if ((axis == 0 && (c.left != 0 || c.turn != 0)) || (axis == 1 && (c.forward != 0 || c.turn != 0)) ||
          (axis == 2 && (c.forward != 0 || c.left != 0)) || commanded == 0) {
        continue;
      }
      if (r.fell) {
        cv::drawMarker(image, at(commanded, 0), cv::Scalar(0, 0, 220), cv::MARKER_TILTED_CROSS, 10, 2);
        continue;
      }
      const double achieved = axis == 0 ? r.forward : axis == 1 ? r.left : r.turn;
      cv::circle(image, at(commanded, achieved), 4, cv::Scalar(180, 60, 0), cv::FILLED, cv::LINE_AA);
    }
    cv::putText(image, titles[axis], {x0 + 4, kMargin - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    char label[64];
    std::snprintf(label, sizeof label, "commanded -%.2f..%.2f", range, range);
    cv::putText(image, label, {x0 + 4, y0 + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(60, 60, 60), 1,
                cv::LINE_AA);
  }
  cv::putText(image, "achieved (dots) against commanded; green: ideal and +-15 %", {kMargin, image.rows - 12},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  if (!cv::imwrite(file, image)) throw ConfigError("--plot " + file + ": cannot write the PNG");
}

int Main(int argc, char** argv) {
  std::string root = UCHILE_SOURCE_ROOT, model = "ERS-7", gait_file, plot;
  double seconds = 10;
  bool sweep = false;
  std::vector<double> numbers;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError(arg + ": needs a value (see --help)");
      return argv[++i];
    };
    if (arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--model") {
      model = value();
    } else if (arg == "--gait") {
      gait_file = value();
    } else if (arg == "--seconds") {
      seconds = std::atof(value().c_str());
      if (!(seconds > 0)) throw ConfigError("--seconds: must be positive");
    } else if (arg == "--sweep") {
      sweep = true;
    } else if (arg == "--plot") {
      plot = value();
    } else if (arg == "--root") {
      root = value();
    } else {
      char* end = nullptr;
      const double number = std::strtod(arg.c_str(), &end);
      if (end == arg.c_str() || *end != '\0') throw ConfigError(arg + ": not an option or a number (see --help)");
      numbers.push_back(number);
    }
  }
  if (!numbers.empty() && numbers.size() != 3) throw ConfigError("give FORWARD LEFT TURN, three numbers");
  if (!plot.empty() && !sweep) throw ConfigError("--plot: only with --sweep");
  const motion::Gait gait = motion::LoadGait(
      gait_file.empty() ? root + "/config/gaits/" + ModelFolder(model) + ".yaml" : gait_file);
  if (!sweep) {
    const motion::WalkCommand c =
        numbers.empty() ? motion::WalkCommand{0.2, 0, 0} : motion::WalkCommand{numbers[0], numbers[1], numbers[2]};
    const Result r = Probe(root, model, &gait, c, seconds);
    Print(c, r);
    return r.fell ? 1 : 0;
  }
  std::vector<std::pair<motion::WalkCommand, Result>> runs;
  const double maxima[] = {gait.max_speed.forward, gait.max_speed.left, gait.max_speed.turn};
  bool fell = false;
  for (int axis = 0; axis < 3; ++axis) {
    for (double share : {-1.0, -0.6, -0.3, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0}) {
      if (axis == 0 && share < 0) continue;  // backward walking is not the forward range
      motion::WalkCommand c;
      (axis == 0 ? c.forward : axis == 1 ? c.left : c.turn) = share * maxima[axis];
      const Result r = Probe(root, model, &gait, c, seconds);
      Print(c, r);
      fell = fell || r.fell;
      runs.emplace_back(c, r);
    }
  }
  if (!plot.empty()) {
    Plot(plot, runs, gait);
    std::printf("wrote %s\n", plot.c_str());
  }
  return fell ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const uchile::ConfigError& e) {
    std::fprintf(stderr, "walk-probe: %s\n", e.what());
    return 2;
  }
}
