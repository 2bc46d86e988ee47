// Shaders compiled from RSL, run through the harness (vm/harness.h) as `render --testshade`
// does: the spec's section 7 cases T-6, T-7, T-9, T-10, T-14, T-39 and T-53, with expected
// values computed here from the formulas of shading.md 2.5 and 3.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "image/backend.h"
#include "image/image.h"
#include "shading/front/compiler.h"
#include "shading/front/standard_shaders.h"
#include "shading/vm/harness.h"

namespace {

namespace fs = std::filesystem;
using shading::vm::HarnessSetup;

struct Outcome {
  bool ok = false;
  std::string printed;
  std::vector<float> values;  // of the one output asked for
  std::string errors;
};

std::shared_ptr<const shading::ir::Program> compile(const std::string& source,
                                                    base::Diagnostics& diag) {
  return shading::front::compile_string(source, "test.sl", {}, diag);
}

// Runs `source` (or the standard shader of that name) with `rib`, returning variable `out`.
Outcome harness(const std::string& source, const std::string& rib, const std::string& out = "Ci",
                int w = 1, int h = 1) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  Outcome r;
  std::string text(shading::front::standard_shader_source(source));
  auto program = compile(text.empty() ? source : text, diag);
  if (!program) {
    for (const auto& m : sink.messages) r.errors += base::format(m) + "\n";
    ADD_FAILURE() << "compile failed:\n" << r.errors;
    return r;
  }
  HarnessSetup setup;
  setup.width = w;
  setup.height = h;
  setup.rib = rib;
  // Unique per process: ctest runs the tests of this file as concurrent processes (gtest's
  // random_seed() is time-based and did collide between two of them).
  const fs::path file =
      fs::temp_directory_path() / ("vm_harness_" + std::to_string(::getpid()) + "_" + out + ".exr");
  if (!out.empty()) setup.outputs.emplace_back(out, file.string());
  setup.images = &image::direct_backend();
  shading::front::ShaderLibrary library;
  auto loader = [&](const std::string& name, base::Diagnostics& d) {
    return library.find(name, d);
  };
  r.ok = shading::vm::run_harness(program, setup, loader, diag, r.printed);
  for (const auto& m : sink.messages) r.errors += base::format(m) + "\n";
  if (!out.empty() && fs::exists(file)) {
    r.values = image::read(file.string()).pixels;
    fs::remove(file);
  }
  return r;
}

float smoothstep(float a, float b, float x) {
  if (x <= a) return 0;
  if (x >= b) return 1;
  const float t = (x - a) / (b - a);
  return t * t * (3 - 2 * t);
}

TEST(VmHarness, T6MatteUnderOneDistantLight) {
  Outcome r = harness("matte", "LightSource \"distantlight\" 1 \"from\" [0 0 0] \"to\" [3 0 4]");
  ASSERT_TRUE(r.ok) << r.errors;
  ASSERT_EQ(r.values.size(), 3u);
  // L toward the light = -(3,0,4)/5, Nf = (0,0,-1): N.L = 0.8.
  for (float c : r.values) EXPECT_NEAR(c, 0.8f, 1e-5f);
}

TEST(VmHarness, T7AmbientPlusDistant) {
  Outcome r = harness("matte",
                      "LightSource \"distantlight\" 1 \"from\" [0 0 0] \"to\" [3 0 4]\n"
                      "LightSource \"ambientlight\" 2 \"intensity\" 0.2\nColor [1 0.6 0.2]");
  ASSERT_TRUE(r.ok) << r.errors;
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_NEAR(r.values[0], 1.0f, 1e-5f);
  EXPECT_NEAR(r.values[1], 0.6f, 1e-5f);
  EXPECT_NEAR(r.values[2], 0.2f, 1e-5f);
}

TEST(VmHarness, T9PlasticPeakIsOneForEveryModel) {
  for (const char* model : {"prman", "ri", "pixie"}) {
    Outcome r =
        harness("plastic", std::string("Option \"shading\" \"string specularmodel\" [\"") + model +
                               "\"]\nLightSource \"distantlight\" 1 \"to\" [0 0 1]");
    ASSERT_TRUE(r.ok) << r.errors;
    ASSERT_EQ(r.values.size(), 3u);
    for (float c : r.values) EXPECT_NEAR(c, 1.0f, 1e-5f) << model;
  }
}

