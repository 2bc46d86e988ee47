// A Display request's own "quantize" and "dither" (shading.md 5.5, 5.7) through the whole
// renderer: small RIB streams rendered by reyes::render_stream, the files read back. Expected
// codes are round(zero + v·(one − zero)) worked out by hand; every frame is covered edge to edge
// by one constant-coloured, opaque square and one box-filtered sample per pixel, so every pixel
// holds exactly the colour given (0.5 and the codes x.5 it makes are exact in float).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "base/diagnostics.h"
#include "image/image.h"
#include "reyes/display.h"
#include "reyes/render_stream.h"
#include "reyes_test_util.h"

namespace {

namespace fs = std::filesystem;

class DisplayParams : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ribkit_display_params_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Renders a 4×4 frame of colour (0.5, 0.2, 0.6), opacity 1, at z = 5 with the given Quantize
  // and Display lines; returns the messages.
  std::vector<base::Diagnostic> render(const std::string& quantize, const std::string& displays) {
    std::string rib = "Format 4 4 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n";
    rib += quantize;
    rib += displays;
    rib +=
        "WorldBegin\nSurface \"constant\"\nColor [0.5 0.2 0.6]\n"
        "Polygon \"P\" [-3 -3 5  3 -3 5  3 3 5  -3 3 5]\nWorldEnd\n";
    std::ofstream(dir_ / "scene.rib") << rib;
    base::CollectingSink sink;
    base::Diagnostics diag(sink);
    reyes::RenderOverrides o;
    o.threads = 1;
    reyes::render_stream({(dir_ / "scene.rib").string()}, o, image::direct_backend(), diag);
    return sink.messages;
  }

  static bool has_message(const std::vector<base::Diagnostic>& messages, const std::string& part) {
    for (const auto& m : messages) {
      if (m.message.find(part) != std::string::npos) return true;
    }
    return false;
  }

  // The pixel type the file stores (OpenImageIO's own reading of it).
  static OIIO::TypeDesc file_type(const std::string& file) {
    auto in = OIIO::ImageInput::open(file);
    if (!in) return OIIO::TypeDesc::UNKNOWN;
    OIIO::TypeDesc t = in->spec().format;
    in->close();
    return t;
  }

  fs::path dir_;
};

TEST_F(DisplayParams, QuantizeSixteenBitGivesExactCodes) {
  const auto messages = render("", "Display \"" + path("q16.tif") +
                                       "\" \"file\" \"rgba\" \"quantize\" [0 65535 0 65535] "
                                       "\"dither\" [0]\n");
  EXPECT_TRUE(messages.empty()) << messages.front().message;
  ASSERT_TRUE(fs::exists(path("q16.tif")));
  EXPECT_EQ(file_type(path("q16.tif")), OIIO::TypeDesc::UINT16);
  const image::Image img = image::read(path("q16.tif"));
  ASSERT_EQ(img.channels, 4);
  // 0.5·65535 = 32767.5 → floor(32768.0) = 32768; 0.2·65535 = 13107; 0.6·65535 = 39321.
  const double expected[4] = {32768, 13107, 39321, 65535};
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(img.at(x, y, c) * 65535.0, expected[c], 0.01) << x << "," << y << " c" << c;
      }
    }
  }
}

TEST_F(DisplayParams, QuantizeZeroGivesFloat) {
  // The frame's Quantize is 8-bit; the display's own [0 0 0 0] keeps the float values.
  const auto messages =
      render("", "Display \"" + path("f.tif") + "\" \"file\" \"rgba\" \"quantize\" [0 0 0 0]\n");
  EXPECT_TRUE(messages.empty()) << messages.front().message;
  EXPECT_EQ(file_type(path("f.tif")), OIIO::TypeDesc::FLOAT);
  const image::Image img = image::read(path("f.tif"));
  ASSERT_EQ(img.channels, 4);
  const float expected[4] = {0.5f, 0.2f, 0.6f, 1.0f};
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(img.at(2, 1, c), expected[c], 1e-6) << "c" << c;
}

