#include "reyes/hider.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace reyes {

namespace {

struct Vec2 {
  float x;
  float y;
};

// The line through two points as ea·x + eb·y + ec, the coefficients computed with the
// endpoints in a canonical order (lexicographically smaller first): the same bits whichever
// way round the points come, so that the edges of neighbouring triangles are exact negatives.
struct Line {
  float a = 0;
  float b = 0;
  float c = 0;
  bool swapped = false;  // the points were given greater first
  float at(float x, float y) const { return a * x + b * y + c; }
};

[[gnu::always_inline]] inline Line make_line(const Vec2& p, const Vec2& q) {
  const bool swap = q.x < p.x || (q.x == p.x && q.y < p.y);
  const Vec2& lo = swap ? q : p;
  const Vec2& hi = swap ? p : q;
  Line l;
  l.a = lo.y - hi.y;
  l.b = hi.x - lo.x;
  l.c = -(l.a * lo.x + l.b * lo.y);
  l.swapped = swap;
  return l;
}

// One edge of a triangle as e(x, y) = a·x + b·y + c, positive inside: a line's coefficients
// times ±1, which is exact, so two triangles sharing an edge evaluate exactly opposite values
// and no sample on a shared edge is counted twice or lost.
struct Edge {
  float a = 0;
  float b = 0;
  float c = 0;
  bool owns_ties = false;  // whether samples with e == 0 belong to this triangle
  float at(float x, float y) const { return a * x + b * y + c; }
  bool inside(float e) const { return e > 0 || (e == 0 && owns_ties); }
};

// The edge p → q of a triangle of orientation `orient` (±1), on `line` made from (p, q), or
// from (q, p) when `reversed`.
[[gnu::always_inline]] inline Edge directed(const Line& line, bool reversed, const Vec2& p,
                                            const Vec2& q, float orient) {
  const float sign = line.swapped != reversed ? -orient : orient;
  Edge e;
  e.a = sign * line.a;
  e.b = sign * line.b;
  e.c = sign * line.c;
  // The fill rule: of the two triangles sharing an edge, which run along it in opposite
  // directions once both are oriented positively, the one going down (or right) owns it.
  const float dx = (q.x - p.x) * orient;
  const float dy = (q.y - p.y) * orient;
  e.owns_ties = dy > 0 || (dy == 0 && dx > 0);
  return e;
}

// A triangle of a micropolygon: t1 = corners (0, 1, 2), t2 = corners (0, 2, 3) of the quad
// (i,j), (i+1,j), (i+1,j+1), (i,j+1), split along the 0–2 diagonal.
struct Triangle {
  Edge e[3];  // e[k] is the edge opposite corner k
  float z[3];
  float inv_area = 0;
  bool valid = false;
};

// `area` is the signed area (twice) of corners c0, c1, c2; l[k] the line of edge k (opposite
// corner k), made from its endpoints reversed when r[k].
[[gnu::always_inline]] inline Triangle make_triangle(const Vec2& c0, const Vec2& c1, const Vec2& c2,
                                                     float area, const Line* const (&l)[3],
                                                     const bool (&r)[3], float z0, float z1,
                                                     float z2) {
  Triangle t;
  if (!(area != 0) || !std::isfinite(area)) return t;  // degenerate (or NaN)
  const float orient = area > 0 ? 1.0f : -1.0f;
  t.e[0] = directed(*l[0], r[0], c1, c2, orient);
  t.e[1] = directed(*l[1], r[1], c2, c0, orient);
  t.e[2] = directed(*l[2], r[2], c0, c1, orient);
  t.z[0] = z0;
  t.z[1] = z1;
  t.z[2] = z2;
  t.inv_area = 1 / std::fabs(area);
  t.valid = true;
  return t;
}

// True when (x, y) is inside t; then the barycentric weights w0, w1 of corners 0 and 1 are set
// and the depth is interpolated.
inline bool hit(const Triangle& t, float x, float y, float& z, float& w0, float& w1) {
  if (!t.valid) return false;
  const float e2 = t.e[2].at(x, y);
  if (!t.e[2].inside(e2)) return false;
  const float e0 = t.e[0].at(x, y);
  if (!t.e[0].inside(e0)) return false;
  const float e1 = t.e[1].at(x, y);
  if (!t.e[1].inside(e1)) return false;
  w0 = e0 * t.inv_area;
  w1 = e1 * t.inv_area;
  z = w0 * t.z[0] + w1 * t.z[1] + (1 - w0 - w1) * t.z[2];
  return true;
}

// floor() for values well inside the int range, without a library call.
int floor_int(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

// NaN → 0.
float clamp01(float x) {
  return std::min(1.0f, std::max(0.0f, x));  // max(0, NaN) is 0
}

// Side codes of a vertex against the region: a micropolygon whose four vertices share a bit
// lies wholly on that side and reaches none of its samples (which lie inside their pixels).
constexpr uint8_t left_of = 1;
constexpr uint8_t right_of = 2;
constexpr uint8_t above = 4;
constexpr uint8_t below = 8;
constexpr uint8_t sides = 15;
constexpr uint8_t not_finite = 16;  // x, y or z is infinite or NaN

// The number of bits set in a 4-bit mask (a table in one constant: no popcount instruction on
// baseline x86-64).
[[maybe_unused]] inline unsigned popcount4(unsigned bits) {
  return static_cast<unsigned>((0x4332322132212110ULL >> (4 * bits)) & 0xF);
}

// Four lanes of floats / lane masks (GCC vector extensions: SSE on x86-64, NEON on ARM). The
// arithmetic is IEEE single precision lane by lane, bit-identical to the scalar code.
using f4 = float __attribute__((vector_size(16)));
using i4 = int32_t __attribute__((vector_size(16)));

inline f4 load4(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, f4 v) {
  std::memcpy(p, &v, sizeof v);
}
inline f4 splat(float x) {
  return f4{x, x, x, x};
}
// Writes at r what resolve() makes of an opaque fragment alone (sample_layout: colour,
// opacity, depth, padding): {c, 1, 1, 1, z, 0}, or for a matte, which cuts a hole,
// {0, 0, 0, 0, 0, 0, z, 0}. Two vector stores: built in a float array, the record went through
// the stack in scalar stores and the copy's loads waited on a failed store forwarding.
inline void store_opaque_record(float* r, const float* c, bool matte, float z) {
  static_assert(sample_layout::color == 0 && sample_layout::opacity == 3 &&
                sample_layout::depth == 6 && sample_layout::aovs == 8);
  const float a = matte ? 0.0f : 1.0f;
  store4(r, matte ? f4{0, 0, 0, 0} : f4{c[0], c[1], c[2], 1});
  store4(r + 4, f4{a, a, z, 0});
}
// Bit l set when lane l of m is set.
[[maybe_unused]] inline unsigned mask_bits(i4 m) {
#if defined(__SSE2__)
  return static_cast<unsigned>(__builtin_ia32_movmskps(reinterpret_cast<f4>(m)));
#else
  unsigned bits = 0;
  for (int l = 0; l < 4; ++l) bits |= (m[l] != 0 ? 1u : 0u) << l;
  return bits;
#endif
}

// Eight lanes whatever the instruction set (two halves without AVX), for the five edges of a
// micropolygon side by side. Only in local variables: no function takes or returns one.
using f8 = float __attribute__((vector_size(32)));
using i8 = int32_t __attribute__((vector_size(32)));

// lanes_of[bits]: lane l set when bit l of `bits` is.
[[maybe_unused]] constexpr i4 lanes_of[16] = {
    {0, 0, 0, 0},   {-1, 0, 0, 0},   {0, -1, 0, 0},   {-1, -1, 0, 0},
    {0, 0, -1, 0},  {-1, 0, -1, 0},  {0, -1, -1, 0},  {-1, -1, -1, 0},
    {0, 0, 0, -1},  {-1, 0, 0, -1},  {0, -1, 0, -1},  {-1, -1, 0, -1},
    {0, 0, -1, -1}, {-1, 0, -1, -1}, {0, -1, -1, -1}, {-1, -1, -1, -1}};

// lanes_below[n]: lanes 0 … n − 1 set.
constexpr i4 lanes_below[5] = {
    {0, 0, 0, 0}, {-1, 0, 0, 0}, {-1, -1, 0, 0}, {-1, -1, -1, 0}, {-1, -1, -1, -1}};

// The fast path's vectors: one or two quarters of four lanes, each quarter four consecutive
// sample columns of one row, so that with AVX2 a micropolygon two rows high is tested in one
// instruction per step where SSE needs two. Lane by lane the same IEEE operations as the
// scalar code, hence the same bits whatever the width.
#if defined(__AVX2__)
constexpr int vector_lanes = 8;
#else
constexpr int vector_lanes = 4;
#endif
constexpr int quarters = vector_lanes / 4;
using fv = float __attribute__((vector_size(4 * vector_lanes)));
using iv = int32_t __attribute__((vector_size(4 * vector_lanes)));

inline fv splat_v(float x) {
#if defined(__AVX2__)
  return fv{x, x, x, x, x, x, x, x};
#else
  return splat(x);
#endif
}
// Quarter q of the result is p[k[q]] … p[k[q] + 3].
inline fv load_quarters(const float* p, const size_t (&k)[quarters]) {
#if defined(__AVX2__)
  return reinterpret_cast<fv>(_mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + k[0])),
                                                   _mm_loadu_ps(p + k[1]), 1));
