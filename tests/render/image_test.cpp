// PNG output: exact round trips, RGB for opaque images, atomic failure.
#include "render/image.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rrrt::render {
namespace {

namespace fs = std::filesystem;

Image gradient(int w, int h, bool with_alpha) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>(x * y);
      p[3] = with_alpha ? static_cast<std::uint8_t>(x + y) : 255;
    }
  return img;
}

class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_png_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PngTest, OpaqueRoundTripIsExactAndStoredAsRgb) {
  const Image img = gradient(37, 21, false);
  const std::string file = (dir_ / "o.png").string();
  write_png(img, file);
  EXPECT_EQ(read_png(file).rgba, img.rgba);
  // IHDR colour type byte (offset 25): 2 = RGB.
  std::ifstream in(file, std::ios::binary);
  char header[26];
  in.read(header, 26);
  EXPECT_EQ(header[25], 2);
}

TEST_F(PngTest, TranslucentRoundTripIsExactAndStoredAsRgba) {
  const Image img = gradient(19, 23, true);
  const std::string file = (dir_ / "t.png").string();
  write_png(img, file);
  const Image back = read_png(file);
  EXPECT_EQ(back.width, 19);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgba, img.rgba);
  std::ifstream in(file, std::ios::binary);
  char header[26];
  in.read(header, 26);
  EXPECT_EQ(header[25], 6);
}

TEST_F(PngTest, FailuresLeaveNoFile) {
  const std::string bad = (dir_ / "missing" / "x.png").string();
  EXPECT_THROW(write_png(gradient(4, 4, false), bad), InputError);
  EXPECT_FALSE(fs::exists(bad + ".tmp"));
  EXPECT_THROW(write_png(Image(), (dir_ / "empty.png").string()), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "empty.png"));
  std::ofstream(dir_ / "junk.png") << "not a png";
  try {
    read_png((dir_ / "junk.png").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.png: malformed PNG (Not a PNG file)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rrrt::render
