#include "reyes/framebuffer.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace reyes {

std::optional<DepthFilter> depth_filter_by_name(std::string_view name) {
  if (name == "min") return DepthFilter::min;
  if (name == "max") return DepthFilter::max;
  if (name == "average") return DepthFilter::average;
  return std::nullopt;
}

PixelRect crop_rect(int xres, int yres, const std::array<float, 4>& crop) {
  // A hair below the exact product so that a window written in decimals (0.3 of 40 pixels is
  // 12.0000005 in float) selects the pixel the writer meant.
  auto edge = [](int res, float t) {
    const double v = std::ceil(static_cast<double>(res) * static_cast<double>(t) - 1e-4);
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(res)));
  };
  PixelRect r{edge(xres, crop[0]), edge(yres, crop[2]), edge(xres, crop[1]), edge(yres, crop[3])};
  if (r.x1 < r.x0) r.x1 = r.x0;
  if (r.y1 < r.y0) r.y1 = r.y0;
  return r;
}

namespace {

// Asks the kernel to back [p, p + bytes) with transparent huge pages where it can (Linux,
// "madvise" mode). A framebuffer at film resolution is tens of MB: faulting it in 4 KiB pages
// costs thousands of page faults, in 2 MiB pages a few dozen. Only a hint: nothing changes
// where it is not honoured.
void advise_huge_pages(void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t huge = uintptr_t{2} << 20;
  if (bytes < 2 * huge) return;
  const long page = sysconf(_SC_PAGESIZE);
  if (page <= 0) return;
  const uintptr_t mask = static_cast<uintptr_t>(page) - 1;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + mask) & ~mask;
  const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes) & ~mask;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace

int filter_margin(float width) {
  // Pixel q's samples sit at dx ∈ (q−p−0.5, q−p+0.5) from p's centre; they can fall inside the
  // window |dx| ≤ width/2 only when |q−p| < width/2 + 0.5.
  const double m = std::ceil(static_cast<double>(width) / 2 + 0.5) - 1;
  return m > 0 ? static_cast<int>(std::min(m, 64.0)) : 0;
}

BucketRenderer::BucketRenderer(const RenderSettings& settings)
    : settings_(settings),
      pattern_(settings.hider.xsamples, settings.hider.ysamples, settings.hider.jitter,
               settings.hider.seed),
      margin_x_(filter_margin(settings.filter.xwidth)),
      margin_y_(filter_margin(settings.filter.ywidth)) {
  settings_.bucket_width = std::max(1, settings_.bucket_width);
  settings_.bucket_height = std::max(1, settings_.bucket_height);
  settings_.threads = std::max(1, settings_.threads);
  framebuffer_.window = crop_rect(settings_.xres, settings_.yres, settings_.crop);
  int aov_floats = 0;
  for (const AovChannel& a : settings_.hider.aovs) aov_floats += a.size;
  framebuffer_.channels = sample_layout::aovs + aov_floats;
  const size_t floats = framebuffer_.window.width() *
                        static_cast<size_t>(framebuffer_.window.height()) *
                        static_cast<size_t>(framebuffer_.channels);
  // Not zeroed: filter_bucket writes every float of every window pixel, so the pages are first
  // touched (and cleared by the kernel) by the worker threads, bucket by bucket, instead of
  // serially here (1800 × 1200: ~70 MB, 0.1-0.2 s of the main thread before any bucket).
  framebuffer_.data.reserve(floats);
  advise_huge_pages(framebuffer_.data.data(), floats * sizeof(float));
  framebuffer_.data.resize(floats);
  const PixelRect& w = framebuffer_.window;
  buckets_x_ = (w.width() + settings_.bucket_width - 1) / settings_.bucket_width;
  buckets_y_ = (w.height() + settings_.bucket_height - 1) / settings_.bucket_height;
  bucket_grids_.resize(static_cast<size_t>(buckets_x_) * static_cast<size_t>(buckets_y_));
  build_weights();
}

BucketRenderer::~BucketRenderer() = default;

PixelRect BucketRenderer::sample_region() const {
  return framebuffer_.window.grown(margin_x_, margin_y_);
}

