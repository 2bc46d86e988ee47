// Displays: modes, quantized channels and files written and read back (T-3, T-21, T-27, T-28,
// T-42).
#include "reyes/display.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cfloat>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "image/depth_map.h"
#include "image/image.h"
#include "reyes_test_util.h"

namespace {

namespace fs = std::filesystem;
using reyes::DisplaySpec;
using reyes_test::exact_output;
using reyes_test::exact_settings;
using reyes_test::rect_grid;
using reyes_test::render;

class Displays : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ribkit_reyes_display_" + std::to_string(static_cast<long>(getpid())));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A 4×2 frame: the left half covered by an opaque (0.2, 0.4, 0.6) plane at z = 5, the right
  // half empty; with an AOV "aovc" = (0.25, 0.5, 0.75).
  reyes::FinishedImage frame(const reyes::OutputSettings& out) {
    auto s = exact_settings(4, 2);
    s.hider.aovs = aovs_;
    auto g = rect_grid(-1, -1, 2, 3, 5, {0.2f, 0.4f, 0.6f});
    std::vector<float> aov;
    for (size_t v = 0; v < g.vertex_count(); ++v) aov.insert(aov.end(), {0.25f, 0.5f, 0.75f});
    g.aovs.push_back({"aovc", 3, aov});
    return reyes::finish(render(s, {g}), out);
  }

  bool write(const reyes::FinishedImage& img, const DisplaySpec& spec,
             const reyes::OutputSettings& out) {
    return reyes::write_display(img, spec, out, aovs_, matrices_, image::direct_backend(),
                                diagnostics_);
  }

  fs::path dir_;
  std::vector<reyes::AovChannel> aovs_ = {{"aovc", 3, true}};
  reyes::DisplayMatrices matrices_;
  base::CollectingSink sink_;
  base::Diagnostics diagnostics_{sink_};
};

TEST_F(Displays, ModesNameTheirChannels) {
  std::string error;
  auto names = [&](const std::string& mode) {
    std::vector<std::string> out;
    auto ch = reyes::display_channels(mode, aovs_, &error);
    if (!ch) return std::vector<std::string>{"<error>"};
    for (const auto& c : *ch) out.push_back(c.name);
    return out;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names("rgb"), (V{"R", "G", "B"}));
  EXPECT_EQ(names("rgba"), (V{"R", "G", "B", "A"}));
  EXPECT_EQ(names("rgbz"), (V{"R", "G", "B", "Z"}));
  EXPECT_EQ(names("rgbaz"), (V{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(names("z"), (V{"Z"}));
  EXPECT_EQ(names("a"), (V{"A"}));
  EXPECT_EQ(names("aovc"), (V{"R", "G", "B"}));
  EXPECT_EQ(names("color aovc"), (V{"R", "G", "B"}));
  EXPECT_EQ(names("Ci,a,aovc"), (V{"R", "G", "B", "A", "aovc.R", "aovc.G", "aovc.B"}));
  EXPECT_EQ(names("bogus"), (V{"<error>"}));
  EXPECT_NE(error.find("bogus"), std::string::npos);
}

TEST_F(Displays, FromRequestStripsThePlus) {
  const DisplaySpec d = DisplaySpec::from_request("+b.tif", "file", "rgb");
  EXPECT_EQ(d.name, "b.tif");
  EXPECT_EQ(d.mode, "rgb");
}

TEST_F(Displays, RgbaTiffReadsBack) {
  const auto out = exact_output();
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("a.tif"), "file", "rgba"), out));
  const image::Image img = image::read(path("a.tif"));
  ASSERT_EQ(img.width, 4);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.channels, 4);
  EXPECT_FLOAT_EQ(img.at(0, 0, 0), 51.0f / 255);
  EXPECT_FLOAT_EQ(img.at(1, 1, 1), 102.0f / 255);
  EXPECT_FLOAT_EQ(img.at(0, 1, 2), 153.0f / 255);
  EXPECT_FLOAT_EQ(img.at(1, 0, 3), 1.0f);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(img.at(3, 1, c), 0.0f);
  EXPECT_TRUE(sink_.messages.empty());
}

