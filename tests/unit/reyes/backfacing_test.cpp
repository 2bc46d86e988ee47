// Back-facing grids dropped before shading (Sides 1): the facing test itself on hand-made quads,
// and whole renders whose pixels must be bit-identical to the same scene shaded in full. A
// surface that assigns P (to itself) makes the renderer shade every grid, since it cannot know
// where the grid ends up; one that does not lets it drop the grids facing away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "image/backend.h"
#include "image/image.h"
#include "reyes/grid.h"
#include "reyes/render_stream.h"

namespace {

namespace fs = std::filesystem;
using reyes::every_micropolygon_faces_away;
using reyes::FaceCull;

// One quad (0,0) (1,0) (1,1) (0,1), in vertex order (i,j), (i+1,j), (i,j+1), (i+1,j+1) of a
// 2 × 2 grid: the shoelace sum over (i,j) → (i+1,j) → (i+1,j+1) → (i,j+1) is
// 0·0−1·0 + 1·1−1·0 + 1·1−0·1 + 0·0−0·1 = 2 > 0.
const std::vector<float> kPositive = {0, 0, 1, 0, 0, 1, 1, 1};

TEST(FacingTest, OneQuadBySign) {
  EXPECT_TRUE(every_micropolygon_faces_away(kPositive.data(), 2, 2, 2, FaceCull::positive_area));
  EXPECT_FALSE(every_micropolygon_faces_away(kPositive.data(), 2, 2, 2, FaceCull::negative_area));
  EXPECT_FALSE(every_micropolygon_faces_away(kPositive.data(), 2, 2, 2, FaceCull::none));
  // Mirrored in x: the sum is −2.
  const std::vector<float> negative = {0, 0, -1, 0, 0, 1, -1, 1};
  EXPECT_TRUE(every_micropolygon_faces_away(negative.data(), 2, 2, 2, FaceCull::negative_area));
  EXPECT_FALSE(every_micropolygon_faces_away(negative.data(), 2, 2, 2, FaceCull::positive_area));
}

TEST(FacingTest, StrideSkipsDepth) {
  // x, y, z per vertex, as ShadedGrid::p holds them; z must not enter the sum.
  const std::vector<float> xyz = {0, 0, 5, 1, 0, -7, 0, 1, 9, 1, 1, 1e30f};
  EXPECT_TRUE(every_micropolygon_faces_away(xyz.data(), 3, 2, 2, FaceCull::positive_area));
}

TEST(FacingTest, OneQuadTheOtherWayKeepsTheGrid) {
  // 3 × 2 vertices: the left quad has sum +2 (as kPositive), the right one is folded back
  // over it: x = 1, 0.5 (y = 0, 1) → sum over (1,0) (0.5,0) (0.5,1) (1,1) is −1.
  const std::vector<float> xy = {0, 0, 1, 0, 0.5f, 0, 0, 1, 1, 1, 0.5f, 1};
  EXPECT_FALSE(every_micropolygon_faces_away(xy.data(), 2, 3, 2, FaceCull::positive_area));
  EXPECT_FALSE(every_micropolygon_faces_away(xy.data(), 2, 3, 2, FaceCull::negative_area));
}

TEST(FacingTest, DegenerateOrNotANumberIsKept) {
  const std::vector<float> flat = {0, 0, 1, 0, 0, 0, 1, 0};  // sum 0: neither sign
  EXPECT_FALSE(every_micropolygon_faces_away(flat.data(), 2, 2, 2, FaceCull::positive_area));
  EXPECT_FALSE(every_micropolygon_faces_away(flat.data(), 2, 2, 2, FaceCull::negative_area));
  std::vector<float> nan = kPositive;
  nan[6] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(every_micropolygon_faces_away(nan.data(), 2, 2, 2, FaceCull::positive_area));
  // Fewer than 2 × 2 vertices: no micropolygon, nothing to say.
  EXPECT_FALSE(every_micropolygon_faces_away(kPositive.data(), 2, 1, 4, FaceCull::positive_area));
}

class BackfacingRender : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ribkit_backfacing_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The same colour, one of them assigning P (to P + 0: the same point).
    const std::string body =
        "  Oi = Os;\n  Ci = Os * Cs * (0.25 + 0.75 * abs(normalize(N) . normalize(I)));\n}\n";
    std::ofstream(dir_ / "keep_p.sl") << "surface keep_p() {\n" << body;
    std::ofstream(dir_ / "move_p.sl") << "surface move_p() {\n  P = P + vector(0, 0, 0);\n" << body;
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Result {
    reyes::FrameStats stats;
    image::Image image;
  };

