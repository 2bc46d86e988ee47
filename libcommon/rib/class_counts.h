// How many values each storage class needs on a primitive (rib.md 5.1), and the structural
// checks of a primitive's positional arguments (index ranges, knot counts, tag arrays).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "rib/call.h"

namespace rib {

// Values per class; -1 where the count cannot be known (e.g. a basis-dependent count in an
// archive fragment whose Basis is unknown).
struct ClassCounts {
  int64_t uniform = 1;
  int64_t varying = -1;
  int64_t vertex = -1;
  int64_t facevarying = -1;

  int64_t of(StorageClass c) const;
};

struct BasisSteps {
  int ustep = 3;
  int vstep = 3;
  bool known = true;
};

// Class counts of a geometric primitive call, or nullopt when the request has no fixed counts
// (Procedural, Geometry, non-primitives). Structural inconsistencies (PointsPolygons indices
// that do not match nverts, a NuPatch knot vector of the wrong length, a missing "P", ...)
// set *error and return nullopt; *code says which RenderMan error it is.
std::optional<ClassCounts> primitive_counts(const Call& call, const BasisSteps& steps,
                                            std::string* error, base::ErrorCode* code);

}  // namespace rib
