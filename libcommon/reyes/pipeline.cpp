#include "reyes/pipeline.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "reyes/sampling.h"

namespace reyes {

namespace {

// bound_span, and the area of the bound's raster box inside the sample region.
std::optional<BucketSpan> span_and_area(const Imath::Box3f& bound, const geom::DiceContext& ctx,
                                        const BucketRenderer& renderer, double* area) {
  const PixelRect region = renderer.sample_region();
  *area = static_cast<double>(region.width()) * region.height();
  if (renderer.bucket_count() == 0 || bound.isEmpty()) return std::nullopt;
  const BucketSpan all{0, 0, renderer.buckets_x() - 1, renderer.buckets_y() - 1};
  // Across the eye plane a projection means nothing: any bucket may be reached.
  if (ctx.perspective && !(bound.min.z >= ctx.near)) return all;
  float minx = FLT_MAX, miny = FLT_MAX, maxx = -FLT_MAX, maxy = -FLT_MAX;
  for (int k = 0; k < 8; ++k) {
    const Imath::V4f h =
        Imath::V4f((k & 1) ? bound.max.x : bound.min.x, (k & 2) ? bound.max.y : bound.min.y,
                   (k & 4) ? bound.max.z : bound.min.z, 1.0f) *
        ctx.camera_to_raster;
    const float x = h.x / h.w;
    const float y = h.y / h.w;
    if (!std::isfinite(x) || !std::isfinite(y) || !(h.w > 0)) return all;
    minx = std::min(minx, x);
    maxx = std::max(maxx, x);
    miny = std::min(miny, y);
    maxy = std::max(maxy, y);
  }
  const double w = std::min<double>(maxx, region.x1) - std::max<double>(minx, region.x0);
  const double h = std::min<double>(maxy, region.y1) - std::max<double>(miny, region.y0);
  *area = w > 0 && h > 0 ? w * h : 0;
  return renderer.span_of(minx, miny, maxx, maxy);
}

}  // namespace

std::optional<BucketSpan> bound_span(const Imath::Box3f& bound, const geom::DiceContext& ctx,
                                     const BucketRenderer& renderer) {
  double area = 0;
  return span_and_area(bound, ctx, renderer, &area);
}

int next_bucket_in(const BucketSpan& span, int buckets_x, int from) {
  if (span.count() == 0 || buckets_x <= 0) return -1;
  const int first = span.by0 * buckets_x + span.bx0;
  if (from <= first) return first;
  const int by = from / buckets_x;
  const int bx = from % buckets_x;
  if (by > span.by1) return -1;
  if (by < span.by0) return first;
  if (bx <= span.bx0) return by * buckets_x + span.bx0;
  if (bx <= span.bx1) return from;
  return by + 1 <= span.by1 ? (by + 1) * buckets_x + span.bx0 : -1;
}

namespace {

using Clock = std::chrono::steady_clock;
using Path = std::vector<uint32_t>;  // child indices from the original primitive down

bool key_less(uint32_t item_a, const Path& a, uint32_t item_b, const Path& b) {
  if (item_a != item_b) return item_a < item_b;
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

struct Piece {
  const geom::Primitive* prim = nullptr;
  // Set once the item is planned (geom::plan_refinement): this piece is plan->leaves[leaf],
  // diced at its rates and stitched to its neighbours. The plan owns the piece.
  std::shared_ptr<const geom::RefinePlan> plan;
  uint32_t leaf = 0;
  uint32_t item = 0;
  Path path;
  std::optional<BucketSpan> span;
  float zmin = 0;
  float zmax = 0;
  double work = 0;         // estimated micropolygons: raster box area / shading rate
  bool forwarded = false;  // it (or a parent) skipped a bucket where it was hidden
};

bool piece_less(const Piece& a, const Piece& b) {
  return key_less(a.item, a.path, b.item, b.path);
}

struct GridRec {
  std::unique_ptr<ShadedGrid> grid;
  uint32_t item = 0;
  Path path;
  BucketSpan span;
  std::atomic<int> refs{0};
  size_t bytes = 0;
  // For the cheap occlusion pre-checks: every vertex fully opaque, the raster box, nearest z.
  bool opaque = false;
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float zmin = 0;
  double micropolygons = 0;
  bool forwarded = false;  // from a piece that skipped buckets where it was hidden
};

// Fills the pre-check fields of `rec` from its grid.
void describe(GridRec& rec) {
  const ShadedGrid& g = *rec.grid;
  bool opaque = true;
  for (float o : g.oi) opaque = opaque && o >= 1;
  float x0 = FLT_MAX, y0 = FLT_MAX, x1 = -FLT_MAX, y1 = -FLT_MAX, z0 = FLT_MAX;
  for (size_t v = 0; v < g.vertex_count(); ++v) {
    const float x = g.p[3 * v], y = g.p[3 * v + 1], z = g.p[3 * v + 2];
    if (!std::isfinite(x) || !std::isfinite(y)) {
      opaque = false;  // clipped at the eye: its coverage is not its box
      continue;
    }
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
    z0 = std::min(z0, z);
  }
  rec.opaque = opaque;
  rec.x0 = x0;
  rec.y0 = y0;
  rec.x1 = x1;
  rec.y1 = y1;
  rec.zmin = z0;
  rec.micropolygons = static_cast<double>(std::max(0, g.usize - 1)) * std::max(0, g.vsize - 1);
}

// Fills a piece's span, nearest z and work estimate from its bound (p.prim->bound()).
void locate(Piece& p, const Imath::Box3f& bound, const geom::DiceContext& ctx,
            const BucketRenderer& renderer) {
  double area = 0;
  p.span = span_and_area(bound, ctx, renderer, &area);
  p.zmin = bound.min.z;
  p.zmax = bound.max.z;
  p.work = area / std::max(ctx.shading_rate, 1e-6f);
}

bool rec_less(const GridRec* a, const GridRec* b) {
  return key_less(a->item, a->path, b->item, b->path);
}

size_t grid_bytes(const ShadedGrid& g) {
  size_t b = sizeof(ShadedGrid) + sizeof(GridRec) +
             (g.p.capacity() + g.ci.capacity() + g.oi.capacity()) * sizeof(float);
  for (const GridAov& a : g.aovs) b += sizeof(GridAov) + a.values.capacity() * sizeof(float);
  return b;
}

struct Output {
  uint32_t item = 0;
  Path path;
  std::unique_ptr<GridOutput> out;
};

// What one refinement step produced, merged into the shared state under the lock.
struct StepResult {
  std::vector<Piece> here;                   // pieces for the bucket being refined
  std::vector<std::pair<int, Piece>> later;  // pieces for later buckets
  std::vector<std::unique_ptr<GridRec>> grids;
  std::vector<Output> outputs;
  PipelineStats counts;
};

struct Bucket {
  std::vector<Piece> queue;     // pieces waiting for this bucket to come up
  std::vector<GridRec*> grids;  // grids reaching this bucket, in no particular order
};

class Run {
 public:
  Run(const std::vector<PipelineItem>& items, BucketRenderer& renderer,
      const PipelineSettings& settings, const ShadeGrid& shade, const BucketDone& on_done)
      : items_(items),
        renderer_(renderer),
        settings_(settings),
        shade_(shade),
        on_done_(on_done),
        total_(renderer.bucket_count()),
        buckets_x_(renderer.buckets_x()),
        buckets_(static_cast<size_t>(std::max(0, renderer.bucket_count()))) {}

  ~Run() {
    // Grids still referenced after a failure.
    for (Bucket& b : buckets_) {
      for (GridRec* r : b.grids) {
        if (r->refs.fetch_sub(1) == 1) delete r;
      }
    }
  }

  PipelineStats run(base::Diagnostics& diagnostics,
                    const std::function<void(std::string_view)>& print) {
    if (total_ == 0) return stats_;
    for (size_t i = 0; i < items_.size(); ++i) {
      Piece p;
      p.prim = items_[i].primitive;
      p.item = static_cast<uint32_t>(i);
      locate(p, p.prim->bound(), items_[i].dice, renderer_);
      const int first = p.span ? next_bucket_in(*p.span, buckets_x_, 0) : 0;
      buckets_[static_cast<size_t>(std::max(0, first))].queue.push_back(std::move(p));
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_next();
    }
    const int workers = std::max(1, settings_.threads);
    if (settings_.workers && settings_.workers->helpers() >= workers - 1) {
      settings_.workers->run(workers, [this] { work(); });
    } else {
      std::vector<std::thread> pool;
      for (int t = 1; t < workers; ++t) pool.emplace_back([this] { work(); });
      work();
      for (std::thread& t : pool) t.join();
    }
    if (failure_) std::rethrow_exception(failure_);

    std::sort(outputs_.begin(), outputs_.end(), [](const Output& a, const Output& b) {
      return key_less(a.item, a.path, b.item, b.path);
    });
    for (Output& o : outputs_) {
      for (base::Diagnostic& d : o.out->sink.messages)
        diagnostics.report(d.severity, d.code, d.loc, std::move(d.message));
      if (!o.out->printed.empty() && print) print(o.out->printed);
    }
    return stats_;
  }

 private:
  // With the lock held, after the frontier bucket's refinement is complete (or at the start):
  // queues the finished bucket's hide and opens the next bucket that has pieces.
  void open_next() {
    while (frontier_ < total_) {
      Bucket& b = buckets_[static_cast<size_t>(frontier_)];
      if (b.queue.empty()) {
        hides_.push_back(frontier_++);
        continue;
      }
      pending_ = std::move(b.queue);
      b.queue.clear();
      b.queue.shrink_to_fit();
      depth_ = std::numeric_limits<float>::infinity();
      tested_cost_ = 0;
      next_wave();
      return;
    }
    phase_ = Phase::idle;
  }

  // With the lock held, when no piece of the frontier bucket is being refined: starts its next
  // wave, or finishes the bucket when no piece is left. A wave is the nearest waiting piece
  // with every other piece that starts before it ends in depth (so none can hide another),
  // at most kMaxWave pieces, in (depth, primitive, split path) order:
  // the nearer surfaces are hidden first, so that the farther ones can be tested against them.
  void next_wave() {
    if (pending_.empty()) {
      hides_.push_back(frontier_++);
      open_next();
      return;
    }
    std::sort(pending_.begin(), pending_.end(), [](const Piece& a, const Piece& b) {
      if (a.zmin != b.zmin) return a.zmin < b.zmin;
      return piece_less(a, b);
    });
    if (settings_.occlusion_culling && worth_testing(frontier_)) {
      phase_ = Phase::prepare;
      return;
    }
    // The bucket's last test stays valid: more grids can only bring its depths nearer.
    load_wave(depth_);
  }

  void load_wave(float depth) {
    constexpr size_t kMinWave = 1, kMaxWave = 64;
    const float front_end = pending_.front().zmax;
    size_t n = 0;
    while (n < pending_.size() && n < kMaxWave && (n < kMinWave || pending_[n].zmin <= front_end)) {
      ++n;
    }
    for (size_t i = 0; i < n; ++i) ready_.push_back(std::move(pending_[i]));
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    refining_ += static_cast<int>(n);
    depth_ = depth;
    phase_ = Phase::refine;
  }

  // Whether the occlusion hide of bucket `b` could cull anything, by necessary conditions —
  // the opaque early grids' boxes must add up to the bucket's sample area (to cover it), and
  // a waiting piece must start behind the nearest of them (the farthest sample depth is at
  // least that) — and pay: the candidates' estimated micropolygons, shaded and hidden, must
  // outnumber those the test hides. With the lock held.
  bool worth_testing(int b) const {
    const Bucket& bucket = buckets_[static_cast<size_t>(b)];
    if (bucket.grids.empty()) return false;
    const PixelRect region =
        renderer_.bucket_rect(b).grown(renderer_.margin_x(), renderer_.margin_y());
    double area = 0, cost = 0;
    for (const GridRec* r : bucket.grids) cost += r->micropolygons;
    // A new test only when the grids grew by half since the last one.
    if (cost < 1.5 * tested_cost_) return false;
    for (const GridRec* r : bucket.grids) {
      if (!r->opaque) continue;
      const double w = std::min<double>(r->x1, region.x1) - std::max<double>(r->x0, region.x0);
      const double h = std::min<double>(r->y1, region.y1) - std::max<double>(r->y0, region.y0);
      if (w > 0 && h > 0) area += w * h;
    }
    if (area < static_cast<double>(region.width()) * region.height()) return false;
    // At each of 3 × 3 probe points some opaque grid's box must hold it, and the depth there
    // is at least the nearest z of those grids: the farthest depth is at least the largest.
    float nearest = -FLT_MAX;
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) {
        const float px = static_cast<float>(region.x0) + 0.5f +
                         static_cast<float>(region.width() - 1) * 0.5f * static_cast<float>(i);
        const float py = static_cast<float>(region.y0) + 0.5f +
                         static_cast<float>(region.height() - 1) * 0.5f * static_cast<float>(j);
        float here = FLT_MAX;
        for (const GridRec* r : bucket.grids) {
          if (r->opaque && px >= r->x0 && px <= r->x1 && py >= r->y0 && py <= r->y1)
            here = std::min(here, r->zmin);
        }
        if (here == FLT_MAX) return false;
        nearest = std::max(nearest, here);
      }
    }
    double gain = 0;
    for (const Piece& p : pending_) {
      // Pieces behind the last test's depth are culled without a new one.
      if (p.span && p.zmin > nearest && p.zmin <= depth_) gain += p.work;
    }
    // A culled piece saves its shading and its hiding, a test costs one hiding.
    return gain > 2 * cost;
  }

