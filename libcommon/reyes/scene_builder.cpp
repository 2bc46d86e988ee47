#include "reyes/scene_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "geom/factory.h"
#include "geom/geometry.h"
#include "geom/group.h"
#include "image/map_lookup.h"
#include "image/map_make.h"
#include "math/filter.h"
#include "math/transform.h"
#include "reyes/display.h"
#include "reyes/framebuffer.h"
#include "reyes/framebuffer_display.h"
#include "reyes/output.h"
#include "reyes/pipeline.h"
#include "reyes/progress.h"
#include "reyes/render_services.h"
#include "shading/front/compiler.h"
#include "shading/vm/grid_runner.h"
#include "shading/vm/instance.h"
#include "state/graphics_state.h"

namespace reyes {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One primitive of the world with the state it was defined in.
struct Item {
  std::unique_ptr<geom::Primitive> primitive;
  std::shared_ptr<const state::Attributes> attributes;
  Imath::M44f object_to_camera;
  std::vector<uint32_t> lights;  // indices into GraphicsState::lights()
  base::SourceLoc loc;
};

shading::TypeSpec type_of(const geom::GridVar& v) {
  shading::TypeSpec t;
  switch (v.type) {
    case rib::ParamType::color:
      t.type = shading::Type::color;
      break;
    case rib::ParamType::point:
    case rib::ParamType::hpoint:
      t.type = shading::Type::point;
      break;
    case rib::ParamType::vector:
      t.type = shading::Type::vector;
      break;
    case rib::ParamType::normal:
      t.type = shading::Type::normal;
      break;
    case rib::ParamType::matrix:
    case rib::ParamType::mpoint:
      t.type = shading::Type::matrix;
      break;
    case rib::ParamType::string:
      t.type = shading::Type::string;
      break;
    default:
      t.type = shading::Type::float_;
      break;
  }
  int per = t.type == shading::Type::string ? 1 : shading::components(t.type);
  int n = per > 0 ? static_cast<int>(v.components) / per : 1;
  t.array_length = n > 1 ? n : 0;
  t.detail = shading::Detail::varying;
  return t;
}

void flatten(const std::vector<Imath::V3f>& in, std::vector<float>& out) {
  // A V3f is its three floats (getValue()): one copy, without zeroing `out` first.
  static_assert(sizeof(Imath::V3f) == 3 * sizeof(float));
  if (in.empty()) {
    out.clear();
    return;
  }
  const float* first = in.front().getValue();
  out.assign(first, first + 3 * in.size());
}

reyes::Quantizer quantizer(const state::Quantizer& q) {
  reyes::Quantizer r;
  r.zero = q.zero;
  r.one = q.one;
  r.min = q.min;
  r.max = q.max;
  r.dither = q.dither;
  return r;
}

std::array<float, 16> to_array(const Imath::M44f& m) {
  std::array<float, 16> a{};
  for (int i = 0; i < 16; ++i) a[i] = m[i / 4][i % 4];
  return a;
}

// The services of one grid: the primitive's, with printf text kept for the grid (grids are
// shaded on several threads; their text is printed afterwards, in grid order).
class GridServices final : public shading::Services {
 public:
  GridServices(const shading::Services& base, std::string& printed)
      : base_(base), printed_(printed) {}

  bool current_to(std::string_view space, Imath::M44f& m) const override {
    return base_.current_to(space, m);
  }
  bool attribute(std::string_view name, shading::QueryValue& out) const override {
    return base_.attribute(name, out);
  }
  bool option(std::string_view name, shading::QueryValue& out) const override {
    return base_.option(name, out);
  }
  bool rendererinfo(std::string_view name, shading::QueryValue& out) const override {
    return base_.rendererinfo(name, out);
  }
  bool textureinfo(std::string_view file, std::string_view name,
                   shading::QueryValue& out) const override {
    return base_.textureinfo(file, name, out);
  }
  bool texture(std::string_view name, int first_channel, int nchannels,
               const shading::MapOptions& opt, int count, const float* s, const float* t,
               float* out) const override {
    return base_.texture(name, first_channel, nchannels, opt, count, s, t, out);
  }
  bool environment(std::string_view name, int first_channel, int nchannels,
                   const shading::MapOptions& opt, int count, const float* dir,
                   float* out) const override {
    return base_.environment(name, first_channel, nchannels, opt, count, dir, out);
  }
  bool shadow(std::string_view name, int first_channel, const shading::MapOptions& opt, int count,
              const float* p, float* out) const override {
    return base_.shadow(name, first_channel, opt, count, p, out);
  }
  void print(std::string_view text) override { printed_ += text; }

