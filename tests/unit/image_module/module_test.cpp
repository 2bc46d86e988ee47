// image::ModuleBackend (image/module.h): the image/oiio/ code loaded from ribkit_image.so with
// dlopen, checked against the same code linked directly (image::direct_backend and the free
// functions), plus the failures a missing or foreign module gives.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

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

// The libraries listed in a preload file are only a head start: paths that do not exist or are
// not shared objects are passed over, and the module still loads and works.
TEST_F(ModuleTest, APreloadListThatCannotBeLoadedLeavesTheLoadToTheModule) {
  const std::string copy = file("ribkit_image.so");
  fs::copy_file(kModule, copy);
  std::ofstream(file("not_a_library.so")) << "not an ELF file\n";
  std::ofstream(image::preload_list_path(copy))
      << "# a comment\n\n"
      << file("missing/libnothing.so.1") << "\n"
      << file("not_a_library.so") << "\nrelative/libalso_missing.so\n";
  const image::ModuleBackend module(copy);
  module.write(file("ramp.exr"), ramp(), {});
  const image::Image back = module.read(file("ramp.exr"));
  ASSERT_EQ(back.width, 3);
  EXPECT_EQ(back.pixels, ramp().pixels);
}

// Comments and empty lines are not libraries; a library whose file name is also in a
// directory of LD_LIBRARY_PATH is left to the dynamic loader, which searches there first.
TEST_F(ModuleTest, PreloadLeavesToTheLoaderWhatTheLibraryPathHolds) {
  const std::string list = file("ribkit_image.preload");
  std::ofstream(list) << "# a comment\n\n/usr/lib/libone.so.1\n/usr/lib/libtwo.so.2\n"
                      << "/usr/lib/libthree.so.3\n";
  fs::create_directories(dir_ / "own");
  std::ofstream(file("own/libtwo.so.2")) << "another copy\n";
  using List = std::vector<std::string>;
  const List all = {"/usr/lib/libone.so.1", "/usr/lib/libtwo.so.2", "/usr/lib/libthree.so.3"};
  EXPECT_EQ(image::preload_libraries(list, nullptr), all);
  EXPECT_EQ(image::preload_libraries(list, ""), all);
  EXPECT_EQ(image::preload_libraries(list, file("nowhere").c_str()), all);
  const std::string path = file("nowhere") + ":" + file("own");
  EXPECT_EQ(image::preload_libraries(list, path.c_str()),
            (List{"/usr/lib/libone.so.1", "/usr/lib/libthree.so.3"}));
  EXPECT_TRUE(image::preload_libraries(file("missing.preload"), nullptr).empty());
}

// The build's list: existing absolute paths, each library after those it needs (two pairs
// that are known to depend: OpenImageIO on its Util library, OpenEXR on Imath).
TEST(ModulePreload, TheBuildListsDependenciesFirst) {
  const std::string list = image::preload_list_path(kModule);
  std::ifstream in(list);
  ASSERT_TRUE(in) << list;
  std::vector<std::string> libs;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    EXPECT_EQ(line[0], '/') << line;
    EXPECT_TRUE(fs::exists(line)) << line;
    libs.push_back(line);
  }
  auto position = [&](const std::string& part) {
    for (size_t k = 0; k < libs.size(); ++k)
      if (fs::path(libs[k]).filename().string().rfind(part, 0) == 0) return static_cast<int>(k);
    return -1;
  };
  const int oiio = position("libOpenImageIO.so");
  const int util = position("libOpenImageIO_Util.so");
  const int exr = position("libOpenEXR-");
  const int imath = position("libImath-");
  ASSERT_GE(oiio, 0);
  ASSERT_GE(util, 0);
  EXPECT_LT(util, oiio);
  ASSERT_GE(exr, 0);
  ASSERT_GE(imath, 0);
  EXPECT_LT(imath, exr);
  EXPECT_EQ(image::preload_list_path("/a/lib/ribkit_image.so"), "/a/lib/ribkit_image.preload");
}

TEST(ModulePath, IsTheLibFolderBesideTheBinaries) {
  // This test program sits in build/tests (or wherever ctest runs it): the path ends the same.
  const std::string p = image::module_path();
  EXPECT_NE(p.find("/lib/ribkit_image.so"), std::string::npos) << p;
  EXPECT_EQ(fs::path(p).parent_path().filename(), "lib");
}

}  // namespace