  void fail() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_) failure_ = std::current_exception();
    cv_.notify_all();
  }

  void work() {
    BucketHider hider = renderer_.make_hider();
    RenderStats local;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!failure_) {
      if (!hides_.empty()) {
        const int b = hides_.front();
        hides_.pop_front();
        ++running_;
        std::vector<GridRec*> list;
        list.swap(buckets_[static_cast<size_t>(b)].grids);
        lock.unlock();
        try {
          hide(b, list, hider, local);
        } catch (...) {
          fail();
        }
        lock.lock();
        --running_;
        cv_.notify_all();
        continue;
      }
      if (phase_ == Phase::prepare) {
        phase_ = Phase::preparing;
        ++running_;
        std::vector<GridRec*> list = buckets_[static_cast<size_t>(frontier_)].grids;
        const int b = frontier_;
        tested_cost_ = 0;
        for (const GridRec* r : list) tested_cost_ += r->micropolygons;
        lock.unlock();
        float depth = std::numeric_limits<float>::infinity();
        try {
          depth = occlusion_depth(b, list, hider);
        } catch (...) {
          fail();
        }
        lock.lock();
        --running_;
        ++stats_.occlusion_tests;
        load_wave(std::min(depth, depth_));
        cv_.notify_all();
        continue;
      }
      if (phase_ == Phase::refine && !ready_.empty()) {
        Piece p = std::move(ready_.front());
        ready_.pop_front();
        ++running_;
        const int f = frontier_;
        const float depth = depth_;
        lock.unlock();
        StepResult r;
        const auto start = Clock::now();
        try {
          step(std::move(p), f, depth, r);
        } catch (...) {
          fail();
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        lock.lock();
        --running_;
        --refining_;
        stats_.refine_seconds += seconds;
        merge(std::move(r));
        if (refining_ == 0 && ready_.empty()) next_wave();
        cv_.notify_all();
        continue;
      }
      if (phase_ == Phase::idle && running_ == 0) break;
      cv_.wait(lock);
    }
    renderer_.merge_stats(local);
    cv_.notify_all();
  }

  // Hides a bucket's early grids for the occlusion test: the farthest depth of its samples,
  // or infinity when a sample is not covered by an opaque surface.
  float occlusion_depth(int bucket, std::vector<GridRec*> list, BucketHider& hider) {
    const auto start = Clock::now();
    std::sort(list.begin(), list.end(), rec_less);
    std::vector<const ShadedGrid*> grids;
    grids.reserve(list.size());
    for (const GridRec* r : list) grids.push_back(r->grid.get());
    RenderStats scratch;
    renderer_.hide_bucket(bucket, grids, hider, scratch);
    const PixelRect& region = hider.region();
    const int n = renderer_.settings().hider.xsamples * renderer_.settings().hider.ysamples;
    float farthest = -FLT_MAX;
    for (int y = region.y0; y < region.y1; ++y) {
      for (int x = region.x0; x < region.x1; ++x) {
        for (int s = 0; s < n; ++s) {
          const float z = hider.resolved(x, y, s)[sample_layout::depth];
          if (!(z < FLT_MAX)) {
            farthest = std::numeric_limits<float>::infinity();
            break;
          }
          farthest = std::max(farthest, z);
        }
        if (std::isinf(farthest)) break;
      }
      if (std::isinf(farthest)) break;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.occlusion_seconds += seconds;
    return farthest;
  }

  void hide(int bucket, std::vector<GridRec*>& list, BucketHider& hider, RenderStats& local) {
    std::sort(list.begin(), list.end(), rec_less);
    std::vector<const ShadedGrid*> grids;
    grids.reserve(list.size());
    for (const GridRec* r : list) grids.push_back(r->grid.get());
    renderer_.hide_bucket(bucket, grids, hider, local);
    for (GridRec* r : list) {
      if (r->refs.fetch_sub(1) == 1) {
        live_bytes_.fetch_sub(r->bytes);
        delete r;
      }
    }
    list.clear();
    renderer_.filter_bucket(bucket, hider, local);
    if (on_done_) {
      std::lock_guard<std::mutex> lock(done_mutex_);
      on_done_(renderer_.framebuffer(), renderer_.bucket_rect(bucket));
    }
  }

  // One refinement step of a piece taken up in bucket `f`: occlusion test, then cull, split or
  // dice and shade.
  void step(Piece p, int f, float depth, StepResult& r) {
    if (p.span && p.zmin > depth) {
      // Behind every sample of this bucket: try the next bucket it touches.
      const int next = next_bucket_in(*p.span, buckets_x_, f + 1);
      if (next < 0) {
        ++r.counts.occlusion_culled;
      } else {
        ++r.counts.occlusion_forwarded;
        p.forwarded = true;
        r.later.emplace_back(next, std::move(p));
      }
      return;
    }
    const PipelineItem& item = items_[p.item];
    if (!p.plan) {
      // The whole primitive is split up front (no dicing: cheap), so that every piece's rates
      // are known before any is diced and T-junctions between pieces can be stitched.
      geom::RefineStats rs;
      auto plan =
          std::make_shared<geom::RefinePlan>(geom::plan_refinement(*p.prim, item.dice, &rs));
      r.counts.culled += rs.culled;
      r.counts.splits += rs.splits;
      for (size_t k = 0; k < plan->leaves.size(); ++k) {
        Piece c;
        c.prim = plan->leaves[k].prim;
        c.plan = plan;
        c.leaf = static_cast<uint32_t>(k);
        c.item = p.item;
        c.path = p.path;
        c.path.push_back(static_cast<uint32_t>(k));
        locate(c, plan->leaves[k].bound, item.dice, renderer_);  // the plan's bound() of it
        c.forwarded = p.forwarded;
        const int next = c.span ? next_bucket_in(*c.span, buckets_x_, f) : f;
        if (next == f) {
          r.here.push_back(std::move(c));
        } else if (next > f) {
          r.later.emplace_back(next, std::move(c));
        } else if (c.forwarded) {
          ++r.counts.occlusion_culled;  // only in buckets where its parent was hidden
        } else {
          ++r.counts.late_grids;
        }
      }
      return;
    }
    const geom::Decision d = p.plan->leaves[p.leaf].decision;
    // A planned leaf is always diced (plan_refinement culled and split already).
    ++r.counts.grids;
    r.counts.micropolygons += static_cast<uint64_t>(d.nu) * static_cast<uint64_t>(d.nv);
    if (d.crosses_near) ++r.counts.crossing_near;
    uint64_t seed = hash_mix(settings_.seed, p.item);
    for (uint32_t k : p.path) seed = hash_mix(seed, k);
    auto out = std::make_unique<GridOutput>();
    base::Diagnostics diag(out->sink);
    geom::Grid diced = p.prim->dice(d.nu, d.nv);
    r.counts.stitched_vertices += p.plan->stitch(p.leaf, diced);
    r.counts.shaded_points += diced.size();
    std::optional<ShadedGrid> g = shade_(p.item, seed, std::move(diced), d, diag, *out);
    if (g) {
      ++r.counts.shaded_grids;
      const std::string why = g->check();
      if (!why.empty()) {
        std::string msg = "render: grid dropped: ";
        msg += why;
        diag.error(base::ErrorCode::bug, item.loc, std::move(msg));
      } else if (std::optional<BucketSpan> span = renderer_.span_of(*g)) {
        auto rec = std::make_unique<GridRec>();
        rec->bytes = grid_bytes(*g);
        rec->grid = std::make_unique<ShadedGrid>(std::move(*g));
        rec->item = p.item;
        rec->path = p.path;
        rec->span = *span;
        rec->forwarded = p.forwarded;
        describe(*rec);
        r.grids.push_back(std::move(rec));
      }
    }
    if (!out->sink.messages.empty() || !out->printed.empty())
      r.outputs.push_back(Output{p.item, std::move(p.path), std::move(out)});
  }

  // With the lock held: hands a step's results to the buckets.
  void merge(StepResult&& r) {
    for (Piece& p : r.here) pending_.push_back(std::move(p));
    for (auto& [b, p] : r.later) buckets_[static_cast<size_t>(b)].queue.push_back(std::move(p));
    for (std::unique_ptr<GridRec>& rec : r.grids) {
      int refs = 0;
      const BucketSpan& s = rec->span;
      for (int by = s.by0; by <= s.by1; ++by) {
        for (int bx = s.bx0; bx <= s.bx1; ++bx) {
          // Buckets before the frontier are hidden already (or being hidden).
          const int b = by * buckets_x_ + bx;
          if (b < frontier_) continue;
          buckets_[static_cast<size_t>(b)].grids.push_back(rec.get());
          ++refs;
        }
      }
      if (refs == 0) {
        // Reaching only hidden buckets: where its piece was found hidden, or (bounds that
        // were too small) somewhere already finished.
        ++(rec->forwarded ? stats_.occlusion_culled_grids : stats_.late_grids);
        continue;
      }
      rec->refs.store(refs);
      stats_.total_grid_bytes += rec->bytes;
      const size_t live = live_bytes_.fetch_add(rec->bytes) + rec->bytes;
      stats_.peak_grid_bytes = std::max(stats_.peak_grid_bytes, live);
      rec.release();
    }
    for (Output& o : r.outputs) outputs_.push_back(std::move(o));
    const PipelineStats& c = r.counts;
    stats_.culled += c.culled;
    stats_.splits += c.splits;
    stats_.grids += c.grids;
    stats_.micropolygons += c.micropolygons;
    stats_.crossing_near += c.crossing_near;
    stats_.shaded_grids += c.shaded_grids;
    stats_.shaded_points += c.shaded_points;
    stats_.occlusion_culled += c.occlusion_culled;
    stats_.occlusion_forwarded += c.occlusion_forwarded;
    stats_.late_grids += c.late_grids;
    stats_.stitched_vertices += c.stitched_vertices;
  }

 private:
  enum class Phase { idle, prepare, preparing, refine };

  const std::vector<PipelineItem>& items_;
  BucketRenderer& renderer_;
  const PipelineSettings& settings_;
  const ShadeGrid& shade_;
  const BucketDone& on_done_;
  const int total_;
  const int buckets_x_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::mutex done_mutex_;
  std::vector<Bucket> buckets_;
  int frontier_ = 0;
  Phase phase_ = Phase::idle;
  std::vector<Piece> pending_;  // pieces of the frontier bucket for later waves
  std::deque<Piece> ready_;     // the current wave's pieces not yet taken
  int refining_ = 0;            // pieces of the current wave queued or being refined
  int running_ = 0;             // tasks being run
  float depth_ = std::numeric_limits<float>::infinity();  // the frontier's occlusion depth
  double tested_cost_ = 0;  // micropolygons its last occlusion test hid
  std::deque<int> hides_;
  std::atomic<size_t> live_bytes_{0};
  std::vector<Output> outputs_;
  PipelineStats stats_;
  std::exception_ptr failure_;
};

}  // namespace

PipelineStats run_pipeline(const std::vector<PipelineItem>& items, BucketRenderer& renderer,
                           const PipelineSettings& settings, const ShadeGrid& shade,
                           const BucketDone& on_done, base::Diagnostics& diagnostics,
                           const std::function<void(std::string_view)>& print) {
  Run run(items, renderer, settings, shade, on_done);
  return run.run(diagnostics, print);
}

}  // namespace reyes
