#include "image/image.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "image/diff.h"

namespace {

namespace fs = std::filesystem;
using image::DiffOptions;
using image::Image;
using image::ImageError;
using image::PixelType;
using image::Verdict;
using image::WriteOptions;

// A smooth gradient in [0, 1] with a different ramp per channel, values not on any 8-bit step.
Image gradient(int width, int height, int channels) {
  Image img(width, height, channels);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) {
        img.at(x, y, c) = std::fmod(
            0.0137f + 0.071f * static_cast<float>(x) + 0.113f * static_cast<float>(y) + 0.29f * c,
            1.0f);
      }
    }
  }
  return img;
}

DiffOptions within(double tolerance) {
  DiffOptions o;
  o.warn = tolerance;
  o.fail = tolerance;
  return o;
}

// Files go to a fresh directory under the build tree, removed after each test.
class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(RIBKIT_BIN_DIR).parent_path() / "tmp" /
           ("unit_image." + std::to_string(::getpid()) + "." + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    // The shared parent build/tmp stays: removing it when empty races with another test
    // program's create_directories between its two mkdirs (seen in CI under ctest -j).
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

TEST(Image, ConstructorAndLayout) {
  Image img(3, 2, 4);
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.height, 2);
  EXPECT_EQ(img.channels, 4);
  EXPECT_EQ(img.pixels.size(), 24u);
  EXPECT_EQ(img.pixel_count(), 6u);
  EXPECT_FALSE(img.empty());
  EXPECT_TRUE(img.valid());
  EXPECT_EQ(img.channel_names, (std::vector<std::string>{"R", "G", "B", "A"}));
  for (float v : img.pixels) EXPECT_EQ(v, 0.0f);
  img.at(1, 1, 2) = 7.0f;  // row 1 starts at pixel 3: (3 + 1) * 4 + 2
  EXPECT_EQ(img.pixels[18], 7.0f);
  EXPECT_EQ(img.index(1, 1, 2), 18u);
  const Image& cref = img;
  EXPECT_EQ(cref.at(1, 1, 2), 7.0f);
  EXPECT_THROW(Image(-1, 2, 3), ImageError);
}

TEST(Image, Validity) {
  Image empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(empty.valid());
  Image img(2, 2, 3);
  img.channel_names.clear();
  EXPECT_TRUE(img.valid());
  EXPECT_EQ(img.channel_name(2), "B");
  img.channel_names = {"R", "G"};
  EXPECT_FALSE(img.valid());
  img.channel_names = {"X", "Y", "Z"};
  EXPECT_EQ(img.channel_name(0), "X");
  img.pixels.push_back(0.0f);
  EXPECT_FALSE(img.valid());
}

TEST(Image, DefaultChannelNames) {
  using V = std::vector<std::string>;
  EXPECT_EQ(image::default_channel_names(0), V{});
  EXPECT_EQ(image::default_channel_names(1), V{"Y"});
  EXPECT_EQ(image::default_channel_names(2), (V{"Y", "A"}));
  EXPECT_EQ(image::default_channel_names(3), (V{"R", "G", "B"}));
  EXPECT_EQ(image::default_channel_names(6), (V{"R", "G", "B", "A", "channel4", "channel5"}));
  EXPECT_EQ(image::pixel_type_name(PixelType::half), "half");
}

TEST_F(ImageFiles, ExrFloatRoundTripIsExact) {
  Image img = gradient(7, 5, 4);
  img.at(3, 2, 0) = 12.5f;  // HDR values and negatives survive float EXR
  img.at(4, 2, 1) = -0.75f;
  image::write(path("out.exr"), img);
  Image back = image::read(path("out.exr"));
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.channel_names, (std::vector<std::string>{"R", "G", "B", "A"}));
  auto r = image::diff(back, img);
  EXPECT_EQ(r.verdict, Verdict::match) << image::to_string(r);
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_EQ(files(), std::vector<std::string>{"out.exr"});
}

TEST_F(ImageFiles, ExrHalfWithCompression) {
  Image img = gradient(9, 4, 3);
  WriteOptions o;
  o.type = PixelType::half;
  o.compression = "piz";
  image::write(path("half.exr"), img, o);
  Image back = image::read(path("half.exr"));
  // half has 11 significant bits: relative error <= 2^-12 for values in [0, 1].
  auto r = image::diff(back, img, within(std::ldexp(1.0, -12)));
  EXPECT_EQ(r.verdict, Verdict::match) << image::to_string(r);
  EXPECT_GT(r.max_abs, 0.0);  // it really was stored as half
}