PixelRect BucketRenderer::bucket_rect(int bucket) const {
  const PixelRect& w = framebuffer_.window;
  const int bx = bucket % buckets_x_;
  const int by = bucket / buckets_x_;
  PixelRect r{w.x0 + bx * settings_.bucket_width, w.y0 + by * settings_.bucket_height, 0, 0};
  r.x1 = std::min(w.x1, r.x0 + settings_.bucket_width);
  r.y1 = std::min(w.y1, r.y0 + settings_.bucket_height);
  return r;
}

void BucketRenderer::build_weights() {
  const int n = pattern_.per_pixel();
  const int ox_count = 2 * margin_x_ + 1;
  const int oy_count = 2 * margin_y_ + 1;
  const int offsets = ox_count * oy_count;
  weights_.assign(static_cast<size_t>(pattern_.pattern_count()) * static_cast<size_t>(offsets), {});
  weight_sums_.assign(weights_.size(), 0.0);
  const math::PixelFilter& f = settings_.filter;
  for (int pt = 0; pt < pattern_.pattern_count(); ++pt) {
    const float* off = pattern_.offsets(pt);
    for (int oy = -margin_y_; oy <= margin_y_; ++oy) {
      for (int ox = -margin_x_; ox <= margin_x_; ++ox) {
        std::vector<WeightEntry>& list =
            weights_[static_cast<size_t>(pt) * static_cast<size_t>(offsets) +
                     static_cast<size_t>((oy + margin_y_) * ox_count + (ox + margin_x_))];
        for (int s = 0; s < n; ++s) {
          // Offset of the sample of pixel p + (ox, oy) from pixel p's centre.
          const float dx = static_cast<float>(ox) + off[2 * s] - 0.5f;
          const float dy = static_cast<float>(oy) + off[2 * s + 1] - 0.5f;
          if (!f.in_window(dx, dy)) continue;
          const float w = f(dx, dy);
          if (w != 0) {
            list.push_back(
                {static_cast<uint32_t>(s) * static_cast<uint32_t>(framebuffer_.channels), w});
          }
        }
        double sum = 0;
        for (const WeightEntry& e : list) {
          sum += e.weight;
          if (!std::isfinite(e.weight)) weights_finite_ = false;
        }
        weight_sums_[static_cast<size_t>(&list - weights_.data())] = sum;
      }
    }
  }
  // A lower bound of any pixel's weight sum: per offset, the smallest over the patterns. It is
  // a sum of a few doubles near 1, so its rounding is far below the margin asked for.
  double lowest = 0;
  for (int o = 0; o < offsets; ++o) {
    double m = INFINITY;
    for (int pt = 0; pt < pattern_.pattern_count(); ++pt) {
      m = std::min(m, weight_sums_[static_cast<size_t>(pt) * static_cast<size_t>(offsets) +
                                   static_cast<size_t>(o)]);
    }
    lowest += m;
  }
  empty_is_zero_ = weights_finite_ && lowest >= 1e-6;

  // The sub-cell columns (rows) any weight list reaches, counted from the first of the pixel
  // filtered: at least the pixel's own, whose samples give its depth. Those beyond, at each
  // edge of a bucket's margin, are trimmed from its hider.
  const int xs = pattern_.xsamples();
  const int ys = pattern_.ysamples();
  int col_lo = 0, col_hi = xs - 1, row_lo = 0, row_hi = ys - 1;
  for (int pt = 0; pt < pattern_.pattern_count(); ++pt) {
    for (int oy = -margin_y_; oy <= margin_y_; ++oy) {
      for (int ox = -margin_x_; ox <= margin_x_; ++ox) {
        const std::vector<WeightEntry>& list =
            weights_[static_cast<size_t>(pt) * static_cast<size_t>(offsets) +
                     static_cast<size_t>((oy + margin_y_) * ox_count + (ox + margin_x_))];
        for (const WeightEntry& e : list) {
          const int s = static_cast<int>(e.offset / static_cast<uint32_t>(framebuffer_.channels));
          const int col = ox * xs + s % xs;
          const int row = oy * ys + s / xs;
          col_lo = std::min(col_lo, col);
          col_hi = std::max(col_hi, col);
          row_lo = std::min(row_lo, row);
          row_hi = std::max(row_hi, row);
        }
      }
    }
  }
  trim_.left = margin_x_ * xs + col_lo;
  trim_.right = (margin_x_ + 1) * xs - 1 - col_hi;
  trim_.top = margin_y_ * ys + row_lo;
  trim_.bottom = (margin_y_ + 1) * ys - 1 - row_hi;
}

