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

// bound_span, and the bound's raster box when there is one (left empty when the bound crosses
// the eye plane or projects badly).
std::optional<BucketSpan> span_and_box(const Imath::Box3f& bound, const geom::DiceContext& ctx,
                                       const BucketRenderer& renderer, Imath::Box2f* box) {
  if (box) box->makeEmpty();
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
  if (box) *box = Imath::Box2f({minx, miny}, {maxx, maxy});
  return renderer.span_of(minx, miny, maxx, maxy);
}

}  // namespace

std::optional<BucketSpan> bound_span(const Imath::Box3f& bound, const geom::DiceContext& ctx,
                                     const BucketRenderer& renderer) {
  return span_and_box(bound, ctx, renderer, nullptr);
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
  Imath::Box2f box;        // raster box of the bound (empty: unknown, never occlusion-tested)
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
  bool forwarded = false;  // from a piece that skipped buckets where it was hidden
  bool in_front = false;   // reaches the frontier bucket it was made in
};

// Fills a piece's span, raster box and depth range from its bound (p.prim->bound()).
void locate(Piece& p, const Imath::Box3f& bound, const geom::DiceContext& ctx,
            const BucketRenderer& renderer) {
  p.span = span_and_box(bound, ctx, renderer, &p.box);
  p.zmin = bound.min.z;
  p.zmax = bound.max.z;
}

bool rec_less(const GridRec* a, const GridRec* b) {
  return key_less(a->item, a->path, b->item, b->path);
}