TEST_F(ImageFiles, ExrKeepsChannelName) {
  Image img = gradient(4, 3, 1);
  img.channel_names = {"Z"};
  image::write(path("depth.exr"), img);
  Image back = image::read(path("depth.exr"));
  EXPECT_EQ(back.channel_names, std::vector<std::string>{"Z"});
  EXPECT_EQ(image::diff(back, img).verdict, Verdict::match);
}

TEST_F(ImageFiles, Png8BitRoundTripWithinQuantization) {
  Image img = gradient(8, 6, 3);
  WriteOptions o;
  o.type = PixelType::uint8;
  image::write(path("out.png"), img, o);
  Image back = image::read(path("out.png"));
  ASSERT_EQ(back.channels, 3);
  auto r = image::diff(back, img, within(0.5 / 255.0 + 1e-6));
  EXPECT_EQ(r.verdict, Verdict::match) << image::to_string(r);
  EXPECT_GT(r.max_abs, 0.0);
  for (float v : back.pixels) {  // every value read back is on an 8-bit step
    EXPECT_NEAR(v * 255.0f, std::round(v * 255.0f), 1e-3f);
  }
  EXPECT_EQ(files(), std::vector<std::string>{"out.png"});
}

TEST_F(ImageFiles, PngClampsOutOfRange) {
  Image img(2, 1, 3);
  img.at(0, 0, 0) = 1.5f;
  img.at(1, 0, 0) = -0.5f;
  WriteOptions o;
  o.type = PixelType::uint8;
  image::write(path("clamp.png"), img, o);
  Image back = image::read(path("clamp.png"));
  EXPECT_EQ(back.at(0, 0, 0), 1.0f);
  EXPECT_EQ(back.at(1, 0, 0), 0.0f);
}

TEST_F(ImageFiles, PngAlphaIsAssociatedInMemory) {
  // Premultiplied 0.25 with alpha 0.5 is stored as 0.5 in the file and comes back as ~0.25.
  Image img(2, 2, 4);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) {
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = 0.25f;
      img.at(x, y, 3) = 0.5f;
    }
  }
  WriteOptions o;
  o.type = PixelType::uint8;
  image::write(path("alpha.png"), img, o);
  Image back = image::read(path("alpha.png"));
  auto r = image::diff(back, img, within(2.0 / 255.0));
  EXPECT_EQ(r.verdict, Verdict::match) << image::to_string(r);
}

TEST_F(ImageFiles, Tiff8And16BitRoundTrip) {
  Image img = gradient(10, 7, 3);
  WriteOptions o;
  o.type = PixelType::uint8;
  image::write(path("out8.tif"), img, o);
  auto r8 = image::diff(image::read(path("out8.tif")), img, within(0.5 / 255.0 + 1e-6));
  EXPECT_EQ(r8.verdict, Verdict::match) << image::to_string(r8);

  o.type = PixelType::uint16;
  o.compression = "lzw";
  image::write(path("out16.tiff"), img, o);
  auto r16 = image::diff(image::read(path("out16.tiff")), img, within(0.5 / 65535.0 + 1e-7));
  EXPECT_EQ(r16.verdict, Verdict::match) << image::to_string(r16);
  EXPECT_LT(r16.max_abs, r8.max_abs);
  EXPECT_EQ(files(), (std::vector<std::string>{"out16.tiff", "out8.tif"}));
}

