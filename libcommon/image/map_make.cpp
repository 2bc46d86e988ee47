#include "image/map_make.h"

#include <algorithm>
#include <cmath>

namespace image {

namespace {

constexpr float kPi = 3.14159265358979323846f;

}  // namespace

std::optional<Wrap> parse_wrap(std::string_view name) {
  if (name == "black" || name == "nonperiodic" || name == "nowrap") return Wrap::black;
  if (name == "periodic") return Wrap::periodic;
  if (name == "clamp") return Wrap::clamp;
  if (name == "mirror") return Wrap::mirror;
  return std::nullopt;
}

std::string_view wrap_name(Wrap w) {
  switch (w) {
    case Wrap::black:
      return "black";
    case Wrap::periodic:
      return "periodic";
    case Wrap::clamp:
      return "clamp";
    case Wrap::mirror:
      return "mirror";
  }
  return "black";
}

std::optional<Resize> parse_resize(std::string_view name) {
  // PRMan's "-" variants (stretch instead of pad) resample the same way here.
  if (!name.empty() && name.back() == '-') name.remove_suffix(1);
  if (name == "none") return Resize::none;
  if (name == "up") return Resize::up;
  if (name == "down") return Resize::down;
  if (name == "round") return Resize::round;
  return std::nullopt;
}

CubeFaceCoord cube_face_coord(float rx, float ry, float rz, float fov_degrees) {
  // Forward, up and right axes of each face (4.4), as (axis index, sign) pairs.
  struct Axis {
    int i;
    float sign;
  };
  struct Face {
    Axis forward, up, right;
  };
  static constexpr Face kFaces[6] = {
      {{0, +1}, {1, +1}, {2, -1}},  // px
      {{0, -1}, {1, +1}, {2, +1}},  // nx
      {{1, +1}, {2, -1}, {0, +1}},  // py
      {{1, -1}, {2, +1}, {0, +1}},  // ny
      {{2, +1}, {1, +1}, {0, +1}},  // pz
      {{2, -1}, {1, +1}, {0, -1}},  // nz
  };
  const float r[3] = {rx, ry, rz};
  const float ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
  int axis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
  CubeFaceCoord c;
  c.face = axis * 2 + (r[axis] < 0 ? 1 : 0);
  const Face& f = kFaces[c.face];
  float k = 1.0f / std::tan(fov_degrees * kPi / 360.0f);
  float forward = r[f.forward.i] * f.forward.sign;
  if (forward == 0) forward = 1e-30f;  // only the zero vector gets here
  c.s = 0.5f + 0.5f * k * (r[f.right.i] * f.right.sign) / forward;
  c.t = 0.5f - 0.5f * k * (r[f.up.i] * f.up.sign) / forward;
  return c;
}

void latlong_coord(float rx, float ry, float rz, float* s, float* t) {
  float len = std::sqrt(rx * rx + ry * ry + rz * rz);
  if (len == 0) {
    *s = 0.5f;
    *t = 0.5f;
    return;
  }
  *s = 0.5f + std::atan2(ry, rx) / (2 * kPi);
  *t = std::acos(std::clamp(rz / len, -1.0f, 1.0f)) / kPi;
}

}  // namespace image
