// Unit tests of motion/itinerary.h: the file format (every bad field named in
// the error), the library's look-ups, and the player's per-joint interpolation.
#include "motion/itinerary.h"

#include <gtest/gtest.h>

#include "common/testing/allocation_counter.h"
#include "common/testing/assertions.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace uchile::motion {
namespace {

namespace fs = std::filesystem;
using ::uchile::testing::ConfigErrorOf;
using ::uchile::testing::Contains;

constexpr double kDeg = std::numbers::pi / 180.0;

const RobotModel& Ers7() {
  static const RobotModel model =
      RobotModel::Load(fs::path(UCHILE_SOURCE_ROOT) / "models", "ERS-7");
  return model;
}

class ItineraryFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("itinerary_test_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path file = folder_ / name;
    std::ofstream(file) << text;
    return file;
  }
  fs::path folder_;
};

// A two-joint head nod: tilt down over 10 frames, then pan left over 5.
const char* kNod = R"(name: nod
kind: other
joints: [head_tilt, head_pan]
keyframes:
  - [10, -20, 0]
  - [5, -20, 30]
)";

std::string Kick(const std::string& body) {
  return "name: k\nkind: kick\njoints: [head_pan]\nkeyframes:\n  - [4, 10]\n" + body;
}

TEST_F(ItineraryFiles, ReadsJointsKeyframesInRadiansAndTotalFrames) {
  const Itinerary it = LoadItinerary(Write("nod.yaml", kNod), Ers7());
  EXPECT_EQ(it.name, "nod");
  EXPECT_EQ(it.kind, Itinerary::Kind::kOther);
  EXPECT_TRUE(it.drives[Index(Joint::kHeadTilt)]);
  EXPECT_TRUE(it.drives[Index(Joint::kHeadPan)]);
  EXPECT_FALSE(it.drives[Index(Joint::kFrontLeftKnee)]);
  ASSERT_EQ(it.keyframes.size(), 2u);
  EXPECT_EQ(it.keyframes[0].frames, 10);
  EXPECT_NEAR(it.keyframes[1].q[Index(Joint::kHeadPan)], 30 * kDeg, 1e-12);
  EXPECT_EQ(it.frames(), 15);
  EXPECT_EQ(it.p_gain, 0);  // no gains: the engine's own
}

TEST_F(ItineraryFiles, ReadsKickBlockGainsAndLyingSide) {
  const Itinerary kick = LoadItinerary(
      Write("k.yaml", Kick("gains: {p: 6, d: 0.03}\nkick: {ball_R: [0.2, 0.05], tolerance: 0.02, "
                           "direction_deg: 90, distance: 1.8}\n")),
      Ers7());
  ASSERT_TRUE(kick.kick);
  EXPECT_DOUBLE_EQ(kick.kick->ball_R.x(), 0.2);
  EXPECT_DOUBLE_EQ(kick.kick->ball_R.y(), 0.05);
  EXPECT_DOUBLE_EQ(kick.kick->tolerance, 0.02);
  EXPECT_NEAR(kick.kick->direction, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(kick.p_gain, 6);
  EXPECT_DOUBLE_EQ(kick.d_gain, 0.03);
  const Itinerary up = LoadItinerary(
      Write("u.yaml",
            "name: u\nkind: get_up\nlying_side: right\njoints: [head_pan]\nkeyframes: [[1, 0]]\n"),
      Ers7());
  EXPECT_EQ(up.lying_side, -1);
}

TEST_F(ItineraryFiles, UnknownJointIsNamedWithFileAndField) {
  const fs::path file = Write(
      "bad.yaml", "name: b\nkind: other\njoints: [head_pan, tail_wag]\nkeyframes: [[1, 0, 0]]\n");
  const std::string message = ConfigErrorOf([&] { LoadItinerary(file, Ers7()); });
  EXPECT_TRUE(Contains(message, file.string()));
  EXPECT_TRUE(Contains(message, "joints[1]"));
  EXPECT_TRUE(Contains(message, "tail_wag"));
}

TEST_F(ItineraryFiles, NonMotionJointIsRejected) {
  const fs::path file =
      Write("bad.yaml", "name: b\nkind: other\njoints: [mouth]\nkeyframes: [[1, -10]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(file, Ers7()); }), "joints[0]: 'mouth'"));
}

TEST_F(ItineraryFiles, AngleBeyondTheModelsLimitIsNamed) {
  // head_tilt only goes down on the ERS-7 (-75 .. 0 deg).
  const fs::path file = Write("bad.yaml",
                              "name: b\nkind: other\njoints: [head_pan, head_tilt]\n"
                              "keyframes: [[1, 0, -10], [3, 0, 20]]\n");
  const std::string message = ConfigErrorOf([&] { LoadItinerary(file, Ers7()); });
  EXPECT_TRUE(Contains(message, file.string() + ": keyframes[1]: head_tilt at 20.00 deg"));
  EXPECT_TRUE(Contains(message, "ERS-7"));
}

TEST_F(ItineraryFiles, WrongRowLengthIsNamed) {
  const fs::path file = Write("bad.yaml",
                              "name: b\nkind: other\njoints: [head_pan, head_tilt]\n"
                              "keyframes: [[1, 0, 0], [3, 0]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(file, Ers7()); }),
                       "keyframes[1]: row of 2 values, expected 3"));
}

TEST_F(ItineraryFiles, FramesBelowOneOrFractionalAreNamed) {
  const fs::path zero =
      Write("zero.yaml", "name: b\nkind: other\njoints: [head_pan]\nkeyframes: [[0, 0]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(zero, Ers7()); }),
                       "keyframes[0]: frames must be"));
  const fs::path half =
      Write("half.yaml", "name: b\nkind: other\njoints: [head_pan]\nkeyframes: [[2.5, 0]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(half, Ers7()); }),
                       "keyframes[0]: frames must be"));
}