// 8-bit TIFF is converted by image::write itself, other 8-bit formats by OpenImageIO: the same
// floats must give the same bytes, including the rounding boundaries (a few ulps either side of
// (k + 0.5) / 255), out-of-range values, infinities and NaN.
TEST_F(ImageFiles, Tiff8BitCodesAreOpenImageIOs) {
  std::vector<float> values = {0.0f,
                               -0.0f,
                               std::numeric_limits<float>::denorm_min(),
                               -1.0f,
                               1.0f,
                               std::nextafter(1.0f, 2.0f),
                               2.0f,
                               1e30f,
                               -1e30f,
                               std::numeric_limits<float>::max(),
                               std::numeric_limits<float>::lowest(),
                               std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::quiet_NaN()};
  for (int k = 0; k <= 255; ++k) {
    for (const float centre :
         {(static_cast<float>(k) + 0.5f) / 255.0f, static_cast<float>(k) / 255.0f}) {
      float lo = centre, hi = centre;
      values.push_back(centre);
      for (int step = 0; step < 6; ++step) {
        lo = std::nextafter(lo, -1.0f);
        hi = std::nextafter(hi, 2.0f);
        values.push_back(lo);
        values.push_back(hi);
      }
    }
  }
  uint32_t state = 12345;
  // 100 pixels a row and more than one band of 64 rows (image::write converts by bands).
  while (values.size() % 300 != 0 || values.size() < 30000) {
    state = state * 1664525u + 1013904223u;
    values.push_back(-0.1f + 1.2f * static_cast<float>(state >> 8) / 16777216.0f);
  }
  Image img(100, static_cast<int>(values.size() / 300), 3);
  ASSERT_GT(img.height, 64);
  img.pixels = values;
  WriteOptions o;
  o.type = PixelType::uint8;
  image::write(path("ours.tif"), img, o);
  image::write(path("oiio.png"), img, o);
  const Image ours = image::read(path("ours.tif"));
  const Image oiio = image::read(path("oiio.png"));
  ASSERT_EQ(ours.pixels.size(), values.size());
  ASSERT_EQ(oiio.pixels.size(), values.size());
  size_t differing = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (ours.pixels[i] != oiio.pixels[i]) {
      if (++differing <= 5) {
        ADD_FAILURE() << "value " << values[i] << " (#" << i << "): tiff " << ours.pixels[i] * 255
                      << ", png " << oiio.pixels[i] * 255;
      }
    }
  }
  EXPECT_EQ(differing, 0u);
  // Spot checks of the rule itself.
  EXPECT_EQ(ours.pixels[13], 0.0f);  // NaN
  EXPECT_EQ(ours.pixels[11], 1.0f);  // +inf
  EXPECT_EQ(ours.pixels[12], 0.0f);  // -inf
}

TEST_F(ImageFiles, TiffFloatRoundTripIsExact) {
  Image img = gradient(5, 5, 2);
  image::write(path("float.tif"), img);
  auto r = image::diff(image::read(path("float.tif")), img);
  EXPECT_EQ(r.verdict, Verdict::match) << image::to_string(r);
}

TEST_F(ImageFiles, OverwriteReplacesFile) {
  Image a = gradient(4, 4, 3);
  Image b(4, 4, 3);
  image::write(path("x.exr"), a);
  image::write(path("x.exr"), b);
  EXPECT_EQ(image::diff(image::read(path("x.exr")), b).verdict, Verdict::match);
  EXPECT_EQ(files(), std::vector<std::string>{"x.exr"});
}

TEST_F(ImageFiles, ReadMissingFileThrowsWithPath) {
  const std::string missing = path("missing.exr");
  try {
    image::read(missing);
    FAIL() << "no exception";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST_F(ImageFiles, ReadGarbageThrowsWithPath) {
  const std::string garbage = path("garbage.png");
  std::ofstream(garbage) << "this is not a PNG file\n";
  try {
    image::read(garbage);
    FAIL() << "no exception";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
  }
}

TEST_F(ImageFiles, FailedWriteLeavesExistingFileAndNoTemporary) {
  Image good = gradient(4, 4, 3);
  WriteOptions o;
  o.type = PixelType::uint8;
  image::write(path("out.png"), good, o);
  Image before = image::read(path("out.png"));

  Image five(4, 4, 5);  // PNG holds at most 4 channels
  try {
    image::write(path("out.png"), five, o);
    FAIL() << "no exception";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(path("out.png")), std::string::npos) << e.what();
  }
  EXPECT_EQ(files(), std::vector<std::string>{"out.png"});
  EXPECT_EQ(image::diff(image::read(path("out.png")), before).verdict, Verdict::match);
}

TEST_F(ImageFiles, WriteErrors) {
  Image img(2, 2, 3);
  EXPECT_THROW(image::write(path("no/such/dir/out.exr"), img), ImageError);
  EXPECT_THROW(image::write(path("out.unknownext"), img), ImageError);
  EXPECT_THROW(image::write(path("empty.exr"), Image()), ImageError);
  Image broken = img;
  broken.pixels.pop_back();
  EXPECT_THROW(image::write(path("broken.exr"), broken), ImageError);
  EXPECT_TRUE(files().empty()) << files().front();
}

}  // namespace