#else
  return load4(p + k[0]);
#endif
}
inline unsigned mask_bits_v(iv m) {
#if defined(__AVX2__)
  return static_cast<unsigned>(_mm256_movemask_ps(reinterpret_cast<__m256>(m)));
#else
  return mask_bits(m);
#endif
}
inline unsigned popcount_v(unsigned bits) {
#if defined(__POPCNT__)
  return static_cast<unsigned>(__builtin_popcount(bits));
#else
  unsigned n = 0;
  for (int q = 0; q < quarters; ++q) n += popcount4((bits >> (4 * q)) & 15);
  return n;
#endif
}
// The lanes of quarters holding n[q] columns (0 … 4).
inline iv quarter_lanes(const int (&n)[quarters]) {
#if defined(__AVX2__)
  return reinterpret_cast<iv>(
      _mm256_insertf128_si256(_mm256_castsi128_si256(reinterpret_cast<__m128i>(lanes_below[n[0]])),
                              reinterpret_cast<__m128i>(lanes_below[n[1]]), 1));
#else
  return lanes_below[n[0]];
#endif
}

// An Edge broadcast to every lane. e > 0, or e == 0 for an edge owning its ties, is one
// comparison against a threshold: no float lies strictly between −denorm_min and 0, so
// e > −denorm_min is e ≥ 0 (with the default floating-point environment: no denormals-are-zero).
struct EdgeV {
  fv a;
  fv b;
  fv c;
  fv threshold;
  // Edge::owns_ties as the threshold: −denorm_min when it owns its ties, else 0.
  EdgeV(float ea, float eb, float ec, float et)
      : a(splat_v(ea)), b(splat_v(eb)), c(splat_v(ec)), threshold(splat_v(et)) {}
  fv at(fv x, fv y) const { return a * x + b * y + c; }
  iv inside(fv e) const { return e > threshold; }
};

// For each lane whose bit is set in `bits`, its sample's (quarter q: qk[q] + lane % 4) depth
// and record slot: what the per-lane stores would write, as masked stores where AVX2 has them.
inline void store_opaque_lanes(unsigned bits, const size_t (&qk)[quarters], fv z, float* depth,
                               uint32_t* slots, uint32_t slot) {
#if defined(__AVX2__)
  const __m256i zs = reinterpret_cast<__m256i>(z);
  const __m128i z_lo = _mm256_castsi256_si128(zs);
  const __m128i z_hi = _mm256_extracti128_si256(zs, 1);
  const __m128i slot4 = _mm_set1_epi32(static_cast<int>(slot));
  for (int q = 0; q < quarters; ++q) {
    const __m128i mask = reinterpret_cast<__m128i>(lanes_of[(bits >> (4 * q)) & 15]);
    _mm_maskstore_epi32(reinterpret_cast<int*>(depth + qk[q]), mask, q == 0 ? z_lo : z_hi);
    _mm_maskstore_epi32(reinterpret_cast<int*>(slots + qk[q]), mask, slot4);
  }
#else
  float zl[vector_lanes];
  std::memcpy(zl, &z, sizeof zl);
  do {
    const int l = std::countr_zero(bits);
    bits &= bits - 1;
    const size_t k = qk[l / 4] + static_cast<size_t>(l % 4);
    depth[k] = zl[l];
    slots[k] = slot;
  } while (bits != 0);
#endif
}

}  // namespace

BucketHider::BucketHider(const HiderSettings& settings, const SamplePattern& pattern,
                         PixelRect region)
    : settings_(settings),
      pattern_(pattern),
      per_pixel_(pattern.per_pixel()),
      far_clip_(std::min(settings.far_clip, FLT_MAX)) {
  aov_floats_ = 0;
  for (const AovChannel& a : settings_.aovs) aov_floats_ += a.size;
  stride_ = sample_layout::aovs + aov_floats_;
  // The offsets of every pattern with x and y apart, for reset()'s vectorisable copy.
  const size_t offsets =
      static_cast<size_t>(pattern_.pattern_count()) * static_cast<size_t>(per_pixel_);
  // Padded by 4 for reset()'s 4-wide copies.
  pattern_x_.assign(offsets + 4, 0.0f);
  pattern_y_.assign(offsets + 4, 0.0f);
  for (size_t q = 0; q < offsets; ++q) {
    pattern_x_[q] = pattern_.offsets(0)[2 * q];
    pattern_y_[q] = pattern_.offsets(0)[2 * q + 1];
  }
  // Each pattern's smallest and largest x offset per sub-cell column and y offset per row.
  const int xs = pattern_.xsamples();
  const int ys = pattern_.ysamples();
  const size_t patterns = static_cast<size_t>(pattern_.pattern_count());
  pattern_col_lo_.assign(patterns * static_cast<size_t>(xs), INFINITY);
  pattern_col_hi_.assign(patterns * static_cast<size_t>(xs), -INFINITY);
  pattern_row_lo_.assign(patterns * static_cast<size_t>(ys), INFINITY);
  pattern_row_hi_.assign(patterns * static_cast<size_t>(ys), -INFINITY);
  for (size_t pt = 0; pt < patterns; ++pt) {
    for (int sj = 0; sj < ys; ++sj) {
      for (int si = 0; si < xs; ++si) {
        const size_t q = pt * static_cast<size_t>(per_pixel_) + static_cast<size_t>(sj * xs + si);
        const size_t c = pt * static_cast<size_t>(xs) + static_cast<size_t>(si);
        const size_t r = pt * static_cast<size_t>(ys) + static_cast<size_t>(sj);
        pattern_col_lo_[c] = std::min(pattern_col_lo_[c], pattern_x_[q]);
        pattern_col_hi_[c] = std::max(pattern_col_hi_[c], pattern_x_[q]);
        pattern_row_lo_[r] = std::min(pattern_row_lo_[r], pattern_y_[q]);
        pattern_row_hi_[r] = std::max(pattern_row_hi_[r], pattern_y_[q]);
      }
    }
  }
  empty_.assign(static_cast<size_t>(per_pixel_) * static_cast<size_t>(stride_), 0.0f);
  for (int s = 0; s < per_pixel_; ++s) {
    empty_[static_cast<size_t>(s * stride_ + sample_layout::depth)] = FLT_MAX;
  }
  reset(region);
}

