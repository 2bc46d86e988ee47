// Shadow maps rendered by render itself (a "shadowmap" display) and used by a later frame of
// the same stream (shading.md 4.5, 5.7, 5.8): reyes::render_stream over small RIB files, with
// expected values worked out by hand from an orthographic light view.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/diagnostics.h"
#include "image/depth_map.h"
#include "image/image.h"
#include "image/map_lookup.h"
#include "image/map_make.h"
#include "reyes/render_stream.h"

namespace {

namespace fs = std::filesystem;

class TwoPass : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ribkit_two_pass_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    old_ = fs::current_path();
    fs::current_path(dir_);  // the RIB names its files relative to the working directory
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }

 public:
  // Renders `rib` (written to scene.rib); returns the messages.
  std::vector<base::Diagnostic> render_rib(const std::string& rib) { return render(rib); }

 protected:
  std::vector<base::Diagnostic> render(const std::string& rib) {
    std::ofstream(dir_ / "scene.rib") << rib;
    base::CollectingSink sink;
    base::Diagnostics diag(sink);
    reyes::RenderOverrides o;
    o.threads = 2;
    reyes::render_stream({(dir_ / "scene.rib").string()}, o, image::direct_backend(), diag);
    return sink.messages;
  }
  fs::path dir_, old_;
};

// An 8×8 orthographic view of the default screen window [-1, 1]²: pixel i has its centre at
// x = -1 + (i + 0.5)/4, so pixels 2..5 lie within |x| < 0.5. One unjittered sample per pixel.
const char* const kView =
    "Format 8 8 1\n"
    "PixelSamples 1 1\n"
    "PixelFilter \"box\" 1 1\n"
    "Hider \"hidden\" \"jitter\" [0]\n";
// The ground at camera depth 5 and, in the light pass, a 1×1 square just in front of it.
const char* const kGround = "Polygon \"P\" [-2 -2 5  2 -2 5  2 2 5  -2 2 5]\n";
const char* const kSquare =
    "Polygon \"P\" [-0.5 -0.5 4.95  0.5 -0.5 4.95  0.5 0.5 4.95  -0.5 0.5 4.95]\n";

std::string light_pass(const std::string& displays) {
  std::string rib = "FrameBegin 1\n";
  rib += kView;
  rib += displays;
  rib += "WorldBegin\n";
  rib += kGround;
  rib += kSquare;
  rib += "WorldEnd\nFrameEnd\n";
  return rib;
}

// The ground alone, lit by a shadowed distant light shining along the view (+z): matte with
// Kd 1 under it is exactly 1 where the light reaches (N·L = 1), 0 in shadow.
std::string beauty_pass(int frame, const std::string& file) {
  std::string rib = "FrameBegin ";
  rib += std::to_string(frame);
  rib += "\n";
  rib += kView;
  rib += "Display \"" + file + "\" \"file\" \"rgb\"\n";
  rib += "WorldBegin\n";
  rib +=
      "LightSource \"shadowdistant\" 1 \"from\" [0 0 0] \"to\" [0 0 1] \"shadowname\" "
      "\"key.shd\" \"samples\" 4\n";
  rib += "Surface \"matte\" \"Ka\" 0 \"Kd\" 1\n";
  rib += kGround;
  rib += "WorldEnd\nFrameEnd\n";
  return rib;
}

int warnings(const std::vector<base::Diagnostic>& m) {
  int n = 0;
  for (const auto& d : m) n += d.severity == base::Severity::warning;
  return n;
}
int errors(const std::vector<base::Diagnostic>& m) {
  int n = 0;
  for (const auto& d : m) n += d.severity == base::Severity::error;
  return n;
}