 private:
  const shading::Services& base_;
  std::string& printed_;
};

// The machine caches of the shading calls in flight: a call borrows one (CacheLoan) and gives
// it back, so there are never more than the calls running at once (the pipeline's workers).
struct CachePool {
  std::mutex mutex;
  std::vector<std::unique_ptr<shading::vm::MachineCache>> free;
};

struct CacheLoan {
  explicit CacheLoan(CachePool& p) : pool(p) {
    {
      std::lock_guard<std::mutex> lock(pool.mutex);
      if (!pool.free.empty()) {
        cache = std::move(pool.free.back());
        pool.free.pop_back();
      }
    }
    if (!cache) cache = std::make_unique<shading::vm::MachineCache>();
  }
  ~CacheLoan() {
    std::lock_guard<std::mutex> lock(pool.mutex);
    pool.free.push_back(std::move(cache));
  }
  CacheLoan(const CacheLoan&) = delete;
  CacheLoan& operator=(const CacheLoan&) = delete;

  CachePool& pool;
  std::unique_ptr<shading::vm::MachineCache> cache;
};

// Whether the shader of `inst` assigns P (for a surface: the grid then moves).
bool writes_p(const shading::vm::Instance* inst) {
  if (inst == nullptr) return false;
  const shading::ir::Program& p = inst->program();
  const int k = p.find_symbol("P");
  return k >= 0 && p.symbols[k].kind == shading::ir::SymbolKind::global && p.symbols[k].written;
}

}  // namespace

struct SceneBuilder::Impl {
  Impl(base::Diagnostics& d, RenderOverrides o, const image::Backend& i)
      : diag(d), overrides(std::move(o)), images(i), state(d, overrides.defaults) {}

  base::Diagnostics& diag;
  RenderOverrides overrides;
  const image::Backend& images;
  state::GraphicsState state;
  std::vector<Item> items;
  std::vector<FrameStats> frames;
  std::set<std::string> warned;  // one-time messages
  base::SourceLoc world_loc;

  void warn_once(const std::string& key, base::ErrorCode code, const base::SourceLoc& loc,
                 const std::string& text) {
    if (warned.insert(key).second) diag.warning(code, loc, text);
  }

  void apply_overrides(const base::SourceLoc& loc) {
    auto synthetic = [&](rib::RequestId id, std::vector<rib::Arg> args) {
      rib::Call c;
      c.id = id;
      c.loc = loc;
      c.args = std::move(args);
      state.apply(c);
    };
    if (overrides.resolution) {
      synthetic(rib::RequestId::Format, {rib::Arg::integer(overrides.resolution->first),
                                         rib::Arg::integer(overrides.resolution->second),
                                         rib::Arg::real(state.options().pixel_aspect)});
    }
    if (overrides.crop) {
      const auto& c = *overrides.crop;
      synthetic(rib::RequestId::CropWindow, {rib::Arg::float_array({c[0], c[1], c[2], c[3]})});
    }
    if (overrides.samples) {
      float n = static_cast<float>(*overrides.samples);
      synthetic(rib::RequestId::PixelSamples, {rib::Arg::real(n), rib::Arg::real(n)});
    }
  }

  void add_geometry(const rib::Call& call) {
    if (!geom::supported_primitive(call.id)) {
      std::string name(call.name());
      warn_once("unsupported:" + name, base::ErrorCode::unimplement, call.loc,
                name + ": not supported yet by render; skipped (reported once)");
      return;
    }
    const state::Attributes& a = state.attributes();
    geom::PrimitiveAttributes pa;
    pa.object_to_camera = state.transform();
    pa.orientation_right_handed = (!state.object_left_handed()) != a.inside;
    pa.ubasis = a.ubasis;
    pa.vbasis = a.vbasis;
    pa.ncolor = static_cast<uint32_t>(state.options().ncolor);
    pa.texture_coordinates = a.texture_coordinates;
    pa.displacement_bound = a.displacement_bound.camera_radius();
    std::vector<std::unique_ptr<geom::Primitive>> made;
    if (!geom::make_primitives(call, pa, diag, made)) return;
    // A mesh's patches are refined together, so the cracks between them are stitched too.
    if (call.id == rib::RequestId::PatchMesh) geom::group_surfaces(made);
    std::shared_ptr<const state::Attributes> shared = state.shared_attributes();
    std::vector<uint32_t> lights;
    const auto& all = state.lights();
    for (const state::Light* l : state.active_lights())
      lights.push_back(static_cast<uint32_t>(l - all.data()));
    for (auto& p : made)
      items.push_back(Item{std::move(p), shared, state.transform(), lights, call.loc});
  }

