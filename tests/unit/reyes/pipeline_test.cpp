// The bucket pipeline (reyes/pipeline.h) on synthetic primitives: camera-space rectangles
// facing an orthographic camera, shaded with a constant colour. The reference is the
// all-at-once path the renderer used before: geom::refine of each primitive in order, every
// grid handed to BucketRenderer::add_grid, then render().
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geom/geometry.h"
#include "reyes/framebuffer.h"
#include "reyes/pipeline.h"

namespace {

// The rectangle [x0, x1] × [y0, y1] at depth z (camera space); splits across its longer side.
class Rect final : public geom::Primitive {
 public:
  Rect(float x0, float y0, float x1, float y1, float z)
      : x0_(x0), y0_(y0), x1_(x1), y1_(y1), z_(z) {}

  Imath::Box3f bound() const override {
    return Imath::Box3f(Imath::V3f(x0_, y0_, z_), Imath::V3f(x1_, y1_, z_));
  }
  geom::RasterSize estimate(const geom::DiceContext& ctx) const override {
    // The orthographic test camera scales x and y alike.
    const float scale = ctx.camera_to_raster[0][0];
    return {(x1_ - x0_) * scale, (y1_ - y0_) * scale};
  }
  void split(const geom::DiceContext&,
             std::vector<std::unique_ptr<geom::Primitive>>& out) const override {
    std::unique_ptr<Rect> a, b;
    if (x1_ - x0_ >= y1_ - y0_) {
      const float m = (x0_ + x1_) / 2;
      a = std::make_unique<Rect>(x0_, y0_, m, y1_, z_);
      b = std::make_unique<Rect>(m, y0_, x1_, y1_, z_);
    } else {
      const float m = (y0_ + y1_) / 2;
      a = std::make_unique<Rect>(x0_, y0_, x1_, m, z_);
      b = std::make_unique<Rect>(x0_, m, x1_, y1_, z_);
    }
    a->depth_ = b->depth_ = depth_ + 1;
    out.push_back(std::move(a));
    out.push_back(std::move(b));
  }
  geom::Grid dice(int nu, int nv) const override {
    geom::Grid g;
    g.resize(nu + 1, nv + 1);
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i <= nu; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(nu);
        const float v = static_cast<float>(j) / static_cast<float>(nv);
        g.P[g.index(i, j)] = Imath::V3f(x0_ + (x1_ - x0_) * u, y0_ + (y1_ - y0_) * v, z_);
      }
    }
    return g;
  }

 private:
  float x0_, y0_, x1_, y1_, z_;
};

struct Shape {
  float x0, y0, x1, y1, z;
  float r, g, b, opacity;
};

// Raster = camera · 4 (orthographic): a camera unit is 4 pixels.
geom::DiceContext dice_context(const reyes::BucketRenderer& renderer, float shading_rate) {
  geom::DiceContext ctx;
  ctx.camera_to_raster = Imath::M44f();
  ctx.camera_to_raster[0][0] = 4;
  ctx.camera_to_raster[1][1] = 4;
  ctx.perspective = false;
  ctx.near = 0.001f;
  const reyes::PixelRect r = renderer.sample_region();
  ctx.raster_window = Imath::Box2f(Imath::V2f(static_cast<float>(r.x0), static_cast<float>(r.y0)),
                                   Imath::V2f(static_cast<float>(r.x1), static_cast<float>(r.y1)));
  ctx.shading_rate = shading_rate;
  ctx.grid_size = 16;  // many splits
  return ctx;
}

reyes::ShadedGrid shade_rect(const Shape& s, const geom::Grid& g, const geom::DiceContext& ctx) {
  reyes::ShadedGrid sg = reyes::ShadedGrid::sized(g.usize, g.vsize);
  for (size_t v = 0; v < g.size(); ++v) {
    Imath::V3f r;
    ctx.camera_to_raster.multVecMatrix(g.P[v], r);
    sg.p[3 * v] = r.x;
    sg.p[3 * v + 1] = r.y;
    sg.p[3 * v + 2] = g.P[v].z;
    const float c[3] = {s.r, s.g, s.b};
    for (int k = 0; k < 3; ++k) {
      sg.ci[3 * v + static_cast<size_t>(k)] = c[k] * s.opacity;
      sg.oi[3 * v + static_cast<size_t>(k)] = s.opacity;
    }
  }
  return sg;
}