// A grid's sequence in every hider: its (primitive, split path) order. Every grid comes from
// a planned leaf, whose path is that one index, so the order is the one key_less gives.
uint64_t sequence_of(uint32_t item, const Path& path) {
  return (static_cast<uint64_t>(item) << 32) | (path.empty() ? 0u : path.back());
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
    auto release = [](std::vector<GridRec*>& list) {
      for (GridRec* r : list) {
        if (r->refs.fetch_sub(1) == 1) delete r;
      }
    };
    for (Bucket& b : buckets_) release(b.grids);
    for (std::unique_ptr<Front>& f : fronts_) {
      for (QueuedGrid& q : f->queue) {
        if (q.rec->refs.fetch_sub(1) == 1) delete q.rec;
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
      advance();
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
  // A bucket ready to be finished: hidden from its grid list with a worker's hider, or (the
  // buckets that were the frontier) resolved from the hider its grids were added to.
  struct HideJob {
    int bucket = 0;
    std::unique_ptr<BucketHider> hider;
  };

  struct QueuedGrid {
    int wave = 0;
    GridRec* rec = nullptr;
  };

  // A bucket's hider from when it becomes the frontier until its hide is queued: one thread at
  // a time (busy) adds the grids of its queue (each holds a reference for it) as they are
  // shaded; closed once the bucket is refined (no more grids will be queued).
  struct Front {
    int bucket = 0;
    std::unique_ptr<BucketHider> hider;
    std::deque<QueuedGrid> queue;  // in wave order
    bool busy = false;
    bool closed = false;
  };

  // With the lock held: a front for `bucket`, whose queue takes over the grids routed to it so
  // far (wave 0; their references pass to the queue).
  Front* make_front(int bucket) {
    auto front = std::make_unique<Front>();
    front->bucket = bucket;
    if (spare_hiders_.empty()) {
      front->hider = std::make_unique<BucketHider>(renderer_.make_hider());
    } else {
      front->hider = std::move(spare_hiders_.back());
      spare_hiders_.pop_back();
    }
    front->hider->reset(renderer_.hider_region(bucket), renderer_.sample_trim());
    std::vector<GridRec*>& grids = buckets_[static_cast<size_t>(bucket)].grids;
    for (GridRec* r : grids) front->queue.push_back({0, r});
    grids.clear();
    fronts_.push_back(std::move(front));
    return fronts_.back().get();
  }

  // With the lock held, after the frontier bucket's refinement is complete (or at the start):
  // opens the next bucket that has pieces, queueing the hides of those without. The grids
  // routed to it before are wave 0 of its hider (see advance()). The kAhead buckets after it
  // get their fronts at once (ahead_), so that idle workers can add the grids reaching them
  // meanwhile.
  void open_next() {
    while (frontier_ < total_) {
      Bucket& b = buckets_[static_cast<size_t>(frontier_)];
      Front* front = nullptr;
      if (!ahead_.empty() && ahead_.front()->bucket == frontier_) {
        front = ahead_.front();
        ahead_.pop_front();
      }
      if (b.queue.empty()) {
        if (front) {
          front->closed = true;
        } else {
          hides_.push_back({frontier_, nullptr});
        }
        ++frontier_;
        continue;
      }
      pending_ = std::move(b.queue);
      b.queue.clear();
      b.queue.shrink_to_fit();
      cur_ = front ? front : make_front(frontier_);
      wave_ = 0;
      snapped_ = -1;
      added_since_snap_ = false;
      phase_ = Phase::refine;
      for (int later = ahead_.empty() ? frontier_ + 1 : ahead_.back()->bucket + 1;
           later <= frontier_ + kAhead && later < total_; ++later) {
        ahead_.push_back(make_front(later));
      }
      retire_fronts();
      return;
    }
    phase_ = Phase::idle;
    retire_fronts();
  }

  // With the lock held, whenever the frontier's state changed: takes the depth snapshots that
  // became due, then starts the next wave or finishes the bucket when it can.
  //
  // Waves: wave 0 is the grids routed to the bucket before it opened; wave w ≥ 1 is the
  // nearest waiting piece with every other piece that starts before it ends in depth (so none
  // can hide another), at least kMinWave and at most kMaxWave pieces, in (depth, primitive,
  // split path) order, so that nearer surfaces are hidden before farther ones are tested.
  // Snapshot S_k is the hider's farthest opaque depths after exactly the grids of waves ≤ k
  // (the hider's result does not depend on the order they were added in); wave w is tested
  // against S_(w−1), a fixed set whatever the threads did. While a wave is refined, one thread
  // at a time adds its grids as they come; workers with nothing else to do add those of the
  // buckets ahead (ahead_) and of refined buckets.
  void advance() {
    while (phase_ == Phase::refine) {
      const bool wave_closed = refining_ == 0 && ready_.empty();
      const int closed = wave_closed ? wave_ : wave_ - 1;
      // S_k is due once wave k is closed and its last grid is in the hider (drain() takes no
      // grid of a later wave before that), and only when a wave k + 1 will test against it:
      // whether the last one is taken must not depend on how soon the drain ends.
      while (snapped_ < closed && (snapped_ + 1 < wave_ || !pending_.empty()) && !cur_->busy &&
             (cur_->queue.empty() || cur_->queue.front().wave > snapped_ + 1)) {
        ++snapped_;
        if (!settings_.occlusion_culling) continue;
        std::vector<float>& slot = snapshots_[snapped_ % 2];
        if (added_since_snap_ || snapped_ == 0) {
          const auto start = Clock::now();
          cur_->hider->farthest_opaque_depths(slot);
          ++stats_.occlusion_tests;
          stats_.occlusion_seconds += std::chrono::duration<double>(Clock::now() - start).count();
        } else {
          slot = snapshots_[(snapped_ + 1) % 2];
        }
        added_since_snap_ = false;
      }
      if (!wave_closed) return;
      if (pending_.empty()) {
        // Refined: the next bucket can open while this one's last grids go into its hider.
        cur_->closed = true;
        cur_ = nullptr;
        ++frontier_;
        open_next();
        continue;
      }
      const int next = wave_ + 1;
      const int tested_against = wave_;
      if (snapped_ < tested_against) return;
      std::sort(pending_.begin(), pending_.end(), [](const Piece& a, const Piece& b) {
        if (a.zmin != b.zmin) return a.zmin < b.zmin;
        return piece_less(a, b);
      });
      constexpr size_t kMinWave = 1, kMaxWave = 64;
      const float front_end = pending_.front().zmax;
      size_t n = 0;
      while (n < pending_.size() && n < kMaxWave &&
             (n < kMinWave || pending_[n].zmin <= front_end)) {
        ++n;
      }
      for (size_t i = 0; i < n; ++i) ready_.push_back(std::move(pending_[i]));
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
      refining_ += static_cast<int>(n);
      wave_ = next;
      wave_depths_ = settings_.occlusion_culling ? &snapshots_[tested_against % 2] : nullptr;
      return;
    }
  }

  // With the lock held: queues the hides of the closed fronts whose hiders are complete.
  void retire_fronts() {
    for (auto it = fronts_.begin(); it != fronts_.end();) {
      Front& f = **it;
      if (f.closed && f.queue.empty() && !f.busy) {
        hides_.push_back({f.bucket, std::move(f.hider)});
        it = fronts_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // Whether a worker can add the frontier's queued grids now (its waves wait for them).
  bool frontier_drainable() const {
    return cur_ && !cur_->busy && !cur_->queue.empty() && cur_->queue.front().wave <= snapped_ + 1;
  }

  // A refined bucket's front with grids left to add, or one of a bucket ahead (null: none).
  Front* background_drainable(bool closed) const {
    if (closed) {
      for (const std::unique_ptr<Front>& f : fronts_) {
        if (f->closed && !f->busy && !f->queue.empty()) return f.get();
      }
    } else {
      for (Front* f : ahead_) {
        if (!f->busy && !f->queue.empty()) return f;
      }
    }
    return nullptr;
  }

  // With the lock held by `lock`: adds the first wave's grids of `front`'s queue to its hider.
  void drain(Front* front, std::unique_lock<std::mutex>& lock, RenderStats& local) {
    // A hider is the one thing only one thread can work on. One wave's grids at a time, and
    // none of the frontier's wave k + 1 before S_k is taken.
    front->busy = true;
    ++running_;
    std::vector<GridRec*> batch;
    const int wave = front->queue.front().wave;
    while (!front->queue.empty() && front->queue.front().wave == wave) {
      batch.push_back(front->queue.front().rec);
      front->queue.pop_front();
    }
    lock.unlock();
    const auto start = Clock::now();
    try {
      for (const GridRec* r : batch) front->hider->add(*r->grid, sequence_of(r->item, r->path));
    } catch (...) {
      fail();
    }
    for (GridRec* r : batch) {
      if (r->refs.fetch_sub(1) == 1) {
        live_bytes_.fetch_sub(r->bytes);
        delete r;
      }
    }
    local.hide_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    lock.lock();
    front->busy = false;
    if (front == cur_) added_since_snap_ = true;
    --running_;
    advance();
    retire_fronts();
    cv_.notify_all();
  }

  // Whether every sample that piece `p` can reach in the frontier bucket (the pixels its raster
  // box overlaps) has an opaque fragment nearer than the piece's nearest z in `depths` (a
  // snapshot of the bucket's hider over `region`, which no one writes while the wave that
  // tests against it is refined).
  static bool hidden_in(const Piece& p, const std::vector<float>& depths, const PixelRect& region) {
    if (depths.empty() || p.box.isEmpty()) return false;
    const int x0 = std::max(
        region.x0,
        static_cast<int>(std::floor(std::max(p.box.min.x, static_cast<float>(region.x0 - 1)))));
    const int y0 = std::max(
        region.y0,
        static_cast<int>(std::floor(std::max(p.box.min.y, static_cast<float>(region.y0 - 1)))));
    const int x1 = std::min(
        region.x1 - 1,
        static_cast<int>(std::floor(std::min(p.box.max.x, static_cast<float>(region.x1)))));
    const int y1 = std::min(
        region.y1 - 1,
        static_cast<int>(std::floor(std::min(p.box.max.y, static_cast<float>(region.y1)))));
    float farthest = -std::numeric_limits<float>::infinity();  // no pixel: nothing to reach
    const size_t w = static_cast<size_t>(region.width());
    for (int y = y0; y <= y1; ++y) {
      const float* row = depths.data() + static_cast<size_t>(y - region.y0) * w;
      for (int x = x0; x <= x1; ++x) farthest = std::max(farthest, row[x - region.x0]);
    }
    return p.zmin > farthest;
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
      // The frontier's hider and its waves first (every other bucket waits for them), then
      // what is behind it and what is ahead: hides queue up only so far.
      if (frontier_drainable()) {
        drain(cur_, lock, local);
        continue;
      }
      if (hides_.size() < kMaxHides && phase_ == Phase::refine && !ready_.empty()) {
        refine(lock);
        continue;
      }
      if (Front* front = background_drainable(true)) {
        drain(front, lock, local);
        continue;
      }
      if (!hides_.empty()) {
        HideJob job = std::move(hides_.front());
        hides_.pop_front();
        ++running_;
        std::vector<GridRec*> list;
        list.swap(buckets_[static_cast<size_t>(job.bucket)].grids);
        lock.unlock();
        try {
          if (job.hider) {
            finish(job.bucket, *job.hider, local);
          } else {
            hide(job.bucket, list, hider, local);
          }
        } catch (...) {
          fail();
        }
        lock.lock();
        if (job.hider) spare_hiders_.push_back(std::move(job.hider));
        --running_;
        cv_.notify_all();
        continue;
      }
      if (phase_ == Phase::refine && !ready_.empty()) {
        refine(lock);
        continue;
      }
      if (Front* front = background_drainable(false)) {
        drain(front, lock, local);
        continue;
      }
      if (phase_ == Phase::idle && running_ == 0) break;
      cv_.wait(lock);
    }
    renderer_.merge_stats(local);
    cv_.notify_all();
  }

  // With the lock held by `lock`: takes the next piece of the current wave and refines it.
  void refine(std::unique_lock<std::mutex>& lock) {
    Piece p = std::move(ready_.front());
    ready_.pop_front();
    ++running_;
    const int f = frontier_;
    const std::vector<float>* depths = wave_depths_;
    const PixelRect region = cur_->hider->region();
    lock.unlock();
    StepResult r;
    const auto start = Clock::now();
    try {
      step(std::move(p), f, depths, region, r);
    } catch (...) {
      fail();
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    lock.lock();
    --running_;
    --refining_;
    stats_.refine_seconds += seconds;
    merge(std::move(r));
    advance();
    cv_.notify_all();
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
    filter(bucket, hider, local);
  }

  // A former frontier bucket: its grids are in `hider` already.
  void finish(int bucket, BucketHider& hider, RenderStats& local) {
    renderer_.resolve_bucket(hider, local);
    filter(bucket, hider, local);
  }

  void filter(int bucket, const BucketHider& hider, RenderStats& local) {
    renderer_.filter_bucket(bucket, hider, local);
    if (on_done_) {
      std::lock_guard<std::mutex> lock(done_mutex_);
      on_done_(renderer_.framebuffer(), renderer_.bucket_rect(bucket));
    }
  }

  // One refinement step of a piece taken up in the frontier bucket `f`: occlusion test against
  // `depths` (null: none) over the bucket's hider region, then cull, split or dice and shade.
  void step(Piece p, int f, const std::vector<float>* depths, const PixelRect& region,
            StepResult& r) {
    if (p.span && depths && hidden_in(p, *depths, region)) {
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
        rec->in_front = span->contains(f % buckets_x_, f / buckets_x_);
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
      if (rec->in_front) {
        cur_->queue.push_back({wave_, rec.get()});
        ++refs;
      }
      const BucketSpan& s = rec->span;
      for (int by = s.by0; by <= s.by1; ++by) {
        for (int bx = s.bx0; bx <= s.bx1; ++bx) {
          // Buckets before the frontier are hidden already (or being hidden); the frontier's
          // hider gets the grid from its queue.
          const int b = by * buckets_x_ + bx;
          if (b <= frontier_) continue;
          if (b - frontier_ <= static_cast<int>(ahead_.size())) {
            ahead_[static_cast<size_t>(b - frontier_ - 1)]->queue.push_back({0, rec.get()});
          } else {
            buckets_[static_cast<size_t>(b)].grids.push_back(rec.get());
          }
          ++refs;
        }
      }
      stats_.total_grid_bytes += rec->bytes;
      if (refs == 0) {
        // Reaching only hidden buckets: where its piece was found hidden, or (bounds that
        // were too small) somewhere already finished.
        ++(rec->forwarded ? stats_.occlusion_culled_grids : stats_.late_grids);
        continue;
      }
      rec->refs.store(refs);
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
  enum class Phase { idle, refine };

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
  std::vector<std::unique_ptr<Front>> fronts_;  // in bucket order
  Front* cur_ = nullptr;                        // the frontier bucket's (in fronts_)
  // The fronts of buckets frontier_ + 1 … frontier_ + kAhead (in fronts_), in order.
  static constexpr int kAhead = 2;
  static constexpr size_t kMaxHides = 8;  // finished buckets waiting before refining yields
  std::deque<Front*> ahead_;
  // The frontier's waves and the snapshots of its hider's depths (occlusion culling).
  int wave_ = 0;      // the frontier's wave being refined, or the last one
  int snapped_ = -1;  // the last wave k whose snapshot S_k was taken (advance())
  bool added_since_snap_ = false;
  std::vector<float> snapshots_[2];                  // S_k in snapshots_[k % 2]
  const std::vector<float>* wave_depths_ = nullptr;  // what the current wave is tested against
  std::vector<std::unique_ptr<BucketHider>> spare_hiders_;
  std::deque<HideJob> hides_;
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
