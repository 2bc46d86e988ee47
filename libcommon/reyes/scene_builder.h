// The renderer's handler: reads a RIB stream into the graphics state, turns geometric requests
// into primitives, and at each WorldEnd renders the world — bound, split and dice each
// primitive into grids (geom), shade them (shading::vm), project and hand them to the bucket
// renderer (reyes::BucketRenderer), then filter, expose, quantize and write the displays.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/diagnostics.h"
#include "base/worker_threads.h"
#include "image/backend.h"
#include "reyes/progress.h"
#include "rib/handler.h"
#include "state/options.h"

namespace reyes {

// Command-line settings that override the stream (render --crop, --resolution, ...).
struct RenderOverrides {
  int threads = 0;                                // 0: every core
  std::optional<std::array<float, 4>> crop;       // CropWindow xmin xmax ymin ymax
  std::optional<std::pair<int, int>> resolution;  // Format
  std::optional<int> samples;                     // PixelSamples n n
  std::string output;                             // -o: the file of the single display
  state::SearchPaths defaults;                    // what `@` means in each search path
  std::function<void(std::string_view)> print;    // shaders' printf output
  ProgressCallback progress;                      // buckets done (render --progress)
  // Helper threads the caller started (null: each frame starts its own); they must outlive
  // the render. See base/worker_threads.h for why render starts them first.
  base::WorkerThreads* workers = nullptr;
};

// What one frame cost and skipped (render --stats).
struct FrameStats {
  int frame = 0;
  uint64_t primitives = 0;              // made from requests
  uint64_t culled_primitives = 0;       // pieces culled by their bound before dicing
  uint64_t occlusion_culled = 0;        // pieces culled unshaded: hidden in every bucket they touch
  uint64_t occlusion_forwarded = 0;     // times a hidden piece skipped a bucket
  uint64_t occlusion_culled_grids = 0;  // grids of such pieces that reached only those buckets
  uint64_t occlusion_tests = 0;         // depth snapshots taken for the waves' tests
  uint64_t late_grids = 0;              // grids or pieces reaching only buckets already hidden
  size_t peak_grid_bytes = 0;           // the most memory live shaded grids held at once
  size_t total_grid_bytes = 0;          // the memory of all shaded grids together
  uint64_t splits = 0;
  uint64_t stitched_vertices = 0;  // grid boundary vertices moved to close cracks
  uint64_t grids = 0;
  uint64_t micropolygons = 0;
  uint64_t shaded_points = 0;            // vertices of the grids the shaders ran on
  uint64_t backfacing_grids = 0;         // grids dropped unshaded: every micropolygon faces away
  uint64_t backfacing_points = 0;        // their vertices
  uint64_t shading_globals_skipped = 0;  // per-point globals no shader read (not computed)
  uint64_t sample_hits = 0;
  // Thread seconds (summed over the workers, which overlap): split, dice and shade; sample,
  // composite and filter; the occlusion tests' hides. seconds_render is the pipeline's wall time.
  double seconds_dice_shade = 0;
  double seconds_hide = 0;
  double seconds_occlusion = 0;
  double seconds_render = 0;
  // After the pipeline: encoding and writing the files, plus exposure and quantize when the
  // displays were not made bucket by bucket during the render (DisplayStream).
  double seconds_output = 0;
  size_t displays_written = 0;
};

class SceneBuilder final : public rib::Handler {
 public:
  // `images` (image I/O, maps, MakeTexture; must outlive the builder) is render's lazily
  // loaded module or image::direct_backend().
  SceneBuilder(base::Diagnostics& diagnostics, RenderOverrides overrides,
               const image::Backend& images);
  ~SceneBuilder() override;

  void request(const rib::Call& call) override;
  // Call at the end of the stream: reports an unterminated world (nothing is rendered for it).
  void finish();

  const std::vector<FrameStats>& frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reyes