TEST_F(TwoPass, ShadowmapDisplayWritesTheLightsDepthAndView) {
  auto msgs =
      render(light_pass("Display \"key.shd\" \"shadowmap\" \"z\"\n"
                        "Display \"+key.z\" \"zfile\" \"z\"\n"));
  EXPECT_EQ(errors(msgs), 0);
  EXPECT_EQ(warnings(msgs), 0);
  image::DepthMap map = image::read_depth("key.shd");
  ASSERT_EQ(map.depth.width, 8);
  ASSERT_EQ(map.depth.height, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool square = x >= 2 && x <= 5 && y >= 2 && y <= 5;
      EXPECT_FLOAT_EQ(map.depth.at(x, y, 0), square ? 4.95f : 5.0f) << x << "," << y;
    }
  // The default camera: world = camera; orthographic screen = camera x, y (and z).
  EXPECT_EQ(map.world_to_camera, image::identity_matrix());
  EXPECT_FLOAT_EQ(map.world_to_screen[0], 1.0f);
  EXPECT_FLOAT_EQ(map.world_to_screen[5], 1.0f);
  EXPECT_FLOAT_EQ(map.world_to_screen[15], 1.0f);
  EXPECT_FLOAT_EQ(map.world_to_screen[12], 0.0f);
  EXPECT_FLOAT_EQ(map.world_to_screen[13], 0.0f);
  // What txmake --shadow makes of the zfile of the same frame: the same map.
  image::make_shadow("key.z", "txmake.shd", {});
  image::DepthMap baked = image::read_depth("txmake.shd");
  EXPECT_EQ(baked.depth.pixels, map.depth.pixels);
  EXPECT_EQ(baked.world_to_camera, map.world_to_camera);
  EXPECT_EQ(baked.world_to_screen, map.world_to_screen);
  image::MapSystem maps;
  auto info = maps.info("key.shd");
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->type, "shadow");
  EXPECT_TRUE(info->has_matrices);
}

TEST_F(TwoPass, OneStreamRendersTheShadowThenUsesIt) {
  // Frame 2: no bias, so the square's shadow (map 4.95 < 5) darkens the middle. Frame 3:
  // Option "shadow" "bias" [0.1] lifts the map above the ground: no shadow at all.
  auto msgs =
      render(light_pass("Display \"key.shd\" \"shadowmap\" \"z\"\n") + beauty_pass(2, "plain.tif") +
             "Option \"shadow\" \"bias\" [0.1]\n" + beauty_pass(3, "biased.tif"));
  EXPECT_EQ(errors(msgs), 0);
  EXPECT_EQ(warnings(msgs), 0);
  image::Image plain = image::read("plain.tif");
  image::Image biased = image::read("biased.tif");
  ASSERT_EQ(plain.width, 8);
  ASSERT_EQ(biased.width, 8);
  // Inside the shadow, away from its edge (x, y in 3..4), and outside it (the corners).
  for (int y : {3, 4})
    for (int x : {3, 4}) {
      EXPECT_EQ(plain.at(x, y, 0), 0.0f) << x << "," << y;
      EXPECT_EQ(biased.at(x, y, 0), 1.0f) << x << "," << y;
    }
  for (int y : {0, 7})
    for (int x : {0, 7}) {
      EXPECT_EQ(plain.at(x, y, 0), 1.0f) << x << "," << y;
      EXPECT_EQ(biased.at(x, y, 0), 1.0f) << x << "," << y;
    }
}

TEST_F(TwoPass, OneStreamWithAZfileAndMakeShadow) {
  // The older workflow in one file: a zfile display, MakeShadow between the frames.
  auto msgs = render(light_pass("Display \"key.z\" \"zfile\" \"z\"\n") +
                     "MakeShadow \"key.z\" \"key.shd\"\n" + beauty_pass(2, "plain.tif"));
  EXPECT_EQ(errors(msgs), 0);
  EXPECT_EQ(warnings(msgs), 0);
  image::Image plain = image::read("plain.tif");
  ASSERT_EQ(plain.width, 8);
  EXPECT_EQ(plain.at(3, 4, 0), 0.0f);
  EXPECT_EQ(plain.at(0, 0, 0), 1.0f);
  EXPECT_EQ(plain.at(7, 7, 0), 1.0f);
}

