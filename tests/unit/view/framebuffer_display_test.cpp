// The render side of the framebuffer display: a "viewer" that is a shell script saving its stdin
// receives the stream LiveDisplay writes; it is decoded and checked against hand-computed codes.
#include "reyes/framebuffer_display.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "image/framebuffer_protocol.h"
#include "reyes/hider.h"

namespace {

namespace fs = std::filesystem;
namespace fbp = image::fbp;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "ribkit-fbtest-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

// Writes an executable shell script.
std::string script(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path p = dir / name;
  std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
  chmod(p.c_str(), 0755);
  return p.string();
}

// A 4 × 2 framebuffer at raster (10, 20): colour R = 0.2·(x − 9), G = 0.4, B = 1, opacity 1.
reyes::Framebuffer framebuffer() {
  reyes::Framebuffer fb;
  fb.window = {10, 20, 14, 22};
  fb.channels = reyes::sample_layout::aovs;
  fb.data.assign(4 * 2 * static_cast<size_t>(fb.channels), 0.0f);
  for (int y = 20; y < 22; ++y) {
    for (int x = 10; x < 14; ++x) {
      float* p = fb.pixel(x, y);
      p[0] = 0.2f * static_cast<float>(x - 9);
      p[1] = 0.4f;
      p[2] = 1;
      p[3] = p[4] = p[5] = 1;
    }
  }
  return fb;
}

reyes::OutputSettings no_dither() {
  reyes::OutputSettings s;
  s.color.dither = 0;
  return s;
}

class EnvDisplay {
 public:
  explicit EnvDisplay(const char* value) {
    if (const char* d = std::getenv("DISPLAY")) saved_ = d;
    if (value) {
      setenv("DISPLAY", value, 1);
    } else {
      unsetenv("DISPLAY");
    }
  }
  ~EnvDisplay() {
    if (saved_.empty()) {
      unsetenv("DISPLAY");
    } else {
      setenv("DISPLAY", saved_.c_str(), 1);
    }
  }