TEST_F(DisplayParams, LoneDitherKeepsTheFrameRangeAndZeroIsAnOffset) {
  // "dither" alone: the range stays Quantize "rgba" 1023 0 1023 → 0.5·1023 = 511.5 → 512
  // (uint16 file). The second display's zero 100: 100 + 0.5·(355 − 100) = 227.5 → 228, and
  // 100 + 0.2·255 = 151, 100 + 0.6·255 = 253; alpha 355 clamps to max 300 (uint16).
  const auto messages = render("Quantize \"rgba\" 1023 0 1023 0.5\n",
                               "Display \"" + path("d.tif") + "\" \"file\" \"rgb\" \"dither\" 0\n" +
                                   "Display \"+" + path("z.tif") +
                                   "\" \"file\" \"rgba\" \"quantize\" [100 355 0 300] "
                                   "\"dither\" [0]\n");
  EXPECT_TRUE(messages.empty()) << messages.front().message;
  EXPECT_EQ(file_type(path("d.tif")), OIIO::TypeDesc::UINT16);
  const image::Image d = image::read(path("d.tif"));
  ASSERT_EQ(d.channels, 3);
  EXPECT_NEAR(d.at(1, 1, 0) * 65535.0, 512, 0.01);
  EXPECT_NEAR(d.at(1, 1, 1) * 65535.0, 205, 0.01);  // 0.2·1023 = 204.6 → 205
  EXPECT_NEAR(d.at(1, 1, 2) * 65535.0, 614, 0.01);  // 0.6·1023 = 613.8 → 614
  const image::Image z = image::read(path("z.tif"));
  ASSERT_EQ(z.channels, 4);
  EXPECT_NEAR(z.at(3, 3, 0) * 65535.0, 228, 0.01);
  EXPECT_NEAR(z.at(3, 3, 1) * 65535.0, 151, 0.01);
  EXPECT_NEAR(z.at(3, 3, 2) * 65535.0, 253, 0.01);
  EXPECT_NEAR(z.at(3, 3, 3) * 65535.0, 300, 0.01);
}

TEST_F(DisplayParams, DepthOnlyDisplayTakesItsOwnQuantizer) {
  // Mode "z": the display's quantizer replaces the (float) depth quantizer: z = 5 → 5·10 = 50.
  const auto messages = render("", "Display \"" + path("depth.tif") +
                                       "\" \"file\" \"z\" \"quantize\" [0 10 0 65535] "
                                       "\"dither\" [0]\n");
  EXPECT_TRUE(messages.empty()) << messages.front().message;
  EXPECT_EQ(file_type(path("depth.tif")), OIIO::TypeDesc::UINT16);
  const image::Image img = image::read(path("depth.tif"));
  ASSERT_EQ(img.channels, 1);
  EXPECT_NEAR(img.at(0, 0, 0) * 65535.0, 50, 0.01);
}

TEST_F(DisplayParams, UnusedParametersAreWarnedByName) {
  // The parser itself rejects undeclared names and wrong value counts; what reaches the display
  // declared and well-formed but unused is a warning naming the parameter.
  const auto messages = render("", "Display \"" + path("w.tif") +
                                       "\" \"file\" \"rgb\" \"integer[2] origin\" [0 0] "
                                       "\"quantize\" [0 255 255 0] \"dither\" [0]\n");
  EXPECT_TRUE(has_message(messages, "parameter \"origin\" is not supported"));
  EXPECT_TRUE(has_message(messages, "parameter \"quantize\" has max below min"));
  EXPECT_EQ(messages.size(), 2u);
  for (const auto& m : messages) EXPECT_EQ(m.severity, base::Severity::warning) << m.message;
  // The bad quantize is ignored: the frame's 8-bit range stays, with the display's dither 0.
  EXPECT_EQ(file_type(path("w.tif")), OIIO::TypeDesc::UINT8);
  const image::Image img = image::read(path("w.tif"));
  EXPECT_NEAR(img.at(0, 0, 1) * 255.0, 51, 0.01);  // 0.2·255 = 51
}