TEST_F(ItineraryFiles, KickWithoutBallPositionIsNamed) {
  const fs::path none = Write("none.yaml", Kick(""));
  EXPECT_TRUE(
      Contains(ConfigErrorOf([&] { LoadItinerary(none, Ers7()); }), none.string() + ": kick:"));
  const fs::path no_ball = Write("noball.yaml", Kick("kick: {direction_deg: 0, distance: 1}\n"));
  EXPECT_TRUE(
      Contains(ConfigErrorOf([&] { LoadItinerary(no_ball, Ers7()); }), "kick.ball_R: required"));
}

TEST_F(ItineraryFiles, MissingKeysUnknownKeysAndBadKindsAreNamed) {
  const fs::path no_name =
      Write("a.yaml", "kind: other\njoints: [head_pan]\nkeyframes: [[1, 0]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(no_name, Ers7()); }), "name: required"));
  const fs::path extra = Write("b.yaml", std::string(kNod) + "speed: 3\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(extra, Ers7()); }), "speed: unknown key"));
  const fs::path kind =
      Write("c.yaml", "name: c\nkind: dance\njoints: [head_pan]\nkeyframes: [[1, 0]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(kind, Ers7()); }), "kind: expected kick"));
  const fs::path side =
      Write("d.yaml", "name: d\nkind: get_up\njoints: [head_pan]\nkeyframes: [[1, 0]]\n");
  EXPECT_TRUE(
      Contains(ConfigErrorOf([&] { LoadItinerary(side, Ers7()); }), "lying_side: required"));
  const fs::path twice = Write(
      "e.yaml", "name: e\nkind: other\njoints: [head_pan, head_pan]\nkeyframes: [[1, 0, 0]]\n");
  EXPECT_TRUE(Contains(ConfigErrorOf([&] { LoadItinerary(twice, Ers7()); }),
                       "joints[1]: 'head_pan' is listed twice"));
}

TEST_F(ItineraryFiles, LibraryRejectsTwoFilesWithOneName) {
  Write("a.yaml", kNod);
  const fs::path second = Write("b.yaml", kNod);
  const std::string message = ConfigErrorOf([&] { ItineraryLibrary::LoadFolder(folder_, Ers7()); });
  EXPECT_TRUE(Contains(message, second.string() + ": name: 'nod'"));
}

TEST_F(ItineraryFiles, LibraryFindsBestKickByDirectionAndGetUpBySide) {
  auto kick = [](const std::string& name, double direction_deg) {
    return "name: " + name +
           "\nkind: kick\njoints: [head_pan]\nkeyframes: [[1, 0]]\nkick: {ball_R: [0.2, 0], "
           "direction_deg: " +
           std::to_string(direction_deg) + ", distance: 1}\n";
  };
  Write("f.yaml", kick("forward", 0));
  Write("l.yaml", kick("left", 90));
  Write("r.yaml", kick("right", -90));
  Write("g.yaml",
        "name: up_left\nkind: get_up\nlying_side: left\njoints: [head_pan]\nkeyframes: [[1, 0]]\n");
  Write("notes.txt", "not an itinerary");
  const ItineraryLibrary library = ItineraryLibrary::LoadFolder(folder_, Ers7());
  EXPECT_EQ(library.all().size(), 4u);
  EXPECT_EQ(library.BestKick(10 * kDeg)->name, "forward");
  EXPECT_EQ(library.BestKick(70 * kDeg)->name, "left");
  EXPECT_EQ(library.BestKick(-120 * kDeg)->name, "right");
  EXPECT_EQ(library.BestKick(200 * kDeg)->name, "right");  // -160 deg: nearer -90 than 90
  EXPECT_EQ(library.GetUp(+1)->name, "up_left");
  EXPECT_EQ(library.GetUp(-1), nullptr);
  EXPECT_EQ(library.Find("left")->kick->direction, 90 * kDeg);
  EXPECT_EQ(library.Find("missing"), nullptr);
}

TEST_F(ItineraryFiles, ShippedErs7AndErs210FoldersLoad) {
  const ItineraryLibrary ers7 =
      ItineraryLibrary::LoadFolder(fs::path(UCHILE_SOURCE_ROOT) / "config/motions/ers7", Ers7());
  for (const char* name : {"stand", "kick_forward_head", "kick_left_side", "kick_right_side",
                           "get_up_left", "get_up_right", "dribble_grab"}) {
    EXPECT_NE(ers7.Find(name), nullptr) << name;
  }
  const RobotModel ers210_model =
      RobotModel::Load(fs::path(UCHILE_SOURCE_ROOT) / "models", "ERS-210");
  const ItineraryLibrary ers210 = ItineraryLibrary::LoadFolder(
      fs::path(UCHILE_SOURCE_ROOT) / "config/motions/ers210", ers210_model);
  EXPECT_NE(ers210.Find("stand"), nullptr);
}

TEST_F(ItineraryFiles, PlayerInterpolatesEachJointAndHoldsUndrivenOnes) {
  const Itinerary it = LoadItinerary(Write("nod.yaml", kNod), Ers7());
  MotionJoints start{};
  start[Index(Joint::kHeadTilt)] = -10 * kDeg;
  start[Index(Joint::kFrontLeftKnee)] = 40 * kDeg;  // not driven: must stay
  FrameInterpolator interpolator;
  interpolator.Reset(start);
  ItineraryPlayer player;
  player.Start(&it, &interpolator);
  EXPECT_TRUE(player.active());
  MotionJoints q{};
  Displacement odometry;
  int frames = 0;
  bool running = true;
  while (running && frames < 100) {
    running = player.Next(&interpolator, &q, &odometry);
    ++frames;
    EXPECT_NEAR(q[Index(Joint::kFrontLeftKnee)], 40 * kDeg, 1e-12);
    if (frames == 5) {  // halfway through the first keyframe: tilt -15 deg, pan 0
      EXPECT_NEAR(q[Index(Joint::kHeadTilt)], -15 * kDeg, 1e-12);
      EXPECT_NEAR(q[Index(Joint::kHeadPan)], 0, 1e-12);
    }
    if (frames == 10) {
      EXPECT_NEAR(q[Index(Joint::kHeadTilt)], -20 * kDeg, 1e-12);
    }
    if (frames == 12) {
      EXPECT_NEAR(q[Index(Joint::kHeadPan)], 12 * kDeg, 1e-12);  // 2 of 5 toward 30
    }
  }
  EXPECT_EQ(frames, it.frames());  // false on the frame that reaches the last keyframe
  EXPECT_FALSE(player.active());
  EXPECT_NEAR(q[Index(Joint::kHeadPan)], 30 * kDeg, 1e-12);
  // Finished, it holds the last reference.
  EXPECT_FALSE(player.Next(&interpolator, &q, &odometry));
  EXPECT_NEAR(q[Index(Joint::kHeadPan)], 30 * kDeg, 1e-12);
}

TEST_F(ItineraryFiles, PlayerStartsFromThePresentReferenceAndDoesNotAllocate) {
  const Itinerary it = LoadItinerary(Write("nod.yaml", kNod), Ers7());
  FrameInterpolator interpolator;
  MotionJoints start{};
  start[Index(Joint::kHeadPan)] = -40 * kDeg;
  interpolator.Reset(start);
  ItineraryPlayer player;
  player.Start(&it, &interpolator);
  MotionJoints q{};
  Displacement odometry;
  const long before = uchile::testing::AllocationCount();
  for (int frame = 0; frame < 20; ++frame) player.Next(&interpolator, &q, &odometry);
  EXPECT_EQ(uchile::testing::AllocationCount(), before);
  EXPECT_NEAR(q[Index(Joint::kHeadPan)], 30 * kDeg, 1e-12);
  // Pan held at -40 through the first keyframe (it is driven, and 0 there):
  // checked by restarting and stepping one frame.
  interpolator.Reset(start);
  player.Start(&it, &interpolator);
  player.Next(&interpolator, &q, &odometry);
  EXPECT_NEAR(q[Index(Joint::kHeadPan)], -40 * kDeg + 4 * kDeg, 1e-12);  // 1/10 of the way to 0
}

}  // namespace
}  // namespace uchile::motion