TEST_F(TwoPass, ShadowDisplayTakesDepthWhateverTheModeAndSaysSo) {
  auto msgs = render(light_pass("Display \"key.shd\" \"shadow\" \"rgba\"\n"));
  EXPECT_EQ(errors(msgs), 0);
  ASSERT_EQ(warnings(msgs), 1);
  EXPECT_NE(msgs[0].message.find("stores depth only"), std::string::npos) << msgs[0].message;
  EXPECT_FLOAT_EQ(image::read_depth("key.shd").depth.at(3, 3, 0), 4.95f);
}

TEST_F(TwoPass, MidpointDepthFilterIsReportedAndMinIsUsed) {
  auto msgs =
      render(light_pass("Hider \"hidden\" \"depthfilter\" \"midpoint\"\n"
                        "Display \"key.shd\" \"shadowmap\" \"z\"\n"));
  ASSERT_EQ(warnings(msgs), 1);
  EXPECT_NE(msgs[0].message.find("\"midpoint\" is not supported"), std::string::npos)
      << msgs[0].message;
  // The minimum: the square's depth, not the midpoint 4.975 of square and ground.
  EXPECT_FLOAT_EQ(image::read_depth("key.shd").depth.at(3, 3, 0), 4.95f);
}

TEST_F(TwoPass, MissingMapsWarnOncePerMapNamingTheShader) {
  // Many grids, three missing maps: each named once, at its shader's call.
  std::string rib = "Format 32 32 1\nWorldBegin\n";
  rib +=
      "LightSource \"shadowspot\" 1 \"from\" [0 0 0] \"to\" [0 0 1] \"shadowname\" "
      "\"none.shd\"\n";
  rib += "Surface \"paintedplastic\" \"texturename\" \"none.tx\"\n";
  rib += "Translate 0 0 5\nSphere 1 -1 1 360\n";
  rib += "Surface \"shinymetal\" \"texturename\" \"none.env\"\n";
  // Behind the first sphere and seen around it: a hidden surface is never shaded (occlusion
  // culling), so it would not warn.
  rib += "Translate 0 0 10\nSphere 3 -3 3 360\n";
  rib += "WorldEnd\n";
  auto msgs = render(rib);
  EXPECT_EQ(errors(msgs), 0);
  ASSERT_EQ(warnings(msgs), 3);
  auto said = [&](const std::string& map, const std::string& shader) {
    for (const auto& d : msgs)
      if (d.message.find("\"" + map + "\"") != std::string::npos &&
          d.loc.to_string().find(shader) != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(said("none.tx", "paintedplastic.sl"));
  EXPECT_TRUE(said("none.env", "shinymetal.sl"));
  EXPECT_TRUE(said("none.shd", "shadowspot.sl"));
}

// shadowpoint (shading.md 3.2): six maps rendered from the light along ±x, ±y, ±z; a point
// uses the map of its direction's dominant axis. The light sits at the origin; a 1×1 square at
// x = 2 shadows the middle of a wall at x = 4; a wall at y = -4 has nothing in front of it.
TEST_F(TwoPass, ShadowpointPicksTheMapOfTheDominantAxis) {
  // Rotate θ about y takes x to x·cosθ + z·sinθ (and z to z·cosθ − x·sinθ): these turn each
  // axis onto the camera's +z.
  const std::pair<const char*, const char*> faces[6] = {{"px", "Rotate -90 0 1 0\n"},
                                                        {"nx", "Rotate 90 0 1 0\n"},
                                                        {"py", "Rotate 90 1 0 0\n"},
                                                        {"ny", "Rotate -90 1 0 0\n"},
                                                        {"pz", ""},
                                                        {"nz", "Rotate 180 0 1 0\n"}};
  const char* const walls =
      "Polygon \"P\" [4 -4 -4  4 4 -4  4 4 4  4 -4 4]\n"
      "Polygon \"P\" [-4 -4 -4  4 -4 -4  4 -4 4  -4 -4 4]\n";
  std::string rib;
  int frame = 1;
  for (const auto& [name, turn] : faces) {
    rib += "FrameBegin ";
    rib += std::to_string(frame++);
    rib += "\nFormat 32 32 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n";
    rib += "Display \"";
    rib += name;
    rib += ".shd\" \"shadowmap\" \"z\"\nProjection \"perspective\" \"fov\" [95]\n";
    rib += turn;
    rib += "WorldBegin\n";
    rib += walls;
    rib += "Polygon \"P\" [2 -0.5 -0.5  2 0.5 -0.5  2 0.5 0.5  2 -0.5 0.5]\n";
    rib += "WorldEnd\nFrameEnd\n";
  }
  rib += "Option \"shadow\" \"bias\" [0.05]\n";
  // Each wall seen from the light along +x and along -y, once lit by shadowpoint with the six
  // maps and once by a plain pointlight (float pixels: Quantize "rgba" 0 0 0 0).
  for (const char* look : {"px", "ny"})
    for (bool shadowed : {true, false}) {
      rib += "FrameBegin ";
      rib += std::to_string(frame++);
      rib += "\nFormat 16 16 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n";
      rib += "Hider \"hidden\" \"jitter\" [0]\nQuantize \"rgba\" 0 0 0 0\n";
      rib += "Display \"";
      rib += shadowed ? "shadowed_" : "plain_";
      rib += look;
      rib += ".tif\" \"file\" \"rgb\"\n";
      rib += "Projection \"perspective\" \"fov\" [90]\n";
      rib += look[0] == 'p' ? faces[0].second : faces[3].second;
      rib += "WorldBegin\n";
      if (shadowed) {
        rib += "LightSource \"shadowpoint\" 1 \"intensity\" 16";
        for (const auto& [name, turn] : faces) {
          rib += " \"sf";
          rib += name;
          rib += "\" \"";
          rib += name;
          rib += ".shd\"";
        }
      } else {
        rib += "LightSource \"pointlight\" 1 \"intensity\" 16";
      }
      rib += "\nSurface \"matte\" \"Ka\" 0 \"Kd\" 1\n";
      rib += walls;
      rib += "WorldEnd\nFrameEnd\n";
    }
  auto msgs = render(rib);
  EXPECT_EQ(errors(msgs), 0);
  EXPECT_EQ(warnings(msgs), 0);
  image::Image px = image::read("shadowed_px.tif"), px0 = image::read("plain_px.tif");
  image::Image ny = image::read("shadowed_ny.tif"), ny0 = image::read("plain_ny.tif");
  ASSERT_EQ(px.width, 16);
  ASSERT_EQ(ny.width, 16);
  // Looking along +x at the wall 4 away (half-width 4 at fov 90): the square's shadow covers
  // |y|, |z| < 1, the middle 4×4 pixels; its 32² map is coarse, so only the middle 2×2 are
  // checked for full shadow, and only pixels two or more away from it for none. The outermost
  // pixels are left out: at the walls' shared edge (45° from both axes) a point uses a map
  // that sees the other wall edge-on, where a bias of 0.05 is too small.
  EXPECT_GT(px0.at(7, 7, 0), 0.95f);  // 16·cos³θ/16 near the middle
  for (int y : {7, 8})
    for (int x : {7, 8}) EXPECT_EQ(px.at(x, y, 0), 0.0f) << x << "," << y;
  for (int y = 1; y < 15; ++y)
    for (int x = 1; x < 15; ++x) {
      if (x >= 4 && x <= 11 && y >= 4 && y <= 11) continue;
      EXPECT_FLOAT_EQ(px.at(x, y, 0), px0.at(x, y, 0)) << x << "," << y;
    }
  // Looking along -y: that wall's map holds no occluder, so it is lit as without shadows.
  for (int y = 1; y < 15; ++y)
    for (int x = 1; x < 15; ++x) EXPECT_FLOAT_EQ(ny.at(x, y, 0), ny0.at(x, y, 0)) << x << "," << y;
}

// The render harness R0 of shading.md section 7: one pixel looking at the plane z = `plane_z`
// (world = camera), exact 8-bit codes. Returns the pixel's codes.
std::array<int, 4> r0(TwoPass& t, const std::string& world, float plane_z,
                      std::vector<base::Diagnostic>* msgs = nullptr) {
  std::string rib =
      "Format 1 1 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nHider \"hidden\" \"jitter\" "
      "[0]\nQuantize \"rgba\" 255 0 255 0\nProjection \"orthographic\"\nScreenWindow -1 1 -1 "
      "1\nDisplay \"out.tif\" \"file\" \"rgba\"\nWorldBegin\n";
  rib += world;
  const std::string z = std::to_string(plane_z);
  rib += "Polygon \"P\" [-2 -2 ";
  rib += z;
  rib += "  -2 2 ";
  rib += z;
  rib += "  2 2 ";
  rib += z;
  rib += "  2 -2 ";
  rib += z;
  rib += "]\nWorldEnd\n";
  auto m = t.render_rib(rib);
  if (msgs) *msgs = m;
  image::Image img = image::read("out.tif");
  std::array<int, 4> codes{-1, -1, -1, -1};
  if (img.width != 1 || img.channels != 4) return codes;
  for (int c = 0; c < 4; ++c) codes[c] = static_cast<int>(std::lround(img.at(0, 0, c) * 255));
  return codes;
}

TEST_F(TwoPass, T37ShadowdistantBehindAndInFrontOfTheStoredDepth) {
  // T-36's map (4×4, depth 5 everywhere, Nl = identity), but with NP scaling x and y by 1/4:
  // the renderer shades the plane at its grid's vertices, out to x, y = ±2, and with the
  // identity NP those lie outside the map (unoccluded), so the pixel would be lit.
  image::DepthMap d;
  d.depth = image::Image(4, 4, 1);
  for (float& v : d.depth.pixels) v = 5;
  d.world_to_screen[0] = d.world_to_screen[5] = 0.25f;
  image::write_depth("m.z", d);
  image::make_shadow("m.z", "m", {});
  const std::string world =
      "LightSource \"shadowdistant\" 1 \"to\" [0 0 1] \"shadowname\" \"m\"\n"
      "Color 1\nSurface \"matte\"\n";
  EXPECT_EQ(r0(*this, world, 6), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_EQ(r0(*this, world, 4), (std::array<int, 4>{255, 255, 255, 255}));
}

TEST_F(TwoPass, T40PaintedplasticTimesItsTexture) {
  image::Image c(1, 1, 3);
  for (float& v : c.pixels) v = 0.6f;
  image::write("c.exr", c);
  // Periodic: with the default black wrap a lookup at the plane's s = t = 0 (a corner of the
  // single texel) would filter in the black border.
  image::MakeOptions periodic;
  periodic.swrap = periodic.twrap = image::Wrap::periodic;
  image::make_texture("c.exr", "c.tx", periodic);
  std::vector<base::Diagnostic> msgs;
  EXPECT_EQ(r0(*this,
               "LightSource \"ambientlight\" 1 \"intensity\" 1\nColor 1\n"
               "Surface \"paintedplastic\" \"Ka\" 1 \"Kd\" 0 \"Ks\" 0 \"texturename\" \"c.tx\"\n",
               5, &msgs),
            (std::array<int, 4>{153, 153, 153, 255}));
  EXPECT_EQ(warnings(msgs), 0);
}

TEST_F(TwoPass, T41ShinymetalReflectsItsEnvironment) {
  image::Image e(8, 4, 3);
  for (float& v : e.pixels) v = 0.6f;
  image::write("e.exr", e);
  image::make_latlong_environment("e.exr", "e.tx", {});
  std::vector<base::Diagnostic> msgs;
  EXPECT_EQ(r0(*this,
               "Color 1\nSurface \"shinymetal\" \"Ka\" 0 \"Ks\" 0 \"Kr\" 1 \"texturename\" "
               "\"e.tx\"\n",
               5, &msgs),
            (std::array<int, 4>{153, 153, 153, 255}));
  EXPECT_EQ(warnings(msgs), 0);
}

}  // namespace
