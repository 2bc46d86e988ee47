// Transform precision: a camera and a world both 10^7 units from the origin. The composed
// object → camera matrix must be as accurate as if the scene were at the origin, so the stack
// composes in double and rounds once.
#include <gtest/gtest.h>

#include <cmath>

#include "graphics_harness.h"

namespace {

using graphics_test::Scene;

Imath::M44f first_sphere(const std::string& rib) {
  Scene r;
  Imath::M44f m;
  bool seen = false;
  r.after = [&](const rib::Call& c, state::Effect) {
    if (c.id == rib::RequestId::Sphere && !seen) {
      m = r.gs.transform();
      seen = true;
    }
  };
  r.parse(rib);
  EXPECT_EQ(r.errors(), 0u) << r.messages();
  EXPECT_TRUE(seen);
  return m;
}

TEST(TransformPrecision, FarTranslationsCancelThroughARotation) {
  // World → camera: translate by -t, rotate, move 5 along the view; the object sits at +t.
  // Exactly, object → camera is Rotate · Translate 0 0 5; each translation is a float
  // (integers below 2^25), so only the composition can lose accuracy. In float the rotated
  // translations of size 3.7e7 cancel to within a few units (ulp 4); in double to 1e-8.
  const std::string far =
      "Translate 0 0 5\nRotate 30 1 1 0\nTranslate -10000000 -20000000 30000000\n"
      "WorldBegin\nTranslate 10000000 20000000 -30000000\nSphere 1 -1 1 360\nWorldEnd\n";
  const std::string near =
      "Translate 0 0 5\nRotate 30 1 1 0\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n";
  const Imath::M44f a = first_sphere(far), b = first_sphere(near);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a[i][j], b[i][j], 1e-6) << i << "," << j;
  // The translation row, independently: the origin lands 5 units down the view axis.
  EXPECT_NEAR(a[3][0], 0, 1e-6);
  EXPECT_NEAR(a[3][1], 0, 1e-6);
  EXPECT_NEAR(a[3][2], 5, 1e-6);
}

TEST(TransformPrecision, IdentityInTheWorldKeepsTheFullPrecisionCamera) {
  // Identity returns to world → camera; its precise form must survive WorldBegin, or the
  // cancellation below would be done against a rounded camera.
  const std::string far =
      "Translate 0 0 5\nRotate 30 1 1 0\nTranslate -10000000 -20000000 30000000\n"
      "WorldBegin\nTranslate 1 1 1\nIdentity\nTranslate 10000000 20000000 -30000000\n"
      "Sphere 1 -1 1 360\nWorldEnd\n";
  const Imath::M44f a = first_sphere(far);
  EXPECT_NEAR(a[3][0], 0, 1e-6);
  EXPECT_NEAR(a[3][1], 0, 1e-6);
  EXPECT_NEAR(a[3][2], 5, 1e-6);
}

TEST(TransformPrecision, AttributeBlocksRestoreThePreciseMatrix) {
  const std::string far =
      "Translate -10000000 0 5\nWorldBegin\nAttributeBegin\nTranslate 0.5 0 0\nAttributeEnd\n"
      "TransformBegin\nRotate 10 0 0 1\nTransformEnd\n"
      "Translate 10000000 0 0\nSphere 1 -1 1 360\nWorldEnd\n";
  const Imath::M44f a = first_sphere(far);
  EXPECT_NEAR(a[3][0], 0, 1e-6);
  EXPECT_NEAR(a[3][2], 5, 1e-6);
  EXPECT_NEAR(a[0][0], 1, 1e-7);
}

}  // namespace
