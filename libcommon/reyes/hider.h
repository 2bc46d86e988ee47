// The hidden-surface stage of one bucket: micropolygons are busted from shaded grids, tested
// against the bucket's sub-pixel samples, kept as visible points per sample and composited front
// to back by depth and opacity (shading.md 5.6, 5.8).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "reyes/grid.h"
#include "reyes/rect.h"
#include "reyes/sampling.h"

namespace reyes {

// An output variable the render produces: matched by name against each grid's GridAov (grids
// without it, or with a different size, contribute 0). `composite` channels are blended front to
// back like colour, the value weighted by the mean of the fragment's opacity (AOV values are not
// premultiplied) and cut by mattes; the others take the value of the nearest non-matte fragment.
struct AovChannel {
  std::string name;
  int size = 1;
  bool composite = true;
};

struct HiderSettings {
  int xsamples = 2;  // PixelSamples
  int ysamples = 2;
  bool jitter = true;  // Hider "hidden" "jitter"
  uint64_t seed = 0;   // frame seed for the jitter patterns
  // Option "limits" "zthreshold": a fragment defines depth only when its opacity reaches this
  // in every channel (values above 1 act as 1: an opaque fragment always does).
  std::array<float, 3> zthreshold{1, 1, 1};
  // Clipping: samples whose interpolated z lies outside [near, far] (or is infinite, whatever
  // far is) are discarded.
  float near_clip = 1e-10f;
  float far_clip = 1e38f;
  // Projection "perspective": depth is interpolated as 1/z across a micropolygon (exact for
  // planar ones); orthographic interpolates z itself. Colours interpolate affinely either way.
  bool perspective = false;
  std::vector<AovChannel> aovs;
  // false sends every micropolygon through the general two-triangle test and every visible
  // sample through the general store: the reference the fast paths (4-wide test of convex
  // quads, direct records for opaque constant ones) must match bit for bit. For tests.
  bool fast_paths = true;
};

// Counters a bucket adds to the render statistics.
struct HiderStats {
  uint64_t micropolygons = 0;  // busted, not culled, with a sample of the region the trim
                               // leaves in their bound
  uint64_t culled = 0;         // dropped by FaceCull, non-finite or zero-area (among those whose
                               // bound reaches those samples)
  uint64_t sample_hits = 0;    // samples (of those) found inside a micropolygon
};

// Layout of a resolved sample: colour, opacity, depth, then the AOV floats in settings order.
namespace sample_layout {
constexpr int color = 0;    // 3 floats, premultiplied
constexpr int opacity = 3;  // 3 floats
constexpr int depth = 6;    // camera z of the nearest fragment reaching zthreshold, or FLT_MAX
// Float 7 is unused: it pads the filtered block to 8 floats (vectorised filtering).
constexpr int aovs = 8;
}  // namespace sample_layout

// The sub-cell columns and rows at each edge of a hider's region whose samples no output
// depends on (the part of the filter margin beyond the filter's reach): they are never hidden.
// All zero: every sample of the region is.
struct SampleTrim {
  int left = 0;
  int right = 0;
  int top = 0;
  int bottom = 0;
};

class BucketHider {
 public:
  // Stores the samples of every pixel in `region` (raster pixels, may extend beyond the frame).
  BucketHider(const HiderSettings& settings, const SamplePattern& pattern, PixelRect region);

  // Starts over on `region`, keeping the allocated storage (one hider serves many buckets).
  // The sample storage is laid out by the first add() after it, so a region no grid is added
  // to costs almost nothing: resolve() then finds every pixel untouched. Samples in the
  // sub-cells `trim` cuts off are left empty whatever is added (and never make a pixel
  // touched); the others get exactly what an untrimmed hider gives them.
  void reset(PixelRect region, SampleTrim trim = {});

  // Busts `grid` into micropolygons and records the fragments it leaves on the region's
  // samples. `sequence` orders fragments at equal depth, the lower first (an opaque fragment
  // level with another keeps the sample when its sequence is lower): results depend only on
  // the grids and their sequence numbers, never on the order of the calls, so a bucket's grids
  // can be added as they come. Within one grid, the earlier micropolygon wins a tie. A sample on an
  // edge shared by two micropolygons (or by the two triangles of one) belongs to exactly one of
  // them (the fill rule); a micropolygon covers a sample at most once, bow-ties included. The grid
  // must pass ShadedGrid::check().
  void add(const ShadedGrid& grid, uint64_t sequence);