void BucketHider::reset(PixelRect region, SampleTrim trim) {
  region_ = region;
  trim_ = trim;
  prepared_ = false;
  fragments_.clear();
  fragment_aovs_.clear();
  records_used_ = 0;
  stats_ = {};
  peak_bytes_ = 0;
}

void BucketHider::prepare() {
  prepared_ = true;
  const int w = region_.width();
  const int h = region_.height();
  const int xs = pattern_.xsamples();
  const int ys = pattern_.ysamples();
  sub_w_ = w * xs;
  sub_h_ = h * ys;
  const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  const size_t n = pixels * static_cast<size_t>(per_pixel_);
  const size_t stride = static_cast<size_t>(stride_);
  // Padded by 4 for the 4-wide loads at the end of the last row.
  depth_.assign(n + 4, INFINITY);
  // Read only where depth_ is finite, i.e. after a write.
  depth_sequence_.resize(n + 4);
  opaque_winner_.resize(n + 4);
  pixel_pattern_.resize(pixels);
  size_t at = 0;
  for (int y = region_.y0; y < region_.y1; ++y) {
    for (int x = region_.x0; x < region_.x1; ++x) {
      pixel_pattern_[at++] = pattern_.pattern_of(x, y);
    }
  }
  sample_x_.resize(n + 8);
  sample_y_.resize(n + 8);
  size_t k = 0;
  for (int py = 0; py < h; ++py) {
    const f4 fy = splat(static_cast<float>(region_.y0 + py));
    for (int sj = 0; sj < ys; ++sj) {
      for (int px = 0; px < w; ++px) {
        const size_t first = static_cast<size_t>(pixel_pattern_[static_cast<size_t>(py * w + px)]) *
                                 static_cast<size_t>(per_pixel_) +
                             static_cast<size_t>(sj * xs);
        const float* ox = pattern_x_.data() + first;
        const float* oy = pattern_y_.data() + first;
        const f4 fx = splat(static_cast<float>(region_.x0 + px));
        float* dx = sample_x_.data() + k;
        float* dy = sample_y_.data() + k;
        // Four at a time; a copy running past this pixel's samples is overwritten by the next
        // pixel's (or lands in the padding, set below).
        for (int si = 0; si < xs; si += 4) {
          store4(dx + si, fx + load4(ox + si));
          store4(dy + si, fy + load4(oy + si));
        }
        k += static_cast<size_t>(xs);
      }
    }
  }
  // NaN padding fails every bound test.
  for (size_t q = n; q < n + 8; ++q) sample_x_[q] = sample_y_[q] = std::nanf("");
  row_out_.resize(static_cast<size_t>(sub_h_));
  for (int ky = 0; ky < sub_h_; ++ky) {
    row_out_[static_cast<size_t>(ky)] =
        (static_cast<size_t>(ky / ys) * static_cast<size_t>(w) * static_cast<size_t>(per_pixel_) +
         static_cast<size_t>((ky % ys) * xs)) *
        stride;
  }
  col_out_.resize(static_cast<size_t>(sub_w_));
  for (int kx = 0; kx < sub_w_; ++kx) {
    col_out_[static_cast<size_t>(kx)] =
        (static_cast<size_t>(kx / xs) * static_cast<size_t>(per_pixel_) +
         static_cast<size_t>(kx % xs)) *
        stride;
  }
  // Records are written by the opaque fragments that reach them and, for the samples no opaque
  // fragment reaches, by resolve(): each once, not cleared first.
  resolved_.resize(n * stride);
  // Monotone extents of the sample columns and rows (see col_hi_), which turn a bound into
  // exactly the sub-cell columns and rows that can hold a sample inside it.
  // Per pixel from its pattern's column and row extents: rounding is monotone, so the least
  // of x + o over the offsets o is x + (the least o), the same float as the least sample.
  // One sentinel at each end, −inf before the first and +inf after the last, which stops
  // add_grid's searches without index checks (the bounds searched for are finite).
  col_lo_.assign(static_cast<size_t>(sub_w_ + 2), INFINITY);
  col_hi_.assign(static_cast<size_t>(sub_w_ + 2), -INFINITY);
  row_lo_.assign(static_cast<size_t>(sub_h_ + 2), INFINITY);
  row_hi_.assign(static_cast<size_t>(sub_h_ + 2), -INFINITY);
  col_lo_.front() = row_lo_.front() = -INFINITY;
  col_hi_.back() = row_hi_.back() = INFINITY;
  for (int py = 0; py < h; ++py) {
    const float fy = static_cast<float>(region_.y0 + py);
    float* rlo = row_lo_.data() + 1 + static_cast<size_t>(py * ys);
    float* rhi = row_hi_.data() + 1 + static_cast<size_t>(py * ys);
    for (int px = 0; px < w; ++px) {
      const float fx = static_cast<float>(region_.x0 + px);
      const size_t pt = static_cast<size_t>(pixel_pattern_[static_cast<size_t>(py * w + px)]);
      const float* plx = pattern_col_lo_.data() + pt * static_cast<size_t>(xs);
      const float* phx = pattern_col_hi_.data() + pt * static_cast<size_t>(xs);
      float* clo = col_lo_.data() + 1 + static_cast<size_t>(px * xs);
      float* chi = col_hi_.data() + 1 + static_cast<size_t>(px * xs);
      for (int si = 0; si < xs; ++si) {
        clo[si] = std::min(clo[si], fx + plx[si]);
        chi[si] = std::max(chi[si], fx + phx[si]);
      }
      const float* ply = pattern_row_lo_.data() + pt * static_cast<size_t>(ys);
      const float* phy = pattern_row_hi_.data() + pt * static_cast<size_t>(ys);
      for (int sj = 0; sj < ys; ++sj) {
        rlo[sj] = std::min(rlo[sj], fy + ply[sj]);
        rhi[sj] = std::max(rhi[sj], fy + phy[sj]);
      }
    }
  }
  for (size_t q = 1; q < col_hi_.size(); ++q) col_hi_[q] = std::max(col_hi_[q], col_hi_[q - 1]);
  for (size_t q = col_lo_.size(); q-- > 1;) col_lo_[q - 1] = std::min(col_lo_[q - 1], col_lo_[q]);
  for (size_t q = 1; q < row_hi_.size(); ++q) row_hi_[q] = std::max(row_hi_[q], row_hi_[q - 1]);
  for (size_t q = row_lo_.size(); q-- > 1;) row_lo_[q - 1] = std::min(row_lo_[q - 1], row_lo_[q]);
  kx_lo_ = std::max(0, trim_.left);
  kx_hi_ = sub_w_ - 1 - std::max(0, trim_.right);
  ky_lo_ = std::max(0, trim_.top);
  ky_hi_ = sub_h_ - 1 - std::max(0, trim_.bottom);
  if (kx_lo_ > kx_hi_ || ky_lo_ > ky_hi_) {
    // Nothing left to hide: every bound test below fails.
    window_x0_ = window_y0_ = INFINITY;
    window_x1_ = window_y1_ = -INFINITY;
    return;
  }
  // The monotone extents (with their sentinel) give the least x of the columns from kx_lo_ on
  // and the greatest of those up to kx_hi_.
  window_x0_ = col_lo_[static_cast<size_t>(kx_lo_) + 1];
  window_x1_ = col_hi_[static_cast<size_t>(kx_hi_) + 1];
  window_y0_ = row_lo_[static_cast<size_t>(ky_lo_) + 1];
  window_y1_ = row_hi_[static_cast<size_t>(ky_hi_) + 1];
}

