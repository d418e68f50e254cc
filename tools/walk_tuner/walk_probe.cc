// walk-probe: walks a gait in UCHILSIM's physics (no processes) and prints
// the achieved velocity against the commanded one.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "motion/walk.h"
#include "uchilsim/trial/trial.h"

using namespace uchile;

int main(int argc, char** argv) {
  const std::string root = UCHILE_SOURCE_ROOT;
  const std::string model = argc > 1 ? argv[1] : "ERS-7";
  const std::string gait_file = argc > 2 ? argv[2] : root + "/config/gaits/ers7.yaml";
  motion::WalkCommand command{argc > 3 ? std::atof(argv[3]) : 0.2, argc > 4 ? std::atof(argv[4]) : 0.0,
                              argc > 5 ? std::atof(argv[5]) : 0.0};
  const double seconds = argc > 6 ? std::atof(argv[6]) : 10;
  const RobotModel robot = RobotModel::Load(root + "/models", model);
  const RobotKinematics kinematics = RobotKinematics::Load(robot);
  const motion::Gait gait = motion::LoadGait(gait_file);
  motion::ParametricWalk walk(kinematics, gait);
  motion::MotionJoints q{};
  walk.StandPose(&q);
  sim::TrialSetup setup;
  setup.root = root;
  setup.model = model;
  setup.ground = sim::TrialSetup::Ground::kOpenCarpet;
  for (std::size_t j = 0; j < kNumMotionJoints; ++j) setup.posture.values[j] = q[j];
  sim::Trial trial(setup);
  JointArray<double> ref = setup.posture, p{}, i{}, d{};
  p.values.fill(gait.p_gain);
  d.values.fill(gait.d_gain);
  motion::Displacement odo, total;
  double x0 = 0, y0 = 0, yaw0 = 0, t0 = 0, turned = 0, last_yaw = trial.yaw();
  for (int frame = 0; trial.time() < seconds + 2; ++frame) {
    const bool go = trial.time() > 0.5;
    walk.Next(go ? command : motion::WalkCommand{}, 0.008, &q, &odo);
    for (std::size_t j = 0; j < kNumMotionJoints; ++j) ref.values[j] = q[j];
    trial.Command(ref, p, i, d);
    trial.Frame();
    turned += std::remainder(trial.yaw() - last_yaw, 2 * 3.14159265358979);  // unwrapped
    last_yaw = trial.yaw();
    if (frame == 250) {  // 2 s: past the acceleration
      x0 = trial.X_WB().translation().x(); y0 = trial.X_WB().translation().y(); yaw0 = trial.yaw(); t0 = trial.time(); turned = 0;
    }
    if (trial.up_z() < 0.5) { std::printf("FELL at %.2f s\n", trial.time()); return 1; }
  }
  const double dt = trial.time() - t0;
  const double dx = trial.X_WB().translation().x() - x0, dy = trial.X_WB().translation().y() - y0;
  const double c = std::cos(yaw0), s = std::sin(yaw0);
  std::printf("cmd %.3f %.3f %.3f  achieved fwd %.3f left %.3f turn %.3f  (z %.3f up %.3f)\n", command.forward,
              command.left, command.turn, (c * dx + s * dy) / dt, (-s * dx + c * dy) / dt,
              turned / dt, trial.X_WB().translation().z(), trial.up_z());
  return 0;
}
