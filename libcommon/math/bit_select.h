// Selects written on a float's bits. Loops over a grid that choose between two results per
// point vectorize only without branches, and the compiler may not turn `keep ? x / l : 0` into
// a select itself (under -ftrapping-math it must not divide where the source does not), so the
// quotient is computed at every point and chosen by these.
#pragma once

#include <cstdint>
#include <cstring>

namespace math {

// `keep` ? x : +0.
inline float or_zero(bool keep, float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits &= 0u - static_cast<uint32_t>(keep);
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}

// `take` ? x : y.
inline float pick(bool take, float x, float y) {
  uint32_t a, b;
  std::memcpy(&a, &x, sizeof a);
  std::memcpy(&b, &y, sizeof b);
  const uint32_t m = 0u - static_cast<uint32_t>(take);
  a = (a & m) | (b & ~m);
  std::memcpy(&x, &a, sizeof a);
  return x;
}

}  // namespace math
