// Proof that the physics step allocates nothing once set up: this test binary
// replaces the global operator new and also the C allocator (malloc, calloc,
// realloc, the aligned forms), because ODE allocates with malloc, and counts
// calls while the match runs. The scene is the busiest the simulator has: the
// 2005 field, the ball and 8 ERS-7s (4 against 4) crowding the ball, moving
// their joints, falling over each other, kicked about and teleported, and
// every sensor, pose and link pose read each 8 ms frame as the simulator does.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "uchilsim/model/field.h"
#include "uchilsim/model/load_urdf.h"
#include "uchilsim/physics/physics_world.h"

#if defined(__SANITIZE_ADDRESS__)
#define UCHILE_COUNT_ALLOCATIONS 0  // ASan owns malloc
#else
#define UCHILE_COUNT_ALLOCATIONS 1
#endif

namespace {
[[maybe_unused]] std::atomic<bool> g_counting{false};
std::atomic<long> g_malloc_calls{0};
std::atomic<long> g_new_calls{0};
[[maybe_unused]] void CountMalloc() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
    if (std::getenv("UCHILE_ABORT_ON_ALLOCATION")) std::abort();
  }
}
[[maybe_unused]] void CountNew() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_new_calls.fetch_add(1, std::memory_order_relaxed);
    if (std::getenv("UCHILE_ABORT_ON_ALLOCATION")) std::abort();  // for a backtrace in gdb
  }
}
}  // namespace

#if UCHILE_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) noexcept {
  CountMalloc();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  CountMalloc();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  CountMalloc();
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  CountMalloc();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  CountMalloc();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** pointer, std::size_t alignment, std::size_t size) noexcept {
  CountMalloc();
  *pointer = __libc_memalign(alignment, size);
  return *pointer ? 0 : ENOMEM;
}
}  // extern "C"

// operator new does not go through the counted malloc: each count says where it came from.
void* operator new(std::size_t size) {
  CountNew();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  CountNew();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  CountNew();
  if (void* p = __libc_memalign(static_cast<std::size_t>(alignment), size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  CountNew();
  if (void* p = __libc_memalign(static_cast<std::size_t>(alignment), size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
#endif

namespace uchile::sim {
namespace {

namespace fs = std::filesystem;

TEST(PhysicsAllocation, TheCounterSeesAllocations) {
  if (!UCHILE_COUNT_ALLOCATIONS) GTEST_SKIP() << "ASan build";
  g_malloc_calls = 0;
  g_new_calls = 0;
  g_counting = true;
  auto* p = new int(3);
  void* q = std::malloc(16);
  g_counting = false;
  delete p;
  std::free(q);
  EXPECT_EQ(g_new_calls.load(), 1);
  EXPECT_EQ(g_malloc_calls.load(), 1);
}

TEST(PhysicsAllocation, AnEightRobotMatchStepsWithoutAllocating) {
  if (!UCHILE_COUNT_ALLOCATIONS) GTEST_SKIP() << "ASan build";
  const fs::path root = UCHILE_SOURCE_ROOT;
  const FieldSpec field = FieldSpec::Load(root / "models/field/field_2005.yaml");
  const Description ers7 = LoadUrdf(root / "models/ers7/ers7.urdf");
  PhysicsWorld world(LoadParams<PhysicsParams>(ConfigPath(root / "config", "", ""), "physics", nullptr));
  world.AddStatic(BuildFieldDescription(field));
  world.AddBall(BuildBallDescription(field), Eigen::Vector3d(0, 0, field.ball_radius));
  JointArray<double> stand{};
  for (int r = 0; r < 8; ++r) {
    const double angle = 2 * M_PI * r / 8;
    world.AddRobot(ers7, "robot" + std::to_string(r), Eigen::Isometry3d::Identity(), stand);
    world.SetRobotPoseOnCarpet(r, 0.2 * std::cos(angle), 0.2 * std::sin(angle), angle + M_PI, stand);
  }
  JointArray<double> p{}, i{}, d{}, q{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    p.values[k] = 6;
    i.values[k] = 1;
    d.values[k] = 0.02;
  }
  RobotSensors sensors;
  double sum = 0;  // keeps the reads alive
  const auto frame = [&](int n) {
    const double t = n * 0.008;
    for (std::size_t k = 0; k < kNumJoints; ++k) q.values[k] = 0.6 * std::sin(3 * t + static_cast<double>(k));
    for (int r = 0; r < world.num_robots(); ++r) world.SetJointTargets(r, q, p, i, d);
    world.Advance(0.008);
    if (n % 100 == 50) world.SetBallState(Eigen::Vector3d(0.5, 0, 0.3), Eigen::Vector3d(-2, 0.3, 0));
    if (n % 300 == 150) world.SetRobotPoseOnCarpet(n / 300 % 8, 0.1, 0.1, 0.5, q);
    for (int r = 0; r < world.num_robots(); ++r) {
      world.ReadRobot(r, &sensors);
      sum += sensors.acceleration_B.z() + world.LinkPoses(r).back().translation().z() +
             world.RobotPose(r).translation().x();
    }
    sum += world.ReadBall().p_WBall.x() + world.contact_count();
  };
  for (int n = 0; n < 250; ++n) frame(n);  // 2 s: ODE's arenas reach their size
  g_malloc_calls = 0;
  g_new_calls = 0;
  g_counting = true;
  int most_contacts = 0;
  for (int n = 250; n < 1500; ++n) {  // 10 s of match
    frame(n);
    most_contacts = std::max(most_contacts, world.contact_count());
  }
  g_counting = false;
  std::printf("10 s of 8 robots: %ld malloc-family calls, %ld operator new calls; up to %d contacts a step\n",
              g_malloc_calls.load(), g_new_calls.load(), most_contacts);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_GT(most_contacts, 32);  // robots touching each other, not only paws on the carpet
  EXPECT_EQ(g_new_calls.load(), 0);
  EXPECT_EQ(g_malloc_calls.load(), 0);
}

}  // namespace
}  // namespace uchile::sim
