#include "reyes/render_stream.h"

#include <cstdio>

#include "rib/filters/archive_expander.h"
#include "rib/parser.h"
#include "state/scopes.h"

namespace reyes {

std::vector<FrameStats> render_stream(const std::vector<std::string>& inputs,
                                      const RenderOverrides& overrides,
                                      const image::Backend& images,
                                      base::Diagnostics& diagnostics) {
  SceneBuilder builder(diagnostics, overrides, images);
  state::ScopeValidator validator(builder, diagnostics, /*fragment=*/false);
  rib::Declarations declarations;
  rib::filters::ArchiveExpanderOptions expand;
  expand.default_path = overrides.defaults.archive;
  // DelayedReadArchive is a geometric procedural: the renderer reads it in place (inside an
  // attribute block), since it has no lazy procedural evaluation yet.
  expand.expand_delayed = true;
  rib::filters::ArchiveExpander expander(validator, declarations, diagnostics, expand);
  rib::parse_files(inputs, expander, declarations, diagnostics);
  expander.finish();
  validator.finish(base::SourceLoc{inputs.empty() ? "-" : inputs.back(), 0, 0, 0, false, nullptr});
  builder.finish();
  return builder.frames();
}

std::string stats_json(const std::vector<FrameStats>& frames, double seconds_total,
                       size_t peak_rss_bytes) {
  std::string out = "{\n  \"seconds\": ";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", seconds_total);
  out += buf;
  out += ",\n  \"peak_rss_bytes\": " + std::to_string(peak_rss_bytes);
  out += ",\n  \"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameStats& f = frames[i];
    out += i ? ",\n    {" : "\n    {";
    auto field = [&](const char* name, uint64_t v, bool last = false) {
      out += "\"";
      out += name;
      out += "\": " + std::to_string(v) + (last ? "" : ", ");
    };
    auto seconds = [&](const char* name, double v) {
      std::snprintf(buf, sizeof buf, "%.6f", v);
      out += "\"";
      out += name;
      out += "\": ";
      out += buf;
      out += ", ";
    };
    field("frame", static_cast<uint64_t>(f.frame));
    field("primitives", f.primitives);
    field("culled_before_dicing", f.culled_primitives);
    field("occlusion_culled_primitives", f.occlusion_culled);
    field("occlusion_culled_grids", f.occlusion_culled_grids);
    field("occlusion_forwarded", f.occlusion_forwarded);
    field("occlusion_tests", f.occlusion_tests);
    field("late_grids", f.late_grids);
    field("splits", f.splits);
    field("stitched_vertices", f.stitched_vertices);
    field("grids", f.grids);
    field("micropolygons", f.micropolygons);
    field("shaded_points", f.shaded_points);
    field("shading_globals_skipped", f.shading_globals_skipped);
    field("backfacing_grids", f.backfacing_grids);
    field("backfacing_points", f.backfacing_points);
    field("sample_hits", f.sample_hits);
    seconds("seconds_dice_shade", f.seconds_dice_shade);
    seconds("seconds_hide", f.seconds_hide);
    seconds("seconds_output", f.seconds_output);
    seconds("seconds_occlusion", f.seconds_occlusion);
    seconds("seconds_render", f.seconds_render);
    field("peak_grid_bytes", f.peak_grid_bytes);
    field("total_grid_bytes", f.total_grid_bytes);
    field("displays_written", f.displays_written, true);
    out += "}";
  }
  out += frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace reyes