std::optional<BucketSpan> BucketRenderer::span_of(float minx, float miny, float maxx,
                                                  float maxy) const {
  if (!(minx <= maxx) || !(miny <= maxy) || buckets_x_ == 0 || buckets_y_ == 0) return std::nullopt;
  const PixelRect region = sample_region();
  // Pixels whose samples the bound may cover, then the output pixels those samples feed.
  const double qx0 = std::max<double>(std::floor(minx), region.x0);
  const double qx1 = std::min<double>(std::floor(maxx), region.x1 - 1);
  const double qy0 = std::max<double>(std::floor(miny), region.y0);
  const double qy1 = std::min<double>(std::floor(maxy), region.y1 - 1);
  if (qx0 > qx1 || qy0 > qy1) return std::nullopt;
  const PixelRect& w = framebuffer_.window;
  BucketSpan s;
  s.bx0 = std::max(0, (static_cast<int>(qx0) - margin_x_ - w.x0) / settings_.bucket_width);
  s.bx1 =
      std::min(buckets_x_ - 1, (static_cast<int>(qx1) + margin_x_ - w.x0) / settings_.bucket_width);
  s.by0 = std::max(0, (static_cast<int>(qy0) - margin_y_ - w.y0) / settings_.bucket_height);
  s.by1 = std::min(buckets_y_ - 1,
                   (static_cast<int>(qy1) + margin_y_ - w.y0) / settings_.bucket_height);
  if (s.bx0 > s.bx1 || s.by0 > s.by1) return std::nullopt;
  return s;
}

std::optional<BucketSpan> BucketRenderer::span_of(const ShadedGrid& grid) const {
  float minx = FLT_MAX, miny = FLT_MAX, maxx = -FLT_MAX, maxy = -FLT_MAX;
  for (size_t v = 0; v < grid.vertex_count(); ++v) {
    const float x = grid.p[3 * v];
    const float y = grid.p[3 * v + 1];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    minx = std::min(minx, x);
    maxx = std::max(maxx, x);
    miny = std::min(miny, y);
    maxy = std::max(maxy, y);
  }
  return span_of(minx, miny, maxx, maxy);
}

BucketHider BucketRenderer::make_hider() const {
  return BucketHider(settings_.hider, pattern_, PixelRect{});
}

void BucketRenderer::merge_stats(const RenderStats& local) {
  stats_.buckets += local.buckets;
  stats_.hider.micropolygons += local.hider.micropolygons;
  stats_.hider.culled += local.hider.culled;
  stats_.hider.sample_hits += local.hider.sample_hits;
  stats_.peak_bucket_bytes = std::max(stats_.peak_bucket_bytes, local.peak_bucket_bytes);
  stats_.hide_seconds += local.hide_seconds;
  stats_.filter_seconds += local.filter_seconds;
}

void BucketRenderer::add_grid(ShadedGrid grid, base::Diagnostics& diagnostics,
                              const base::SourceLoc& loc) {
  const std::string why = grid.check();
  if (!why.empty()) {
    std::string msg = "render: grid dropped: ";
    msg += why;
    diagnostics.error(base::ErrorCode::bug, loc, std::move(msg));
    return;
  }
  const std::optional<BucketSpan> span = span_of(grid);
  if (!span) return;
  const uint32_t id = static_cast<uint32_t>(grids_.size());
  grids_.push_back(std::make_unique<ShadedGrid>(std::move(grid)));
  grid_refs_.push_back(std::make_unique<std::atomic<int>>(span->count()));
  for (int by = span->by0; by <= span->by1; ++by) {
    for (int bx = span->bx0; bx <= span->bx1; ++bx) {
      bucket_grids_[static_cast<size_t>(by * buckets_x_ + bx)].push_back(id);
    }
  }
  ++stats_.grids;
}

