#include "reyes/grid.h"

namespace reyes {

ShadedGrid ShadedGrid::sized(int usize, int vsize) {
  ShadedGrid g;
  g.usize = usize;
  g.vsize = vsize;
  g.p.assign(g.vertex_count() * 3, 0.0f);
  g.ci.assign(g.vertex_count() * 3, 0.0f);
  g.oi.assign(g.vertex_count() * 3, 0.0f);
  return g;
}

std::string ShadedGrid::check() const {
  if (usize < 2 || vsize < 2) return "a grid needs at least 2 x 2 vertices";
  const size_t n = vertex_count();
  if (p.size() != 3 * n) return "P has the wrong number of values";
  if (ci.size() != 3 * n) return "Ci has the wrong number of values";
  if (oi.size() != 3 * n) return "Oi has the wrong number of values";
  for (const GridAov& a : aovs) {
    if (a.size < 1 || a.values.size() != static_cast<size_t>(a.size) * n) {
      std::string why = "output variable '";
      why += a.name;
      why += "' has the wrong number of values";
      return why;
    }
  }
  return {};
}

bool every_micropolygon_faces_away(const float* xy, size_t stride, int usize, int vsize,
                                   FaceCull cull) {
  if (cull == FaceCull::none || usize < 2 || vsize < 2) return false;
  const size_t nu = static_cast<size_t>(usize);
  for (size_t j = 0; j + 1 < static_cast<size_t>(vsize); ++j) {
    for (size_t i = 0; i + 1 < nu; ++i) {
      const size_t vid[4] = {j * nu + i, j * nu + i + 1, (j + 1) * nu + i + 1, (j + 1) * nu + i};
      const float area = quad_shoelace(xy + stride * vid[0], xy + stride * vid[1],
                                       xy + stride * vid[2], xy + stride * vid[3]);
      if (!faces_away(cull, area)) return false;
    }
  }
  return true;
}

}  // namespace reyes