template <bool Aovs>
[[gnu::always_inline]] inline void BucketHider::store(uint32_t sample, size_t out, float z,
                                                      uint64_t sequence, uint32_t micropolygon,
                                                      const float* c, const float* o, bool matte,
                                                      const float* aov) {
  // The caller has checked that z lies in front of the nearest opaque fragment.
  if (o[0] >= 1 && o[1] >= 1 && o[2] >= 1) {
    depth_[sample] = z;
    depth_sequence_[sample] = sequence;
    opaque_winner_[sample] = kInResolved;
    float* r = resolved_.data() + out;
    store_opaque_record(r, c, matte, z);
    if constexpr (Aovs) {
      for (int q = 0; q < aov_floats_; ++q) r[sample_layout::aovs + q] = matte ? 0.0f : aov[q];
    }
    return;
  }
  Fragment f{sample,
             z,
             sequence,
             micropolygon,
             {c[0], c[1], c[2]},
             {o[0], o[1], o[2]},
             matte,
             static_cast<uint32_t>(fragment_aovs_.size())};
  fragments_.push_back(f);
  fragment_aovs_.insert(fragment_aovs_.end(), aov, aov + aov_floats_);
}

void BucketHider::add(const ShadedGrid& grid, uint64_t sequence) {
  if (region_.empty()) return;
  if (!prepared_) prepare();
  const bool smooth = grid.interpolation == ShadingInterpolation::smooth;
  if (aov_floats_ > 0) {
    smooth ? add_grid<true, true>(grid, sequence) : add_grid<false, true>(grid, sequence);
  } else {
    smooth ? add_grid<true, false>(grid, sequence) : add_grid<false, false>(grid, sequence);
  }
}