void BucketRenderer::hide_bucket(int bucket, const std::vector<const ShadedGrid*>& grids,
                                 BucketHider& hider, RenderStats& local) const {
  const auto start = std::chrono::steady_clock::now();
  hider.reset(hider_region(bucket), trim_);
  for (size_t k = 0; k < grids.size(); ++k) hider.add(*grids[k], k);
  local.hide_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  resolve_bucket(hider, local);
}

PixelRect BucketRenderer::hider_region(int bucket) const {
  return bucket_rect(bucket).grown(margin_x_, margin_y_);
}

void BucketRenderer::resolve_bucket(BucketHider& hider, RenderStats& local) const {
  const auto start = std::chrono::steady_clock::now();
  hider.resolve();
  local.hide_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  local.peak_bucket_bytes = std::max(local.peak_bucket_bytes, hider.peak_bytes());
  const HiderStats& hs = hider.stats();
  local.hider.micropolygons += hs.micropolygons;
  local.hider.culled += hs.culled;
  local.hider.sample_hits += hs.sample_hits;
}

void BucketRenderer::render_bucket(int bucket, RenderStats& local, BucketHider& hider) {
  std::vector<uint32_t>& list = bucket_grids_[static_cast<size_t>(bucket)];
  std::vector<const ShadedGrid*> grids;
  grids.reserve(list.size());
  for (uint32_t id : list) grids.push_back(grids_[id].get());
  // Arrival order: the grid's index, which hide_bucket's k follows within this bucket.
  hide_bucket(bucket, grids, hider, local);
  for (uint32_t id : list) {
    if (grid_refs_[id]->fetch_sub(1) == 1) grids_[id].reset();
  }
  list.clear();
  list.shrink_to_fit();
  filter_bucket(bucket, hider, local);
}

namespace {

// Eight float lanes (GCC vector extensions; two halves without AVX): lane by lane IEEE single
// precision, the same bits as the scalar expressions. Only in local variables: no function
// takes or returns one.
using f8 = float __attribute__((vector_size(32)));

}  // namespace

template <int K>
void BucketRenderer::filter_color(const BucketHider& hider, const int* xs, int y, float (*c)[8],
                                  double* wsum) const {
  const int ox_count = 2 * margin_x_ + 1;
  const size_t offsets = static_cast<size_t>(ox_count) * static_cast<size_t>(2 * margin_y_ + 1);
  f8 sum[K];
  for (int k = 0; k < K; ++k) {
    sum[k] = f8{};
    wsum[k] = 0;
  }
  for (int oy = -margin_y_; oy <= margin_y_; ++oy) {
    for (int ox = -margin_x_; ox <= margin_x_; ++ox) {
      const WeightEntry* list[K];
      const float* samples[K];
      size_t count[K];
      size_t common = SIZE_MAX;
      for (int k = 0; k < K; ++k) {
        const int qx = xs[k] + ox;
        const int qy = y + oy;
        const size_t table = static_cast<size_t>(hider.pattern_at(qx, qy)) * offsets +
                             static_cast<size_t>((oy + margin_y_) * ox_count + (ox + margin_x_));
        wsum[k] += weight_sums_[table];
        list[k] = weights_[table].data();
        samples[k] = hider.resolved(qx, qy, 0);
        // An empty pixel's terms are ±0 (see weights_finite_).
        count[k] = weights_finite_ && !hider.touched(qx, qy) ? 0 : weights_[table].size();
        common = std::min(common, count[k]);
      }
      // c[k][ch] += weight · v[ch] for the 8 floats of each sample (depth and padding ride
      // along unused), in list order; the K pixels side by side while all have terms left.
      size_t i = 0;
      for (; i < common; ++i) {
        for (int k = 0; k < K; ++k) {
          const WeightEntry& e = list[k][i];
          f8 v;
          std::memcpy(&v, samples[k] + e.offset, sizeof v);
          sum[k] += e.weight * v;
        }
      }
      for (int k = 0; k < K; ++k) {
        for (size_t j = i; j < count[k]; ++j) {
          const WeightEntry& e = list[k][j];
          f8 v;
          std::memcpy(&v, samples[k] + e.offset, sizeof v);
          sum[k] += e.weight * v;
        }
      }
    }
  }
  for (int k = 0; k < K; ++k) std::memcpy(c[k], &sum[k], sizeof sum[k]);
}