  // A perspective view of spheres and a torus (one of them with the orientation flipped) with
  // the given surface and Sides, rendered to float pixels.
  Result render(const std::string& surface, int sides, const std::string& name) {
    const std::string out = (dir_ / (name + ".exr")).string();
    std::string rib = "Option \"searchpath\" \"shader\" [\"" + dir_.string() + ":&\"]\n";
    rib += "Display \"" + out + "\" \"file\" \"rgba\"\nQuantize \"rgba\" 0 0 0 0\n";
    // No occlusion culling (it needs zthreshold 1): which pieces are diced then never depends
    // on the grids dropped, so the counts below are exact identities.
    rib += "Option \"limits\" \"zthreshold\" [0.5 0.5 0.5]\n";
    rib +=
        "Format 320 240 1\nPixelSamples 2 2\nShadingRate 1\nProjection \"perspective\" \"fov\" 40\n"
        "Translate 0 0 8\nWorldBegin\n";
    rib += "Surface \"" + surface + "\"\nSides " + std::to_string(sides) + "\n";
    rib += "AttributeBegin Translate -1.5 0 0 Sphere 1 -1 1 360 AttributeEnd\n";
    rib +=
        "AttributeBegin Translate 1.5 0 0 Orientation \"rh\" Color [1 0.5 0.2] "
        "Sphere 1 -1 1 360 AttributeEnd\n";
    rib += "AttributeBegin Translate 0 1.2 1 Rotate 60 1 0 0 Torus 1 0.3 0 360 360 AttributeEnd\n";
    rib += "WorldEnd\n";
    std::ofstream(dir_ / (name + ".rib")) << rib;
    base::CollectingSink sink;
    base::Diagnostics diag(sink);
    reyes::RenderOverrides o;
    o.threads = 2;
    std::vector<reyes::FrameStats> frames =
        reyes::render_stream({(dir_ / (name + ".rib")).string()}, o, image::direct_backend(), diag);
    for (const base::Diagnostic& d : sink.messages) ADD_FAILURE() << d.message;
    Result r;
    if (frames.size() == 1) r.stats = frames[0];
    r.image = image::read(out);
    return r;
  }

  fs::path dir_;
};

TEST_F(BackfacingRender, DroppedGridsLeaveThePixelsAlone) {
  const Result all = render("move_p", 1, "all");
  const Result culled = render("keep_p", 1, "culled");
  // The P-assigning surface is shaded everywhere.
  EXPECT_EQ(all.stats.backfacing_grids, 0u);
  EXPECT_EQ(all.stats.backfacing_points, 0u);
  // The far half of each sphere faces away from the eye (N·(P − E) > 0 there), so at least a
  // quarter of the vertices lie on grids entirely facing away.
  EXPECT_GT(culled.stats.backfacing_grids, 0u);
  EXPECT_GE(4 * culled.stats.backfacing_points,
            culled.stats.shaded_points + culled.stats.backfacing_points);
  // Same dicing: every vertex is either shaded or dropped.
  EXPECT_EQ(culled.stats.occlusion_tests + all.stats.occlusion_tests, 0u);
  EXPECT_EQ(culled.stats.grids, all.stats.grids);
  EXPECT_EQ(culled.stats.shaded_points + culled.stats.backfacing_points, all.stats.shaded_points);
  // Same samples hit, same pixels, bit for bit.
  EXPECT_EQ(culled.stats.sample_hits, all.stats.sample_hits);
  ASSERT_EQ(culled.image.pixels.size(), all.image.pixels.size());
  ASSERT_FALSE(all.image.pixels.empty());
  size_t differ = 0;
  for (size_t i = 0; i < all.image.pixels.size(); ++i) {
    if (std::memcmp(&all.image.pixels[i], &culled.image.pixels[i], sizeof(float)) != 0) ++differ;
  }
  EXPECT_EQ(differ, 0u);
  // Not a blank frame: the objects cover part of it.
  size_t covered = 0;
  for (int y = 0; y < all.image.height; ++y)
    for (int x = 0; x < all.image.width; ++x) covered += all.image.at(x, y, 3) > 0 ? 1 : 0;
  EXPECT_GT(covered, all.image.pixel_count() / 10);
}

TEST_F(BackfacingRender, TwoSidedSurfacesAreAllShaded) {
  const Result two = render("keep_p", 2, "two");
  EXPECT_EQ(two.stats.backfacing_grids, 0u);
  EXPECT_GT(two.stats.shaded_points, 0u);
}

}  // namespace
