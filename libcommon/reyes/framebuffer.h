// Bucket rendering: grids are routed to the buckets whose samples they may cover, each bucket is
// hidden, composited and filtered on its own (by a pool of threads), and its finished pixels are
// handed on. Results are bit-identical for any thread count: a bucket's pixels depend only on the
// grids (in arrival order) and the per-pixel sample patterns.
//
// Use: fill RenderSettings from the options; BucketRenderer r(settings); r.add_grid(...) for
// every shaded grid (raster x, y, camera z; cull by r.sample_region()); r.render(on_done);
// then write_displays(r.framebuffer(), ...) (reyes/display.h) with the OutputSettings.
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "base/default_init.h"
#include "base/diagnostics.h"
#include "math/filter.h"
#include "reyes/grid.h"
#include "reyes/hider.h"
#include "reyes/rect.h"

namespace reyes {

// How a pixel's depth is formed from the depths of its own samples (Hider "hidden"
// "depthfilter"): empty samples count as FLT_MAX for min and max and are skipped by average.
enum class DepthFilter : uint8_t { min, max, average };

// "min", "max", "average" (Hider "hidden" "depthfilter"); nullopt otherwise ("midpoint" is not
// implemented).
std::optional<DepthFilter> depth_filter_by_name(std::string_view name);

struct RenderSettings {
  int xres = 640;  // Format
  int yres = 480;
  std::array<float, 4> crop{0, 1, 0, 1};  // CropWindow xmin xmax ymin ymax (NDC, y down)
  math::PixelFilter filter;               // PixelFilter, default gaussian 2 2
  HiderSettings hider;
  DepthFilter depth_filter = DepthFilter::min;
  int bucket_width = 16;  // Option "limits" "bucketsize"
  int bucket_height = 16;
  int threads = 1;  // worker threads (values < 1 mean 1)
};

// The pixels a crop window selects: columns ceil(xres·xmin) … ceil(xres·xmax) − 1, likewise rows
// (rib.md 7.4), clamped to the frame. Empty when the window selects nothing.
PixelRect crop_rect(int xres, int yres, const std::array<float, 4>& crop);

// How many pixels beyond a pixel a filter of this width reaches: samples of pixel q contribute
// to pixel p only when |q − p| ≤ margin (samples lie strictly inside their pixel).
int filter_margin(float width);

// The filtered image of the crop region: per pixel the channels of sample_layout (colour,
// opacity, depth, padding 0, AOVs), indexed by raster pixel coordinates inside `window`.
// BucketRenderer allocates `data` without writing it: every float of a bucket's pixels is
// written when the bucket is filtered, so the frame's page faults are taken by the workers.
struct Framebuffer {
  PixelRect window;
  int channels = 0;
  std::vector<float, base::DefaultInitAllocator<float>> data;

  size_t offset(int x, int y) const {
    return (static_cast<size_t>(y - window.y0) * static_cast<size_t>(window.width()) +
            static_cast<size_t>(x - window.x0)) *
           static_cast<size_t>(channels);
  }
  float* pixel(int x, int y) { return data.data() + offset(x, y); }
  const float* pixel(int x, int y) const { return data.data() + offset(x, y); }
};

struct RenderStats {
  uint64_t grids = 0;
  uint64_t buckets = 0;
  HiderStats hider;
  // Thread seconds (summed over workers; measurements, not part of any image) spent hiding
  // (busting, sampling, compositing) and filtering.
  double hide_seconds = 0;
  double filter_seconds = 0;
  size_t peak_bucket_bytes = 0;  // the most sample storage one bucket held (BucketHider)
};

// Called once per finished bucket with the framebuffer and the pixels just completed (inside
// framebuffer.window). Calls are serialised, but come from worker threads in completion order.
using BucketDone = std::function<void(const Framebuffer&, const PixelRect&)>;

// A rectangle of buckets (inclusive column and row ranges), numbered in scan order: bucket
// (bx, by) is index by · buckets_x + bx.
struct BucketSpan {
  int bx0 = 0;
  int by0 = 0;
  int bx1 = -1;
  int by1 = -1;