void BucketRenderer::finish_pixel(Framebuffer& fb, const BucketHider& hider, int x, int y,
                                  const float* c, const float* aov, double wsum) {
  float* out = fb.pixel(x, y);
  const float inv = wsum != 0 ? static_cast<float>(1 / wsum) : 0.0f;
  for (int ch = 0; ch < 6; ++ch) out[ch] = c[ch] * inv;
  const int aov_channels = fb.channels - sample_layout::aovs;
  for (int ch = 0; ch < aov_channels; ++ch) out[sample_layout::aovs + ch] = aov[ch] * inv;
  // Depth comes from the pixel's own samples, never through the colour filter (5.8).
  // The pixel's samples lie stride() floats apart (BucketHider::resolved).
  const int n = pattern_.per_pixel();
  const size_t stride = static_cast<size_t>(hider.stride());
  const float* z = hider.resolved(x, y, 0) + sample_layout::depth;
  float depth = FLT_MAX;
  switch (settings_.depth_filter) {
    case DepthFilter::min:
      for (int s = 0; s < n; ++s) depth = std::min(depth, z[static_cast<size_t>(s) * stride]);
      break;
    case DepthFilter::max:
      depth = -FLT_MAX;
      for (int s = 0; s < n; ++s) depth = std::max(depth, z[static_cast<size_t>(s) * stride]);
      break;
    case DepthFilter::average: {
      double dsum = 0;
      int dcount = 0;
      for (int s = 0; s < n; ++s) {
        const float zs = z[static_cast<size_t>(s) * stride];
        if (zs != FLT_MAX) {
          dsum += zs;
          ++dcount;
        }
      }
      depth = dcount > 0 ? static_cast<float>(dsum / dcount) : FLT_MAX;
      break;
    }
  }
  out[sample_layout::depth] = depth;
  out[sample_layout::depth + 1] = 0.0f;  // the padding (the framebuffer is not zeroed)
}