 private:
  std::string saved_;
};

reyes::DisplaySpec spec() {
  return reyes::DisplaySpec::from_request("out.tif", "framebuffer", "rgba");
}

TEST(FramebufferDisplay, StreamsBucketsThenTheFinalFrame) {
  TempDir dir;
  const std::string out = (dir.path / "stream").string();
  const std::string viewer = script(dir.path, "viewer", "cat > '" + out + "'");
  EnvDisplay env(":ribkit-test");
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  const reyes::Framebuffer fb = framebuffer();
  std::string why;
  int pid = -1;
  {
    auto live = reyes::LiveDisplay::open(spec(), fb.window, {}, no_dither(), viewer, diag, &why);
    ASSERT_TRUE(live) << why;
    pid = live->viewer_pid();
    live->send(fb, {10, 20, 12, 22});  // the left bucket
    live->send(fb, {12, 20, 14, 22});
    reyes::OutputSettings final_settings = no_dither();
    final_settings.gain = 0.5f;  // the final frame uses the settings given to finish()
    live->finish(fb, final_settings);
  }
  ASSERT_GT(pid, 0);
  waitpid(pid, nullptr, 0);
  EXPECT_TRUE(sink.messages.empty());

  std::ifstream in(out, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string s = bytes.str();
  fbp::Decoder d;
  d.feed(s.data(), s.size());
  std::vector<fbp::Message> m;
  while (auto msg = d.next()) m.push_back(std::move(*msg));
  ASSERT_FALSE(d.failed()) << d.error();
  ASSERT_EQ(m.size(), 5u);
  const auto& h = std::get<fbp::Header>(m[0]);
  EXPECT_EQ(h.width, 4u);
  EXPECT_EQ(h.height, 2u);
  EXPECT_EQ(h.x_origin, 10);
  EXPECT_EQ(h.y_origin, 20);
  EXPECT_EQ(h.channel_names, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(h.name, "out.tif");

  // Bucket 2 covers image columns 2 and 3: R = 0.6 and 0.8 → codes 153, 204; G 0.4 → 102.
  const auto& b = std::get<fbp::Pixels>(m[2]);
  EXPECT_EQ(b.x0, 2u);
  EXPECT_EQ(b.x1, 4u);
  EXPECT_EQ(b.y0, 0u);
  EXPECT_EQ(b.y1, 2u);
  ASSERT_EQ(b.values.size(), 2u * 2u * 4u);
  EXPECT_FLOAT_EQ(b.values[0], 153.0f / 255);
  EXPECT_FLOAT_EQ(b.values[1], 102.0f / 255);
  EXPECT_FLOAT_EQ(b.values[2], 1.0f);
  EXPECT_FLOAT_EQ(b.values[3], 1.0f);
  EXPECT_FLOAT_EQ(b.values[4], 204.0f / 255);

  // The final frame at gain 0.5: R of column 0 is 0.1 → 25.5 → 26; B 0.5 → 127.5 → 128.
  const auto& f = std::get<fbp::Pixels>(m[3]);
  EXPECT_EQ(f.x0, 0u);
  EXPECT_EQ(f.x1, 4u);
  ASSERT_EQ(f.values.size(), 4u * 2u * 4u);
  EXPECT_FLOAT_EQ(f.values[0], 26.0f / 255);
  EXPECT_FLOAT_EQ(f.values[2], 128.0f / 255);
  EXPECT_EQ(std::get<fbp::End>(m[4]).status, fbp::EndStatus::complete);
}

TEST(FramebufferDisplay, NoDisplayOrNoViewerMeansNoWindow) {
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  const reyes::Framebuffer fb = framebuffer();
  std::string why;
  {
    EnvDisplay env(nullptr);
    EXPECT_FALSE(reyes::LiveDisplay::open(spec(), fb.window, {}, {}, "/bin/sh", diag, &why));
    EXPECT_NE(why.find("$DISPLAY is not set"), std::string::npos) << why;
  }
  EnvDisplay env(":ribkit-test");
  EXPECT_FALSE(
      reyes::LiveDisplay::open(spec(), fb.window, {}, {}, "/nonexistent/imgview", diag, &why));
  EXPECT_NE(why.find("imgview not found at /nonexistent/imgview"), std::string::npos) << why;
  EXPECT_TRUE(sink.messages.empty());  // reasons go to the caller, who says them once
}

TEST(FramebufferDisplay, AViewerThatQuitsIsReportedOnceAndForgotten) {
  TempDir dir;
  const std::string viewer = script(dir.path, "viewer", "exec 0<&-; exit 0");
  EnvDisplay env(":ribkit-test");
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  const reyes::Framebuffer fb = framebuffer();
  std::string why;
  auto live = reyes::LiveDisplay::open(spec(), fb.window, {}, no_dither(), viewer, diag, &why);
  ASSERT_TRUE(live) << why;
  waitpid(live->viewer_pid(), nullptr, 0);
  live->send(fb, {10, 20, 12, 22});
  live->send(fb, {12, 20, 14, 22});
  live->finish(fb, no_dither());
  EXPECT_FALSE(live->connected());
  ASSERT_EQ(sink.messages.size(), 1u);
  EXPECT_EQ(sink.messages[0].severity, base::Severity::warning);
  EXPECT_NE(sink.messages[0].message.find("the framebuffer window is gone"), std::string::npos);
}

TEST(FramebufferDisplay, OnlyFramebufferSpecsGetWindows) {
  EnvDisplay env(nullptr);
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  std::vector<std::string> warned;
  const std::vector<reyes::DisplaySpec> specs = {
      reyes::DisplaySpec::from_request("a.tif", "file", "rgb"),
      reyes::DisplaySpec::from_request("b.tif", "framebuffer", "rgb")};
  reyes::LiveDisplays live(
      specs, {0, 0, 4, 4}, {}, {}, diag,
      [&](const reyes::DisplaySpec& d, const std::string&) { warned.push_back(d.name); });
  EXPECT_TRUE(live.empty());
  EXPECT_FALSE(live.callback());
  EXPECT_EQ(warned, (std::vector<std::string>{"b.tif"}));
}

}  // namespace