TEST(VmHarness, T10PlasticOffPeakLobes) {
  // L = (0.6, 0, -0.8), V = (0,0,-1): N.L = 0.8, N.H = sqrt(0.9); Ci = 0.5 N.L + 0.5 (N.H)^e.
  const double nh = std::sqrt(0.9);
  const struct {
    const char* model;
    double exponent;
  } cases[] = {{"prman", 80}, {"ri", 10}, {"pixie", 100}};
  for (const auto& c : cases) {
    Outcome r =
        harness("plastic", std::string("Option \"shading\" \"string specularmodel\" [\"") +
                               c.model + "\"]\nLightSource \"distantlight\" 1 \"to\" [-0.6 0 0.8]");
    ASSERT_TRUE(r.ok) << r.errors;
    ASSERT_EQ(r.values.size(), 3u);
    const double expect = 0.5 * 0.8 + 0.5 * std::pow(nh, c.exponent);
    EXPECT_NEAR(r.values[0], expect, 1e-5) << c.model;
  }
  // The default is the PRMan-compatible 8/r lobe: 0.407390 (shading.md T-10).
  Outcome d = harness("plastic", "LightSource \"distantlight\" 1 \"to\" [-0.6 0 0.8]");
  ASSERT_EQ(d.values.size(), 3u);
  EXPECT_NEAR(d.values[0], 0.407390f, 1e-5f);
}

TEST(VmHarness, T14SpotlightFalloffAtTheConeEdge) {
  // The harness point is P = (0,0,1); placing the light at P - 2(sin t, 0, cos t) with its axis
  // along +z puts P at angle t off the axis, distance 2.
  for (double deg : {0.0, 20.0, 27.5, 30.0, 31.0}) {
    const double t = deg * M_PI / 180.0;
    const double fx = -2 * std::sin(t), fz = 1 - 2 * std::cos(t);
    const std::string rib = "LightSource \"spotlight\" 1 \"intensity\" 4 \"from\" [" +
                            std::to_string(fx) + " 0 " + std::to_string(fz) + "] \"to\" [" +
                            std::to_string(fx) + " 0 " + std::to_string(fz + 1) + "]";
    Outcome r = harness("spotlight", rib, "Cl");
    ASSERT_TRUE(r.ok) << r.errors;
    ASSERT_EQ(r.values.size(), 3u);
    const float c = static_cast<float>(std::cos(t));
    const float expect = deg > 30.0
                             ? 0.0f
                             : c * c *
                                   smoothstep(static_cast<float>(std::cos(M_PI / 6)),
                                              static_cast<float>(std::cos(25 * M_PI / 180)), c);
    EXPECT_NEAR(r.values[0], expect, 1e-5f) << deg;
    if (deg == 27.5) {
      EXPECT_NEAR(r.values[0], 0.418114f, 1e-5f);
    }
  }
}

TEST(VmHarness, T39IlluminanceCategories) {
  // The standard lights have no __category parameter: use a light that declares one.
  const std::string light_src =
      "light catlight(float intensity = 1; string __category = \"\"; float __nondiffuse = 0) {"
      " solar(vector(0,0,1), 0) { Cl = intensity; } }";
  const struct {
    const char* category;
    float expect;
  } cases[] = {{"key", 0.3f}, {"-key", 0.5f}, {"", 0.8f}};
  for (const auto& c : cases) {
    const std::string surf = std::string("surface cats() { color C = 0; illuminance(\"") +
                             c.category + "\", P) { C += Cl; } Ci = C; }";
    // The lights are compiled from files on the search path of the loader: write them.
    const fs::path dir =
        fs::temp_directory_path() / ("vm_harness_lights_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    {
      std::FILE* f = std::fopen((dir / "catlight.sl").c_str(), "w");
      ASSERT_NE(f, nullptr);
      std::fputs(light_src.c_str(), f);
      std::fclose(f);
    }
    base::CollectingSink sink;
    base::Diagnostics diag(sink);
    auto program = compile(surf, diag);
    ASSERT_TRUE(program);
    HarnessSetup setup;
    setup.rib =
        "LightSource \"catlight\" 1 \"intensity\" 0.3 \"__category\" [\"key\"]\n"
        "LightSource \"catlight\" 2 \"intensity\" 0.5 \"__category\" [\"fill\"]\n"
        "LightSource \"catlight\" 3 \"intensity\" 7 \"__category\" [\"other\"] "
        "\"__nondiffuse\" 1";
    const fs::path out = dir / "ci.exr";
    setup.outputs.emplace_back("Ci", out.string());
    setup.images = &image::direct_backend();
    shading::front::ShaderLibrary library;
    library.set_search_path(std::vector<std::string>{dir.string()});
    auto loader = [&](const std::string& name, base::Diagnostics& d) {
      return library.find(name, d);
    };
    std::string printed;
    ASSERT_TRUE(shading::vm::run_harness(program, setup, loader, diag, printed));
    const auto px = image::read(out.string()).pixels;
    ASSERT_EQ(px.size(), 3u);
    // "other" (7) passes "-key" and "" as well.
    const float other = std::string(c.category) == "key" ? 0.0f : 7.0f;
    EXPECT_NEAR(px[0], c.expect + other, 1e-5f) << c.category;
    fs::remove_all(dir);
  }
}