reyes::RenderSettings settings(int xres, int yres) {
  reyes::RenderSettings s;
  s.xres = xres;
  s.yres = yres;
  s.hider.xsamples = 3;
  s.hider.ysamples = 3;
  s.bucket_width = 8;
  s.bucket_height = 8;
  return s;
}

struct Result {
  std::vector<float> pixels;
  reyes::PipelineStats stats;
  std::vector<std::string> messages;
  std::string printed;
  std::map<std::pair<int, int>, int> finished;  // on_done calls per bucket (its pixels' corner)
  int bucket_count = 0;
};

Result run_pipeline(const std::vector<Shape>& shapes, int threads, bool occlusion, int xres = 64,
                    int yres = 48, float shading_rate = 1) {
  reyes::RenderSettings rs = settings(xres, yres);
  rs.threads = threads;
  reyes::BucketRenderer renderer(rs);
  std::vector<std::unique_ptr<Rect>> prims;
  std::vector<reyes::PipelineItem> items;
  for (const Shape& s : shapes) {
    prims.push_back(std::make_unique<Rect>(s.x0, s.y0, s.x1, s.y1, s.z));
    reyes::PipelineItem item;
    item.primitive = prims.back().get();
    item.dice = dice_context(renderer, shading_rate);
    items.push_back(item);
  }
  reyes::PipelineSettings ps;
  ps.threads = threads;
  ps.occlusion_culling = occlusion;
  const reyes::ShadeGrid shade = [&](uint32_t item, uint64_t seed, geom::Grid&& g,
                                     const geom::Decision&, base::Diagnostics& diag,
                                     reyes::GridOutput& out) -> std::optional<reyes::ShadedGrid> {
    // The seed depends on the grid, not on the thread: say it, and say which grid this was.
    const std::string id = std::to_string(item) + ":" + std::to_string(seed) + ";";
    diag.warning(base::ErrorCode::none, {}, id);
    out.printed += id;
    return shade_rect(shapes[item], g, items[item].dice);
  };
  base::CollectingSink sink;
  base::Diagnostics diag(sink, 1u << 20);
  Result r;
  const reyes::BucketDone on_done = [&](const reyes::Framebuffer&, const reyes::PixelRect& px) {
    ++r.finished[{px.x0, px.y0}];
  };
  r.stats = reyes::run_pipeline(items, renderer, ps, shade, on_done, diag,
                                [&](std::string_view t) { r.printed += t; });
  r.bucket_count = renderer.bucket_count();
  r.pixels.assign(renderer.framebuffer().data.begin(), renderer.framebuffer().data.end());
  for (const base::Diagnostic& d : sink.messages) r.messages.push_back(d.message);
  return r;
}

// The old all-at-once path, with the same seeds (frame seed 0 mixed with the item and path).
Result run_reference(const std::vector<Shape>& shapes, int xres = 64, int yres = 48) {
  reyes::RenderSettings rs = settings(xres, yres);
  reyes::BucketRenderer renderer(rs);
  base::CollectingSink sink;
  base::Diagnostics diag(sink);
  Result r;
  for (size_t k = 0; k < shapes.size(); ++k) {
    const Shape& s = shapes[k];
    Rect prim(s.x0, s.y0, s.x1, s.y1, s.z);
    const geom::DiceContext ctx = dice_context(renderer, 1);
    geom::RefineStats st;
    geom::refine(
        prim, ctx,
        [&](geom::Grid&& g, const geom::Primitive&, const geom::Decision&) {
          r.messages.push_back(std::to_string(k));
          renderer.add_grid(shade_rect(s, g, ctx), diag, {});
        },
        &st);
    r.stats.grids += st.grids;
    r.stats.splits += st.splits;
    r.stats.micropolygons += st.micropolygons;
  }
  renderer.render();
  r.pixels.assign(renderer.framebuffer().data.begin(), renderer.framebuffer().data.end());
  return r;
}

