// bench_hider: the back half of the pipeline alone — bucketing, busting, sampling, compositing
// and filtering — on synthetic shaded grids that tile the frame with micropolygons of a given
// area (the ShadingRate), as a screen-filling opaque surface would after dicing and shading.
//
//   hider/<xres>/<samples>/<threads>   BucketRenderer::add_grid for every grid + render()
//   output/finish|quantize|write/<xres> the output stage of an xres × (2/3 xres) frame: finish()
//                                       (exposure, alpha), display_image() (quantize and
//                                       dither to 8 bits, "rgba"), image::write of that TIFF
//
// Counters: micropolygons/s (micropolygons busted and sampled per second of wall time) and
// samples/s (sub-pixel samples resolved and filtered). Grids are generated outside the timed
// region and moved in, as the scene side hands them over.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <cstdio>
#include <string>

#include "base/diagnostics.h"
#include "image/image.h"
#include "reyes/display.h"
#include "reyes/framebuffer.h"
#include "reyes/grid.h"
#include "reyes/output.h"

namespace {

// 16 × 16-micropolygon grids of side sqrt(rate) pixels covering [−2, xres+2] × [−2, yres+2],
// with a gentle colour ramp and a depth tilt so that nothing is constant.
std::vector<reyes::ShadedGrid> tile_frame(int xres, int yres, float rate) {
  const float side = std::sqrt(rate);
  const int n = 16;
  const float span = side * static_cast<float>(n);
  std::vector<reyes::ShadedGrid> grids;
  for (float y0 = -2; y0 < static_cast<float>(yres) + 2; y0 += span) {
    for (float x0 = -2; x0 < static_cast<float>(xres) + 2; x0 += span) {
      reyes::ShadedGrid g = reyes::ShadedGrid::sized(n + 1, n + 1);
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
          const size_t v = static_cast<size_t>(j * (n + 1) + i);
          const float x = x0 + side * static_cast<float>(i);
          const float y = y0 + side * static_cast<float>(j);
          g.p[3 * v] = x;
          g.p[3 * v + 1] = y;
          g.p[3 * v + 2] = 10 + 0.001f * x;
          g.ci[3 * v] = x / static_cast<float>(xres);
          g.ci[3 * v + 1] = y / static_cast<float>(yres);
          g.ci[3 * v + 2] = 0.5f;
          for (int c = 0; c < 3; ++c) g.oi[3 * v + static_cast<size_t>(c)] = 1;
        }
      }
      grids.push_back(std::move(g));
    }
  }
  return grids;
}

void bm_hider(benchmark::State& state) {
  const int xres = static_cast<int>(state.range(0));
  const int yres = xres * 2 / 3;
  const int samples = static_cast<int>(state.range(1));
  reyes::RenderSettings s;
  s.xres = xres;
  s.yres = yres;
  s.hider.xsamples = samples;
  s.hider.ysamples = samples;
  s.threads = static_cast<int>(state.range(2));
  base::CollectingSink sink;
  base::Diagnostics diagnostics(sink);
  uint64_t micropolygons = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto grids = tile_frame(xres, yres, 0.25f);
    state.ResumeTiming();
    reyes::BucketRenderer r(s);
    for (reyes::ShadedGrid& g : grids) r.add_grid(std::move(g), diagnostics, {});
    r.render();
    micropolygons += r.stats().hider.micropolygons;
    benchmark::DoNotOptimize(r.framebuffer().data.data());
  }
  state.counters["micropolygons/s"] =
      benchmark::Counter(static_cast<double>(micropolygons), benchmark::Counter::kIsRate);
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * xres * yres * samples * samples,
                         benchmark::Counter::kIsRate);
}

BENCHMARK(bm_hider)
    ->Name("hider")
    ->ArgNames({"xres", "samples", "threads"})
    ->Args({320, 6, 1})
    ->Args({640, 2, 1})
    ->Args({640, 6, 1})
    ->Args({640, 6, 2})
    ->Args({1800, 6, 1})
    ->Args({1800, 6, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A filtered frame with smooth colour ramps, opacity 1 over most of it and an empty corner.
reyes::Framebuffer ramp_frame(int xres) {
  const int yres = xres * 2 / 3;
  reyes::Framebuffer fb;
  fb.window = reyes::PixelRect{0, 0, xres, yres};
  fb.channels = reyes::sample_layout::aovs;
  fb.data.assign(static_cast<size_t>(xres) * static_cast<size_t>(yres) * 8, 0.0f);
  for (int y = 0; y < yres; ++y) {
    for (int x = 0; x < xres; ++x) {
      float* p = fb.pixel(x, y);
      const float a = x + y < xres / 8 ? 0.0f : 1.0f;
      p[0] = a * static_cast<float>(x) / static_cast<float>(xres);
      p[1] = a * static_cast<float>(y) / static_cast<float>(yres);
      p[2] = a * 0.5f;
      p[3] = p[4] = p[5] = a;
      p[6] = 10;
    }
  }
  return fb;
}

void bm_output(benchmark::State& state) {
  const int stage = static_cast<int>(state.range(0));  // 0 finish, 1 quantize, 2 write
  const reyes::Framebuffer fb = ramp_frame(static_cast<int>(state.range(1)));
  const reyes::OutputSettings settings;
  const reyes::DisplaySpec spec = reyes::DisplaySpec::from_request("out.tif", "file", "rgba");
  const reyes::FinishedImage img = reyes::finish(fb, settings);
  std::string error;
  const auto di = reyes::display_image(img, spec, settings, {}, &error);
  const std::string path = "/tmp/bench_hider_output.tif";
  for (auto _ : state) {
    if (stage == 0) {
      benchmark::DoNotOptimize(reyes::finish(fb, settings).data.data());
    } else if (stage == 1) {
      benchmark::DoNotOptimize(reyes::display_image(img, spec, settings, {}, &error));
    } else {
      image::write(path, di->pixels, di->options);
    }
  }
  std::remove(path.c_str());
  state.counters["pixels/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) *
                             static_cast<double>(fb.window.width() * fb.window.height()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK(bm_output)
    ->Name("output")
    ->ArgNames({"stage", "xres"})
    ->Args({0, 1800})
    ->Args({1, 1800})
    ->Args({2, 1800})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
