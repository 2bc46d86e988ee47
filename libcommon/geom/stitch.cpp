#include "geom/stitch.h"

#include <algorithm>
#include <cmath>

namespace geom {

void Stitcher::closure(const SurfacePrimitive& surface, bool* closed_u, bool* closed_v) {
  const Imath::Box3f b = surface.bound();
  const float size = b.isEmpty() ? 0.0f : (b.max - b.min).length();
  const float tol = 1e-6f * size;
  *closed_u = *closed_v = size > 0 && std::isfinite(size);
  for (int k = 0; k <= 8; ++k) {
    const float t = float(k) / 8;
    if ((surface.position(0, t) - surface.position(1, t)).length() > tol) *closed_u = false;
    if ((surface.position(t, 0) - surface.position(t, 1)).length() > tol) *closed_v = false;
  }
}

Stitcher::Stitcher(std::vector<StitchPiece> pieces, const SurfacePrimitive::Lattice& extent,
                   bool closed_u, bool closed_v)
    : pieces_(std::move(pieces)), extent_(extent), closed_u_(closed_u), closed_v_(closed_v) {
  for (size_t k = 0; k < pieces_.size(); ++k) {
    const StitchPiece& p = pieces_[k];
    const SurfacePrimitive::Lattice& l = p.piece->lattice();
    const int64_t su = (l.u1 - l.u0) / std::max(p.nu, 1), sv = (l.v1 - l.v0) / std::max(p.nv, 1);
    const auto id = static_cast<uint32_t>(k);
    u_lines_[l.u0].starts.push_back(Edge{l.v0, l.v1, sv, id});
    u_lines_[l.u1].ends.push_back(Edge{l.v0, l.v1, sv, id});
    v_lines_[l.v0].starts.push_back(Edge{l.u0, l.u1, su, id});
    v_lines_[l.v1].ends.push_back(Edge{l.u0, l.u1, su, id});
  }
  auto by_start = [](const Edge& a, const Edge& b) { return a.a0 < b.a0; };
  for (Lines* lines : {&u_lines_, &v_lines_})
    for (auto& [line, l] : *lines) {
      std::sort(l.starts.begin(), l.starts.end(), by_start);
      std::sort(l.ends.begin(), l.ends.end(), by_start);
    }
  // Each edge meets the pieces on the other side of its line: those ending where it starts and
  // starting where it ends; on a closed surface's seam also those at the opposite boundary.
  // Looked up here, once, so that stitching (per grid, later, from any thread) walks no map;
  // a list is kept only when some edge on it could make a vertex move (a coarser neighbour
  // overlapping the side), so most sides cost nothing when their grid is stitched.
  sides_.resize(pieces_.size());
  for (size_t k = 0; k < pieces_.size(); ++k) {
    const SurfacePrimitive::Lattice& l = pieces_[k].piece->lattice();
    auto find = [&](size_t slot, bool u_line, int64_t line, bool at_start) {
      const Lines& lines = u_line ? u_lines_ : v_lines_;
      const int64_t lo = u_line ? extent_.u0 : extent_.v0, hi = u_line ? extent_.u1 : extent_.v1;
      const bool closed = u_line ? closed_u_ : closed_v_;
      auto keep = [&](const std::vector<Edge>* e) {
        return e && may_move(k, u_line, *e) ? e : nullptr;
      };
      sides_[k][2 * slot] = keep(side(lines, line, !at_start));
      if (closed && at_start && line == lo) sides_[k][2 * slot + 1] = keep(side(lines, hi, false));
      if (closed && !at_start && line == hi) sides_[k][2 * slot + 1] = keep(side(lines, lo, true));
    };
    find(0, true, l.u0, true);
    find(1, true, l.u1, false);
    find(2, false, l.v0, true);
    find(3, false, l.v1, false);
  }
}

bool Stitcher::may_move(size_t k, bool u_line, const std::vector<Edge>& across) const {
  const StitchPiece& p = pieces_[k];
  const SurfacePrimitive::Lattice& l = p.piece->lattice();
  const int64_t a0 = u_line ? l.v0 : l.u0, a1 = u_line ? l.v1 : l.u1;
  const int n = u_line ? p.nv : p.nu;
  // stitch_edge()'s own early exits.
  if (n < 1 || (a1 - a0) % n != 0 || across.empty()) return false;
  const int64_t spacing = (a1 - a0) / n;
  // Every neighbour stitch_edge() can pick for a vertex in [a0, a1] starts at or before a1,
  // ends at or after a0, and is at or after the last one starting at or before a0.
  auto it = std::upper_bound(across.begin(), across.end(), a0,
                             [](int64_t v, const Edge& e) { return v < e.a0; });
  if (it != across.begin()) --it;
  for (; it != across.end() && it->a0 <= a1; ++it)
    if (it->piece != k && it->spacing > spacing && it->a1 >= a0) return true;
  return false;
}

const std::vector<Stitcher::Edge>* Stitcher::side(const Lines& lines, int64_t line,
                                                  bool starts) const {
  auto it = lines.find(line);
  if (it == lines.end()) return nullptr;
  return starts ? &it->second.starts : &it->second.ends;
}

size_t Stitcher::stitch(size_t k, Grid& grid) const {
  const StitchPiece& p = pieces_[k];
  if (grid.usize != p.nu + 1 || grid.vsize != p.nv + 1) return 0;
  size_t moved = 0;
  // The sides in the constructor's order (u0, u1, v0, v1; each its own line, then the seam):
  // corners are moved by the later side.
  const std::array<const std::vector<Edge>*, 8>& lists = sides_[k];
  const int fixed[4] = {0, p.nu, 0, p.nv};
  for (size_t slot = 0; slot < 4; ++slot) {
    const bool u_line = slot < 2, at_start = slot % 2 == 0;
    for (size_t n = 0; n < 2; ++n)
      if (const auto* e = lists[2 * slot + n])
        moved += stitch_edge(k, grid, u_line, fixed[slot], *e, !at_start);
  }
  return moved;
}

size_t Stitcher::stitch_edge(size_t k, Grid& grid, bool u_line, int fixed,
                             const std::vector<Edge>& across, bool across_starts) const {
  const StitchPiece& p = pieces_[k];
  const SurfacePrimitive::Lattice& l = p.piece->lattice();
  const int64_t a0 = u_line ? l.v0 : l.u0, a1 = u_line ? l.v1 : l.u1;
  const int n = u_line ? p.nv : p.nu;
  if (n < 1 || (a1 - a0) % n != 0 || across.empty()) return 0;
  const int64_t spacing = (a1 - a0) / n;
  size_t moved = 0;
  // Consecutive vertices share their neighbour's vertices (the end of one segment starts the
  // next; a segment holds several finer vertices when the rates differ by more than two), so
  // the last two positions evaluated are kept: the same call, the same bits.
  struct Cached {
    uint32_t piece = UINT32_MAX;
    int64_t a = 0;
    Imath::V3f p{0, 0, 0};
  };
  Cached cache[2];
  int next_slot = 0;
  // The neighbour whose range holds `a`: the last one starting at or before it. `a` grows
  // with j, so that one is found by walking the sorted list once, not searched per vertex.
  auto it = std::upper_bound(across.begin(), across.end(), a0,
                             [](int64_t v, const Edge& e) { return v < e.a0; });
  for (int j = 0; j <= n; ++j) {
    const int64_t a = a0 + j * spacing;
    while (it != across.end() && it->a0 <= a) ++it;
    if (it == across.begin()) continue;
    const Edge& e = *(it - 1);
    if (e.piece == k || e.spacing <= spacing || a > e.a1) continue;
    if ((a - e.a0) % e.spacing == 0) continue;  // a vertex of the neighbour too
    const int64_t aa = e.a0 + (a - e.a0) / e.spacing * e.spacing, ab = aa + e.spacing;
    const SurfacePrimitive& nb = *pieces_[e.piece].piece;
    // The neighbour's own local coordinates of its two vertices around `a`: its range along
    // the line is the edge's, and it starts on the line exactly when it is in a starts list.
    const int64_t n0 = e.a0, n1 = e.a1;
    const float fixed_local = across_starts ? 0.0f : 1.0f;
    const float ta = static_cast<float>(double(aa - n0) / double(n1 - n0));
    const float tb = static_cast<float>(double(ab - n0) / double(n1 - n0));
    auto at = [&](int64_t lattice, float t) {
      for (const Cached& c : cache)
        if (c.piece == e.piece && c.a == lattice) return c.p;
      const Imath::V3f pos = u_line ? nb.position(fixed_local, t) : nb.position(t, fixed_local);
      cache[next_slot] = Cached{e.piece, lattice, pos};
      next_slot ^= 1;
      return pos;
    };
    const Imath::V3f pa = at(aa, ta);
    const Imath::V3f pb = at(ab, tb);
    const float w = static_cast<float>(double(a - aa) / double(ab - aa));
    const size_t idx = u_line ? grid.index(fixed, j) : grid.index(j, fixed);
    grid.P[idx] = pa + (pb - pa) * w;
    ++moved;
  }
  return moved;
}

}  // namespace geom
