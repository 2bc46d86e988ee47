// render's whole pipeline for a list of RIB inputs: parser → archive expansion (the same
// filter ribfilter uses, with the archive search path) → scope checks → SceneBuilder.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "reyes/scene_builder.h"

namespace reyes {

// Renders every frame of the inputs ("-" is stdin), in order, as one stream. Returns the
// statistics of the frames rendered; errors go to `diagnostics` (the caller decides the exit
// status from its error count). Images, maps and MakeTexture go through `images` (render's
// image::ModuleBackend, or image::direct_backend() in programs that link OpenImageIO).
std::vector<FrameStats> render_stream(const std::vector<std::string>& inputs,
                                      const RenderOverrides& overrides,
                                      const image::Backend& images, base::Diagnostics& diagnostics);

// The statistics as JSON (render --stats FILE).
std::string stats_json(const std::vector<FrameStats>& frames, double seconds_total,
                       size_t peak_rss_bytes);

}  // namespace reyes