  void make_map(const rib::Call& call) {
    image::MakeOptions o;
    auto str = [&](size_t i) { return i < call.args.size() ? call.args[i].s : std::string(); };
    auto num = [&](size_t i) { return i < call.args.size() ? call.args[i].f : 1.0f; };
    try {
      switch (call.id) {
        case rib::RequestId::MakeTexture: {
          auto sw = image::parse_wrap(str(2)), tw = image::parse_wrap(str(3));
          if (!sw || !tw) {
            diag.error(base::ErrorCode::badtoken, call.loc,
                       "MakeTexture: unknown wrap mode \"" + (sw ? str(3) : str(2)) + "\"");
            return;
          }
          o.swrap = *sw;
          o.twrap = *tw;
          o.filter = str(4);
          o.swidth = num(5);
          o.twidth = num(6);
          images.make_texture(str(0), str(1), o);
          break;
        }
        case rib::RequestId::MakeLatLongEnvironment:
          o.filter = str(2);
          o.swidth = num(3);
          o.twidth = num(4);
          images.make_latlong_environment(str(0), str(1), o);
          break;
        case rib::RequestId::MakeCubeFaceEnvironment:
          o.fov = num(7);
          o.filter = str(8);
          o.swidth = num(9);
          o.twidth = num(10);
          images.make_cube_environment({str(0), str(1), str(2), str(3), str(4), str(5)}, str(6), o);
          break;
        case rib::RequestId::MakeShadow:
          images.make_shadow(str(0), str(1), o);
          break;
        default:
          warn_once(std::string("make:") + std::string(call.name()), base::ErrorCode::unimplement,
                    call.loc, std::string(call.name()) + ": not supported (obsolete); skipped");
          break;
      }
    } catch (const std::exception& e) {
      diag.error(base::ErrorCode::nofile, call.loc, std::string(call.name()) + ": " + e.what());
    }
  }

  void render_world();
};

SceneBuilder::SceneBuilder(base::Diagnostics& diagnostics, RenderOverrides overrides,
                           const image::Backend& images)
    : impl_(std::make_unique<Impl>(diagnostics, std::move(overrides), images)) {}

SceneBuilder::~SceneBuilder() = default;

const std::vector<FrameStats>& SceneBuilder::frames() const {
  return impl_->frames;
}

void SceneBuilder::request(const rib::Call& call) {
  Impl& m = *impl_;
  if (call.id == rib::RequestId::WorldBegin) {
    m.apply_overrides(call.loc);
    m.world_loc = call.loc;
  }
  switch (m.state.apply(call)) {
    case state::Effect::geometry:
      m.add_geometry(call);
      break;
    case state::Effect::instance:
      m.state.replay(call, [&](const rib::Call& c) { m.add_geometry(c); });
      break;
    case state::Effect::world_end:
      m.render_world();
      m.items.clear();
      break;
    case state::Effect::passthrough:
      if (call.info().kind == rib::RequestKind::texture) m.make_map(call);
      break;
    default:
      break;
  }
}

void SceneBuilder::finish() {
  if (impl_->state.in_world()) {
    impl_->diag.error(base::ErrorCode::nesting, impl_->world_loc,
                      "WorldBegin without WorldEnd: the world is not rendered");
  }
}