// Overlapping opaque and transparent rectangles, two of them at the same depth (a tie the
// earlier primitive wins), some crossing the frame's edges.
std::vector<Shape> busy_scene() {
  return {
      {-2, -2, 9, 7, 5, 0.2f, 0.4f, 0.9f, 1},          //
      {3, 2, 14, 11, 5, 0.9f, 0.1f, 0.1f, 1},          // ties the first where they overlap
      {1, 1, 12, 6, 3, 0.1f, 0.9f, 0.2f, 0.5f},        // transparent, in front
      {6, 4, 18, 13, 4, 0.8f, 0.8f, 0.1f, 0.35f},      // transparent, between
      {10.5f, 0.5f, 15.5f, 5.5f, 2, 1, 1, 1, 1},       // opaque, nearest
      {0.25f, 8, 3.75f, 11.75f, 6, 0.5f, 0, 0.5f, 1},  // behind nothing
  };
}

// Every bucket is hidden and filtered exactly once, whether it had pieces of its own, only grids
// from earlier buckets, or nothing, and wherever the last pieces are.
TEST(Pipeline, EveryBucketIsFinishedOnce) {
  const std::vector<std::vector<Shape>> scenes = {
      busy_scene(),
      {{1, 1, 63, 47, 5, 1, 1, 1, 1}},    // one frame-filling piece
      {{30, 20, 34, 24, 5, 1, 1, 1, 1}},  // one small piece in the middle
      {{60, 44, 70, 50, 5, 1, 1, 1, 1}},  // only in the last bucket
      {{-5, -5, 70, 60, 9, 1, 1, 1, 1}, {2, 2, 6, 6, 3, 1, 0, 0, 1}},  // a wall behind
      {},
  };
  for (size_t k = 0; k < scenes.size(); ++k) {
    for (int threads : {1, 2}) {
      for (bool occlusion : {true, false}) {
        const Result r = run_pipeline(scenes[k], threads, occlusion);
        EXPECT_EQ(static_cast<int>(r.finished.size()), r.bucket_count) << "scene " << k;
        for (const auto& [corner, calls] : r.finished) {
          EXPECT_EQ(calls, 1) << "scene " << k << " bucket " << corner.first << ","
                              << corner.second;
        }
      }
    }
  }
}

TEST(Pipeline, NextBucketInFollowsScanOrderInsideTheSpan) {
  const reyes::BucketSpan s{2, 1, 4, 3};  // columns 2..4, rows 1..3, 10 buckets per row
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 0), 12);
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 12), 12);
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 13), 13);
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 15), 22);  // past the row's last column
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 20), 22);  // before the row's first column
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 34), 34);
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 35), -1);
  EXPECT_EQ(reyes::next_bucket_in(s, 10, 40), -1);
}

TEST(Pipeline, SamePixelsCountsAndMessagesForAnyThreadCount) {
  const Result one = run_pipeline(busy_scene(), 1, true);
  ASSERT_GT(one.stats.splits, 20u);
  for (int threads : {2, 5}) {
    const Result n = run_pipeline(busy_scene(), threads, true);
    EXPECT_EQ(n.pixels, one.pixels) << threads << " threads";
    EXPECT_EQ(n.stats.grids, one.stats.grids);
    EXPECT_EQ(n.stats.splits, one.stats.splits);
    EXPECT_EQ(n.stats.occlusion_culled, one.stats.occlusion_culled);
    EXPECT_EQ(n.stats.occlusion_forwarded, one.stats.occlusion_forwarded);
    EXPECT_EQ(n.stats.occlusion_tests, one.stats.occlusion_tests);
    EXPECT_EQ(n.stats.shaded_points, one.stats.shaded_points);
    EXPECT_EQ(n.messages, one.messages);
    EXPECT_EQ(n.printed, one.printed);
  }
}