void BucketRenderer::filter_bucket(int bucket, const BucketHider& hider, RenderStats& local) {
  const PixelRect core = bucket_rect(bucket);
  const int channels = framebuffer_.channels;
  // Without a kept frame, the bucket's own pixels (a few kilobytes, reused by the allocator
  // from bucket to bucket) instead of the frame's: no page of a frame-sized buffer is touched.
  Framebuffer tile;
  if (!keep_framebuffer_) {
    tile.window = core;
    tile.channels = channels;
    tile.data.resize(static_cast<size_t>(core.width()) * static_cast<size_t>(core.height()) *
                     static_cast<size_t>(channels));
  }
  Framebuffer& fb = keep_framebuffer_ ? framebuffer_ : tile;
  const auto hidden = std::chrono::steady_clock::now();
  const int ox_count = 2 * margin_x_ + 1;
  const size_t offsets = static_cast<size_t>(ox_count) * static_cast<size_t>(2 * margin_y_ + 1);
  const int aov_channels = channels - sample_layout::aovs;
  // Whether pixel (x, y)'s filter neighbourhood holds only untouched (empty) pixels.
  auto all_empty = [&](int x, int y) {
    for (int qy = y - margin_y_; qy <= y + margin_y_; ++qy) {
      for (int qx = x - margin_x_; qx <= x + margin_x_; ++qx) {
        if (hider.touched(qx, qy)) return false;
      }
    }
    return true;
  };
  const bool any = hider.any_touched();
  std::vector<float> acc(static_cast<size_t>(aov_channels));
  int pending[4];
  int npending = 0;
  float c[4][8];
  double wsum[4];
  for (int y = core.y0; y < core.y1; ++y) {
    for (int x = core.x0; x < core.x1; ++x) {
      if (empty_is_zero_ && (!any || all_empty(x, y))) {
        // What the filter computes for it: colour, opacity and AOVs +0 (see empty_is_zero_),
        // depth FLT_MAX for every depth filter (min and max of FLT_MAX, and the average of no
        // depths), padding 0.
        float* out = fb.pixel(x, y);
        std::fill(out, out + 6, 0.0f);
        out[sample_layout::depth] = FLT_MAX;
        out[sample_layout::depth + 1] = 0.0f;
        std::fill(out + sample_layout::aovs, out + channels, 0.0f);
        continue;
      }
      if (aov_channels == 0) {
        // Four pixels of the row at a time.
        pending[npending++] = x;
        if (npending == 4) {
          filter_color<4>(hider, pending, y, c, wsum);
          for (int k = 0; k < 4; ++k)
            finish_pixel(fb, hider, pending[k], y, c[k], nullptr, wsum[k]);
          npending = 0;
        }
        continue;
      }
      // With AOVs, one pixel at a time, colour and AOVs together.
      float c8[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      std::fill(acc.begin(), acc.end(), 0.0f);
      double sum = 0;
      for (int oy = -margin_y_; oy <= margin_y_; ++oy) {
        for (int ox = -margin_x_; ox <= margin_x_; ++ox) {
          const int qx = x + ox;
          const int qy = y + oy;
          const size_t table = static_cast<size_t>(hider.pattern_at(qx, qy)) * offsets +
                               static_cast<size_t>((oy + margin_y_) * ox_count + (ox + margin_x_));
          sum += weight_sums_[table];
          // An empty pixel's terms are ±0 (see weights_finite_).
          if (weights_finite_ && !hider.touched(qx, qy)) continue;
          const float* samples = hider.resolved(qx, qy, 0);
          for (const WeightEntry& e : weights_[table]) {
            const float* v = samples + e.offset;
            for (int ch = 0; ch < 8; ++ch) c8[ch] += e.weight * v[ch];
            for (int ch = 0; ch < aov_channels; ++ch) {
              acc[static_cast<size_t>(ch)] += e.weight * v[sample_layout::aovs + ch];
            }
          }
        }
      }
      finish_pixel(fb, hider, x, y, c8, acc.data(), sum);
    }
    // The row's last pixels, one by one.
    for (int k = 0; k < npending; ++k) {
      filter_color<1>(hider, pending + k, y, c, wsum);
      finish_pixel(fb, hider, pending[k], y, c[0], nullptr, wsum[0]);
    }
    npending = 0;
  }
  local.filter_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - hidden).count();
  ++local.buckets;
  if (on_filtered_) on_filtered_(fb, core);
}

void BucketRenderer::keep_framebuffer(bool keep) {
  keep_framebuffer_ = keep;
  if (keep) {
    framebuffer_.data.resize(static_cast<size_t>(framebuffer_.window.width()) *
                             static_cast<size_t>(framebuffer_.window.height()) *
                             static_cast<size_t>(framebuffer_.channels));
  } else {
    // Never written yet (filter_bucket writes it): its pages were never touched either.
    decltype(framebuffer_.data)().swap(framebuffer_.data);
  }
}

void BucketRenderer::render(const BucketDone& on_done) {
  const int total = buckets_x_ * buckets_y_;
  std::atomic<int> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  auto work = [&]() {
    RenderStats local;
    try {
      BucketHider hider = make_hider();
      for (int b = next.fetch_add(1); b < total; b = next.fetch_add(1)) {
        render_bucket(b, local, hider);
        if (on_done) {
          std::lock_guard<std::mutex> lock(mutex);
          on_done(framebuffer_, bucket_rect(b));
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next.store(total);
    }
    std::lock_guard<std::mutex> lock(mutex);
    merge_stats(local);
  };
  const int workers = std::min(settings_.threads, std::max(1, total));
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace reyes