  // Composites every sample's fragments front to back; afterwards resolved() and touched()
  // are valid.
  void resolve();

  const PixelRect& region() const { return region_; }
  int stride() const { return stride_; }
  // Whether any fragment (opaque or not, visible or later hidden) was recorded on a sample of
  // pixel (x, y) in region(). Every sample of an untouched pixel is empty: colour and opacity
  // 0, depth FLT_MAX, AOVs 0.
  bool touched(int x, int y) const { return touched_[pixel_index(x, y)] != 0; }
  // Whether touched() holds for some pixel of region().
  bool any_touched() const { return any_touched_; }
  // The resolved values (layout in sample_layout) of sample s of pixel (x, y) in region(). For
  // an untouched pixel, `stride()` floats of the empty value (the same storage for every
  // untouched pixel, consecutive samples `stride()` apart as for a touched one).
  const float* resolved(int x, int y, int s) const {
    const size_t p = pixel_index(x, y);
    if (touched_[p] == 0)
      return empty_.data() + static_cast<size_t>(s) * static_cast<size_t>(stride_);
    return resolved_.data() + (p * static_cast<size_t>(per_pixel_) + static_cast<size_t>(s)) *
                                  static_cast<size_t>(stride_);
  }
  // The jitter pattern of pixel (x, y) in region() (SamplePattern::pattern_of, cached once the
  // storage is laid out).
  int pattern_at(int x, int y) const {
    return prepared_ ? pixel_pattern_[pixel_index(x, y)] : pattern_.pattern_of(x, y);
  }
  // Per pixel of region() (row-major), the farthest of its samples' nearest opaque depths
  // (+inf when some sample has no opaque fragment yet; samples the trim cuts off do not count,
  // and a pixel left with none gets −inf once a grid was added): whatever is added later and
  // lies behind it at every sample of a pixel the trim leaves is hidden there.
  void farthest_opaque_depths(std::vector<float>& out) const;
  const HiderStats& stats() const { return stats_; }
  // The memory the sample and fragment storage held for this region (measured at resolve()).
  size_t peak_bytes() const { return peak_bytes_; }

 private:
  struct Fragment {
    uint32_t sample;  // internal index (sub-cell raster order, see sample_x_)
    float z;
    uint64_t sequence;
    uint32_t micropolygon;
    float c[3];
    float o[3];
    bool matte;
    uint32_t aov_offset;  // into fragment_aovs_
  };

  size_t pixel_index(int x, int y) const {
    return static_cast<size_t>(y - region_.y0) * static_cast<size_t>(region_.width()) +
           static_cast<size_t>(x - region_.x0);
  }
  // The sequence of internal sample k's nearest opaque fragment (depth_[k] finite).
  uint64_t opaque_sequence(size_t k) const {
    const uint32_t w = opaque_winner_[k];
    return w == kInResolved ? depth_sequence_[k] : record_sequence_[w];
  }
  // Lays out the sample storage of region_ (the work reset() defers to the first add()).
  void prepare();
  // Sets touched_ from depth_ and the fragments (after the fragments are sorted).
  void mark_touched();
  // Per pixel of the region (row-major, into `out`): `op` folded over the depths in depth_ of
  // its samples the trim leaves, starting from `none` (what a pixel with none of them gets).
  // The storage must be laid out.
  template <typename Op>
  void fold_pixel_depths(float none, Op op, std::vector<float>& out) const;
  template <bool Smooth, bool Aovs>
  void add_grid(const ShadedGrid& grid, uint64_t sequence);
  // Records a visible fragment of internal sample `sample`, whose resolved values start at
  // resolved_[out].
  template <bool Aovs>
  void store(uint32_t sample, size_t out, float z, uint64_t sequence, uint32_t micropolygon,
             const float* c, const float* o, bool matte, const float* aov);