TEST_F(Displays, T3FloatExr) {
  reyes::OutputSettings out;
  out.color = reyes::Quantizer{0, 0, 0, 0, 0};
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("f.exr"), "file", "rgba"), out));
  const image::Image img = image::read(path("f.exr"));
  EXPECT_EQ(img.at(0, 0, 0), 0.2f);
  EXPECT_EQ(img.at(0, 0, 1), 0.4f);
  EXPECT_EQ(img.at(0, 0, 2), 0.6f);
  EXPECT_EQ(img.at(0, 0, 3), 1.0f);
}

TEST_F(Displays, T21TenBitTiff) {
  reyes::OutputSettings out;
  out.color = reyes::Quantizer{0, 1023, 0, 1023, 0};
  auto img = frame(out);
  for (size_t i = 0; i < img.data.size(); i += static_cast<size_t>(img.channels)) {
    img.data[i] = 0.5f;  // R = 0.5 → 511.5 → 512
  }
  const DisplaySpec spec = DisplaySpec::from_request(path("q.tif"), "file", "rgb");
  std::string error;
  const auto di = reyes::display_image(img, spec, out, aovs_, &error);
  ASSERT_TRUE(di.has_value());
  EXPECT_EQ(di->options.type, image::PixelType::uint16);
  ASSERT_TRUE(write(img, spec, out));
  const image::Image back = image::read(path("q.tif"));
  EXPECT_NEAR(back.at(2, 0, 0) * 65535, 512.0, 1e-3);
}

TEST_F(Displays, T27DepthDisplay) {
  const auto out = exact_output();
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("z.tif"), "file", "z"), out));
  const image::Image img = image::read(path("z.tif"));
  ASSERT_EQ(img.channels, 1);
  EXPECT_EQ(img.at(0, 0, 0), 5.0f);
  EXPECT_EQ(img.at(3, 0, 0), FLT_MAX);
}

TEST_F(Displays, MixedTypesGoToFloat) {
  const auto out = exact_output();
  const DisplaySpec spec = DisplaySpec::from_request(path("m.exr"), "file", "rgbaz");
  ASSERT_TRUE(write(frame(out), spec, out));
  const image::Image img = image::read(path("m.exr"));
  ASSERT_EQ(img.channels, 5);
  EXPECT_FLOAT_EQ(img.at(0, 0, 0), 51.0f / 255);  // the 8-bit code, as an 8-bit file reads
  EXPECT_EQ(img.at(1, 1, 4), 5.0f);
}

TEST_F(Displays, T28AovFile) {
  const auto out = exact_output();
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("aov.exr"), "file", "aovc"), out));
  const image::Image img = image::read(path("aov.exr"));
  ASSERT_EQ(img.channels, 3);
  EXPECT_EQ(img.at(1, 0, 0), 0.25f);
  EXPECT_EQ(img.at(1, 0, 1), 0.5f);
  EXPECT_EQ(img.at(1, 0, 2), 0.75f);
}

TEST_F(Displays, T42SeveralDisplaysShareOneRender) {
  const auto out = exact_output();
  const auto img = frame(out);
  ASSERT_TRUE(write(img, DisplaySpec::from_request(path("a.tif"), "file", "rgba"), out));
  ASSERT_TRUE(write(img, DisplaySpec::from_request("+" + path("b.png"), "file", "rgb"), out));
  EXPECT_TRUE(fs::exists(path("a.tif")));
  EXPECT_EQ(image::read(path("b.png")).at(0, 0, 2), 153.0f / 255);
}

