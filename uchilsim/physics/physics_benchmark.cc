// Benchmark of uchilsim/physics: real-time factor (simulated seconds per wall
// second) of the physics alone, on the 2005 field with the ball, for 1 ERS-7
// and for 8 (4 against 4, at kickoff-like places, the ball between them). The
// robots step in place (a trot-like joint pattern at the config hold gains) so
// that paws make and break contact as in a match. Counter `real_time_factor`
// (simulated s per wall s; the in-run baseline is real time, 1.0), and
// `real_time_factor_cpu` (per s of this thread's CPU time), which a machine
// shared with other jobs disturbs less.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/physics/physics_world.h"

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kFrame = 0.008;  // [s] one motion frame: 4 physics steps

JointArray<double> Stand() {
  JointArray<double> q{};
  constexpr double kDeg = M_PI / 180;
  for (Joint j : {Joint::kFrontLeftRotator, Joint::kFrontRightRotator}) q[j] = 10 * kDeg;
  for (Joint j : {Joint::kRearLeftRotator, Joint::kRearRightRotator}) q[j] = -10 * kDeg;
  for (Joint j : {Joint::kFrontLeftAbductor, Joint::kFrontRightAbductor, Joint::kRearLeftAbductor,
                  Joint::kRearRightAbductor}) {
    q[j] = 8 * kDeg;
  }
  for (Joint j : {Joint::kFrontLeftKnee, Joint::kFrontRightKnee, Joint::kRearLeftKnee, Joint::kRearRightKnee}) {
    q[j] = 40 * kDeg;
  }
  q[Joint::kTailTilt] = 20 * kDeg;
  q[Joint::kMouth] = -5 * kDeg;
  return q;
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Match {
  std::unique_ptr<PhysicsWorld> world;
  JointArray<double> p{}, i{}, d{};
};

Match MakeMatch(int robots) {
  const fs::path root = UCHILE_SOURCE_ROOT;
  const FieldSpec field = FieldSpec::Load(root / "models/field/field_2005.yaml");
  const Description ers7 = LoadUrdf(root / "models/ers7/ers7.urdf");
  Match match;
  match.world = std::make_unique<PhysicsWorld>(
      LoadParams<PhysicsParams>(ConfigPath(root / "config", "", ""), "physics", nullptr));
  PhysicsWorld& world = *match.world;
  world.AddStatic(BuildFieldDescription(field));
  world.AddBall(BuildBallDescription(field), Eigen::Vector3d(0, 0, field.ball_radius));
  // Kickoff-like places: per team a goalie, two defenders, an attacker near the centre.
  const double places[4][2] = {{2.4, 0.0}, {1.4, 0.6}, {1.4, -0.6}, {0.35, 0.1}};
  for (int r = 0; r < robots; ++r) {
    const double side = r % 2 == 0 ? -1.0 : 1.0;  // blue at -x facing +x, red at +x facing -x
    const double* place = places[(r / 2) % 4];
    const int index = world.AddRobot(ers7, (side < 0 ? "blue" : "red") + std::to_string(r / 2 + 1),
                                     Eigen::Isometry3d::Identity(), Stand());
    world.SetRobotPoseOnCarpet(index, side * place[0], side * place[1], side < 0 ? 0.0 : M_PI, Stand());
  }
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    match.p.values[k] = 8;
    match.d.values[k] = 0.02;
  }
  world.SetBallState(Eigen::Vector3d(0, 0, field.ball_radius), Eigen::Vector3d(0.4, 0.3, 0));
  return match;
}

// Trot in place: diagonal legs lift their paws in turn, 2 Hz; the head scans.
void Drive(Match* match, double t) {
  JointArray<double> q = Stand();
  const double phase = 2 * M_PI * 2.0 * t;
  const double lift[4] = {std::sin(phase), -std::sin(phase), -std::sin(phase), std::sin(phase)};
  const Joint knees[4] = {Joint::kFrontLeftKnee, Joint::kFrontRightKnee, Joint::kRearLeftKnee, Joint::kRearRightKnee};
  for (int leg = 0; leg < 4; ++leg) q[knees[leg]] += 0.25 * std::max(0.0, lift[leg]);
  q[Joint::kHeadPan] = 0.8 * std::sin(2 * M_PI * 0.5 * t);
  for (int r = 0; r < match->world->num_robots(); ++r) {
    match->world->SetJointTargets(r, q, match->p, match->i, match->d);
  }
}

void BM_Physics(benchmark::State& state) {
  Match match = MakeMatch(static_cast<int>(state.range(0)));
  double t = 0;
  for (int frame = 0; frame < 125; ++frame, t += kFrame) {  // 1 s of warm-up: settle, size the arenas
    Drive(&match, t);
    match.world->Advance(kFrame);
  }
  int contacts = 0;
  const double cpu_start = ThreadCpuSeconds();
  for (auto _ : state) {
    Drive(&match, t);
    match.world->Advance(kFrame);
    t += kFrame;
    contacts += match.world->contact_count();
  }
  const double cpu = ThreadCpuSeconds() - cpu_start;
  const double simulated = static_cast<double>(state.iterations()) * kFrame;
  // kIsRate divides by the (real, UseRealTime) time: simulated s per wall s.
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["real_time_factor_cpu"] = simulated / cpu;
  state.counters["contacts_per_step"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
  state.counters["robots"] = static_cast<double>(state.range(0));
}

BENCHMARK(BM_Physics)->Arg(1)->Arg(8)->ArgName("robots")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace uchile::sim

BENCHMARK_MAIN();
