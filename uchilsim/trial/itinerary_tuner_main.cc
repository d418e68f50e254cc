// itinerary-tuner: plays itinerary files in the physics over several seeds and
// prints what they did (kick: ball distance and direction; get-up: time to
// stand). For designing and tuning config/motions/<model>/*.yaml; a parameter
// sweep writes variants of a file and runs them all. The options: kUsage below.
// Kicks are played through the motion engine (ItineraryRig, RigSetup::from_walk_stand:
// the walk's stand, the library's `stand`, the settle, the kick), the ball put
// at the kick point in R as the kick starts (jittered as the seed says, or on
// the --grid of offsets); --spawned starts them in the stand posture instead
// (R the start pose); --walk-in walks first, as a robot lining up on the ball.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "common/config.h"
#include "uchilsim/trial/itinerary_rig.h"

namespace {

std::string ModelFolder(std::string model) {
  std::string folder;
  for (char c : model) {
    if (c != '-') folder += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return folder;
}

void Summary(const char* what, std::vector<double> values) {
  if (values.empty()) return;
  std::sort(values.begin(), values.end());
  std::printf("  %s min %.3f median %.3f max %.3f\n", what, values.front(),
              values[values.size() / 2], values.back());
}

constexpr const char* kUsage =
    "usage: itinerary-tuner [--root DIR] [--model ERS-7] [--seeds N] [--stand FILE] [--trace]\n"
    "                       [--grab-x M] [--spawned] [--settle N] [--grid MM]\n"
    "                       [--walk-in F,L,T,S] FILE...\n"
    "Plays itinerary files (config/motions/<model>/*.yaml) in UCHILSIM's physics through the\n"
    "motion engine's path and prints what they did: a kick's ball distance and direction, a\n"
    "get-up's time to stand, where a grab holds the ball.\n"
    "  --root DIR    the project root with models/ and config/ (default: the current directory)\n"
    "  --model NAME  the robot model (default ERS-7)\n"
    "  --seeds N     runs per file (default 10), each jittered by its seed\n"
    "  --grid MM     kicks: the ball on the 3 x 3 grid {-MM, 0, +MM} mm around the kick point,\n"
    "                nine runs per seed\n"
    "  --stand FILE  the stand itinerary (default config/motions/<model>/stand.yaml)\n"
    "  --spawned     start kicks in the stand posture, not from the walk's stand\n"
    "  --walk-in F,L,T,S  kicks: walk forward F, left L [m/s] and turn T [rad/s] for S s\n"
    "                before asking for the kick, as a robot walking up to the ball\n"
    "  --settle N    frames of settling before the itinerary\n"
    "  --grab-x M    a grab: the ball's start, metres ahead (dribble_grab: 0.165)\n"
    "  --trace       body, head, joints and ball every 4th frame\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace uchile;
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  sim::RigSetup setup;
  int seeds = 10;
  bool trace = false;
  double grid = -1;  // [mm] the ball on the 3 x 3 grid of offsets; < 0: the seed's draw
  double grab_x = 0;  // [m] ball start for a grab; 0: not a grab (dribble_grab: 0.165)
  std::string stand_file;
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--root" && a + 1 < argc) {
      setup.root = argv[++a];
    } else if (arg == "--model" && a + 1 < argc) {
      setup.model = argv[++a];
    } else if (arg == "--seeds" && a + 1 < argc) {
      seeds = std::atoi(argv[++a]);
    } else if (arg == "--grab-x" && a + 1 < argc) {
      grab_x = std::atof(argv[++a]);
    } else if (arg == "--settle" && a + 1 < argc) {
      setup.settle_frames = std::atoi(argv[++a]);
    } else if (arg == "--spawned") {
      setup.from_walk_stand = false;
    } else if (arg == "--walk-in" && a + 1 < argc) {
      motion::WalkCommand& walk = setup.walk_in;
      if (std::sscanf(argv[++a], "%lf,%lf,%lf,%lf", &walk.forward, &walk.left, &walk.turn,
                      &setup.walk_in_time) != 4 || setup.walk_in_time < 0) {
        std::fprintf(stderr, "itinerary-tuner: --walk-in wants F,L,T,S (four numbers, S >= 0): %s\n",
                     argv[a]);
        return 2;
      }
    } else if (arg == "--grid" && a + 1 < argc) {
      grid = std::atof(argv[++a]);
    } else if (arg == "--trace") {
      trace = true;
    } else if (arg == "--stand" && a + 1 < argc) {
      stand_file = argv[++a];
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg.starts_with("-")) {
      std::fprintf(stderr, "itinerary-tuner: unknown option or missing value: %s\n%s", arg.c_str(), kUsage);
      return 2;
    } else {
      files.push_back(arg);
    }
  }
  if (setup.walk_in_time > 0 && !setup.from_walk_stand) {
    std::fprintf(stderr, "itinerary-tuner: --walk-in walks through the motion engine: not with --spawned\n");
    return 2;
  }
  if (files.empty()) {
    std::fprintf(stderr, "itinerary-tuner: no itinerary FILE given\n%s", kUsage);
    return 2;
  }
  try {
    const RobotModel model =
        RobotModel::Load(std::filesystem::path(setup.root) / "models", setup.model);
    if (stand_file.empty()) {
      stand_file = setup.root + "/config/motions/" + ModelFolder(setup.model) + "/stand.yaml";
    }
    const motion::Itinerary stand = motion::LoadItinerary(stand_file, model);
    sim::ItineraryRig rig(setup, stand);
    if (trace) {
      // Every 4th frame: body position, pitch and roll, height of the up axis, the ball.
      rig.observer = [](const sim::Trial& const_trial) {
        if (const_trial.frames() % 4 != 0) return;
        // The head link's origin (on the nod axis) and its skull's front-bottom edge, in W.
        auto& trial = const_cast<sim::Trial&>(const_trial);
        const auto& links = trial.physics().robot_description(trial.robot()).links;
        const auto& poses = trial.physics().LinkPoses(trial.robot());
        for (std::size_t l = 0; l < links.size(); ++l) {
          if (links[l].name != "head") continue;
          const Eigen::Vector3d chin = poses[l] * Eigen::Vector3d(0.08, 0, -0.017);
          std::printf("    head %.3f %.3f %.3f chin %.3f %.3f %.3f\n", poses[l].translation().x(),
                      poses[l].translation().y(), poses[l].translation().z(), chin.x(), chin.y(),
                      chin.z());
        }
        const Eigen::Vector3d p = trial.X_WB().translation();
        const Eigen::Matrix3d R = trial.X_WB().linear();
        const Eigen::Vector3d ball = trial.ball().p_WBall;
        std::printf(
            "    t %.3f body %.3f %.3f %.3f yaw %.1f pitch %.0f roll %.0f up %.2f ball %.3f %.3f %.3f\n",
            trial.time(), p.x(), p.y(), p.z(), trial.yaw() * kRadToDeg, std::asin(-R(2, 0)) * 57.3,
            std::atan2(R(2, 1), R(2, 2)) * 57.3, trial.up_z(), ball.x(), ball.y(), ball.z());
        std::printf("    joints");
        for (std::size_t j = 0; j < kNumJoints; ++j) {
          std::printf(" %.0f", trial.sensors().position.values[j] * kRadToDeg);
        }
        std::printf("\n");
      };
    }
    std::printf("stand height %.4f m\n", rig.stand_height());
    for (const auto& file : files) {
      const motion::Itinerary itinerary = motion::LoadItinerary(file, model);
      std::printf("%s (%s, %d frames)\n", itinerary.name.c_str(), file.c_str(), itinerary.frames());
      std::vector<double> distances, errors, times;
      const int runs = grid >= 0 && itinerary.kick ? 9 * seeds : seeds;
      for (int seed = 0; seed < runs; ++seed) {
        if (itinerary.kick) {
          const Eigen::Vector2d offset(((seed % 9) / 3 - 1) * grid / 1000,
                                       ((seed % 9) % 3 - 1) * grid / 1000);
          const Eigen::Vector2d* placed = grid >= 0 ? &offset : nullptr;
          const sim::KickResult r = rig.Kick(itinerary, seed, 8.0, placed);
          const double error =
              std::remainder(r.direction - itinerary.kick->direction, 2 * std::numbers::pi);
          std::printf("  seed %d ball (%.3f %.3f): %.3f m at %.1f deg (error %.1f) in %.2f s\n",
                      seed, r.ball_start_R.x(), r.ball_start_R.y(), r.distance,
                      r.direction * kRadToDeg, error * kRadToDeg, r.time);
          distances.push_back(r.distance);
          errors.push_back(std::abs(error) * kRadToDeg);
        } else if (itinerary.name == "dribble_grab" || grab_x > 0) {
          // The grab: where a ball put at (grab_x, 0) is after the grab and 1 s of holding it.
          const Eigen::Vector2d ball = rig.BallAfter(
              itinerary, Eigen::Vector2d(grab_x > 0 ? grab_x : 0.165, 0), 0.005, seed, 1.0);
          std::printf("  seed %d ball ends at (%.3f %.3f) in R\n", seed, ball.x(), ball.y());
        } else if (itinerary.kind == motion::Itinerary::Kind::kGetUp) {
          const sim::GetUpResult r = rig.GetUp(itinerary, seed);
          std::printf("  seed %d up after %.3f s (end up_z %.3f, max %.3f, height %.4f of %.4f)\n",
                      seed, r.time_up, r.final_up_z, r.max_up_z, r.final_height, r.stand_height);
          times.push_back(r.time_up);
        }
      }
      Summary("distance [m]", distances);
      Summary("|direction error| [deg]", errors);
      Summary("time up [s]", times);
      // One line to sort a sweep by: the worst seed.
      if (!distances.empty()) {
        std::printf("SUMMARY %s min_distance %.3f max_error_deg %.1f\n", itinerary.name.c_str(),
                    *std::min_element(distances.begin(), distances.end()),
                    *std::max_element(errors.begin(), errors.end()));
      }
      if (!times.empty()) {
        const bool all_up =
            std::all_of(times.begin(), times.end(), [](double t) { return t >= 0; });
        std::printf("SUMMARY %s worst_time_up %.3f\n", itinerary.name.c_str(),
                    all_up ? *std::max_element(times.begin(), times.end()) : -1.0);
      }
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "itinerary-tuner: %s\n", e.what());
    return 1;
  }
  return 0;
}
