// A shaded micropolygon grid: what the shading side hands to the hider. Vertices are already
// projected (raster x, y) and shaded (Ci, Oi); the hider needs nothing else.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace reyes {

// How colours vary over one micropolygon (Attribute ShadingInterpolation, shading.md 6.4).
enum class ShadingInterpolation : uint8_t {
  constant,  // the whole micropolygon takes the values of its first vertex (i, j)
  smooth,    // values are interpolated bilinearly from the four vertices
};

// Which micropolygons the hider drops by the sign of their raster-space area, the shoelace sum
// over (i,j), (i+1,j), (i+1,j+1), (i,j+1) with raster y pointing down. The scene side picks the
// sign that means "facing away" from Sides, Orientation and the handedness of the transform.
enum class FaceCull : uint8_t { none, negative_area, positive_area };

// An output variable (AOV) carried per vertex: `size` floats per vertex in `values`.
struct GridAov {
  std::string name;
  int size = 1;
  std::vector<float> values;  // usize * vsize * size
};

// usize × vsize vertices (at least 2 × 2), stored row by row: vertex (i, j) (i along u, j along
// v) is index j * usize + i. Micropolygon (i, j) is the quad of vertices (i,j), (i+1,j),
// (i+1,j+1), (i,j+1).
struct ShadedGrid {
  int usize = 0;
  int vsize = 0;
  std::vector<float> p;   // 3 per vertex: raster x, raster y, camera-space z
  std::vector<float> ci;  // 3 per vertex, premultiplied by Oi (shading.md 5.6)
  std::vector<float> oi;  // 3 per vertex, opacity
  std::vector<GridAov> aovs;
  bool matte = false;  // Matte 1: resolved like geometry, contributes neither colour nor alpha
  ShadingInterpolation interpolation = ShadingInterpolation::constant;
  FaceCull cull = FaceCull::none;

  size_t vertex_count() const {
    return static_cast<size_t>(usize > 0 ? usize : 0) * static_cast<size_t>(vsize > 0 ? vsize : 0);
  }
  // A grid of usize × vsize vertices with every array sized (zero-filled).
  static ShadedGrid sized(int usize, int vsize);
  // Empty when the arrays match the sizes; otherwise a sentence saying what is wrong.
  std::string check() const;
};

// Twice the signed raster area of the quad a, b, c, d (each x then y): the shoelace sum in the
// one order of operations that the hider and every_micropolygon_faces_away both use, so that
// they agree bit for bit.
inline float quad_shoelace(const float* a, const float* b, const float* c, const float* d) {
  const float* const q[4] = {a, b, c, d};
  float area = 0;
  for (int k = 0; k < 4; ++k) {
    const float* s = q[k];
    const float* t = q[(k + 1) % 4];
    area += s[0] * t[1] - t[0] * s[1];
  }
  return area;
}

// Whether `cull` drops a micropolygon whose quad_shoelace is `area` (zero and NaN never are).
inline bool faces_away(FaceCull cull, float area) {
  return (cull == FaceCull::negative_area && area < 0) ||
         (cull == FaceCull::positive_area && area > 0);
}

// True when the hider's facing test (FaceCull) drops every micropolygon of a usize × vsize grid
// whose raster x, y are xy[stride * v], xy[stride * v + 1] for vertex v: each quad's shoelace sum
// is formed in the hider's order (so the answer is exact, not a tolerance) and has the culled
// sign. False for FaceCull::none, for grids smaller than 2 × 2 and whenever some quad's sum is
// zero or not a number (the hider keeps those, or drops them by other tests).
bool every_micropolygon_faces_away(const float* xy, size_t stride, int usize, int vsize,
                                   FaceCull cull);

}  // namespace reyes
