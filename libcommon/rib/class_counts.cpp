#include "rib/class_counts.h"

#include <algorithm>
#include <numeric>

namespace rib {
namespace {

int64_t sum(const std::vector<int32_t>& v) {
  int64_t s = 0;
  for (int32_t x : v) s += x;
  return s;
}

bool all_non_negative(const std::vector<int32_t>& v) {
  return std::all_of(v.begin(), v.end(), [](int32_t x) { return x >= 0; });
}

// Number of positions given by P (3 per point), Pw (4) or Pz (1); -1 when none is present.
int64_t position_count(const Call& call, bool allow_pz) {
  if (const Param* p = call.find("P")) return static_cast<int64_t>(p->floats.size() / 3);
  if (const Param* p = call.find("Pw")) return static_cast<int64_t>(p->floats.size() / 4);
  if (allow_pz)
    if (const Param* p = call.find("Pz")) return static_cast<int64_t>(p->floats.size());
  return -1;
}

struct Checker {
  std::string* error;
  base::ErrorCode* code;
  std::optional<ClassCounts> fail(base::ErrorCode c, std::string message) {
    *code = c;
    *error = std::move(message);
    return std::nullopt;
  }
  std::optional<ClassCounts> missing_position() {
    return fail(base::ErrorCode::missingdata, "missing position data (\"P\")");
  }
};

// Products of counts from the file: a hostile file may ask for 2^31 x 2^31 points. Saturates,
// and primitive_counts refuses anything that large.
constexpr int64_t kTooLarge = int64_t{1} << 48;
int64_t mul(int64_t a, int64_t b) {
  int64_t r;
  if (__builtin_mul_overflow(a, b, &r) || r > kTooLarge || r < -kTooLarge) return kTooLarge;
  return r;
}

int64_t max_index_plus_one(const std::vector<int32_t>& indices) {
  int64_t m = -1;
  for (int32_t i : indices) m = std::max<int64_t>(m, i);
  return m + 1;
}

// Segments of one bicubic direction; -1 when the count of points does not fit the step.
int64_t cubic_segments(int64_t n, int step, bool periodic) {
  if (step <= 0) return -1;
  if (periodic) return n % step == 0 ? n / step : -1;
  if (n < 4 || (n - 4) % step != 0) return -1;
  return (n - 4) / step + 1;
}

}  // namespace

int64_t ClassCounts::of(StorageClass c) const {
  switch (c) {
    case StorageClass::constant:
      return 1;
    case StorageClass::uniform:
      return uniform;
    case StorageClass::varying:
      return varying;
    case StorageClass::vertex:
      return vertex;
    case StorageClass::facevarying:
    case StorageClass::facevertex:
      return facevarying;
  }
  return -1;
}

namespace {

std::optional<ClassCounts> counts_of(const Call& call, const BasisSteps& steps, std::string* error,
                                     base::ErrorCode* code) {
  Checker check{error, code};
  const auto& a = call.args;
  ClassCounts c;
  using base::ErrorCode;
  switch (call.id) {
    case RequestId::Sphere:
    case RequestId::Cone:
    case RequestId::Cylinder:
    case RequestId::Hyperboloid:
    case RequestId::Paraboloid:
    case RequestId::Disk:
    case RequestId::Torus:
      c.varying = c.vertex = c.facevarying = 4;
      return c;
    case RequestId::Polygon:
    case RequestId::Points: {
      int64_t n = position_count(call, false);
      if (n < 0) return check.missing_position();
      c.varying = c.vertex = c.facevarying = n;
      return c;
    }
    case RequestId::GeneralPolygon: {
      if (!all_non_negative(a[0].ints))
        return check.fail(ErrorCode::consistency, "negative vertex count");
      int64_t n = sum(a[0].ints);
      if (position_count(call, false) < 0) return check.missing_position();
      c.varying = c.vertex = c.facevarying = n;
      return c;
    }
    case RequestId::PointsPolygons:
    case RequestId::PointsGeneralPolygons: {
      bool general = call.id == RequestId::PointsGeneralPolygons;
      const auto& nverts = general ? a[1].ints : a[0].ints;
      const auto& verts = general ? a[2].ints : a[1].ints;
      if (!all_non_negative(a[0].ints) || (general && !all_non_negative(a[1].ints)))
        return check.fail(ErrorCode::consistency, "negative loop or vertex count");
      if (general && sum(a[0].ints) != static_cast<int64_t>(nverts.size()))
        return check.fail(ErrorCode::consistency,
                          "nloops adds up to " + std::to_string(sum(a[0].ints)) + " but " +
                              std::to_string(nverts.size()) + " loops are given");
      if (sum(nverts) != static_cast<int64_t>(verts.size()))
        return check.fail(ErrorCode::consistency,
                          "nvertices adds up to " + std::to_string(sum(nverts)) + " but " +
                              std::to_string(verts.size()) + " vertex indices are given");
      if (!all_non_negative(verts)) return check.fail(ErrorCode::consistency, "negative index");
      if (position_count(call, false) < 0) return check.missing_position();
      c.uniform = static_cast<int64_t>(a[0].ints.size());
      c.varying = c.vertex = max_index_plus_one(verts);
      c.facevarying = static_cast<int64_t>(verts.size());
      return c;
    }
    case RequestId::Patch: {
      const std::string& type = a[0].s;
      if (position_count(call, true) < 0) return check.missing_position();
      c.varying = c.facevarying = 4;
      if (type == "bilinear") {
        c.vertex = 4;
      } else if (type == "bicubic") {
        c.vertex = 16;
      } else {
        return check.fail(ErrorCode::badtoken, "unknown patch type \"" + type + "\"");
      }
      return c;
    }
    case RequestId::PatchMesh: {
      const std::string& type = a[0].s;
      int64_t nu = a[1].i, nv = a[3].i;
      const std::string& uwrap = a[2].s;
      const std::string& vwrap = a[4].s;
      for (const std::string* w : {&uwrap, &vwrap})
        if (*w != "periodic" && *w != "nonperiodic")
          return check.fail(ErrorCode::badtoken, "unknown wrap mode \"" + *w + "\"");
      bool up = uwrap == "periodic", vp = vwrap == "periodic";
      if (position_count(call, true) < 0) return check.missing_position();
      c.vertex = mul(nu, nv);
      if (type == "bilinear") {
        if (nu < 2 || nv < 2)
          return check.fail(ErrorCode::consistency, "bilinear patch mesh needs nu, nv >= 2");
        int64_t nup = up ? nu : nu - 1, nvp = vp ? nv : nv - 1;
        c.uniform = mul(nup, nvp);
        c.varying = mul(nu, nv);
        c.facevarying = mul(4, mul(nup, nvp));
      } else if (type == "bicubic") {
        if (!steps.known) {
          c.uniform = c.varying = c.facevarying = -1;
          return c;
        }
        int64_t nup = cubic_segments(nu, steps.ustep, up);
        int64_t nvp = cubic_segments(nv, steps.vstep, vp);
        if (nup < 0 || nvp < 0)
          return check.fail(ErrorCode::consistency, "bicubic patch mesh of " + std::to_string(nu) +
                                                        " x " + std::to_string(nv) +
                                                        " points does not fit basis steps " +
                                                        std::to_string(steps.ustep) + " and " +
                                                        std::to_string(steps.vstep));
        c.uniform = mul(nup, nvp);
        c.varying = mul(up ? nup : nup + 1, vp ? nvp : nvp + 1);
        c.facevarying = mul(4, mul(nup, nvp));
      } else {
        return check.fail(ErrorCode::badtoken, "unknown patch type \"" + type + "\"");
      }
      return c;
    }
    case RequestId::NuPatch: {
      int64_t nu = a[0].i, uorder = a[1].i, nv = a[5].i, vorder = a[6].i;
      if (uorder < 1 || vorder < 1 || nu < uorder || nv < vorder)
        return check.fail(ErrorCode::consistency, "NuPatch needs n >= order >= 1 in u and v");
      if (static_cast<int64_t>(a[2].floats.size()) != nu + uorder)
        return check.fail(ErrorCode::consistency,
                          "u knot vector needs " + std::to_string(nu + uorder) + " values, got " +
                              std::to_string(a[2].floats.size()));
      if (static_cast<int64_t>(a[7].floats.size()) != nv + vorder)
        return check.fail(ErrorCode::consistency,
                          "v knot vector needs " + std::to_string(nv + vorder) + " values, got " +
                              std::to_string(a[7].floats.size()));
      if (position_count(call, false) < 0) return check.missing_position();
      int64_t su = nu - uorder + 1, sv = nv - vorder + 1;
      c.uniform = mul(su, sv);
      c.varying = mul(su + 1, sv + 1);
      c.vertex = mul(nu, nv);
      c.facevarying = mul(4, mul(su, sv));
      return c;
    }
    case RequestId::SubdivisionMesh:
    case RequestId::HierarchicalSubdivisionMesh: {
      const auto& nverts = a[1].ints;
      const auto& verts = a[2].ints;
      if (!all_non_negative(nverts) || !all_non_negative(verts))
        return check.fail(ErrorCode::consistency, "negative vertex count or index");
      if (sum(nverts) != static_cast<int64_t>(verts.size()))
        return check.fail(ErrorCode::consistency,
                          "nvertices adds up to " + std::to_string(sum(nverts)) + " but " +
                              std::to_string(verts.size()) + " vertex indices are given");
      if (a.size() > 3 && a.size() < (call.id == RequestId::SubdivisionMesh ? 7u : 8u))
        return check.fail(ErrorCode::syntax, "tags need nargs, intargs and floatargs");
      if (a.size() > 3) {
        size_t per_tag = call.id == RequestId::SubdivisionMesh ? 2 : 3;
        const auto& tags = a[3].strings;
        const auto& nargs = a[4].ints;
        if (nargs.size() != per_tag * tags.size())
          return check.fail(ErrorCode::consistency, std::to_string(tags.size()) + " tags need " +
                                                        std::to_string(per_tag * tags.size()) +
                                                        " nargs values, got " +
                                                        std::to_string(nargs.size()));
        int64_t nint = 0, nfloat = 0, nstring = 0;
        for (size_t t = 0; t < tags.size(); ++t) {
          nint += nargs[per_tag * t];
          nfloat += nargs[per_tag * t + 1];
          if (per_tag == 3) nstring += nargs[per_tag * t + 2];
        }
        if (nint != static_cast<int64_t>(a[5].ints.size()) ||
            nfloat != static_cast<int64_t>(a[6].floats.size()) ||
            (per_tag == 3 && a.size() > 7 && nstring != static_cast<int64_t>(a[7].strings.size())))
          return check.fail(ErrorCode::consistency,
                            "tag argument arrays do not match the counts in nargs");
      }
      if (position_count(call, false) < 0) return check.missing_position();
      c.uniform = static_cast<int64_t>(nverts.size());
      c.varying = c.vertex = max_index_plus_one(verts);
      c.facevarying = static_cast<int64_t>(verts.size());
      return c;
    }
    case RequestId::Curves: {
      const std::string& type = a[0].s;
      const auto& nv = a[1].ints;
      const std::string& wrap = a[2].s;
      if (wrap != "periodic" && wrap != "nonperiodic")
        return check.fail(ErrorCode::badtoken, "unknown wrap mode \"" + wrap + "\"");
      bool periodic = wrap == "periodic";
      if (position_count(call, false) < 0) return check.missing_position();
      c.uniform = static_cast<int64_t>(nv.size());
      c.vertex = sum(nv);
      if (type == "linear") {
        for (int32_t n : nv)
          if (n < (periodic ? 3 : 2))
            return check.fail(ErrorCode::consistency, "linear curve with too few vertices");
        c.varying = c.vertex;
      } else if (type == "cubic") {
        if (!steps.known) {
          c.varying = -1;
        } else {
          c.varying = 0;
          for (int32_t n : nv) {
            int64_t seg = cubic_segments(n, steps.vstep, periodic);
            if (seg < 0)
              return check.fail(ErrorCode::consistency, "cubic curve of " + std::to_string(n) +
                                                            " vertices does not fit basis step " +
                                                            std::to_string(steps.vstep));
            c.varying += periodic ? seg : seg + 1;
          }
        }
      } else {
        return check.fail(ErrorCode::badtoken, "unknown curve type \"" + type + "\"");
      }
      c.facevarying = c.varying;
      return c;
    }
    case RequestId::NuCurves: {
      if (position_count(call, false) < 0) return check.missing_position();
      c.uniform = static_cast<int64_t>(a[0].ints.size());
      c.vertex = sum(a[0].ints);
      return c;
    }
    case RequestId::Blobby: {
      int64_t n = a[0].i;
      if (n < 0) return check.fail(ErrorCode::consistency, "negative leaf count");
      c.varying = c.vertex = c.facevarying = n;
      return c;
    }
    default:
      return std::nullopt;
  }
}

}  // namespace

std::optional<ClassCounts> primitive_counts(const Call& call, const BasisSteps& steps,
                                            std::string* error, base::ErrorCode* code) {
  std::optional<ClassCounts> c = counts_of(call, steps, error, code);
  if (c && (c->uniform >= kTooLarge || c->varying >= kTooLarge || c->vertex >= kTooLarge ||
            c->facevarying >= kTooLarge)) {
    *code = base::ErrorCode::limit;
    *error = "primitive too large (more than 2^48 values in one class)";
    return std::nullopt;
  }
  return c;
}

}  // namespace rib
