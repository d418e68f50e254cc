// PNG and MP4 output of rendered images.
#include "uchilsim/render/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace uchile::sim {
namespace {

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("uchile_image_io_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

RgbImage Pattern(int w, int h) {
  RgbImage image;
  image.Resize(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.At(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>(x == 0 && y == 0 ? 255 : 0);  // marks the top-left pixel
    }
  }
  return image;
}

TEST_F(ImageIoTest, PngRoundTripKeepsRgbOrderAndTopRowFirst) {
  const RgbImage image = Pattern(31, 17);
  WritePng(image, dir_ / "pattern.png");
  const RgbImage read = ReadImage(dir_ / "pattern.png");
  EXPECT_EQ(read.width, 31);
  EXPECT_EQ(read.height, 17);
  EXPECT_EQ(read.pixels, image.pixels);
}

TEST_F(ImageIoTest, PngIntoAMissingFolderThrowsNamingThePath) {
  const auto path = dir_ / "no" / "such" / "folder.png";
  try {
    WritePng(Pattern(4, 4), path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(ImageIoTest, Mp4VideoIsWrittenFrameByFrame) {
  const auto path = dir_ / "clip.mp4";
  {
    VideoWriter video(path, 208, 160, 30);
    for (int i = 0; i < 10; ++i) video.Write(Pattern(208, 160));
    EXPECT_EQ(video.frames_written(), 10);
    EXPECT_THROW(video.Write(Pattern(100, 100)), std::invalid_argument);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
}

TEST_F(ImageIoTest, VideoThatCannotOpenThrowsAClearError) {
  const auto path = dir_ / "missing_folder" / "clip.mp4";
  try {
    VideoWriter video(path, 208, 160, 30);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mp4v"), std::string::npos) << e.what();
  }
}

TEST(ClassImageToRgb, PaintsEachClassInItsColour) {
  ClassImage classes;
  classes.Resize(2, 1);
  classes.pixels = {static_cast<std::uint8_t>(ColorClass::kBackground),
                    static_cast<std::uint8_t>(ColorClass::kOrange)};
  const RgbImage rgb = ClassImageToRgb(classes);
  EXPECT_EQ(rgb.At(0, 0)[0], 0);
  EXPECT_GT(rgb.At(1, 0)[0], 200);
}

TEST(Enlarge, RepeatsEachPixel) {
  const RgbImage big = Enlarge(Pattern(3, 2), 3);
  EXPECT_EQ(big.width, 9);
  EXPECT_EQ(big.height, 6);
  EXPECT_EQ(big.At(2, 2)[2], 255);
  EXPECT_EQ(big.At(3, 0)[2], 0);
}

}  // namespace
}  // namespace uchile::sim