template <bool Smooth, bool Aovs>
void BucketHider::add_grid(const ShadedGrid& grid, uint64_t sequence) {
  // Which of the grid's AOVs feeds each render AOV (null: none, the fragment carries 0).
  if constexpr (Aovs) {
    aov_sources_.clear();
    for (const AovChannel& a : settings_.aovs) {
      const GridAov* found = nullptr;
      for (const GridAov& g : grid.aovs) {
        if (g.name == a.name && g.size == a.size) found = &g;
      }
      aov_sources_.push_back(found);
    }
  }
  aov_value_.assign(static_cast<size_t>(aov_floats_), 0.0f);
  const bool perspective = settings_.perspective;
  const float near_clip = settings_.near_clip;
  const float far_clip = far_clip_;
  const int nu = grid.usize;
  const float* gp = grid.p.data();

  // Once per vertex rather than once per micropolygon corner: the depth to interpolate (1/z,
  // not z, is affine in raster space under perspective) and the side codes, four vertices at a
  // time.
  const size_t nverts = grid.vertex_count();
  vertex_z_.resize(nverts);
  vertex_code_.resize(nverts);
  const float x0f = static_cast<float>(region_.x0);
  const float x1f = static_cast<float>(region_.x1);
  const float y0f = static_cast<float>(region_.y0);
  const float y1f = static_cast<float>(region_.y1);
  // Side codes against the samples left by the trim: a micropolygon wholly beyond them on one
  // side holds none of them.
  const float wx0 = window_x0_;
  const float wx1 = window_x1_;
  const float wy0 = window_y0_;
  const float wy1 = window_y1_;
  float* vzw = vertex_z_.data();
  uint8_t* vcw = vertex_code_.data();
  {
    const f4 one = splat(1);
    const f4 zero = splat(0);
    size_t v = 0;
    for (; v + 4 <= nverts; v += 4) {
      const float* q = gp + 3 * v;
      const f4 x = {q[0], q[3], q[6], q[9]};
      const f4 y = {q[1], q[4], q[7], q[10]};
      const f4 z = {q[2], q[5], q[8], q[11]};
      store4(vzw + v, perspective ? one / z : z);
      // x·0 is 0 for a finite x and NaN otherwise: the sum is 0 when all three are finite.
      const i4 finite = (x * zero + y * zero + z * zero) == zero;
      const i4 c = ((x < splat(wx0)) & left_of) | ((x > splat(wx1)) & right_of) |
                   ((y < splat(wy0)) & above) | ((y > splat(wy1)) & below) | (~finite & not_finite);
      for (int l = 0; l < 4; ++l) vcw[v + static_cast<size_t>(l)] = static_cast<uint8_t>(c[l]);
    }
    for (; v < nverts; ++v) {
      const float x = gp[3 * v];
      const float y = gp[3 * v + 1];
      const float z = gp[3 * v + 2];
      vzw[v] = perspective ? 1 / z : z;
      const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
      vcw[v] = static_cast<uint8_t>((x < wx0 ? left_of : 0) | (x > wx1 ? right_of : 0) |
                                    (y < wy0 ? above : 0) | (y > wy1 ? below : 0) |
                                    (finite ? 0 : not_finite));
    }
  }
  const float* vz = vertex_z_.data();
  const uint8_t* code = vertex_code_.data();
  // The side codes every vertex of a row (column) of vertices shares: a row (column) of
  // micropolygons between two such rows sharing a side lies wholly outside and is rejected by
  // the per-micropolygon test below. Those at the ends are left out of the loops at once (the
  // part of the grid beyond the region's edges, most of it for a grid reaching several
  // buckets).
  const int nv = grid.vsize;
  int j_first = 0;
  int j_last = nv - 2;
  int i_first = 0;
  int i_last = nu - 2;
  {
    edge_code_.assign(static_cast<size_t>(nu + nv), sides);
    uint8_t* column_code = edge_code_.data();
    uint8_t* row_code = column_code + nu;
    for (int j = 0; j < nv; ++j) {
      const uint8_t* c = code + static_cast<size_t>(j) * static_cast<size_t>(nu);
      uint8_t all = sides;
      for (int i = 0; i < nu; ++i) {
        all &= c[i];
        column_code[i] &= c[i];
      }
      row_code[j] = all;
    }
    while (j_first <= j_last && (row_code[j_first] & row_code[j_first + 1]) != 0) ++j_first;
    while (j_last >= j_first && (row_code[j_last] & row_code[j_last + 1]) != 0) --j_last;
    while (i_first <= i_last && (column_code[i_first] & column_code[i_first + 1]) != 0) ++i_first;
    while (i_last >= i_first && (column_code[i_last] & column_code[i_last + 1]) != 0) --i_last;
  }
  // Bounds are clamped to just around the region first: raster coordinates can be huge near
  // the eye.
  const float rx0 = x0f - 1;
  const float rx1 = x1f + 1;
  const float ry0 = y0f - 1;
  const float ry1 = y1f + 1;
  const float fxs = static_cast<float>(pattern_.xsamples());
  const float fys = static_cast<float>(pattern_.ysamples());
  const float* sample_x = sample_x_.data();
  const float* sample_y = sample_y_.data();
  float* depth = depth_.data();
  const size_t* row_out = row_out_.data();
  const size_t* col_out = col_out_.data();
  const size_t sub_w = static_cast<size_t>(sub_w_);
  // The first padding sample (NaN position) after the region's samples.
  const size_t padding = static_cast<size_t>(sub_w_) * static_cast<size_t>(sub_h_);
  // Past the sentinels (see prepare()).
  const float* col_lo = col_lo_.data() + 1;
  const float* col_hi = col_hi_.data() + 1;
  const float* row_lo = row_lo_.data() + 1;
  const float* row_hi = row_hi_.data() + 1;
  uint64_t hits = 0;
  // Of the lanes in `level` (level with their sample's opaque fragment), those whose fragment
  // has a higher sequence than this grid's, which therefore takes the sample.
  auto lower_sequence_lanes = [this, sequence](unsigned level, const size_t* qk) {
    unsigned bits = 0;
    do {
      const int l = std::countr_zero(level);
      level &= level - 1;
      if (sequence < opaque_sequence(qk[l / 4] + static_cast<size_t>(l % 4))) bits |= 1u << l;
    } while (level != 0);
    return bits;
  };

  for (int j = j_first; j <= j_last; ++j) {
    for (int i = i_first; i <= i_last; ++i) {
      const int vid[4] = {j * nu + i, j * nu + i + 1, (j + 1) * nu + i + 1, (j + 1) * nu + i};
      const uint8_t c0 = code[vid[0]], c1 = code[vid[1]], c2 = code[vid[2]], c3 = code[vid[3]];
      if (c0 & c1 & c2 & c3 & sides) continue;
      if ((c0 | c1 | c2 | c3) & not_finite) {
        ++stats_.culled;
        continue;
      }
      Vec2 p[4];
      float z[4];
      for (int k = 0; k < 4; ++k) {
        const float* v = gp + static_cast<size_t>(vid[k]) * 3;
        p[k] = {v[0], v[1]};
        z[k] = vz[vid[k]];
      }
      // The bound, x in lanes 0–3 and y in 4–7, by two rounds of pairwise min and max. The
      // coordinates are finite, so only the sign of a zero may depend on the order, and no
      // comparison or floor below tells −0 from +0.
      const f4 vx = {p[0].x, p[1].x, p[2].x, p[3].x};
      const f4 vy = {p[0].y, p[1].y, p[2].y, p[3].y};
      const f8 vxy = __builtin_shufflevector(vx, vy, 0, 1, 2, 3, 4, 5, 6, 7);
      const f8 vxy2 = __builtin_shufflevector(vxy, vxy, 2, 3, 0, 1, 6, 7, 4, 5);
      const f8 lo2 = vxy2 < vxy ? vxy2 : vxy;
      const f8 hi2 = vxy < vxy2 ? vxy2 : vxy;
      const f8 lo4 = __builtin_shufflevector(lo2, lo2, 1, 0, 3, 2, 5, 4, 7, 6);
      const f8 hi4 = __builtin_shufflevector(hi2, hi2, 1, 0, 3, 2, 5, 4, 7, 6);
      const f8 lo = lo4 < lo2 ? lo4 : lo2;
      const f8 hi = hi2 < hi4 ? hi4 : hi2;
      const float minx = lo[0], maxx = hi[0], miny = lo[4], maxy = hi[4];
      if (grid.cull != FaceCull::none) {
        // The same sum as every_micropolygon_faces_away's (reyes/grid.h).
        const float area = quad_shoelace(
            gp + static_cast<size_t>(vid[0]) * 3, gp + static_cast<size_t>(vid[1]) * 3,
            gp + static_cast<size_t>(vid[2]) * 3, gp + static_cast<size_t>(vid[3]) * 3);
        if (faces_away(grid.cull, area)) {
          ++stats_.culled;
          continue;
        }
      }
      // The sub-cell columns and rows holding samples inside the bound, once for the
      // micropolygon: from the cell of each bound edge, moved while the monotone extents say
      // a neighbour may (or this one cannot) hold such a sample.
      int sx0 = std::clamp(floor_int((std::clamp(minx, rx0, rx1) - x0f) * fxs), 0, sub_w_ - 1);
      while (col_hi[sx0 - 1] >= minx) --sx0;
      while (col_hi[sx0] < minx) ++sx0;
      int sx1 = std::clamp(floor_int((std::clamp(maxx, rx0, rx1) - x0f) * fxs), 0, sub_w_ - 1);
      while (col_lo[sx1 + 1] <= maxx) ++sx1;
      while (col_lo[sx1] > maxx) --sx1;
      int sy0 = std::clamp(floor_int((std::clamp(miny, ry0, ry1) - y0f) * fys), 0, sub_h_ - 1);
      while (row_hi[sy0 - 1] >= miny) --sy0;
      while (row_hi[sy0] < miny) ++sy0;
      int sy1 = std::clamp(floor_int((std::clamp(maxy, ry0, ry1) - y0f) * fys), 0, sub_h_ - 1);
      while (row_lo[sy1 + 1] <= maxy) ++sy1;
      while (row_lo[sy1] > maxy) --sy1;
      sx0 = std::max(sx0, kx_lo_);
      sx1 = std::min(sx1, kx_hi_);
      sy0 = std::max(sy0, ky_lo_);
      sy1 = std::min(sy1, ky_hi_);
      if (sx0 > sx1 || sy0 > sy1) continue;
      // Bow-tie and non-planar quads: two triangles along the (i,j)–(i+1,j+1) diagonal; a
      // sample counts once even where the triangles overlap.
      // The lines of the edges 0→1, 1→2, 2→3, 3→0 and of the diagonal 0→2 side by side in
      // the lanes of one vector (lanes 5–7 repeat 0→1, unused): make_line()'s operations lane
      // by lane, the same bits as the scalar lines the general path makes below.
      const f8 lpx = __builtin_shufflevector(vx, vx, 0, 1, 2, 3, 0, 0, 0, 0);
      const f8 lpy = __builtin_shufflevector(vy, vy, 0, 1, 2, 3, 0, 0, 0, 0);
      const f8 lqx = __builtin_shufflevector(vx, vx, 1, 2, 3, 0, 2, 1, 1, 1);
      const f8 lqy = __builtin_shufflevector(vy, vy, 1, 2, 3, 0, 2, 1, 1, 1);
      const i8 lswap = (lqx < lpx) | ((lqx == lpx) & (lqy < lpy));
      const f8 lox = lswap ? lqx : lpx;
      const f8 loy = lswap ? lqy : lpy;
      const f8 la = loy - (lswap ? lpy : lqy);
      const f8 lb = (lswap ? lpx : lqx) - lox;
      const f8 lc = -(la * lox + lb * loy);
      // Twice the signed areas: line 0→1 at corner 2 (t1, lane 0), line 0→2 at corner 3 (t2,
      // lane 4), as Line::at with the sign of the canonical order undone.
      const f8 ax = __builtin_shufflevector(vx, vx, 2, 2, 2, 2, 3, 3, 3, 3);
      const f8 ay = __builtin_shufflevector(vy, vy, 2, 2, 2, 2, 3, 3, 3, 3);
      const f8 lat = la * ax + lb * ay + lc;
      const f8 areas = lswap ? -lat : lat;
      const float area1 = areas[0];
      const float area2 = areas[4];
      const bool valid1 = area1 != 0 && std::isfinite(area1);
      const bool valid2 = area2 != 0 && std::isfinite(area2);
      if (!valid1 && !valid2) {
        ++stats_.culled;
        continue;
      }
      ++stats_.micropolygons;
      const uint32_t mp = static_cast<uint32_t>(j * nu + i);

      float cc[3] = {0, 0, 0};
      float oc[3] = {0, 0, 0};
      if constexpr (!Smooth) {
        for (int c = 0; c < 3; ++c) {
          cc[c] = grid.ci[static_cast<size_t>(vid[0]) * 3 + static_cast<size_t>(c)];
          oc[c] = clamp01(grid.oi[static_cast<size_t>(vid[0]) * 3 + static_cast<size_t>(c)]);
        }
        if constexpr (Aovs) {
          size_t at = 0;
          for (size_t a = 0; a < aov_sources_.size(); ++a) {
            const int n = settings_.aovs[a].size;
            for (int c = 0; c < n; ++c) {
              aov_value_[at + static_cast<size_t>(c)] =
                  aov_sources_[a] ? aov_sources_[a]->values[static_cast<size_t>(vid[0] * n + c)]
                                  : 0.0f;
            }
            at += static_cast<size_t>(n);
          }
        }
        // Fully transparent, not a matte: can be dropped (shading.md 6.5).
        if (oc[0] == 0 && oc[1] == 0 && oc[2] == 0 && !grid.matte) continue;
      }

      // A visible sample: (w0, w1) are the barycentric weights of the first two corners of
      // triangle t1 (`first`) or t2.
      auto shade_sample = [&](size_t sample, size_t out, float sz, float w0, float w1, bool first) {
        if constexpr (Smooth) {
          // (u, v) inside the micropolygon from the triangle's corners — t1 has (0, 0),
          // (1, 0), (1, 1), t2 (0, 0), (1, 1), (0, 1) — then bilinear.
          const float w2 = 1 - w0 - w1;
          const float u = first ? w1 + w2 : w1;
          const float v = first ? w2 : w1 + w2;
          const float w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
          for (int c = 0; c < 3; ++c) {
            cc[c] = 0;
            oc[c] = 0;
            for (int k = 0; k < 4; ++k) {
              const size_t at = static_cast<size_t>(vid[k]) * 3 + static_cast<size_t>(c);
              cc[c] += w[k] * grid.ci[at];
              oc[c] += w[k] * grid.oi[at];
            }
            oc[c] = clamp01(oc[c]);
          }
          if constexpr (Aovs) {
            size_t at = 0;
            for (size_t a = 0; a < aov_sources_.size(); ++a) {
              const int n = settings_.aovs[a].size;
              for (int c = 0; c < n; ++c) {
                float value = 0;
                if (aov_sources_[a]) {
                  for (int k = 0; k < 4; ++k) {
                    value += w[k] * aov_sources_[a]->values[static_cast<size_t>(vid[k] * n + c)];
                  }
                }
                aov_value_[at + static_cast<size_t>(c)] = value;
              }
              at += static_cast<size_t>(n);
            }
          }
          if (oc[0] == 0 && oc[1] == 0 && oc[2] == 0 && !grid.matte) return;
        } else {
          (void)w0;
          (void)w1;
          (void)first;
        }
        store<Aovs>(static_cast<uint32_t>(sample), out, sz, sequence, mp, cc, oc, grid.matte,
                    aov_value_.data());
      };

      if (settings_.fast_paths && valid1 && valid2 && (area1 > 0) == (area2 > 0)) {
        // Both triangles valid and of one orientation: they lie on opposite sides of the
        // diagonal, where their edges are exact negatives with complementary tie ownership,
        // so its sign alone says which triangle can hold a sample. The candidates go by
        // quarters (four columns of one row, from sx0), `quarters` of them per step.
        const float orient = area1 > 0 ? 1.0f : -1.0f;
        // directed() on the lanes: the diagonal (lane 4) runs 2 → 0, t1's edge 1, made from
        // 0 → 2 (reversed); the others run the way they were made.
        const i8 reversed = {0, 0, 0, 0, -1, 0, 0, 0};
        const f8 forward = f8{} + orient;
        const f8 sign = (lswap ^ reversed) ? -forward : forward;
        const f8 ea = sign * la;
        const f8 eb = sign * lb;
        const f8 ec = sign * lc;
        const f8 dx = (reversed ? lpx - lqx : lqx - lpx) * forward;
        const f8 dy = (reversed ? lpy - lqy : lqy - lpy) * forward;
        const f8 threshold = ((dy > 0) | ((dy == 0) & (dx > 0)))
                                 ? f8{} - std::numeric_limits<float>::denorm_min()
                                 : f8{};
        const EdgeV diag(ea[4], eb[4], ec[4], threshold[4]);  // t1's edge 1
        const EdgeV e01(ea[0], eb[0], ec[0], threshold[0]);   // t1's edge 2
        const EdgeV e12(ea[1], eb[1], ec[1], threshold[1]);   // t1's edge 0
        const EdgeV e23(ea[2], eb[2], ec[2], threshold[2]);   // t2's edge 0
        const EdgeV e30(ea[3], eb[3], ec[3], threshold[3]);   // t2's edge 1
        const fv inv1 = splat_v(1 / std::fabs(area1));
        const fv inv2 = splat_v(1 / std::fabs(area2));
        const fv za = splat_v(z[0]);
        const fv zb1 = splat_v(z[1]);
        const fv zc1 = splat_v(z[2]);
        const fv zb2 = splat_v(z[2]);
        const fv zc2 = splat_v(z[3]);
        const fv one = splat_v(1);
        const fv fminx = splat_v(minx);
        const fv fmaxx = splat_v(maxx);
        const fv fminy = splat_v(miny);
        const fv fmaxy = splat_v(maxy);
        // Opaque and constant: every visible sample gets the same record but for its depth.
        const bool opaque = !Smooth && !Aovs && oc[0] >= 1 && oc[1] >= 1 && oc[2] >= 1;
        // This micropolygon's record: written now into the next free slot, which is taken
        // (records_used_) at its first winning sample. Without a branch on whether it is the
        // first (about as often not as so, and a mispredict each time).
        uint32_t record_slot = 0;
        size_t record_end = 0;
        if (opaque) {
          if (records_used_ + 8 > opaque_records_.size()) {
            opaque_records_.resize(std::max<size_t>(64, 2 * opaque_records_.size()));
            record_sequence_.resize(opaque_records_.size() / 8);
          }
          // Made after the call: a record kept across it went through the stack too.
          store_opaque_record(opaque_records_.data() + records_used_, cc, grid.matte, 0);
          record_slot = static_cast<uint32_t>(records_used_ / 8);
          record_sequence_[record_slot] = sequence;
          record_end = records_used_ + 8;
        }
        int ky = sy0;
        int kx = sx0;
        // Lanes of a quarter past sx1 need no mask: their columns' samples all lie beyond
        // maxx (col_lo_), and fail the bound test. Only a quarter running past the last
        // column the trim leaves (into trimmed columns or the next row's samples) does.
        const int row_stop = kx_hi_ + 1;
        const bool row_end = sx1 + 3 >= row_stop;
        while (ky <= sy1) {
          // The next quarters in row order (the first exists: ky <= sy1); a missing one
          // reads the NaN padding after the last sample, which fails the bound test.
          int qy[quarters];
          int qx[quarters];
          size_t qk[quarters];
          for (int q = 0; q < quarters; ++q) {
            const bool present = q == 0 || ky <= sy1;
            qy[q] = present ? ky : qy[0];
            qx[q] = present ? kx : qx[0];
            qk[q] = present ? static_cast<size_t>(ky) * sub_w + static_cast<size_t>(kx) : padding;
            if (present) {
              kx += 4;
              if (kx > sx1) {
                kx = sx0;
                ++ky;
              }
            }
          }
          const fv x = load_quarters(sample_x, qk);
          const fv y = load_quarters(sample_y, qk);
          iv m = (x >= fminx) & (x <= fmaxx) & (y >= fminy) & (y <= fmaxy);
          if (row_end) {
            // Lanes past the row's last column hold trimmed samples or the next row's: left
            // out.
            int qn[quarters];
            for (int q = 0; q < quarters; ++q) {
              qn[q] = qk[q] == padding ? 0 : std::clamp(row_stop - qx[q], 0, 4);
            }
            m &= quarter_lanes(qn);
          }
          // No test for an empty mask yet: the edges cost less than that branch's mispredicts.
          const fv d = diag.at(x, y);
          const iv side = diag.inside(d);  // t1's side
          const fv v01 = e01.at(x, y);
          const fv v12 = e12.at(x, y);
          const fv v23 = e23.at(x, y);
          const fv v30 = e30.at(x, y);
          m &= (side & e01.inside(v01) & e12.inside(v12)) |
               (~side & e23.inside(v23) & e30.inside(v30));
          if (mask_bits_v(m) == 0) continue;
          const fv inv = side ? inv1 : inv2;
          const fv w0 = (side ? v12 : v23) * inv;
          const fv w1 = (side ? d : v30) * inv;
          fv sz = w0 * za + w1 * (side ? zb1 : zb2) + (one - w0 - w1) * (side ? zc1 : zc2);
          if (perspective) sz = one / sz;
          m &= (sz >= near_clip) & (sz <= far_clip);
          hits += popcount_v(mask_bits_v(m));
          // Behind the nearest opaque fragment: hidden, whatever its colour. Level with it:
          // hidden unless this grid's sequence is lower (rare, so lane by lane).
          const fv dq = load_quarters(depth, qk);
          unsigned bits = mask_bits_v(m & (sz < dq));
          if (const unsigned level = mask_bits_v(m & (sz == dq)); level != 0) [[unlikely]] {
            bits |= lower_sequence_lanes(level, qk);
          }
          if (bits == 0) continue;
          if (opaque) {
            // The values go to resolved_ in resolve(), from one record per micropolygon.
            records_used_ = record_end;
            store_opaque_lanes(bits, qk, sz, depth, opaque_winner_.data(), record_slot);
            continue;
          }
          float zl[vector_lanes];
          std::memcpy(zl, &sz, sizeof zl);
          const size_t* q_col[quarters];
          for (int q = 0; q < quarters; ++q) q_col[q] = col_out + qx[q];
          float w0l[vector_lanes];
          float w1l[vector_lanes];
          std::memcpy(w0l, &w0, sizeof w0l);
          std::memcpy(w1l, &w1, sizeof w1l);
          const unsigned first = mask_bits_v(side);
          do {
            const int l = std::countr_zero(bits);
            bits &= bits - 1;
            const int q = l / 4;
            const int c = l % 4;
            shade_sample(qk[q] + static_cast<size_t>(c), row_out[qy[q]] + q_col[q][c], zl[l],
                         w0l[l], w1l[l], ((first >> l) & 1) != 0);
          } while (bits != 0);
        }
        continue;
      }

      const Line l01 = make_line(p[0], p[1]);
      const Line l12 = make_line(p[1], p[2]);
      const Line l23 = make_line(p[2], p[3]);
      const Line l30 = make_line(p[3], p[0]);
      const Line l02 = make_line(p[0], p[2]);
      const Line* const lines1[3] = {&l12, &l02, &l01};
      const Line* const lines2[3] = {&l23, &l30, &l02};
      static constexpr bool rev1[3] = {false, true, false};
      static constexpr bool rev2[3] = {false, false, false};
      const Triangle t1 = make_triangle(p[0], p[1], p[2], area1, lines1, rev1, z[0], z[1], z[2]);
      const Triangle t2 = make_triangle(p[0], p[2], p[3], area2, lines2, rev2, z[0], z[2], z[3]);
      for (int ky = sy0; ky <= sy1; ++ky) {
        const size_t row = static_cast<size_t>(ky) * sub_w;
        for (int kx = sx0; kx <= sx1; ++kx) {
          const size_t sample = row + static_cast<size_t>(kx);
          const float sx = sample_x[sample];
          const float sy = sample_y[sample];
          if (sx < minx || sx > maxx || sy < miny || sy > maxy) continue;
          float sz, w0, w1;
          bool first = true;  // the sample lies in t1 (else t2)
          if (!hit(t1, sx, sy, sz, w0, w1)) {
            if (!hit(t2, sx, sy, sz, w0, w1)) continue;
            first = false;
          }
          if (perspective) sz = 1 / sz;
          if (!(sz >= near_clip && sz <= far_clip)) continue;
          ++hits;
          if (!(sz < depth[sample]) &&
              !(sz == depth[sample] && sequence < opaque_sequence(sample))) {
            continue;
          }
          shade_sample(sample, row_out[ky] + col_out[kx], sz, w0, w1, first);
        }
      }
    }
  }
  stats_.sample_hits += hits;
}

