// Map lookups (issue: txmake and maps): filtered texture() lookups on a 2048² MIP-mapped map
// and shadow() lookups with 16 percentage-closer samples, per second on one core. The maps are
// baked on first use under build/bench-data.
#include <benchmark/benchmark.h>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <vector>

#include "image/depth_map.h"
#include "image/image.h"
#include "image/map_lookup.h"
#include "image/map_make.h"

namespace {

namespace fs = std::filesystem;

std::string data(const std::string& name) {
  fs::create_directories(RIBKIT_BENCH_DATA_DIR);
  return (fs::path(RIBKIT_BENCH_DATA_DIR) / name).string();
}

// A 2048² RGB picture with detail at every scale (sines of several frequencies), baked once.
const std::string& texture_2k() {
  static const std::string path = [] {
    std::string tx = data("maps_2k.tx");
    if (!fs::exists(tx)) {
      image::Image img(2048, 2048, 3);
      for (int y = 0; y < 2048; ++y)
        for (int x = 0; x < 2048; ++x)
          for (int c = 0; c < 3; ++c)
            img.at(x, y, c) = 0.5f + 0.25f * std::sin(0.01f * (c + 1) * x) +
                              0.25f * std::sin(0.37f * y + 0.11f * x);
      image::write(data("maps_2k.exr"), img);
      image::MakeOptions o;
      o.swrap = o.twrap = image::Wrap::periodic;
      image::make_texture(data("maps_2k.exr"), tx, o);
    }
    return tx;
  }();
  return path;
}

const std::string& shadow_1k() {
  static const std::string path = [] {
    std::string shd = data("maps_1k.shd");
    if (!fs::exists(shd)) {
      image::DepthMap d;
      d.depth = image::Image(1024, 1024, 1);
      for (int y = 0; y < 1024; ++y)
        for (int x = 0; x < 1024; ++x)
          d.depth.at(x, y, 0) = ((x / 64 + y / 64) % 2) ? 5.0f : FLT_MAX;
      image::write_depth(data("maps_1k.z"), d);
      image::make_shadow(data("maps_1k.z"), shd, {});
    }
    return shd;
  }();
  return path;
}

// A 32×32 grid of lookups with micropolygon-sized footprints, wandering over the map.
void BM_TextureFiltered(benchmark::State& state) {
  // Baked before the timing starts: a bake inside the first iteration made the benchmark
  // settle on one (cold-cache) iteration per repetition.
  const std::string& map = texture_2k();
  image::MapSystem maps;
  const int n = 1024;
  std::vector<float> s(4 * n), t(4 * n), out(3 * n);
  const float d = 1.0f / 512;  // a footprint of 4 texels on the top level
  size_t lookups = 0;
  float offset = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) {
      float u = offset + static_cast<float>(i % 32) / 32.0f * 0.25f;
      float v = static_cast<float>(i / 32) / 32.0f * 0.25f;
      const float cs[4] = {u, u + d, u + d, u}, ct[4] = {v, v, v + d, v + d};
      for (int k = 0; k < 4; ++k) {
        s[4 * i + k] = cs[k];
        t[4 * i + k] = ct[k];
      }
    }
    maps.texture(map, 0, 3, {}, n, s.data(), t.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    offset += 0.013f;
    lookups += n;
  }
  state.counters["lookups/s"] =
      benchmark::Counter(static_cast<double>(lookups), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TextureFiltered)->Unit(benchmark::kMillisecond);

void BM_Shadow16Samples(benchmark::State& state) {
  const std::string& map = shadow_1k();  // baked before the timing starts
  image::MapSystem maps;
  const int n = 1024;
  std::vector<float> p(12 * n), out(n);
  image::LookupOptions opt;
  opt.samples = 16;
  opt.blur = 0.02f;  // about 20 texels: the 16 jittered samples are used
  size_t lookups = 0;
  float offset = 0;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) {
      float x = -0.9f + offset + 1.6f * static_cast<float>(i % 32) / 32.0f;
      float y = -0.8f + 1.6f * static_cast<float>(i / 32) / 32.0f;
      for (int k = 0; k < 4; ++k) {
        p[12 * i + 3 * k] = x;
        p[12 * i + 3 * k + 1] = y;
        p[12 * i + 3 * k + 2] = 6;
      }
    }
    maps.shadow(map, opt, n, p.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    offset = std::fmod(offset + 0.011f, 0.2f);
    lookups += n;
  }
  state.counters["lookups/s"] =
      benchmark::Counter(static_cast<double>(lookups), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Shadow16Samples)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