TEST(VmHarness, NondiffuseLightAddsNothingToDiffuse) {
  const fs::path dir =
      fs::temp_directory_path() / ("vm_harness_lights2_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::FILE* f = std::fopen((dir / "ndlight.sl").c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(
      "light ndlight(float intensity = 1; float __nondiffuse = 0; float __nonspecular = 0) {"
      " solar(vector(0,0,1), 0) { Cl = intensity; } }",
      f);
  std::fclose(f);
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  auto program = shading::front::compile_string(shading::front::standard_shader_source("matte"),
                                                "matte.sl", {}, diag);
  ASSERT_TRUE(program);
  HarnessSetup setup;
  setup.rib =
      "LightSource \"ndlight\" 1 \"intensity\" 0.25\n"
      "LightSource \"ndlight\" 2 \"intensity\" 5 \"__nondiffuse\" 1";
  const fs::path out = dir / "ci.exr";
  setup.outputs.emplace_back("Ci", out.string());
  setup.images = &image::direct_backend();
  shading::front::ShaderLibrary library;
  library.set_search_path(std::vector<std::string>{dir.string()});
  auto loader = [&](const std::string& name, base::Diagnostics& d) {
    return library.find(name, d);
  };
  std::string printed;
  ASSERT_TRUE(shading::vm::run_harness(program, setup, loader, diag, printed));
  const auto px = image::read(out.string()).pixels;
  ASSERT_EQ(px.size(), 3u);
  EXPECT_NEAR(px[0], 0.25f, 1e-6f);
  fs::remove_all(dir);
}

TEST(VmHarness, T53LightReadsTheSurfacesParameter) {
  const std::string light =
      "light msglight(float intensity = 1) { float k = -1; float found = surface(\"Kd\", k);"
      " solar(vector(0,0,1), 0) { Cl = color(k, found, intensity); } }";
  Outcome r = harness(light, "Surface \"matte\" \"Kd\" 0.25", "Cl");
  ASSERT_TRUE(r.ok) << r.errors;
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_FLOAT_EQ(r.values[0], 0.25f);
  EXPECT_FLOAT_EQ(r.values[1], 1.0f);
  EXPECT_FLOAT_EQ(r.values[2], 1.0f);
}

TEST(VmHarness, T53SurfaceReadsEachLightsIntensity) {
  const std::string surf =
      "surface msgsurf() { float sum = 0, sq = 0, bad = 1; illuminance(P) { float x = 0;"
      " lightsource(\"intensity\", x); sum += x; sq += x * x;"
      " float y = 0; bad = lightsource(\"nonsense\", y); } Ci = color(sum, sq, bad); }";
  Outcome r = harness(surf,
                      "LightSource \"distantlight\" 1 \"intensity\" 0.3 \"to\" [0 0 1]\n"
                      "LightSource \"distantlight\" 2 \"intensity\" 0.5 \"to\" [0 0 1]");
  ASSERT_TRUE(r.ok) << r.errors;
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_NEAR(r.values[0], 0.8f, 1e-6f);
  EXPECT_NEAR(r.values[1], 0.09f + 0.25f, 1e-6f);
  EXPECT_EQ(r.values[2], 0.0f);
}

TEST(VmHarness, UniformPrintfOnceVaryingPrintfPerPointInOrder) {
  Outcome r = harness(
      "surface pr() { uniform float k = 2; printf(\"k %f\\n\", k);"
      " if (u > 0.5) printf(\"u %f\\n\", u); }",
      "", "", 3, 2);
  ASSERT_TRUE(r.ok) << r.errors;
  // u = 0, 0.5, 1 per row, two rows: only u = 1 passes, once per row.
  EXPECT_EQ(r.printed, "k 2.000000\nu 1.000000\nu 1.000000\n");
}

TEST(VmHarness, VaryingParameterFromTheRibAndUnknownNamesWarn) {
  Outcome r = harness("constant", "Color [0.2 0.4 0.6]\nSurface \"constant\" \"nosuch\" 1");
  ASSERT_TRUE(r.ok) << r.errors;
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_FLOAT_EQ(r.values[0], 0.2f);
  EXPECT_FLOAT_EQ(r.values[2], 0.6f);
  EXPECT_NE(r.errors.find("nosuch"), std::string::npos);
}

TEST(VmHarness, UnsupportedSetupRequestIsAnError) {
  Outcome r = harness("constant", "Sphere 1 -1 1 360");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find("not supported"), std::string::npos);
}

}  // namespace