TEST_F(Displays, Zfile) {
  const auto out = exact_output();
  matrices_.world_to_camera[3] = 7;  // recognisable values
  matrices_.world_to_screen[0] = 2;
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("d.z"), "zfile", "z"), out));
  std::ifstream in(path("d.z"), std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(bytes.size(), 8u + 2 * 64 + 4 * 2 * 4);
  auto u32 = [&](size_t at) {
    return static_cast<uint32_t>(bytes[at]) | static_cast<uint32_t>(bytes[at + 1]) << 8 |
           static_cast<uint32_t>(bytes[at + 2]) << 16 | static_cast<uint32_t>(bytes[at + 3]) << 24;
  };
  auto f32 = [&](size_t at) {
    const uint32_t v = u32(at);
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  };
  EXPECT_EQ(u32(0), 0x2f0867abu);
  EXPECT_EQ(bytes[4] | bytes[5] << 8, 4);
  EXPECT_EQ(bytes[6] | bytes[7] << 8, 2);
  // shading.md 4.5: Nl (world to camera), then NP (world to screen).
  EXPECT_EQ(f32(8 + 12), 7.0f);           // world to camera [3]
  EXPECT_EQ(f32(8 + 64), 2.0f);           // world to screen [0]
  EXPECT_EQ(f32(8 + 128), 5.0f);          // pixel (0, 0)
  EXPECT_EQ(f32(8 + 128 + 12), FLT_MAX);  // pixel (3, 0)
  // MakeShadow's reader takes it back.
  image::DepthMap back = image::read_depth(path("d.z"));
  EXPECT_EQ(back.depth.width, 4);
  EXPECT_EQ(back.world_to_camera[3], 7.0f);
  EXPECT_EQ(back.world_to_screen[0], 2.0f);
  EXPECT_EQ(back.depth.at(0, 0, 0), 5.0f);
}

TEST_F(Displays, FailuresAreReportedAndLeaveNoFile) {
  const auto out = exact_output();
  const auto img = frame(out);
  DisplaySpec bad_type = DisplaySpec::from_request(path("x.tif"), "teletype", "rgb");
  bad_type.loc.file = "scene.rib";
  bad_type.loc.line = 3;
  EXPECT_FALSE(write(img, bad_type, out));
  EXPECT_FALSE(write(img, DisplaySpec::from_request(path("y.tif"), "file", "nonsense"), out));
  EXPECT_FALSE(
      write(img, DisplaySpec::from_request(path("missing/dir/z.tif"), "file", "rgb"), out));
  ASSERT_EQ(sink_.messages.size(), 3u);
  EXPECT_EQ(sink_.messages[0].loc.line, 3u);
  EXPECT_NE(sink_.messages[0].message.find("teletype"), std::string::npos);
  EXPECT_NE(sink_.messages[1].message.find("nonsense"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("x.tif")));
  EXPECT_FALSE(fs::exists(path("y.tif")));
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 0u);
}

TEST_F(Displays, WriteDisplaysFinishesOnceAndGoesOnAfterAFailure) {
  auto s = exact_settings(4, 2);
  s.hider.aovs = aovs_;
  const auto fb = render(s, {rect_grid(-1, -1, 5, 3, 5, {0.2f, 0.4f, 0.6f})});
  std::vector<DisplaySpec> displays = {
      DisplaySpec::from_request(path("one.tif"), "file", "rgb"),
      DisplaySpec::from_request(path("two.tif"), "file", "nonsense"),
      DisplaySpec::from_request(path("three.exr"), "file", "rgbaz")};
  reyes::OutputSettings out = exact_output();
  out.gain = 2;
  EXPECT_EQ(reyes::write_displays(fb, displays, out, aovs_, matrices_, image::direct_backend(),
                                  diagnostics_),
            2u);
  EXPECT_EQ(sink_.messages.size(), 1u);
  EXPECT_FLOAT_EQ(image::read(path("one.tif")).at(3, 1, 0), 102.0f / 255);  // 0.4 → 102
  EXPECT_EQ(image::read(path("three.exr")).at(0, 0, 4), 5.0f);
}

TEST_F(Displays, NameWithoutImageExtensionIsTiff) {
  const auto out = exact_output();
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("ri.pic"), "file", "rgba"), out));
  std::ifstream in(path("ri.pic"), std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  // TIFF little-endian "II*\0" (or big-endian "MM\0*").
  EXPECT_TRUE((magic[0] == 'I' && magic[1] == 'I' && magic[2] == 42) ||
              (magic[0] == 'M' && magic[1] == 'M' && magic[3] == 42));
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no staging file left behind
  ASSERT_TRUE(write(frame(out), DisplaySpec::from_request(path("depth"), "openexr", "z"), out));
  std::ifstream exr(path("depth"), std::ios::binary);
  unsigned char m[4] = {};
  exr.read(reinterpret_cast<char*>(m), 4);
  EXPECT_EQ(m[0], 0x76);  // OpenEXR magic 76 2f 31 01
  EXPECT_EQ(m[1], 0x2f);
}

}  // namespace