TEST(Pipeline, MatchesTheAllAtOnceRenderIncludingTies) {
  const Result ref = run_reference(busy_scene());
  const Result got = run_pipeline(busy_scene(), 2, false);
  EXPECT_EQ(got.stats.grids, ref.stats.grids);
  EXPECT_EQ(got.stats.splits, ref.stats.splits);
  EXPECT_EQ(got.stats.micropolygons, ref.stats.micropolygons);
  ASSERT_EQ(got.pixels.size(), ref.pixels.size());
  EXPECT_EQ(got.pixels, ref.pixels);
  // Culling drops only what the hider would have hidden, so the ties come out the same too.
  EXPECT_EQ(run_pipeline(busy_scene(), 2, true).pixels, ref.pixels);
  // Messages come back in primitive order, then depth-first split order, as refine made them.
  ASSERT_EQ(got.messages.size(), ref.messages.size());
  for (size_t i = 0; i < got.messages.size(); ++i) {
    EXPECT_EQ(got.messages[i].substr(0, got.messages[i].find(':')), ref.messages[i]) << i;
  }
}

TEST(Pipeline, GridSeedsDifferAndDoNotDependOnOrder) {
  const Result r = run_pipeline(busy_scene(), 3, false);
  std::vector<std::string> seeds = r.messages;
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::unique(seeds.begin(), seeds.end()), seeds.end()) << "two grids share a seed";
}

TEST(Pipeline, OcclusionCullsHiddenPrimitivesWithoutChangingPixels) {
  // An opaque wall covering the frame in front, split into small grids, and rectangles behind
  // it that start in later buckets (the wall's grids reach them first).
  std::vector<Shape> scene = {{-1, -1, 17, 13, 1, 0.3f, 0.6f, 0.9f, 1}};
  for (int k = 0; k < 6; ++k) {
    const float x = 2.5f + static_cast<float>(k % 3) * 4.5f;
    const float y = 2.5f + static_cast<float>(k / 3) * 4.5f;
    scene.push_back({x, y, x + 3.5f, y + 3.5f, 3, 1, 0, 0, 1});
  }
  scene.push_back({2, 2, 14, 10, 4, 0, 1, 0, 1});  // one large one further back
  const Result with = run_pipeline(scene, 2, true, 64, 48, 0.25f);
  const Result without = run_pipeline(scene, 2, false, 64, 48, 0.25f);
  EXPECT_EQ(with.pixels, without.pixels);
  EXPECT_GT(with.stats.occlusion_tests, 0u);
  EXPECT_GT(with.stats.occlusion_culled, 0u);
  EXPECT_LT(with.stats.grids, without.stats.grids);
  EXPECT_EQ(without.stats.occlusion_culled, 0u);
  // A transparent wall hides nothing: only the large rectangle's pieces behind the opaque small
  // ones can go (per pixel), and the pixels still equal the render without culling.
  scene[0].opacity = 0.5f;
  const Result see_through = run_pipeline(scene, 2, true, 64, 48, 0.25f);
  EXPECT_EQ(see_through.pixels, run_pipeline(scene, 2, false, 64, 48, 0.25f).pixels);
  EXPECT_GT(see_through.stats.grids, with.stats.grids);
  EXPECT_LT(see_through.stats.grids, without.stats.grids);
  EXPECT_GT(see_through.stats.occlusion_culled, 0u);
}

TEST(Pipeline, LiveGridsStayNearOneBucketRow) {
  // A frame-filling rectangle finely diced: 256 × 192 pixels, 24 bucket rows of 8 pixels.
  const std::vector<Shape> scene = {{-1, -1, 65, 49, 2, 1, 1, 1, 1}};
  const Result r = run_pipeline(scene, 2, true, 256, 192, 0.25f);
  // Every grid's bytes: 3 arrays of 3 floats per vertex, about 25 vertices per 16
  // micropolygons; the total is what the all-at-once renderer held at its peak.
  const double total = static_cast<double>(r.stats.micropolygons) * (25.0 / 16.0) * 9 * 4;
  ASSERT_GT(r.stats.grids, 1000u);
  EXPECT_GT(r.stats.peak_grid_bytes, 0u);
  EXPECT_LT(static_cast<double>(r.stats.peak_grid_bytes), total * 3 / 24)
      << "more than three bucket rows of grids alive at once";
}

}  // namespace
