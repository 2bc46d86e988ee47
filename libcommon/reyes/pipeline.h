// The Reyes pipeline of one frame, bucket by bucket (the book's section 2.3): every primitive
// waits in the first bucket (scan order) its raster bound touches; buckets come up in scan
// order, and a bucket's primitives are then bound, split (pieces are re-bucketed), diced and
// shaded, on every worker thread. The bucket being refined and the next two have hiders of
// their own, which grids are added to as they are shaded (one worker per hider at a time); a
// bucket is resolved and filtered once nothing can send it anything more, and a grid is freed
// after its last bucket. Memory therefore stays near the grids of one bucket row, not the
// whole image's.
//
// Occlusion culling: a bucket's pieces are refined in waves, nearest first. Each wave is
// tested against the farthest opaque depth, per pixel, of every grid the earlier waves (and
// earlier buckets) sent to the bucket: a piece whose bound lies behind it at every pixel its
// raster box overlaps contributes nothing there and moves on to the next bucket of its bound
// (culled when there is none) without being diced or shaded.
//
// Deterministic: a grid's shading seed and its hider sequence (which decides exact depth ties
// whatever order the grids are added in) come from its primitive's index and its split path,
// never from thread timing, and each wave is tested against a fixed set of grids; run-time
// messages and printf output are replayed in that same order after the frame. The same scene
// gives the same pixels and counts for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Imath/ImathMatrix.h>

#include "base/diagnostics.h"
#include "base/worker_threads.h"
#include "geom/geometry.h"
#include "reyes/framebuffer.h"
#include "reyes/grid.h"

namespace reyes {

// One primitive of the frame and how it is diced. The primitive must outlive the run.
struct PipelineItem {
  const geom::Primitive* primitive = nullptr;
  geom::DiceContext dice;
  base::SourceLoc loc;  // where run-time messages of its grids are reported when not their own
};

struct PipelineSettings {
  int threads = 1;                // worker threads (values < 1 mean 1)
  uint64_t seed = 0;              // the frame's seed, mixed into every grid's shading seed
  bool occlusion_culling = true;  // only valid when a fully opaque fragment defines depth
  // Threads started in advance (base/worker_threads.h); null, or too few helpers for
  // `threads`, starts the frame's own threads instead.
  base::WorkerThreads* workers = nullptr;
};

// What the pipeline did (counts are the same for any thread count).
struct PipelineStats {
  uint64_t culled = 0;  // pieces culled by their bound before dicing (geom::decide)
  uint64_t splits = 0;
  uint64_t grids = 0;  // grids diced
  uint64_t micropolygons = 0;
  uint64_t crossing_near = 0;
  uint64_t stitched_vertices = 0;    // grid boundary vertices moved onto a coarser neighbour
  uint64_t shaded_grids = 0;         // grids the shading function returned
  uint64_t shaded_points = 0;        // vertices of the grids handed to it
  uint64_t occlusion_culled = 0;     // pieces dropped unshaded: hidden in every bucket they touch
  uint64_t occlusion_forwarded = 0;  // times a hidden piece moved on to its next bucket
  uint64_t occlusion_culled_grids = 0;  // shaded grids of such pieces reaching only those buckets
  uint64_t occlusion_tests = 0;         // depth snapshots taken for the waves' tests
  uint64_t late_grids = 0;       // grids reaching only buckets already hidden (bounds too small)
  size_t peak_grid_bytes = 0;    // the most memory the live shaded grids held at once
  size_t total_grid_bytes = 0;   // the memory of every shaded grid (all alive at once = this)
  double occlusion_seconds = 0;  // thread seconds of taking the snapshots
  double refine_seconds = 0;     // thread seconds of bounding, splitting, dicing and shading
};

// Messages and printf text one grid's shading produced; replayed after the frame in grid order.
struct GridOutput {
  base::CollectingSink sink;
  std::string printed;
};

// Shades a diced grid of item `item` with `seed` and returns it projected to raster space
// (nullopt: nothing to hide). Called concurrently from worker threads; messages go to `out`.
using ShadeGrid = std::function<std::optional<ShadedGrid>(
    uint32_t item, uint64_t seed, geom::Grid&& grid, const geom::Decision& decision,
    base::Diagnostics& diagnostics, GridOutput& out)>;

// Renders `items` into `renderer` (whose framebuffer then holds the frame). `on_done` is called
// once per finished bucket (serialised, in completion order). The messages of the grids go to
// `diagnostics` and their printf text to `print`, in grid order, after the last bucket.
// Exceptions from `shade`, `on_done` or allocation stop the workers and are rethrown.
PipelineStats run_pipeline(const std::vector<PipelineItem>& items, BucketRenderer& renderer,
                           const PipelineSettings& settings, const ShadeGrid& shade,
                           const BucketDone& on_done, base::Diagnostics& diagnostics,
                           const std::function<void(std::string_view)>& print);

// The bucket span of a camera-space bound under `ctx` (its camera_to_raster, perspective and
// near plane): every bucket when the bound crosses the near plane in perspective; nullopt when
// it reaches no bucket.
std::optional<BucketSpan> bound_span(const Imath::Box3f& bound, const geom::DiceContext& ctx,
                                     const BucketRenderer& renderer);

// The first bucket of `span` (scan order of a renderer `buckets_x` wide) whose index is at
// least `from`; -1 when there is none.
int next_bucket_in(const BucketSpan& span, int buckets_x, int from);

}  // namespace reyes