  bool contains(int bx, int by) const { return bx >= bx0 && bx <= bx1 && by >= by0 && by <= by1; }
  int count() const { return bx1 < bx0 || by1 < by0 ? 0 : (bx1 - bx0 + 1) * (by1 - by0 + 1); }
};

class BucketRenderer {
 public:
  explicit BucketRenderer(const RenderSettings& settings);
  ~BucketRenderer();
  BucketRenderer(const BucketRenderer&) = delete;
  BucketRenderer& operator=(const BucketRenderer&) = delete;

  const RenderSettings& settings() const { return settings_; }
  // The output pixels (the crop region, in raster coordinates).
  const PixelRect& window() const { return framebuffer_.window; }
  // The raster pixels whose samples are rendered: the window grown by the filter's margin. Grids
  // entirely outside it can be culled by the caller.
  PixelRect sample_region() const;

  // Keeps `grid` for every bucket whose samples its bound may reach; a grid outside the sample
  // region is dropped. A grid failing ShadedGrid::check() is reported at `loc` and dropped.
  void add_grid(ShadedGrid grid, base::Diagnostics& diagnostics, const base::SourceLoc& loc);

  // Renders every bucket (each grid's memory is released once its last bucket is done; each
  // worker thread keeps one bucket's sample storage, reused bucket after bucket) and fills
  // framebuffer(). A renderer renders one frame: call it once, after the last add_grid().
  // Exceptions from on_done or from allocation stop the workers and are rethrown here.
  void render(const BucketDone& on_done = {});

  // The streaming interface (reyes/pipeline.h drives it): buckets are hidden one by one, from
  // grids the caller keeps, in any order and from any thread (distinct buckets at once).
  int buckets_x() const { return buckets_x_; }
  int buckets_y() const { return buckets_y_; }
  int bucket_count() const { return buckets_x_ * buckets_y_; }
  // How many pixels beyond its own a bucket's samples reach (the filter margin): a bucket
  // hides the samples of bucket_rect() grown by these.
  int margin_x() const { return margin_x_; }
  int margin_y() const { return margin_y_; }
  // The output pixels of bucket `bucket` (scan order).
  PixelRect bucket_rect(int bucket) const;
  // The buckets whose samples a raster bound [minx, maxx] × [miny, maxy] may reach (the same
  // rule add_grid uses); nullopt when it reaches none.
  std::optional<BucketSpan> span_of(float minx, float miny, float maxx, float maxy) const;
  // The span of a grid's finite vertices; nullopt when it reaches no bucket.
  std::optional<BucketSpan> span_of(const ShadedGrid& grid) const;
  // A hider for this renderer's settings and sample patterns (one per worker thread).
  BucketHider make_hider() const;
  // Hides `grids` (each must pass ShadedGrid::check()) on the samples of bucket `bucket`: grid
  // k gets sequence number k, so the caller's order decides ties. Afterwards hider.resolved()
  // holds the bucket's samples. Adds the hider's counters to `local`.
  void hide_bucket(int bucket, const std::vector<const ShadedGrid*>& grids, BucketHider& hider,
                   RenderStats& local) const;
  // The region a hider of bucket `bucket` covers: its pixels and the filter's margins.
  PixelRect hider_region(int bucket) const;
  // The sub-cells at the edges of every hider_region() whose samples no pixel of the bucket
  // filters (beyond the filter's reach) and whose depth no pixel takes: a hider reset with it
  // gives the bucket the same pixels with less work.
  const SampleTrim& sample_trim() const { return trim_; }
  // The last step of hide_bucket() for a hider reset to hider_region(bucket) and given the
  // bucket's grids some other way (BucketHider::add in any order, each with its sequence):
  // resolves it and adds its counters to `local`.
  void resolve_bucket(BucketHider& hider, RenderStats& local) const;
  // Filters the samples of the last hide_bucket(bucket, ...) on `hider` into the bucket's
  // framebuffer pixels (every float of each, which nothing wrote before: the framebuffer holds
  // indeterminate values until its bucket is filtered), or into a framebuffer of the bucket's
  // own (keep_framebuffer(false)). Distinct buckets may be filtered concurrently.
  void filter_bucket(int bucket, const BucketHider& hider, RenderStats& local);
  // Called at the end of every filter_bucket() with the framebuffer holding the bucket's pixels
  // (the frame's, or the bucket's own: see keep_framebuffer) and the bucket's rectangle, on
  // the filtering thread and not serialised: concurrently for distinct buckets, so it may read
  // only the pixels it is given (DisplayStream::add). Set it before rendering.
  void set_on_filtered(BucketDone on_filtered) { on_filtered_ = std::move(on_filtered); }
  // false: each bucket is filtered into a bucket-sized framebuffer of its own (window the
  // bucket's pixels), handed to on_filtered and dropped, and framebuffer() keeps its window and
  // channels but holds no pixels — for renders whose only reader of the pixels is on_filtered
  // (a streaming DisplayStream), which then never touch a frame-sized buffer. Call it before
  // rendering; true (the default) filters into framebuffer().
  void keep_framebuffer(bool keep);
  // Adds a worker's counters to stats() (not thread-safe: call after the workers are done).
  void merge_stats(const RenderStats& local);