  const HiderSettings& settings_;
  const SamplePattern& pattern_;
  PixelRect region_;
  SampleTrim trim_;
  int per_pixel_;
  int aov_floats_;
  int stride_;
  float far_clip_;  // settings_.far_clip, at most FLT_MAX (depth_ uses +inf for "empty")
  // While hiding, samples are numbered in sub-cell raster order: sample (si, sj) of pixel
  // (x, y) is row (y − y0)·ysamples + sj, column (x − x0)·xsamples + si of a
  // sub_w_ × sub_h_ array, so that the samples a micropolygon's bound reaches are a rectangle.
  int sub_w_ = 0;
  int sub_h_ = 0;
  // The sub-cell columns [kx_lo_, kx_hi_] and rows [ky_lo_, ky_hi_] left by the trim, and the
  // least and greatest x (y) of their samples (set by prepare()).
  int kx_lo_ = 0;
  int kx_hi_ = -1;
  int ky_lo_ = 0;
  int ky_hi_ = -1;
  float window_x0_ = 0;
  float window_x1_ = 0;
  float window_y0_ = 0;
  float window_y1_ = 0;
  // Raster positions of the samples (padded by a vector's width for 4-wide loads).
  std::vector<float> sample_x_;
  std::vector<float> sample_y_;
  // col_hi_[kx]: the largest x of the samples in columns 0 … kx; col_lo_[kx]: the smallest x in
  // columns kx … end; row_hi_, row_lo_ likewise for y by rows. A sample at x ≥ minx lies in a
  // column with col_hi_ ≥ minx, one at x ≤ maxx in a column with col_lo_ ≤ maxx. Each holds
  // one more entry at either end, −inf before column (row) 0 and +inf after the last.
  std::vector<float> col_lo_;
  std::vector<float> col_hi_;
  std::vector<float> row_lo_;
  std::vector<float> row_hi_;
  // Every pattern's sample offsets, x and y apart (pattern-major, then sample).
  std::vector<float> pattern_x_;
  std::vector<float> pattern_y_;
  // Per pattern, the least and greatest x offset of each sub-cell column (pattern-major, then
  // column) and y offset of each row.
  std::vector<float> pattern_col_lo_;
  std::vector<float> pattern_col_hi_;
  std::vector<float> pattern_row_lo_;
  std::vector<float> pattern_row_hi_;
  // The depth of each sample's nearest opaque fragment (+inf: none), and that fragment's
  // sequence where store() wrote it (valid where the depth is finite and opaque_winner_ is
  // kInResolved; see opaque_sequence()).
  std::vector<float> depth_;
  std::vector<uint64_t> depth_sequence_;
  // resolved_ doubles as the opaque storage: an opaque fragment's final resolved values
  // ({c, 1, 1, 1, z} or, for a matte, {0, 0, 0, 0, 0, 0, z}) are known at once, so resolve()
  // composites only the samples with partly transparent fragments. store() writes them there;
  // add_grid's fast path, for a constant-coloured opaque micropolygon, appends its values once
  // to opaque_records_ (8 floats, depth 0; the first records_used_ floats are in use) and
  // gives each sample it wins the record's index in opaque_winner_ (kInResolved: the values
  // are in resolved_), and resolve() copies them in. record_sequence_[i] is record i's
  // sequence: the fast path writes it once per micropolygon, not once per sample it wins.
  // Both are valid where depth_ is finite. The resolved offset of internal sample (kx, ky) is
  // row_out_[ky] + col_out_[kx] (in floats).
  static constexpr uint32_t kInResolved = UINT32_MAX;
  std::vector<uint32_t> opaque_winner_;
  std::vector<float> opaque_records_;
  std::vector<uint64_t> record_sequence_;
  size_t records_used_ = 0;
  std::vector<size_t> row_out_;
  std::vector<size_t> col_out_;
  bool opaque_sets_depth_ = true;  // an opaque fragment reaches zthreshold
  std::vector<Fragment> fragments_;
  std::vector<float> fragment_aovs_;
  std::vector<float> resolved_;
  std::vector<int> pixel_pattern_;
  bool prepared_ = false;  // the storage is laid out for region_ (see reset())
  // Per pixel of the region (row-major): 1 when touched() (set by resolve()).
  std::vector<uint8_t> touched_;
  bool any_touched_ = false;
  // One pixel's samples of the empty value (resolved() of an untouched pixel).
  std::vector<float> empty_;
  // Per-add() scratch, kept to avoid allocations: per-vertex depth (1/z under perspective) and
  // side codes against the region, the AOV sources and one fragment's AOV values.
  std::vector<float> vertex_z_;
  std::vector<uint8_t> vertex_code_;
  std::vector<uint8_t> edge_code_;  // per-add(): codes shared by each column, then each row
  std::vector<const GridAov*> aov_sources_;
  std::vector<float> aov_value_;
  std::vector<int> nearest_set_;
  std::vector<float> nearest_;  // mark_touched()'s per-pixel nearest opaque depths
  HiderStats stats_;
  size_t peak_bytes_ = 0;
};

}  // namespace reyes
