#include "reyes/display.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "image/depth_map.h"
#include "image/map_make.h"
#include "state/values.h"

namespace reyes {

namespace {

const char* const rgba_names[4] = {"R", "G", "B", "A"};

void add_color(std::vector<ChannelSource>& out, ChannelSource::Kind kind) {
  for (int c = 0; c < 3; ++c) {
    ChannelSource ch;
    ch.kind = kind;
    ch.component = c;
    ch.name = rgba_names[c];
    out.push_back(ch);
  }
}

void add_single(std::vector<ChannelSource>& out, ChannelSource::Kind kind, const char* name) {
  ChannelSource ch;
  ch.kind = kind;
  ch.name = name;
  out.push_back(ch);
}

// One item of a mode: a standard mode word, Ci/Oi/a/z, or an AOV name. `alone` when the item is
// the whole mode (a lone AOV then takes the plain R G B names).
bool add_item(std::string item, bool alone, const std::vector<AovChannel>& aovs,
              std::vector<ChannelSource>& out, std::string* error) {
  // A typed AOV ("color aov_diffuse", "varying float x"): the name is the last word.
  const size_t space = item.find_last_of(' ');
  if (space != std::string::npos) item = item.substr(space + 1);
  using K = ChannelSource::Kind;
  if (item == "rgb" || item == "Ci") {
    add_color(out, K::color);
  } else if (item == "rgba") {
    add_color(out, K::color);
    add_single(out, K::alpha, "A");
  } else if (item == "rgbz") {
    add_color(out, K::color);
    add_single(out, K::depth, "Z");
  } else if (item == "rgbaz") {
    add_color(out, K::color);
    add_single(out, K::alpha, "A");
    add_single(out, K::depth, "Z");
  } else if (item == "a" || item == "alpha") {
    add_single(out, K::alpha, "A");
  } else if (item == "z") {
    add_single(out, K::depth, "Z");
  } else if (item == "az") {
    add_single(out, K::alpha, "A");
    add_single(out, K::depth, "Z");
  } else if (item == "Oi") {
    add_color(out, K::opacity);
  } else {
    for (size_t a = 0; a < aovs.size(); ++a) {
      if (aovs[a].name != item) continue;
      const int n = aovs[a].size;
      for (int c = 0; c < n; ++c) {
        ChannelSource ch;
        ch.kind = K::aov;
        ch.aov = static_cast<int>(a);
        ch.component = c;
        if (alone && (n == 3 || n == 4)) {
          ch.name = rgba_names[c];
        } else if (n == 1) {
          ch.name = item;
        } else {
          ch.name = item;
          ch.name += '.';
          ch.name += n <= 4 ? std::string(rgba_names[c]) : std::to_string(c);
        }
        out.push_back(ch);
      }
      return true;
    }
    if (error) {
      *error = "unknown display mode or output variable '";
      *error += item;
      *error += "'";
    }
    return false;
  }
  return true;
}

// The view and an image for the depth channel of `window`, as zfile and shadow displays store
// them; fill_depth() copies the depths in.
image::DepthMap start_depth_map(const PixelRect& window, const DisplayMatrices& matrices) {
  image::DepthMap map;
  map.depth = image::Image(window.width(), window.height(), 1);
  map.depth.channel_names = {"Z"};
  map.world_to_camera = matrices.world_to_camera;
  map.world_to_screen = matrices.world_to_screen;
  return map;
}

// The depths of `part` (rows inside `window`, the map's own).
void fill_depth(image::DepthMap& map, const PixelRect& window, const FinishedImage& part) {
  for (int y = part.window.y0; y < part.window.y1; ++y)
    for (int x = part.window.x0; x < part.window.x1; ++x)
      map.depth.at(x - window.x0, y - window.y0, 0) = part.pixel(x, y)[finished_layout::depth];
}

image::DepthMap depth_map_of(const FinishedImage& img, const DisplayMatrices& matrices) {
  image::DepthMap map = start_depth_map(img.window, matrices);
  fill_depth(map, img.window, img);
  return map;
}

// One implementation of the zfile layout (image/depth_map.h) and of the shadow map
// (image/map_make.h) for these displays, txmake and MakeShadow.
bool write_depth_display(const image::DepthMap& map, const DisplaySpec& spec, bool shadow_map,
                         const image::Backend& images, std::string* error) {
  try {
    if (shadow_map)
      images.make_shadow_from(map, spec.name, image::MakeOptions{});
    else
      image::write_zfile(spec.name, map);
  } catch (const image::ImageError& e) {
    *error = e.what();
    return false;
  }
  return true;
}

// The name's extension in lower case ("" when there is none).
std::string lower_extension(const std::string& name) {
  const size_t slash = name.find_last_of('/');
  const size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = name.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

DisplaySpec DisplaySpec::from_request(std::string name, std::string type, std::string mode) {
  DisplaySpec d;
  if (!name.empty() && name[0] == '+') name.erase(0, 1);
  d.name = std::move(name);
  d.type = std::move(type);
  d.mode = std::move(mode);
  return d;
}

std::vector<std::string> apply_display_params(DisplaySpec& spec, const rib::ParamList& params,
                                              const OutputSettings& settings) {
  std::vector<std::string> problems;
  auto problem = [&](const rib::Param& p, const char* why) {
    std::string msg = "Display: '";
    msg += spec.name;
    msg += "': parameter \"";
    msg += p.decl.name;
    msg += "\" ";
    msg += why;
    problems.push_back(std::move(msg));
  };
  const bool depth_file = spec.type == "zfile" || spec.type == "shadow" || spec.type == "shadowmap";
  Quantizer q = spec.mode == "z" ? settings.depth : settings.color;
  bool set = false;
  for (const rib::Param& p : params) {
    const std::string& name = p.decl.name;
    if (name == "compression" && p.strings.size() == 1 && !depth_file) {
      spec.compression = p.strings[0] == "deflate" ? std::string("zip") : p.strings[0];
      continue;
    }
    if (name != "quantize" && name != "dither") {
      problem(p, "is not supported; ignored");
      continue;
    }
    if (depth_file) {
      problem(p, "is ignored by zfile and shadow displays (float depth, fixed layout)");
      continue;
    }
    const std::vector<float> v = state::numbers(p);
    bool finite = !v.empty();
    for (float x : v) finite = finite && std::isfinite(x);
    if (name == "quantize") {
      if (v.size() != 4 || !finite) {
        problem(p, "needs 4 finite numbers [zero one min max]; ignored");
      } else if (v[3] < v[2]) {
        problem(p, "has max below min; ignored");
      } else {
        q.zero = v[0];
        q.one = v[1];
        q.min = v[2];
        q.max = v[3];
        set = true;
      }
    } else if (v.size() != 1 || !finite) {
      problem(p, "needs 1 finite amplitude; ignored");
    } else {
      q.dither = v[0];
      set = true;
    }
  }
  if (set) spec.quantize = q;
  return problems;
}

std::optional<std::vector<ChannelSource>> display_channels(const std::string& mode,
                                                           const std::vector<AovChannel>& aovs,
                                                           std::string* error) {
  std::vector<ChannelSource> out;
  if (mode.find(',') == std::string::npos) {
    if (!add_item(mode, true, aovs, out, error)) return std::nullopt;
    return out;
  }
  std::stringstream in(mode);
  std::string item;
  while (std::getline(in, item, ',')) {
    while (!item.empty() && item.front() == ' ') item.erase(0, 1);
    while (!item.empty() && item.back() == ' ') item.pop_back();
    if (!add_item(item, false, aovs, out, error)) return std::nullopt;
  }
  return out;
}

namespace {

// A display image being made, strip by strip of finished rows: its channels, their quantizers
// and the image (allocated for the whole window at the start).
struct DisplayFill {
  std::vector<ChannelSource> channels;
  std::vector<Quantizer> quant;
  std::vector<int> aov_offset;
  bool mixed = false;
  PixelRect window;
  DisplayImage out;
};

std::optional<DisplayFill> start_display(const PixelRect& window, const DisplaySpec& spec,
                                         const OutputSettings& settings,
                                         const std::vector<AovChannel>& aovs, std::string* error) {
  auto channels = display_channels(spec.mode, aovs, error);
  if (!channels) return std::nullopt;
  DisplayFill f;
  f.channels = std::move(*channels);
  f.window = window;
  f.aov_offset.assign(aovs.size(), 0);
  for (size_t a = 1; a < aovs.size(); ++a) f.aov_offset[a] = f.aov_offset[a - 1] + aovs[a - 1].size;
  const Quantizer float_q = default_depth_quantizer();
  bool depth_only = !f.channels.empty();
  for (const ChannelSource& ch : f.channels)
    depth_only = depth_only && ch.kind == ChannelSource::Kind::depth;
  for (const ChannelSource& ch : f.channels) {
    switch (ch.kind) {
      case ChannelSource::Kind::color:
      case ChannelSource::Kind::opacity:
      case ChannelSource::Kind::alpha:
        f.quant.push_back(spec.quantize ? *spec.quantize : settings.color);
        break;
      case ChannelSource::Kind::depth:
        f.quant.push_back(spec.quantize && depth_only ? *spec.quantize : settings.depth);
        break;
      case ChannelSource::Kind::aov: {
        Quantizer q = float_q;
        for (const auto& [name, aq] : settings.aov_quantizers) {
          if (name == aovs[static_cast<size_t>(ch.aov)].name) q = aq;
        }
        f.quant.push_back(q);
        break;
      }
    }
  }
  DisplayImage& out = f.out;
  out.options.type = f.quant.empty() ? image::PixelType::float32 : f.quant[0].pixel_type();
  for (const Quantizer& q : f.quant) {
    if (q.pixel_type() != out.options.type) out.options.type = image::PixelType::float32;
  }
  out.options.compression = spec.compression;
  f.mixed = !f.quant.empty() && out.options.type != f.quant[0].pixel_type();
  out.pixels = image::Image(window.width(), window.height(), static_cast<int>(f.channels.size()));
  out.pixels.channel_names.clear();
  for (const ChannelSource& ch : f.channels) out.pixels.channel_names.push_back(ch.name);
  return f;
}

// Quantizes the pixels of `part` (rows inside f.window) into f.out.
void fill_display(DisplayFill& f, const FinishedImage& part, const OutputSettings& settings) {
  const size_t n = f.channels.size();
  // Per channel, once rather than per pixel: where its value sits in a finished pixel, and
  // stored()'s divisor when the image holds what the file type reads back as (0: the code
  // itself). Alone, a channel's type is its quantizer's; mixed into a float file, integer codes
  // keep the value an integer file would read back as.
  struct Term {
    int source = 0;
    float divisor = 0;
  };
  std::vector<Term> terms(n);
  for (size_t c = 0; c < n; ++c) {
    const ChannelSource& ch = f.channels[c];
    Term& t = terms[c];
    switch (ch.kind) {
      case ChannelSource::Kind::color:
        t.source = finished_layout::color + ch.component;
        break;
      case ChannelSource::Kind::opacity:
        t.source = finished_layout::opacity + ch.component;
        break;
      case ChannelSource::Kind::alpha:
        t.source = finished_layout::alpha;
        break;
      case ChannelSource::Kind::depth:
        t.source = finished_layout::depth;
        break;
      case ChannelSource::Kind::aov:
        t.source = finished_layout::aovs + f.aov_offset[static_cast<size_t>(ch.aov)] + ch.component;
        break;
    }
    const Quantizer& q = f.quant[c];
    const bool as_stored =
        !q.is_float() && (f.mixed || q.pixel_type() != image::PixelType::float32);
    if (as_stored) t.divisor = q.stored_divisor();
  }
  image::Image& out = f.out.pixels;
  for (int y = part.window.y0; y < part.window.y1; ++y) {
    float* o = out.pixels.data() + out.index(part.window.x0 - f.window.x0, y - f.window.y0, 0);
    for (int x = part.window.x0; x < part.window.x1; ++x, o += n) {
      const float* p = part.pixel(x, y);
      const float xi = dither_value(x, y, settings.seed);
      for (size_t c = 0; c < n; ++c) {
        const Term& t = terms[c];
        const float code = f.quant[c].code(p[t.source], xi);
        o[c] = t.divisor != 0 ? code / t.divisor : code;
      }
    }
  }
}

// What a display writes, once its type is checked: a file image, a zfile or a shadow map.
enum class DisplayKind : uint8_t { file, zfile, shadow };

// The kind of `spec`'s display; failures (an empty image, an unknown type) are reported through
// `fail` and give nullopt. A zfile or shadow display with another mode than "z" is warned about.
template <typename Fail>
std::optional<DisplayKind> display_kind(const DisplaySpec& spec, const PixelRect& window,
                                        base::Diagnostics& diagnostics, const Fail& fail) {
  if (window.empty()) {
    fail("the image is empty (crop window selects no pixel)");
    return std::nullopt;
  }
  const bool shadow_map = spec.type == "shadow" || spec.type == "shadowmap";
  if (spec.type == "zfile" || shadow_map) {
    if (spec.mode != "z") {
      std::string msg = "Display: '";
      msg += spec.name;
      msg += shadow_map ? "': a shadow map stores depth only; mode '"
                        : "': a zfile stores depth only; mode '";
      msg += spec.mode;
      msg += "' ignored";
      diagnostics.warning(base::ErrorCode::consistency, spec.loc, std::move(msg));
    }
    return shadow_map ? DisplayKind::shadow : DisplayKind::zfile;
  }
  static constexpr const char* file_types[] = {"file",    "tiff", "framebuffer",
                                               "openexr", "exr",  "png"};
  bool known = false;
  for (const char* t : file_types) known = known || spec.type == t;
  if (!known) {
    std::string why = "display type '";
    why += spec.type;
    why += "' is not supported (file, tiff, framebuffer, openexr, exr, png, zfile, shadow)";
    fail(why);
    return std::nullopt;
  }
  return DisplayKind::file;
}

// Writes a finished display image under spec.name. The extension picks the format when it names
// one; otherwise (RenderMan's "ri.pic", a name without extension) the display type does: file,
// tiff and framebuffer mean TIFF. image::write chooses by extension, so such files are written
// under a name with the right one and renamed.
template <typename Fail>
bool write_image_file(const DisplaySpec& spec, const DisplayImage& di, const image::Backend& images,
                      const Fail& fail) {
  const std::string ext = lower_extension(spec.name);
  static constexpr const char* image_extensions[] = {"tif",  "tiff", "exr", "png", "jpg",
                                                     "jpeg", "tx",   "tex", "hdr", "tga",
                                                     "bmp",  "ppm",  "pnm", "sgi", "dpx"};
  bool by_extension = false;
  for (const char* e : image_extensions) by_extension = by_extension || ext == e;
  const char* staged_ext = spec.type == "openexr" || spec.type == "exr" ? "exr"
                           : spec.type == "png"                         ? "png"
                                                                        : "tif";
  const bool tiff = by_extension ? ext == "tif" || ext == "tiff" : staged_ext[0] == 't';
  image::WriteOptions options = di.options;
  // Renders are written often and read back rarely: zlib's fastest level takes a third of the
  // default level's time for a file about a third larger (1800×1200 8-bit RGBA: 0.07 s against
  // 0.20 s). A Display "compression" parameter still chooses.
  if (tiff && options.compression.empty()) options.compression = "zip:1";
  try {
    if (by_extension) {
      images.write(spec.name, di.pixels, options);
      return true;
    }
    std::string staged = spec.name;
    staged += ".ribkit-stage.";
    staged += staged_ext;
    images.write(staged, di.pixels, options);
    if (std::rename(staged.c_str(), spec.name.c_str()) != 0) {
      std::remove(staged.c_str());
      std::string why = "cannot rename the finished file onto '";
      why += spec.name;
      why += "'";
      return fail(why);
    }
  } catch (const image::ImageError& e) {
    return fail(e.what());
  }
  return true;
}

// The diagnostic of a display that cannot be written; returns false.
bool display_failure(const DisplaySpec& spec, const std::string& why,
                     base::Diagnostics& diagnostics) {
  std::string msg = "Display: '";
  msg += spec.name;
  msg += "': ";
  msg += why;
  diagnostics.error(base::ErrorCode::system, spec.loc, std::move(msg));
  return false;
}

}  // namespace

std::optional<DisplayImage> display_image(const FinishedImage& img, const DisplaySpec& spec,
                                          const OutputSettings& settings,
                                          const std::vector<AovChannel>& aovs, std::string* error) {
  auto f = start_display(img.window, spec, settings, aovs, error);
  if (!f) return std::nullopt;
  fill_display(*f, img, settings);
  return std::move(f->out);
}

bool write_display(const FinishedImage& img, const DisplaySpec& spec,
                   const OutputSettings& settings, const std::vector<AovChannel>& aovs,
                   const DisplayMatrices& matrices, const image::Backend& images,
                   base::Diagnostics& diagnostics) {
  auto fail = [&](const std::string& why) { return display_failure(spec, why, diagnostics); };
  const auto kind = display_kind(spec, img.window, diagnostics, fail);
  if (!kind) return false;
  std::string error;
  if (*kind != DisplayKind::file) {
    if (!write_depth_display(depth_map_of(img, matrices), spec, *kind == DisplayKind::shadow,
                             images, &error))
      return fail(error);
    return true;
  }
  auto di = display_image(img, spec, settings, aovs, &error);
  if (!di) return fail(error);
  return write_image_file(spec, *di, images, fail);
}

namespace {

// A display being made: its image (file displays) or depth map (zfile, shadow) and the
// DisplaySpec it is for. write_displays() fills them strip by strip, DisplayStream bucket by
// bucket; both then write them with write_pending().
struct PendingDisplay {
  const DisplaySpec* spec = nullptr;
  DisplayKind kind = DisplayKind::file;
  std::optional<DisplayFill> fill;
  image::DepthMap depth;
};

// Adds the finished pixels of `part` to every pending display of `window`.
void fill_pending(std::vector<PendingDisplay>& pending, const FinishedImage& part,
                  const PixelRect& window, const OutputSettings& settings) {
  for (PendingDisplay& p : pending) {
    if (p.fill)
      fill_display(*p.fill, part, settings);
    else
      fill_depth(p.depth, window, part);
  }
}

// Writes every pending display (depth maps with `matrices`), releasing each once written;
// failures are reported. How many were written.
size_t write_pending(std::vector<PendingDisplay>& pending, const DisplayMatrices& matrices,
                     const image::Backend& images, base::Diagnostics& diagnostics) {
  size_t written = 0;
  for (PendingDisplay& p : pending) {
    const DisplaySpec& d = *p.spec;
    auto fail = [&](const std::string& why) { return display_failure(d, why, diagnostics); };
    bool ok = false;
    if (p.fill) {
      ok = write_image_file(d, p.fill->out, images, fail);
      p.fill.reset();
    } else {
      p.depth.world_to_camera = matrices.world_to_camera;
      p.depth.world_to_screen = matrices.world_to_screen;
      std::string error;
      ok = write_depth_display(p.depth, d, p.kind == DisplayKind::shadow, images, &error);
      if (!ok) fail(error);
      p.depth = image::DepthMap{};
    }
    written += ok ? 1 : 0;
  }
  return written;
}

}  // namespace

size_t write_displays(const Framebuffer& fb, const std::vector<DisplaySpec>& displays,
                      const OutputSettings& settings, const std::vector<AovChannel>& aovs,
                      const DisplayMatrices& matrices, const image::Backend& images,
                      base::Diagnostics& diagnostics) {
  if (displays.empty()) return 0;
  const PixelRect window = fb.window.empty() ? PixelRect{} : fb.window;
  const int finished_channels = finished_layout::aovs + (fb.channels - sample_layout::aovs);
  // Finishing strip by strip into every display's image at once keeps only the display images
  // and one strip, not a whole finished copy of the frame besides. When the displays together
  // hold more channels than the finished image and the largest display (several copies of
  // the same channels), finishing the frame once and making one display at a time needs less.
  int total = 0, largest = 0;
  for (const DisplaySpec& d : displays) {
    std::string ignored;
    const auto ch = display_channels(d.mode, aovs, &ignored);
    const bool depth = d.type == "zfile" || d.type == "shadow" || d.type == "shadowmap";
    const int n = depth ? 1 : ch ? static_cast<int>(ch->size()) : 0;
    total += n;
    largest = std::max(largest, n);
  }
  size_t written = 0;
  if (window.empty() || total > finished_channels + largest) {
    const FinishedImage img = finish(fb, settings);
    for (const DisplaySpec& d : displays) {
      written += write_display(img, d, settings, aovs, matrices, images, diagnostics) ? 1 : 0;
    }
    return written;
  }
  std::vector<PendingDisplay> pending;
  for (const DisplaySpec& d : displays) {
    auto fail = [&](const std::string& why) { return display_failure(d, why, diagnostics); };
    const auto kind = display_kind(d, window, diagnostics, fail);
    if (!kind) continue;
    PendingDisplay p;
    p.spec = &d;
    p.kind = *kind;
    if (*kind == DisplayKind::file) {
      std::string error;
      p.fill = start_display(window, d, settings, aovs, &error);
      if (!p.fill) {
        fail(error);
        continue;
      }
    } else {
      p.depth = start_depth_map(window, matrices);
    }
    pending.push_back(std::move(p));
  }
  if (pending.empty()) return 0;
  // About a megabyte of finished floats a strip; finish() gives each pixel exactly as the
  // whole-frame finish does.
  const size_t row_floats =
      static_cast<size_t>(window.width()) * static_cast<size_t>(finished_channels);
  const int rows = static_cast<int>(std::max<size_t>(1, (size_t{1} << 18) / row_floats));
  for (int y = window.y0; y < window.y1; y += rows) {
    const PixelRect strip{window.x0, y, window.x1, std::min(window.y1, y + rows)};
    const FinishedImage part = finish(fb, settings, strip);
    fill_pending(pending, part, window, settings);
  }
  written += write_pending(pending, matrices, images, diagnostics);
  return written;
}

struct DisplayStream::Pending {
  std::vector<PendingDisplay> displays;  // one for each of displays_, in order
};

DisplayStream::DisplayStream(const PixelRect& window, std::vector<DisplaySpec> displays,
                             OutputSettings settings, std::vector<AovChannel> aovs)
    : displays_(std::move(displays)),
      settings_(std::move(settings)),
      aovs_(std::move(aovs)),
      window_(window) {
  if (window_.empty() || displays_.empty()) return;
  // The same choice as write_displays(): stream only where it would finish strip by strip.
  int aov_floats = 0;
  for (const AovChannel& a : aovs_) aov_floats += a.size;
  const int finished_channels = finished_layout::aovs + aov_floats;
  int total = 0, largest = 0;
  for (const DisplaySpec& d : displays_) {
    // Any message write_displays() would give while starting the displays keeps the stream
    // off, so that messages come where and when they always did.
    base::CollectingSink sink;
    base::Diagnostics quiet(sink);
    bool failed = false;
    const auto kind =
        display_kind(d, window_, quiet, [&](const std::string&) { return failed = true; });
    if (!kind || failed || !sink.messages.empty()) return;
    int n = 1;
    if (*kind == DisplayKind::file) {
      std::string error;
      const auto ch = display_channels(d.mode, aovs_, &error);
      if (!ch) return;
      n = static_cast<int>(ch->size());
    }
    total += n;
    largest = std::max(largest, n);
  }
  if (total > finished_channels + largest) return;
  streaming_ = true;
}

DisplayStream::~DisplayStream() = default;

void DisplayStream::add(const Framebuffer& fb, const PixelRect& rect) {
  if (!streaming_) return;
  // The images are allocated (and zeroed) on the first bucket's worker, not before the render.
  std::call_once(started_, [&] {
    auto pending = std::make_unique<Pending>();
    for (const DisplaySpec& d : displays_) {
      base::CollectingSink sink;
      base::Diagnostics quiet(sink);
      PendingDisplay p;
      p.spec = &d;
      p.kind = *display_kind(d, window_, quiet, [](const std::string&) { return false; });
      if (p.kind == DisplayKind::file) {
        std::string error;
        p.fill = start_display(window_, d, settings_, aovs_, &error);  // checked by the constructor
      } else {
        p.depth = start_depth_map(window_, DisplayMatrices{});
      }
      pending->displays.push_back(std::move(p));
    }
    pending_ = std::move(pending);
  });
  const PixelRect r = rect.intersect(window_);
  if (r.empty()) return;
  const FinishedImage part = finish(fb, settings_, r);
  fill_pending(pending_->displays, part, window_, settings_);
}

size_t DisplayStream::write(const Framebuffer& fb, const DisplayMatrices& matrices,
                            const image::Backend& images, base::Diagnostics& diagnostics) {
  if (!streaming_)
    return write_displays(fb, displays_, settings_, aovs_, matrices, images, diagnostics);
  if (!pending_) add(fb, PixelRect{});  // no bucket was added: allocate (all pixels 0)
  return write_pending(pending_->displays, matrices, images, diagnostics);
}

}  // namespace reyes