  const Framebuffer& framebuffer() const { return framebuffer_; }
  const RenderStats& stats() const { return stats_; }

 private:
  struct WeightEntry {
    uint32_t offset;  // of the sample's resolved values from its pixel's first (in floats)
    float weight;
  };
  void build_weights();
  // Filters colour and opacity (the first 8 floats of sample_layout) of the K pixels (xs[k], y)
  // of `hider`'s region into c[k] (8 floats each) and their weight sums into wsum[k], each
  // pixel's terms added in the same order as for one pixel alone: the K sums are interleaved
  // only to overlap their additions. For renders without AOVs.
  template <int K>
  void filter_color(const BucketHider& hider, const int* xs, int y, float (*c)[8],
                    double* wsum) const;
  // Writes pixel (x, y)'s values in `fb` from its filtered colour and opacity, AOVs
  // (`aov`, null without AOVs) and weight sum, and its depth from its own samples.
  void finish_pixel(Framebuffer& fb, const BucketHider& hider, int x, int y, const float* c,
                    const float* aov, double wsum);
  void render_bucket(int bucket, RenderStats& local, BucketHider& hider);

  RenderSettings settings_;
  SamplePattern pattern_;
  int margin_x_;
  int margin_y_;
  int buckets_x_;
  int buckets_y_;
  Framebuffer framebuffer_;
  std::vector<std::unique_ptr<ShadedGrid>> grids_;
  std::vector<std::unique_ptr<std::atomic<int>>> grid_refs_;
  std::vector<std::vector<uint32_t>> bucket_grids_;
  // weights_[(pattern * offsets + offset)] lists the (sample, weight) pairs a pixel gives the
  // pixel `offset` away; offsets run over (2·margin_y+1) × (2·margin_x+1), row-major.
  std::vector<std::vector<WeightEntry>> weights_;
  std::vector<double> weight_sums_;  // the sum of each list's weights
  // Every weight is finite, so an empty sample's terms (weight · 0) are ±0 and can be left out
  // of a sum (which starts at +0 and so is never −0) without changing a bit.
  bool weights_finite_ = true;
  // Moreover every pixel's weight sum is positive and large enough for its float inverse to be
  // finite: a pixel whose whole neighbourhood is empty filters to exactly +0 in colour,
  // opacity and AOVs.
  bool empty_is_zero_ = false;
  SampleTrim trim_;  // from the weights (build_weights)
  bool keep_framebuffer_ = true;
  RenderStats stats_;
  BucketDone on_filtered_;
};

}  // namespace reyes