template <typename Op>
void BucketHider::fold_pixel_depths(float none, Op op, std::vector<float>& out) const {
  const int w = region_.width();
  const int h = region_.height();
  out.resize(static_cast<size_t>(w) * static_cast<size_t>(h));
  const int xs = pattern_.xsamples();
  const int ys = pattern_.ysamples();
  const size_t sub_w = static_cast<size_t>(sub_w_);
  // Per pixel row: its sub-cell rows the trim leaves folded elementwise (vectorisable), then
  // each pixel's columns of that the trim leaves.
  std::vector<float> columns(sub_w);
  for (int py = 0; py < h; ++py) {
    float* o = out.data() + static_cast<size_t>(py) * static_cast<size_t>(w);
    const int r0 = std::max(py * ys, ky_lo_);
    const int r1 = std::min(py * ys + ys - 1, ky_hi_);
    if (r0 > r1) {
      std::fill(o, o + w, none);
      continue;
    }
    const float* d = depth_.data() + static_cast<size_t>(r0) * sub_w;
    std::copy(d, d + sub_w, columns.begin());
    for (int r = r0 + 1; r <= r1; ++r) {
      d += sub_w;
      for (size_t k = 0; k < sub_w; ++k) columns[k] = op(columns[k], d[k]);
    }
    for (int px = 0; px < w; ++px) {
      const int k0 = std::max(px * xs, kx_lo_);
      const int k1 = std::min(px * xs + xs - 1, kx_hi_);
      float folded = none;
      for (int k = k0; k <= k1; ++k) folded = op(folded, columns[static_cast<size_t>(k)]);
      o[px] = folded;
    }
  }
}