TEST_F(DisplayParams, CompressionReachesTheFile) {
  const auto messages =
      render("", "Display \"" + path("c.tif") + "\" \"file\" \"rgb\" \"compression\" \"lzw\"\n");
  EXPECT_TRUE(messages.empty()) << messages.front().message;
  auto in = OIIO::ImageInput::open(path("c.tif"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("compression"), "lzw");
}

// write_displays finishes the frame in strips of rows (about 1 MB of floats each: 109 rows of
// a 300-pixel-wide frame, so 4 strips here, the last one partial) straight into each display.
// Its files must hold exactly what one whole-frame finish() and write_display() give, dither
// (a per-pixel value), the background imager and a zfile included.
TEST_F(DisplayParams, StripsGiveTheWholeFrameResult) {
  auto s = reyes_test::exact_settings(300, 400);
  const std::vector<reyes::ShadedGrid> grids = {
      reyes_test::rect_grid(-2, -2, 302, 150, 5, {0.2f, 0.4f, 0.6f}),
      reyes_test::rect_grid(40, 100, 260, 390, 3, {0.3f, 0.7f, 0.1f}, 0.5f),
  };
  const reyes::Framebuffer fb = reyes_test::render(s, grids);
  reyes::OutputSettings out;  // default dither 0.5: codes of 0.3·255 = 76.5 depend on ξ
  out.imager = reyes::background_imager({0.1f, 0.1f, 0.1f});
  out.seed = 7;
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  const reyes::DisplayMatrices matrices;
  std::vector<reyes::DisplaySpec> displays = {
      reyes::DisplaySpec::from_request(path("strips.tif"), "file", "rgba"),
      reyes::DisplaySpec::from_request(path("strips.z"), "zfile", "z")};
  ASSERT_EQ(reyes::write_displays(fb, displays, out, {}, matrices, image::direct_backend(), diag),
            2u);
  const reyes::FinishedImage whole = reyes::finish(fb, out);
  displays[0].name = path("whole.tif");
  displays[1].name = path("whole.z");
  for (const auto& d : displays)
    ASSERT_TRUE(reyes::write_display(whole, d, out, {}, matrices, image::direct_backend(), diag));
  EXPECT_TRUE(sink.messages.empty());
  const image::Image a = image::read(path("strips.tif"));
  const image::Image b = image::read(path("whole.tif"));
  ASSERT_EQ(a.width, 300);
  ASSERT_EQ(a.height, 400);
  EXPECT_TRUE(a.pixels == b.pixels);
  // By hand: the opaque top band is exact whatever ξ (51, 102, 153 are whole codes).
  EXPECT_NEAR(a.at(10, 10, 0) * 255.0, 51, 0.01);
  EXPECT_NEAR(a.at(10, 10, 2) * 255.0, 153, 0.01);
  std::ifstream za(path("strips.z"), std::ios::binary), zb(path("whole.z"), std::ios::binary);
  const std::string zfile_a((std::istreambuf_iterator<char>(za)), std::istreambuf_iterator<char>());
  const std::string zfile_b((std::istreambuf_iterator<char>(zb)), std::istreambuf_iterator<char>());
  EXPECT_GT(zfile_a.size(), 300u * 400u * 4u);
  EXPECT_TRUE(zfile_a == zfile_b);
}

// DisplayStream: the pixels added rectangle by rectangle (32 × 32 blocks, in reverse order and
// from two threads at once, as buckets finish) give the very files write_displays() writes from
// the whole framebuffer: dither, background imager, an AOV-free zfile and the strip path alike.
TEST_F(DisplayParams, StreamedBucketsGiveTheSameFiles) {
  auto s = reyes_test::exact_settings(150, 100);
  s.crop = {0.1f, 0.9f, 0.05f, 1.0f};  // a crop window: the stream's window is not the frame
  const std::vector<reyes::AovChannel> aovs = {{"diffuse", 3, true}};
  s.hider.aovs = aovs;
  std::vector<reyes::ShadedGrid> grids = {
      reyes_test::rect_grid(-2, -2, 152, 60, 5, {0.2f, 0.4f, 0.6f}),
      reyes_test::rect_grid(40, 30, 130, 99, 3, {0.3f, 0.7f, 0.1f}, 0.5f),
  };
  for (size_t k = 0; k < grids.size(); ++k) {
    const float v = 0.25f + 0.5f * static_cast<float>(k);
    grids[k].aovs = {{"diffuse", 3, std::vector<float>(grids[k].vertex_count() * 3, v)}};
  }
  const reyes::Framebuffer fb = reyes_test::render(s, grids);
  reyes::OutputSettings out;  // default dither 0.5
  out.imager = reyes::background_imager({0.1f, 0.1f, 0.1f});
  out.seed = 7;
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  const reyes::DisplayMatrices matrices;
  std::vector<reyes::DisplaySpec> displays = {
      reyes::DisplaySpec::from_request(path("stream.tif"), "file", "rgba"),
      reyes::DisplaySpec::from_request(path("stream.exr"), "file", "rgbaz"),
      reyes::DisplaySpec::from_request(path("stream.z"), "zfile", "z"),
      reyes::DisplaySpec::from_request(path("stream.aov.exr"), "file", "diffuse")};
  reyes::DisplayStream stream(fb.window, displays, out, aovs);
  ASSERT_TRUE(stream.streaming());
  std::vector<reyes::PixelRect> blocks;
  for (int y = fb.window.y0; y < fb.window.y1; y += 32)
    for (int x = fb.window.x0; x < fb.window.x1; x += 32)
      blocks.push_back({x, y, std::min(fb.window.x1, x + 32), std::min(fb.window.y1, y + 32)});
  ASSERT_GT(blocks.size(), 6u);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < blocks.size(); i = next++)
      stream.add(fb, blocks[blocks.size() - 1 - i]);
  };
  std::thread other(work);
  work();
  other.join();
  ASSERT_EQ(stream.write(fb, matrices, image::direct_backend(), diag), 4u);
  for (auto& d : displays) d.name = path("whole" + d.name.substr(d.name.find('.')));
  ASSERT_EQ(reyes::write_displays(fb, displays, out, aovs, matrices, image::direct_backend(), diag),
            4u);
  EXPECT_TRUE(sink.messages.empty());
  auto bytes = [&](const std::string& name) {
    std::ifstream in(path(name), std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  // The image files by their stored values (their bytes include the time of writing).
  for (const char* ext : {".tif", ".exr", ".aov.exr"}) {
    const image::Image a = image::read(path(std::string("stream") + ext));
    const image::Image b = image::read(path(std::string("whole") + ext));
    EXPECT_EQ(a.width, 120) << ext;
    EXPECT_EQ(a.height, 95) << ext;
    EXPECT_EQ(a.channel_names, b.channel_names) << ext;
    EXPECT_TRUE(a.pixels == b.pixels) << ext;
  }
  const std::string za = bytes("stream.z");
  EXPECT_GT(za.size(), 120u * 95u * 4u);
  EXPECT_TRUE(za == bytes("whole.z"));
}

// Where write_displays() would say something while starting the displays (a zfile of another
// mode than "z", an unknown type or mode) or keep the frame whole (channels repeated), the
// stream stays off and write() is write_displays(), messages included.
TEST_F(DisplayParams, StreamStaysOffWhereWriteDisplaysWouldSpeak) {
  const reyes::PixelRect window{0, 0, 8, 8};
  const reyes::OutputSettings out;
  auto d = [&](const char* name, const char* type, const char* mode) {
    return reyes::DisplaySpec::from_request(path(name), type, mode);
  };
  EXPECT_TRUE(reyes::DisplayStream(window, {d("a.tif", "file", "rgba")}, out, {}).streaming());
  EXPECT_TRUE(reyes::DisplayStream(window, {d("a.z", "zfile", "z")}, out, {}).streaming());
  EXPECT_FALSE(reyes::DisplayStream(window, {d("a.z", "zfile", "rgba")}, out, {}).streaming());
  EXPECT_FALSE(reyes::DisplayStream(window, {d("a.tif", "nosuch", "rgba")}, out, {}).streaming());
  EXPECT_FALSE(reyes::DisplayStream(window, {d("a.tif", "file", "nosuch")}, out, {}).streaming());
  EXPECT_FALSE(
      reyes::DisplayStream(reyes::PixelRect{}, {d("a.tif", "file", "rgba")}, out, {}).streaming());
  // Three rgbaz displays (15 channels) outweigh the finished frame (8) plus the largest (5).
  EXPECT_FALSE(reyes::DisplayStream(window,
                                    {d("a.exr", "file", "rgbaz"), d("b.exr", "file", "rgbaz"),
                                     d("c.exr", "file", "rgbaz")},
                                    out, {})
                   .streaming());
  // Off, add() does nothing and write() reports as write_displays() does.
  reyes::DisplayStream off(window, {d("a.tif", "nosuch", "rgba")}, out, {});
  reyes::Framebuffer fb;
  fb.window = window;
  fb.channels = reyes::sample_layout::aovs;
  fb.data.assign(64 * 8, 0.0f);
  off.add(fb, window);
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  EXPECT_EQ(off.write(fb, {}, image::direct_backend(), diag), 0u);
  ASSERT_EQ(sink.messages.size(), 1u);
  EXPECT_NE(sink.messages[0].message.find("display type 'nosuch' is not supported"),
            std::string::npos);
}

}  // namespace
