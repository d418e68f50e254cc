// Frames and annotations from files: LCM logs, PNG, raw YUV, label images,
// per-class masks and polygons, and the errors that name the file.
#include "tools/colour_trainer/frame_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <uchile_msgs/camera_frame_t.hpp>

#include "common/config.h"
#include "uchilsim/render/image_io.h"

namespace uchile::tools {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(UCHILE_BINARY_ROOT) / "colour_trainer_test" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void PutBigEndian(std::string* out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

// One lcm-logger event.
std::string Event(std::int64_t number, const std::string& channel, const std::string& data) {
  std::string e;
  PutBigEndian(&e, 0xEDA1DA01, 4);
  PutBigEndian(&e, static_cast<std::uint64_t>(number), 8);
  PutBigEndian(&e, 1000 * static_cast<std::uint64_t>(number), 8);
  PutBigEndian(&e, channel.size(), 4);
  PutBigEndian(&e, data.size(), 4);
  return e + channel + data;
}

std::string CameraFrame(int index, int w, int h, std::uint8_t y0) {
  uchile_msgs::camera_frame_t m{};
  m.frame_index = index;
  m.width = static_cast<std::int16_t>(w);
  m.height = static_cast<std::int16_t>(h);
  m.y.assign(h, std::vector<std::uint8_t>(w, y0));
  m.u.assign(h, std::vector<std::uint8_t>(w, 90));
  m.v.assign(h, std::vector<std::uint8_t>(w, 200));
  m.y[1][2] = 7;
  std::string data(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(data.data(), 0, static_cast<int>(data.size()));
  return data;
}

void Write(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// Runs f, expects a ConfigError whose message holds every one of `parts`.
template <typename F>
void ExpectError(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST(FrameIo, ReadsCameraFramesOfEveryRobotFromAnLcmLogAndTheirLabelImages) {
  const fs::path dir = TempDir();
  Write(dir / "run.lcm", Event(0, "red1/camera", CameraFrame(5, 8, 6, 100)) +
                             Event(1, "red1/joint_state", "xxxx") +
                             Event(2, "blue2/camera", CameraFrame(9, 8, 6, 120)));
  std::vector<std::uint8_t> labels(48, kUnlabelled);
  labels[0] = 7;
  WriteLabelImage(labels, 8, 6, dir / "red1_5_classes.png");
  const auto frames = ReadFrames(dir / "run.lcm", {});
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].name, "red1_5");
  EXPECT_EQ(frames[1].name, "blue2_9");
  EXPECT_EQ(frames[0].image.y[1 * 8 + 2], 7);
  EXPECT_EQ(frames[0].image.v[0], 200);
  ASSERT_EQ(frames[0].labels.size(), 48u);
  EXPECT_EQ(frames[0].labels[0], 7);
  EXPECT_EQ(frames[0].labels[1], kUnlabelled);
  EXPECT_TRUE(frames[1].labels.empty()) << "no annotation for blue2_9";
  FrameReadOptions one;
  one.channel = "blue2/camera";
  EXPECT_EQ(ReadFrames(dir / "run.lcm", one).size(), 1u);
}

TEST(FrameIo, ACorruptLogIsAnErrorNamingTheFileAndTheEvent) {
  const fs::path dir = TempDir();
  const std::string good = Event(0, "red1/camera", CameraFrame(0, 8, 6, 100));
  Write(dir / "truncated.lcm", good + good.substr(0, good.size() / 2));
  ExpectError([&] { ReadLcmLog(dir / "truncated.lcm", ""); },
              {(dir / "truncated.lcm").string(), "event 1", "truncated"});
  Write(dir / "garbage.lcm", "this is not an LCM log at all, only text");
  ExpectError([&] { ReadLcmLog(dir / "garbage.lcm", ""); }, {"garbage.lcm", "sync word"});
  std::string bad_message = good;
  bad_message[28 + 11 + 3] ^= 0x55;  // the type fingerprint
  Write(dir / "bad_message.lcm", bad_message);
  ExpectError([&] { ReadLcmLog(dir / "bad_message.lcm", ""); },
              {"bad_message.lcm", "event 0", "not a camera_frame_t"});
}

TEST(FrameIo, AMissingFrameIsAnErrorNamingIt) {
  const fs::path dir = TempDir();
  ExpectError([&] { ReadFrames(dir / "nowhere.png", {}); },
              {(dir / "nowhere.png").string(), "no such"});
}

TEST(FrameIo, PngAndRawYuvFramesAndTheirSizeCheck) {
  const fs::path dir = TempDir();
  sim::RgbImage rgb;
  rgb.Resize(4, 3);
  std::fill(rgb.pixels.begin(), rgb.pixels.end(), std::uint8_t{200});
  sim::WritePng(rgb, dir / "a.png");
  Write(dir / "b.yuv", std::string(3 * 4 * 3, 'x'));
  FrameReadOptions o;
  o.raw_width_px = 4;
  o.raw_height_px = 3;
  const auto frames = ReadFrames(dir, o);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].name, "a");
  EXPECT_EQ(frames[0].image.y[0], 200);  // grey: Y = R = G = B
  EXPECT_EQ(frames[0].image.u[0], 128);
  EXPECT_EQ(frames[1].image.v[11], 'x');
  o.raw_width_px = 5;
  ExpectError([&] { ReadFrames(dir / "b.yuv", o); }, {"b.yuv", "--raw-size"});
}

TEST(FrameIo, ALabelImageOfTheWrongSizeIsAnErrorNamingIt) {
  const fs::path dir = TempDir();
  sim::RgbImage rgb;
  rgb.Resize(4, 3);
  sim::WritePng(rgb, dir / "f.png");
  WriteLabelImage(std::vector<std::uint8_t>(5 * 3, 0), 5, 3, dir / "f_classes.png");
  ExpectError([&] { ReadFrames(dir / "f.png", {}); }, {"f_classes.png", "5x3", "4x3"});
  std::vector<std::uint8_t> labels(12, 0);
  labels[5] = 9;
  WriteLabelImage(labels, 4, 3, dir / "f_classes.png");
  ExpectError([&] { ReadFrames(dir / "f.png", {}); }, {"f_classes.png", "(1, 1)", "value 9"});
}

TEST(FrameIo, PolygonsAndPerClassMasksPaintOverTheLabelImage) {
  const fs::path dir = TempDir();
  sim::RgbImage rgb;
  rgb.Resize(10, 10);
  sim::WritePng(rgb, dir / "f.png");
  WriteLabelImage(std::vector<std::uint8_t>(100, 3), 10, 10, dir / "f_classes.png");  // all green
  std::vector<std::uint8_t> mask(100, 0);
  mask[0] = 255;
  WriteLabelImage(mask, 10, 10, dir / "f_mask_white.png");
  Write(dir / "f_polygons.yaml",
        "polygons:\n  - class: orange\n    points: [[5, 5], [8, 5], [8, 8], [5, 8]]\n");
  const auto frames = ReadFrames(dir / "f.png", {});
  ASSERT_EQ(frames[0].labels.size(), 100u);
  EXPECT_EQ(frames[0].labels[0], 8);           // white mask
  EXPECT_EQ(frames[0].labels[6 * 10 + 6], 7);  // inside the polygon
  EXPECT_EQ(frames[0].labels[2 * 10 + 2], 3);  // the label image
}

TEST(FrameIo, AnUnknownClassNameIsAnErrorNamingTheFileAndField) {
  const fs::path dir = TempDir();
  sim::RgbImage rgb;
  rgb.Resize(10, 10);
  sim::WritePng(rgb, dir / "f.png");
  Write(dir / "f_polygons.yaml",
        "polygons:\n  - class: purple\n    points: [[1, 1], [5, 1], [5, 5]]\n");
  ExpectError([&] { ReadFrames(dir / "f.png", {}); },
              {"f_polygons.yaml", "polygons[0].class", "unknown class 'purple'"});
  fs::remove(dir / "f_polygons.yaml");
  WriteLabelImage(std::vector<std::uint8_t>(100, 0), 10, 10, dir / "f_mask_ball.png");
  ExpectError([&] { ReadFrames(dir / "f.png", {}); }, {"f_mask_ball.png", "unknown class 'ball'"});
}

}  // namespace
}  // namespace uchile::tools