void BucketHider::farthest_opaque_depths(std::vector<float>& out) const {
  if (!prepared_) {
    out.assign(static_cast<size_t>(std::max(0, region_.width())) *
                   static_cast<size_t>(std::max(0, region_.height())),
               INFINITY);
    return;
  }
  fold_pixel_depths(
      -INFINITY, [](float a, float b) { return std::max(a, b); }, out);
}

void BucketHider::mark_touched() {
  const int w = region_.width();
  touched_.assign(static_cast<size_t>(w) * static_cast<size_t>(region_.height()), 0);
  any_touched_ = false;
  if (!prepared_) return;
  const int xs = pattern_.xsamples();
  const int ys = pattern_.ysamples();
  // An opaque fragment left its depth (finite) in depth_ (trimmed samples never get one); the
  // others are in fragments_.
  fold_pixel_depths(
      INFINITY, [](float a, float b) { return std::min(a, b); }, nearest_);
  for (size_t p = 0; p < touched_.size(); ++p) touched_[p] = nearest_[p] < INFINITY;
  const uint32_t sub_w = static_cast<uint32_t>(sub_w_);
  for (const Fragment& f : fragments_) {
    const uint32_t ky = f.sample / sub_w;
    const uint32_t kx = f.sample % sub_w;
    touched_[static_cast<size_t>(ky / static_cast<uint32_t>(ys)) * static_cast<size_t>(w) +
             static_cast<size_t>(kx / static_cast<uint32_t>(xs))] = 1;
  }
  any_touched_ = std::find(touched_.begin(), touched_.end(), uint8_t{1}) != touched_.end();
}

