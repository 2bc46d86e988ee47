// image::ModuleBackend (image/module.h): the image/oiio/ code loaded from ribkit_image.so with
// dlopen, checked against the same code linked directly (image::direct_backend and the free
// functions), plus the failures a missing or foreign module gives.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "image/backend.h"
#include "image/image.h"
#include "image/map_lookup.h"
#include "image/module.h"

namespace {

namespace fs = std::filesystem;

const std::string kModule = std::string(RIBKIT_BIN_DIR) + "/../lib/ribkit_image.so";

class ModuleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("image_module_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// A 3x2 RGB image whose values are exact in half and float: (x + 10 y + c) / 64.
image::Image ramp() {
  image::Image img(3, 2, 3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(x + 10 * y + c) / 64.0f;
  return img;
}

// The threads in this process (/proc/self/task).
int thread_count() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/task")) ++n;
  return n;
}

// ~ModuleBackend stops the pools the module's libraries start (log4cplus's at load, OpenEXR's
// at an EXR write, OpenImageIO's at a TIFF write): afterwards only this thread is left (the
// pool threads OpenImageIO 2.4 detaches end on their own: waited for up to 5 s).
TEST_F(ModuleTest, NoPoolThreadOutlivesTheBackend) {
  {
    const image::ModuleBackend module(kModule);
    module.write(file("ramp.exr"), ramp(), {});
    module.write(file("ramp.tif"), ramp(), {});
  }
  int n = thread_count();
  for (int k = 0; k < 500 && n > 1; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    n = thread_count();
  }
  EXPECT_EQ(n, 1);
}

TEST_F(ModuleTest, WritesThroughTheModuleWhatTheLinkedCodeReadsBack) {
  const image::ModuleBackend module(kModule);
  module.write(file("ramp.exr"), ramp(), {});
  const image::Image back = image::read(file("ramp.exr"));
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  ASSERT_EQ(back.channels, 3);
  EXPECT_EQ(back.pixels, ramp().pixels);
  EXPECT_EQ(back.channel_names, (std::vector<std::string>{"R", "G", "B"}));
}

TEST_F(ModuleTest, ReadsThroughTheModuleWhatTheLinkedCodeWrote) {
  image::write(file("ramp.tif"), ramp(), {});
  const image::ModuleBackend module(kModule);
  EXPECT_EQ(module.read(file("ramp.tif")).pixels, ramp().pixels);
}

TEST_F(ModuleTest, ItsErrorsArriveAsImageError) {
  const image::ModuleBackend module(kModule);
  const std::string missing = file("missing.exr");
  try {
    module.read(missing);
    FAIL() << "reading a missing file succeeded";
  } catch (const image::ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST_F(ModuleTest, DepthMapsKeepTheirMatrices) {
  const image::ModuleBackend module(kModule);
  image::DepthMap map;
  map.depth = image::Image(2, 1, 1);
  map.depth.pixels = {1.5f, 4.0f};
  map.world_to_camera[12] = 7;  // a translation by x = 7
  module.write_depth(file("z.tif"), map);
  const image::DepthMap back = image::read_depth(file("z.tif"));
  EXPECT_EQ(back.depth.pixels, map.depth.pixels);
  EXPECT_EQ(back.world_to_camera, map.world_to_camera);
  EXPECT_EQ(back.world_to_screen, image::identity_matrix());
}

TEST_F(ModuleTest, MapsLookUpThroughTheModule) {
  // A constant 4x4 map of (0.25, 0.5, 0.75): any filtered lookup gives exactly those values.
  image::Image flat(4, 4, 3);
  for (size_t i = 0; i < flat.pixels.size(); ++i)
    flat.pixels[i] = 0.25f * static_cast<float>(i % 3 + 1);
  image::write(file("flat.tif"), flat, {});
  const image::ModuleBackend module(kModule);
  module.make_texture(file("flat.tif"), file("flat.tx"), image::MakeOptions{});
  image::MapSystem maps(module, image::MapSystemOptions{});
  const float s[4] = {0.4f, 0.6f, 0.6f, 0.4f}, t[4] = {0.4f, 0.4f, 0.6f, 0.6f};
  float out[3] = {0, 0, 0};
  ASSERT_TRUE(maps.texture(file("flat.tx"), 0, 3, image::LookupOptions{}, 1, s, t, out));
  EXPECT_FLOAT_EQ(out[0], 0.25f);
  EXPECT_FLOAT_EQ(out[1], 0.5f);
  EXPECT_FLOAT_EQ(out[2], 0.75f);
  const auto info = maps.info(file("flat.tx"));
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->width, 4);
  EXPECT_EQ(info->type, "texture");
}

TEST_F(ModuleTest, AMissingModuleIsNamedAtTheFirstUse) {
  const std::string path = file("nowhere/ribkit_image.so");
  const image::ModuleBackend module(path);
  try {
    module.write(file("x.exr"), ramp(), {});
    FAIL() << "writing without a module succeeded";
  } catch (const image::ImageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot load " + path), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(file("x.exr")));
}

TEST_F(ModuleTest, AFileThatIsNotAModuleIsRefused) {
  const std::string path = file("ribkit_image.so");
  std::ofstream(path) << "not an ELF file\n";
  const image::ModuleBackend module(path);
  EXPECT_THROW(module.loaded(), image::ImageError);
}

TEST_F(ModuleTest, WithoutAModuleEveryMapReadsAsMissing) {
  const image::ModuleBackend module(file("nowhere.so"));
  image::MapSystem maps(module, image::MapSystemOptions{});
  const float s[4] = {0, 1, 1, 0}, t[4] = {0, 0, 1, 1};
  float out[2] = {-1, -1};
  image::LookupOptions opt;
  opt.fill = 0.125f;
  EXPECT_FALSE(maps.texture("any.tx", 0, 2, opt, 1, s, t, out));
  EXPECT_EQ(out[0], 0.125f);
  EXPECT_EQ(out[1], 0.125f);
  EXPECT_FALSE(maps.info("any.tx").has_value());
}

TEST(ModulePath, IsTheLibFolderBesideTheBinaries) {
  // This test program sits in build/tests (or wherever ctest runs it): the path ends the same.
  const std::string p = image::module_path();
  EXPECT_NE(p.find("/lib/ribkit_image.so"), std::string::npos) << p;
  EXPECT_EQ(fs::path(p).parent_path().filename(), "lib");
}

}  // namespace