void SceneBuilder::Impl::render_world() {
  FrameStats stats;
  stats.frame = state.frame_number();
  const state::Options& opt = state.options();
  const state::Camera cam = state.camera();
  const Imath::M44f camera_to_raster = cam.camera_to_raster();
  const bool perspective = opt.projection == state::ProjectionKind::perspective;

  RenderSettings rs;
  rs.xres = opt.xres;
  rs.yres = opt.yres;
  rs.crop = opt.crop;
  if (auto f = math::filter_type_by_name(opt.filter)) {
    rs.filter.type = *f;
  } else {
    warn_once("filter:" + opt.filter, base::ErrorCode::badtoken, world_loc,
              "PixelFilter \"" + opt.filter + "\" is not known; using gaussian 2 2");
  }
  rs.filter.xwidth = opt.filter_xwidth;
  rs.filter.ywidth = opt.filter_ywidth;
  rs.hider.xsamples = std::max(1, static_cast<int>(std::lround(opt.xsamples)));
  rs.hider.ysamples = std::max(1, static_cast<int>(std::lround(opt.ysamples)));
  rs.hider.jitter = opt.jitter;
  rs.hider.seed = static_cast<uint64_t>(stats.frame);
  rs.hider.zthreshold = opt.limits.zthreshold;
  rs.hider.near_clip = opt.near_clip;
  rs.hider.far_clip = opt.far_clip;
  rs.hider.perspective = perspective;
  if (auto df = depth_filter_by_name(opt.depth_filter)) rs.depth_filter = *df;
  rs.bucket_width = opt.limits.bucket_x;
  rs.bucket_height = opt.limits.bucket_y;
  rs.threads = overrides.threads > 0
                   ? overrides.threads
                   : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  BucketRenderer renderer(rs);

  // Shading: shaders from the search path (then the built-in ones), maps from theirs.
  shading::front::ShaderLibrary library;
  library.set_search_path(opt.searchpath.shader);
  image::MapSystemOptions mso;
  mso.search_path = opt.searchpath.texture;
  mso.max_memory_mb = static_cast<float>(opt.limits.texturememory_kb) / 1024.0f;
  image::MapSystem maps(images, mso);
  shading::builtins::WarnOnce warnings;  // "cannot read map" and the like: once per frame
  ShadingScene scene;
  scene.options = &opt;
  scene.named = &state.world_coordinate_systems();
  scene.world_to_camera = cam.world_to_camera;
  scene.maps = &maps;
  scene.print = overrides.print;
  shading::builtins::SpecularModel model = shading::builtins::SpecularModel::prman;
  if (opt.specular_model == "ri") model = shading::builtins::SpecularModel::ri;
  if (opt.specular_model == "pixie") model = shading::builtins::SpecularModel::pixie;

  std::map<std::string, std::shared_ptr<const shading::vm::Shader>> shaders;
  auto load = [&](const std::string& name, const base::SourceLoc& loc,
                  std::string_view request) -> std::shared_ptr<const shading::vm::Shader> {
    auto it = shaders.find(name);
    if (it != shaders.end()) return it->second;
    std::shared_ptr<const shading::vm::Shader> shader;
    // The library's own messages carry no RIB location: compile errors (in the .sl file) are
    // passed on, "not found" is said here, at the request that named the shader.
    base::CollectingSink found_sink;
    base::Diagnostics found(found_sink);
    auto program = library.find(name, found);
    bool compile_errors = false;
    for (const base::Diagnostic& d : found_sink.messages) {
      if (d.loc.line > 0 || program) {
        diag.report(d.severity, d.code, d.loc, d.message);
        compile_errors = compile_errors || d.severity >= base::Severity::error;
      }
    }
    if (program) {
      auto s = std::make_shared<shading::vm::Shader>(program, diag);
      if (s->ok()) shader = s;
    } else if (!compile_errors) {
      std::string text(request);
      text += ": shader \"" + name + "\" not found on the shader search path (" +
              opt.searchpath.shader + ") nor among the standard shaders";
      diag.error(base::ErrorCode::noshader, loc, std::move(text));
    }
    shaders[name] = shader;
    return shader;
  };
  // Instances are made once per binding (a shared attribute set holds its bindings).
  std::map<const void*, std::unique_ptr<shading::vm::Instance>> instances;
  std::vector<std::unique_ptr<RenderServices>> services_keep;
  auto instance = [&](const state::ShaderBinding& b, const state::Attributes& a,
                      const Imath::M44f& object_to_camera,
                      std::string_view request) -> const shading::vm::Instance* {
    auto it = instances.find(&b);
    if (it != instances.end()) return it->second.get();
    const shading::vm::Instance* made = nullptr;
    if (auto shader = load(b.name, b.loc, request)) {
      services_keep.push_back(
          std::make_unique<RenderServices>(scene, a, object_to_camera, b.shader_to_camera));
      auto inst = shading::vm::instantiate(shader, b.params, b.shader_to_camera,
                                           services_keep.back().get(), diag, b.loc);
      made = inst.get();
      instances[&b] = std::move(inst);
    } else {
      instances[&b] = nullptr;
    }
    return made;
  };
  state::ShaderBinding default_surface;
  default_surface.name = "defaultsurface";
  default_surface.shader_to_camera = cam.world_to_camera;

  geom::DiceContext dice;
  dice.camera_to_raster = camera_to_raster;
  dice.perspective = perspective;
  dice.near = opt.near_clip;
  dice.far = opt.far_clip;
  PixelRect region = renderer.sample_region();
  dice.raster_window =
      Imath::Box2f(Imath::V2f(static_cast<float>(region.x0), static_cast<float>(region.y0)),
                   Imath::V2f(static_cast<float>(region.x1), static_cast<float>(region.y1)));
  dice.grid_size = opt.limits.gridsize;
  dice.eyesplits = opt.limits.eyesplits;

  // Everything shared by the grids is made here, on this thread and in primitive order (so
  // shader loading reports in a fixed order); the pipeline's workers only read it.
  const auto start = Clock::now();
  struct ItemShading {
    shading::vm::ShaderSet set;
    std::unique_ptr<RenderServices> services;
    // The hider drops this item's micropolygons that face away (Sides 1, culling on).
    FaceCull cull = FaceCull::none;
    // Its grids' raster positions are known before shading: no shader moves P.
    bool fixed_p = false;
  };
  std::vector<ItemShading> shading_of(items.size());
  std::vector<PipelineItem> work(items.size());
  for (size_t k = 0; k < items.size(); ++k) {
    const Item& item = items[k];
    ++stats.primitives;
    const state::Attributes& a = *item.attributes;
    shading::vm::ShaderSet& set = shading_of[k].set;
    set.surface =
        instance(a.surface ? *a.surface : default_surface, a, item.object_to_camera, "Surface");
    // A surface that cannot be loaded is shaded as if none were given (shading.md 3.1).
    if (!set.surface) set.surface = instance(default_surface, a, item.object_to_camera, "Surface");
    if (a.displacement)
      set.displacement = instance(*a.displacement, a, item.object_to_camera, "Displacement");
    if (a.atmosphere)
      set.atmosphere = instance(*a.atmosphere, a, item.object_to_camera, "Atmosphere");
    for (uint32_t l : item.lights) {
      const state::Light& light = state.lights()[l];
      if (const auto* li = instance(light.shader, a, light.shader.shader_to_camera,
                                    light.area ? "AreaLightSource" : "LightSource"))
        set.lights.push_back(li);
    }
    shading_of[k].services = std::make_unique<RenderServices>(
        scene, a, item.object_to_camera,
        a.surface ? std::optional(a.surface->shader_to_camera) : std::nullopt);
    if (a.sides == 1 && a.cull_backfacing) {
      // Facing away: dPdu × dPdv (or its negation when Ng is flipped) points away from the
      // eye, which with raster y down is a negative shoelace area (see reyes/grid.h); the
      // flip is the grid's, so only whether to cull is fixed here.
      shading_of[k].cull = FaceCull::negative_area;
    }
    // A displacement moves P; a surface may assign it (the result is its P, grid_runner.h).
    shading_of[k].fixed_p = set.displacement == nullptr && !writes_p(set.surface);
    work[k].primitive = item.primitive.get();
    work[k].dice = dice;
    work[k].dice.shading_rate = a.shading_rate;
    work[k].dice.binary_dicing = a.dice_binary;
    work[k].loc = item.loc;
  }

  // Machine caches for the shading calls, one per call running at a time.
  CachePool caches;
  // Called from the pipeline's worker threads: reads the shared objects above only (the map
  // system is thread-safe), and sends messages and printf text to the grid's own output.
  // Per-point globals no shader of a grid reads, and so never filled (summed over threads).
  std::atomic<uint64_t> globals_skipped{0};
  // Grids dropped before shading because every micropolygon faces away, and their vertices.
  std::atomic<uint64_t> backfacing_grids{0}, backfacing_points{0};
  const ShadeGrid shade = [&](uint32_t k, uint64_t seed, geom::Grid&& g,
                              const geom::Decision& decision, base::Diagnostics& grid_diag,
                              GridOutput& out) -> std::optional<ShadedGrid> {
    const state::Attributes& a = *items[k].attributes;
    const ItemShading& ish = shading_of[k];
    FaceCull cull = ish.cull;
    if (cull != FaceCull::none && g.flip_orientation) cull = FaceCull::positive_area;
    // When no shader moves P, the raster positions are those of the diced P (bit for bit the
    // ones computed after shading): a grid the hider would drop entirely is not shaded, as
    // PRMan does for back-facing grids (its printf text and messages are not produced).
    // Behind the eye, projections are not usable: such grids are always shaded.
    // P is made here; Ci and Oi are the runner's, copied whole once it ran.
    ShadedGrid sg;
    sg.usize = g.usize;
    sg.vsize = g.vsize;
    sg.p.resize(sg.vertex_count() * 3);
    const bool projected = cull != FaceCull::none && ish.fixed_p && !decision.crosses_near;
    if (projected) {
      for (size_t i = 0; i < g.size(); ++i) {
        Imath::V3f pr;
        camera_to_raster.multVecMatrix(g.P[i], pr);
        sg.p[3 * i] = pr.x;
        sg.p[3 * i + 1] = pr.y;
        sg.p[3 * i + 2] = g.P[i].z;
      }
      if (every_micropolygon_faces_away(sg.p.data(), 3, g.usize, g.vsize, cull)) {
        ++backfacing_grids;
        backfacing_points += g.size();
        return std::nullopt;
      }
    }
    // The machines come from a cache this call has to itself (given back on return, also by
    // an exception): no per-grid allocation of shader storage. Declared before the runner,
    // which gives its machines back to it when destroyed.
    CacheLoan loan(caches);
    shading::vm::GridRunner runner(ish.set, g.usize, g.vsize, loan.cache.get());
    using shading::vm::Global;
    shading::vm::GridGlobals gl;
    gl.usize = g.usize;
    gl.vsize = g.vsize;
    const size_t n = g.size();
    // Globals no shader of the grid reads stay empty (GridRunner::needs).
    flatten(g.P, gl.P);
    if (runner.needs(Global::N)) flatten(g.N, gl.N);
    if (runner.needs(Global::Ng)) flatten(g.Ng, gl.Ng);
    if (runner.needs(Global::dPdu)) flatten(g.dPdu, gl.dPdu);
    if (runner.needs(Global::dPdv)) flatten(g.dPdv, gl.dPdv);
    gl.u = std::move(g.u);
    gl.v = std::move(g.v);
    gl.du = std::move(g.du);
    gl.dv = std::move(g.dv);
    gl.s = std::move(g.s);
    gl.t = std::move(g.t);
    if (runner.needs(Global::I)) {
      // I = P - E with the eye at the origin; orthographic rays run along the view axis
      // (shading.md 6.2).
      gl.I = gl.P;
      if (!perspective) {
        for (size_t i = 0; i < n; ++i) gl.I[3 * i] = gl.I[3 * i + 1] = 0;
      }
    }
    auto colour = [&](Global which, const char* name, const std::array<float, 3>& constant,
                      std::vector<float>& dst) {
      if (!runner.needs(which)) return;
      dst.resize(3 * n);
      if (const geom::GridVar* var = g.find(name)) {
        for (size_t i = 0; i < n; ++i)
          for (int c = 0; c < 3; ++c) dst[3 * i + c] = var->at(i)[c];
      } else {
        for (size_t i = 0; i < n; ++i)
          for (int c = 0; c < 3; ++c) dst[3 * i + c] = constant[c];
      }
    };
    colour(Global::Cs, "Cs", a.color, gl.Cs);
    colour(Global::Os, "Os", a.opacity, gl.Os);
    for (const geom::GridVar& v : g.vars) {
      shading::vm::PrimVar pv;
      pv.name = v.name;
      pv.type = type_of(v);
      for (size_t i = 0; i < n; ++i) {
        if (pv.type.type == shading::Type::string) {
          pv.strings.push_back(v.strings.empty() ? std::string() : v.strings[v.varying ? i : 0]);
        } else {
          const float* src = v.at(i);
          pv.floats.insert(pv.floats.end(), src, src + v.components);
        }
      }
      gl.primvars.push_back(std::move(pv));
    }
    GridServices services(*shading_of[k].services, out.printed);
    shading::vm::RunOptions ro;
    ro.services = &services;
    ro.diagnostics = &grid_diag;
    ro.random_seed = seed;
    ro.specular_model = model;
    ro.flip_normals = g.flip_orientation;
    ro.warnings = &warnings;
    runner.run(gl, ro);
    globals_skipped += runner.stats().globals_skipped;

    // P as the shaders left it: the diced P itself when none of them moves it.
    const std::vector<float>& P = ish.fixed_p ? gl.P : runner.P();
    const std::vector<float>& ci = runner.Ci();
    const std::vector<float>& oi = runner.Oi();
    for (size_t i = 0; i < n; ++i) {
      Imath::V3f pc(P[3 * i], P[3 * i + 1], P[3 * i + 2]), pr;
      if (projected) {
        // Already there (P did not move).
      } else if (decision.crosses_near && pc.z < opt.near_clip) {
        // Behind the eye: no usable projection; the hider drops non-finite vertices.
        const float nan = std::numeric_limits<float>::quiet_NaN();
        sg.p[3 * i] = sg.p[3 * i + 1] = nan;
      } else {
        camera_to_raster.multVecMatrix(pc, pr);
        sg.p[3 * i] = pr.x;
        sg.p[3 * i + 1] = pr.y;
      }
      sg.p[3 * i + 2] = pc.z;
    }
    sg.ci = ci;  // 3 floats per vertex, like P
    sg.oi = oi;
    sg.matte = a.matte;
    sg.interpolation =
        a.smooth_shading ? ShadingInterpolation::smooth : ShadingInterpolation::constant;
    sg.cull = cull;
    return sg;
  };

  PipelineSettings ps;
  ps.threads = rs.threads;
  ps.workers = overrides.workers;
  ps.seed = static_cast<uint64_t>(stats.frame) << 32;
  // The occlusion test reads the depth of the nearest fragment reaching zthreshold: only a
  // fully opaque one hides everything behind it.
  ps.occlusion_culling = opt.limits.zthreshold[0] >= 1 && opt.limits.zthreshold[1] >= 1 &&
                         opt.limits.zthreshold[2] >= 1;
  // Framebuffer displays: each finished bucket goes to an imgview window as well as, at the end,
  // to the file (reyes/framebuffer_display.h); the buckets use the options' exposure and
  // quantizers, the final frame (live.finish below) is exactly the file's.
  std::vector<DisplaySpec> live_specs;
  for (const state::Display& d : opt.displays) {
    live_specs.push_back(DisplaySpec::from_request(d.name, d.type, d.mode));
    live_specs.back().loc = d.loc;
  }
  // Exposure and quantizers of the frame; the files' settings add the imager below.
  OutputSettings preview;
  preview.gain = opt.gain;
  preview.gamma = opt.gamma;
  preview.color = quantizer(opt.color_quantizer);
  preview.depth = quantizer(opt.depth_quantizer);
  preview.seed = static_cast<uint64_t>(stats.frame);
  LiveDisplays live(live_specs, renderer.window(), rs.hider.aovs, preview, diag,
                    [&](const DisplaySpec& d, const std::string& why) {
                      warn_once("framebuffer", base::ErrorCode::system, d.loc, why);
                    });
  // The files' settings and displays, known before the render so that the buckets can make
  // the display pixels as they finish (DisplayStream); their warnings are given after the
  // frame, where they always came.
  struct Warning {
    std::string key;
    base::ErrorCode code;
    base::SourceLoc loc;
    std::string text;
  };
  std::vector<Warning> output_warnings;
  auto warn_after = [&](std::string key, base::ErrorCode code, const base::SourceLoc& loc,
                        std::string text) {
    output_warnings.push_back({std::move(key), code, loc, std::move(text)});
  };
  OutputSettings os = preview;
  if (opt.imager) {
    if (opt.imager->name == "background") {
      std::array<float, 3> bg{1, 1, 1};
      const rib::Param* p = opt.imager->find("background");
      if (!p) p = opt.imager->find("bgcolor");
      if (p && p->floats.size() >= 3) bg = {p->floats[0], p->floats[1], p->floats[2]};
      os.imager = background_imager(bg);
    } else if (opt.imager->name != "null") {
      warn_after("imager:" + opt.imager->name, base::ErrorCode::unimplement, opt.imager->loc,
                 "Imager \"" + opt.imager->name +
                     "\": only the standard \"background\" imager is supported; ignored");
    }
  }
  std::vector<DisplaySpec> specs;
  for (const state::Display& d : opt.displays) {
    DisplaySpec spec = DisplaySpec::from_request(d.name, d.type, d.mode);
    spec.loc = d.loc;
    // Keyed by the message: a stream of frames repeating one Display hears it once.
    for (const std::string& problem : apply_display_params(spec, d.params, os))
      warn_after("display-param:" + problem, base::ErrorCode::unimplement, d.loc, problem);
    specs.push_back(std::move(spec));
  }
  if (!overrides.output.empty() && !specs.empty()) {
    if (specs.size() > 1)
      warn_after("output", base::ErrorCode::consistency, world_loc,
                 "-o renames only the first of " + std::to_string(specs.size()) + " displays");
    specs.front().name = overrides.output;
  }
  DisplayStream files(renderer.window(), specs, os, rs.hider.aovs);
  if (files.streaming()) {
    renderer.set_on_filtered(
        [&files](const Framebuffer& fb, const PixelRect& r) { files.add(fb, r); });
    // Nothing else reads the frame's pixels (framebuffer windows would): each bucket is
    // filtered into pixels of its own instead of a frame-sized buffer (70 MB at 1800 × 1200).
    if (live.empty()) renderer.keep_framebuffer(false);
  }

  const BucketDone live_done = live.callback();
  BucketDone on_done;
  Progress progress(overrides.progress, renderer.bucket_count());
  if (overrides.progress || live_done) {
    on_done = [&](const Framebuffer& fb, const PixelRect& r) {
      if (live_done) live_done(fb, r);
      if (overrides.progress) progress.bucket_done();
    };
  }
  const PipelineStats pstats =
      run_pipeline(work, renderer, ps, shade, on_done, diag, overrides.print);
  progress.finish();
  stats.culled_primitives = pstats.culled;
  stats.splits = pstats.splits;
  stats.stitched_vertices = pstats.stitched_vertices;
  stats.grids = pstats.grids;
  stats.micropolygons = pstats.micropolygons;
  stats.occlusion_culled = pstats.occlusion_culled;
  stats.occlusion_forwarded = pstats.occlusion_forwarded;
  stats.occlusion_culled_grids = pstats.occlusion_culled_grids;
  stats.occlusion_tests = pstats.occlusion_tests;
  stats.late_grids = pstats.late_grids;
  stats.peak_grid_bytes = pstats.peak_grid_bytes;
  stats.total_grid_bytes = pstats.total_grid_bytes;
  stats.seconds_render = seconds_since(start);
  stats.seconds_dice_shade = pstats.refine_seconds;
  stats.seconds_occlusion = pstats.occlusion_seconds;
  stats.seconds_hide = renderer.stats().hide_seconds + renderer.stats().filter_seconds;
  stats.sample_hits = renderer.stats().hider.sample_hits;
  // The pipeline counts every diced vertex as shaded; back-facing grids were not.
  stats.shaded_points = pstats.shaded_points - backfacing_points.load();
  stats.backfacing_grids = backfacing_grids.load();
  stats.backfacing_points = backfacing_points.load();
  stats.shading_globals_skipped = globals_skipped.load();

  const auto out_start = Clock::now();
  for (const Warning& w : output_warnings) warn_once(w.key, w.code, w.loc, w.text);
  DisplayMatrices matrices;
  matrices.world_to_camera = to_array(cam.world_to_camera);
  matrices.world_to_screen = to_array(cam.world_to_camera * cam.camera_to_screen);
  stats.displays_written = files.write(renderer.framebuffer(), matrices, images, diag);
  live.finish(renderer.framebuffer(), os);  // framebuffer displays: the final frame, then end
  stats.seconds_output = seconds_since(out_start);
  frames.push_back(stats);
}

}  // namespace reyes
