// Stitching T-junctions between the diced pieces of one surface (geom::refine). Pieces are
// rectangles of their surface's integer lattice (SurfacePrimitive::lattice) diced at
// power-of-two rates, so along a shared edge the vertices of the coarser piece are vertices of
// the finer one too; a finer piece's boundary vertex that falls inside a coarser neighbour's
// edge segment is moved onto that segment's chord, evaluated by the neighbour itself. A surface
// closed in u or v (a full sphere's seam, a torus) is also stitched across its seam.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "geom/grid.h"
#include "geom/surface.h"

namespace geom {

struct StitchPiece {
  const SurfacePrimitive* piece = nullptr;
  int nu = 1;  // the rates it is diced at: powers of two
  int nv = 1;
};

class Stitcher {
 public:
  // `closed_u`: the lines u = extent.u0 and u = extent.u1 are the same curve (likewise v);
  // `extent` is the whole surface's lattice rectangle.
  Stitcher(std::vector<StitchPiece> pieces, const SurfacePrimitive::Lattice& extent, bool closed_u,
           bool closed_v);

  // Whether `surface` (a whole primitive) meets itself along u = 0 / u = 1 (and v = 0 / v = 1):
  // positions along both lines agree to 1e-6 of the bound's size at nine points.
  static void closure(const SurfacePrimitive& surface, bool* closed_u, bool* closed_v);

  // Moves the boundary vertices of `grid`, diced from pieces[k] at its rates, that lie strictly
  // inside a coarser neighbour's edge segment onto that segment. Returns how many moved.
  size_t stitch(size_t k, Grid& grid) const;

 private:
  // One side of a piece on a lattice line: the range along the line and the vertex spacing.
  struct Edge {
    int64_t a0, a1, spacing;
    uint32_t piece;
  };
  // For each lattice line, the edges of the pieces that start there (their u0 or v0 is the line)
  // and of those that end there, each list sorted by a0: on one side of a line the pieces do not
  // overlap, so the neighbour across an edge is found by binary search.
  struct Line {
    std::vector<Edge> starts, ends;
  };
  using Lines = std::map<int64_t, Line>;

  // Stitches one edge of piece k against `across` (the other side's edges, a starts list when
  // `across_starts`); returns moves.
  size_t stitch_edge(size_t k, Grid& grid, bool u_line, int fixed_index,
                     const std::vector<Edge>& across, bool across_starts) const;
  // False when stitch_edge(k, ..., across) certainly moves nothing: no coarser neighbour of
  // another piece overlaps that side of piece k.
  bool may_move(size_t k, bool u_line, const std::vector<Edge>& across) const;
  const std::vector<Edge>* side(const Lines& lines, int64_t line, bool starts) const;

  std::vector<StitchPiece> pieces_;
  Lines u_lines_, v_lines_;
  // Per piece, the lists its sides are stitched against (see the constructor), null for none.
  std::vector<std::array<const std::vector<Edge>*, 8>> sides_;
  SurfacePrimitive::Lattice extent_;
  bool closed_u_ = false, closed_v_ = false;
};

}  // namespace geom