void BucketHider::resolve() {
  // Fragments grouped by sample, front to back; equal depths in arrival order.
  std::sort(fragments_.begin(), fragments_.end(), [](const Fragment& a, const Fragment& b) {
    if (a.sample != b.sample) return a.sample < b.sample;
    if (a.z != b.z) return a.z < b.z;
    if (a.sequence != b.sequence) return a.sequence < b.sequence;
    return a.micropolygon < b.micropolygon;
  });
  peak_bytes_ = (depth_.capacity() + sample_x_.capacity() + sample_y_.capacity() +
                 fragment_aovs_.capacity() + resolved_.capacity() + opaque_records_.capacity()) *
                    sizeof(float) +
                (depth_sequence_.capacity() + record_sequence_.capacity()) * sizeof(uint64_t) +
                opaque_winner_.capacity() * sizeof(uint32_t) +
                (row_out_.capacity() + col_out_.capacity()) * sizeof(size_t) +
                fragments_.capacity() * sizeof(Fragment) + pixel_pattern_.capacity() * sizeof(int) +
                touched_.capacity();
  mark_touched();
  if (!any_touched_) return;  // nothing was recorded: no fragments either
  // Opacity clamps to 1, so a threshold above 1 acts as 1: an opaque fragment reaches it.
  const float zt[3] = {std::min(settings_.zthreshold[0], 1.0f),
                       std::min(settings_.zthreshold[1], 1.0f),
                       std::min(settings_.zthreshold[2], 1.0f)};
  nearest_set_.resize(settings_.aovs.size());
  aov_value_.resize(static_cast<size_t>(aov_floats_));
  // Samples of touched pixels no opaque fragment reached: empty (no colour, no opacity, depth
  // FLT_MAX, AOVs 0) until the fragments below, if any, are composited over nothing. Those an
  // opaque fragment of add_grid's fast path reached: its record. Untouched pixels are not
  // written: resolved() and the filter know them empty.
  {
    const f4 head = {0, 0, 0, 0};
    const f4 tail = {0, 0, FLT_MAX, 0};
    static constexpr float empty_record[8] = {0, 0, 0, 0, 0, 0, FLT_MAX, 0};
    const int xs = pattern_.xsamples();
    const int ys = pattern_.ysamples();
    const int w = region_.width();
    const float* dz = depth_.data();
    const uint32_t* winner = opaque_winner_.data();
    for (int ky = 0; ky < sub_h_; ++ky) {
      float* out_row = resolved_.data() + row_out_[static_cast<size_t>(ky)];
      const uint8_t* touched_row = touched_.data() + static_cast<size_t>(ky / ys * w);
      for (int px = 0; px < w; ++px, dz += xs, winner += xs) {
        if (touched_row[px] == 0) continue;
        // The pixel row's samples lie stride_ floats apart.
        float* r = out_row + col_out_[static_cast<size_t>(px * xs)];
        if (aov_floats_ == 0) {
          // Each sample's 8 floats are copied from where they are (empty, its record, or
          // already in place) and its depth set, without a branch on which (they alternate
          // along the edges of what covers the pixel).
          for (int si = 0; si < xs; ++si, r += 8) {
            const bool reached = dz[si] < INFINITY;
            const bool recorded = reached && winner[si] != kInResolved;
            const float* record = opaque_records_.data() + 8 * size_t{recorded ? winner[si] : 0};
            const float* from = recorded ? record : reached ? r : empty_record;
            f8 v;
            std::memcpy(&v, from, sizeof v);
            v[sample_layout::depth] = reached ? dz[si] : FLT_MAX;
            std::memcpy(r, &v, sizeof v);
          }
          continue;
        }
        // With AOVs, add_grid's fast path records nothing (its opaque fragments all went
        // through store()): only the samples no opaque fragment reached are written.
        for (int si = 0; si < xs; ++si, r += stride_) {
          if (dz[si] < INFINITY) continue;
          store4(r, head);
          store4(r + 4, tail);
          std::fill(r + sample_layout::aovs, r + stride_, 0.0f);
        }
      }
    }
  }
  // Samples with only an opaque fragment (or none) are final already; the others are
  // composited here.
  for (size_t next = 0; next < fragments_.size();) {
    const uint32_t k = fragments_[next].sample;
    float* out = resolved_.data() + row_out_[k / static_cast<uint32_t>(sub_w_)] +
                 col_out_[k % static_cast<uint32_t>(sub_w_)];
    const float oz = depth_[k];
    const bool op_set = oz < INFINITY;
    const float op_c[3] = {out[sample_layout::color], out[sample_layout::color + 1],
                           out[sample_layout::color + 2]};
    const bool op_matte = out[sample_layout::opacity] == 0;
    std::copy(out + sample_layout::aovs, out + stride_, aov_value_.begin());
    std::fill(out, out + stride_, 0.0f);
    float* c = out + sample_layout::color;
    float* o = out + sample_layout::opacity;
    float* aov = out + sample_layout::aovs;
    float depth = FLT_MAX;
    float t[3] = {1, 1, 1};  // transmission of what lies in front
    float t_aov = 1;
    std::fill(nearest_set_.begin(), nearest_set_.end(), 0);

    // Blends one fragment behind what has been composited so far.
    auto composite = [&](const float* fc, const float* fo, bool matte, float z, const float* faov) {
      if (depth == FLT_MAX && fo[0] >= zt[0] && fo[1] >= zt[1] && fo[2] >= zt[2]) depth = z;
      const float mean_o = (fo[0] + fo[1] + fo[2]) / 3;
      size_t at = 0;
      for (size_t a = 0; a < settings_.aovs.size(); ++a) {
        const AovChannel& ch = settings_.aovs[a];
        for (int q = 0; q < ch.size; ++q) {
          const size_t i = at + static_cast<size_t>(q);
          if (ch.composite) {
            if (!matte) aov[i] += t_aov * mean_o * faov[i];
          } else if (!matte && !nearest_set_[a]) {
            aov[i] = faov[i];
          }
        }
        if (!matte) nearest_set_[a] = 1;
        at += static_cast<size_t>(ch.size);
      }
      t_aov *= 1 - mean_o;
      for (int q = 0; q < 3; ++q) {
        // A matte cuts a hole: it adds nothing and attenuates everything behind it.
        if (!matte) {
          c[q] += t[q] * fc[q];
          o[q] += t[q] * fo[q];
        }
        t[q] *= 1 - fo[q];
      }
    };

    for (; next < fragments_.size() && fragments_[next].sample == k; ++next) {
      const Fragment& f = fragments_[next];
      if (op_set && !(f.z < oz)) continue;
      composite(f.c, f.o, f.matte, f.z, fragment_aovs_.data() + f.aov_offset);
    }
    if (op_set) {
      static constexpr float one[3] = {1, 1, 1};
      composite(op_c, one, op_matte, oz, aov_value_.data());
    }
    out[sample_layout::depth] = depth;
  }
  // The storage keeps its capacity for the next reset(): a worker reuses one hider for all its
  // buckets, so memory stays at one bucket's worth per thread.
  fragments_.clear();
  fragment_aovs_.clear();
}

}  // namespace reyes
