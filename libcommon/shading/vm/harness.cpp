#include "shading/vm/harness.h"

#include <Imath/ImathMatrix.h>

#include <cmath>
#include <map>

#include "image/backend.h"
#include "image/image.h"
#include "rib/parser.h"
#include "shading/services.h"
#include "shading/vm/grid_runner.h"
#include "shading/vm/instance.h"

namespace shading::vm {

namespace {

// Services of the harness: spaces from the set-up's transforms ("current" = "camera" = "world"
// = identity), queries from its Attribute/Option requests, printf into a string.
class HarnessServices final : public Services {
 public:
  explicit HarnessServices(std::string& printed) : printed_(printed) {}

  std::map<std::string, Imath::M44f, std::less<>> spaces;  // space -> current
  std::map<std::string, QueryValue, std::less<>> attributes, options;
  Imath::M44f shader_space;  // of the instance being made or run
  Imath::M44f object_space;

  bool current_to(std::string_view space, Imath::M44f& m) const override {
    m.makeIdentity();
    if (space == "current" || space == "camera" || space == "world") return true;
    if (space == "shader") {
      m = shader_space.inverse();
      return true;
    }
    if (space == "object") {
      m = object_space.inverse();
      return true;
    }
    auto it = spaces.find(space);
    if (it == spaces.end()) return false;
    m = it->second.inverse();
    return true;
  }
  bool attribute(std::string_view name, QueryValue& out) const override {
    return find(attributes, name, out);
  }
  bool option(std::string_view name, QueryValue& out) const override {
    return find(options, name, out);
  }
  bool rendererinfo(std::string_view name, QueryValue& out) const override {
    out = QueryValue{};
    if (name == "renderer" || name == "versionstring") {
      out.type = Type::string;
      out.strings = {name == "renderer" ? "ribkit" : "0.1.0"};
      return true;
    }
    if (name == "version") {
      out.array_length = 4;
      out.floats = {0, 1, 0, 0};
      return true;
    }
    return false;
  }
  void print(std::string_view text) override { printed_ += text; }

 private:
  static bool find(const std::map<std::string, QueryValue, std::less<>>& m, std::string_view name,
                   QueryValue& out) {
    auto it = m.find(name);
    if (it == m.end()) return false;
    out = it->second;
    return true;
  }
  std::string& printed_;
};

QueryValue query_value(const rib::Param& p) {
  QueryValue q;
  switch (p.decl.type) {
    case rib::ParamType::string:
      q.type = Type::string;
      break;
    case rib::ParamType::color:
      q.type = Type::color;
      break;
    case rib::ParamType::point:
      q.type = Type::point;
      break;
    case rib::ParamType::vector:
      q.type = Type::vector;
      break;
    case rib::ParamType::normal:
      q.type = Type::normal;
      break;
    case rib::ParamType::matrix:
      q.type = Type::matrix;
      break;
    default:
      q.type = Type::float_;
      break;
  }
  q.array_length = p.decl.array_size > 1 ? static_cast<int>(p.decl.array_size) : 0;
  q.strings = p.strings;
  q.floats = p.floats;
  for (int32_t i : p.ints) q.floats.push_back(static_cast<float>(i));
  return q;
}

QueryValue floats_value(std::vector<float> v) {
  QueryValue q;
  q.array_length = v.size() > 1 ? static_cast<int>(v.size()) : 0;
  q.floats = std::move(v);
  return q;
}

QueryValue string_value(std::string s) {
  QueryValue q;
  q.type = Type::string;
  q.strings = {std::move(s)};
  return q;
}

struct ShaderRequest {
  std::string name;
  rib::ParamList params;
  Imath::M44f space;
  base::SourceLoc loc;
};

// Collects the set-up; every request it does not know is an error.
class SetupHandler final : public rib::Handler {
 public:
  SetupHandler(HarnessServices& services, base::Diagnostics& diag)
      : services_(services), diag_(diag) {}

  std::vector<ShaderRequest> lights;
  std::map<std::string, ShaderRequest> shaders;  // "surface", "displacement", ... -> request
  std::vector<float> color{1, 1, 1}, opacity{1, 1, 1};
  std::string specular_model = "prman";

  void request(const rib::Call& c) override {
    diag_.error(base::ErrorCode::unimplement, c.loc,
                std::string(c.name()) + ": not supported in a shader-harness set-up");
  }
  void Declare(const rib::Call&) override {}  // the parser keeps the declarations
  void LightSource(const rib::Call& c) override {
    lights.push_back(ShaderRequest{c.args[0].s, c.params, ctm_.back(), c.loc});
    attribute_shader("lightsource", c);
  }
  void AreaLightSource(const rib::Call& c) override { LightSource(c); }
  void Surface(const rib::Call& c) override { attribute_shader("surface", c); }
  void Displacement(const rib::Call& c) override { attribute_shader("displacement", c); }
  void Atmosphere(const rib::Call& c) override { attribute_shader("atmosphere", c); }
  void Imager(const rib::Call& c) override { attribute_shader("imager", c); }
  void Color(const rib::Call& c) override { color = c.args[0].floats; }
  void Opacity(const rib::Call& c) override { opacity = c.args[0].floats; }
  void ShadingRate(const rib::Call& c) override {
    services_.attributes["ShadingRate"] = floats_value({c.args[0].f});
    services_.attributes["Ri:ShadingRate"] = floats_value({c.args[0].f});
  }
  void Sides(const rib::Call& c) override {
    const float s = static_cast<float>(c.args[0].i);
    services_.attributes["Sides"] = floats_value({s});
    services_.attributes["Ri:Sides"] = floats_value({s});
  }
  void Matte(const rib::Call& c) override {
    const float s = static_cast<float>(c.args[0].i);
    services_.attributes["Matte"] = floats_value({s});
    services_.attributes["Ri:Matte"] = floats_value({s});
  }
  void Orientation(const rib::Call& c) override {
    services_.attributes["Ri:Orientation"] = string_value(c.args[0].s);
  }
  void Clipping(const rib::Call& c) override {
    services_.options["Clipping"] = floats_value({c.args[0].f, c.args[1].f});
  }
  void Format(const rib::Call& c) override {
    services_.options["Format"] = floats_value(
        {static_cast<float>(c.args[0].i), static_cast<float>(c.args[1].i), c.args[2].f});
  }
  void Attribute(const rib::Call& c) override {
    for (const rib::Param& p : c.params) {
      services_.attributes[c.args[0].s + ":" + p.decl.name] = query_value(p);
    }
  }
  void Option(const rib::Call& c) override {
    for (const rib::Param& p : c.params) {
      if (c.args[0].s == "shading" && p.decl.name == "specularmodel" && !p.strings.empty()) {
        specular_model = p.strings[0];
      }
      services_.options[c.args[0].s + ":" + p.decl.name] = query_value(p);
    }
  }
  void CoordinateSystem(const rib::Call& c) override {
    services_.spaces[c.args[0].s] = ctm_.back();
  }
  void ScopedCoordinateSystem(const rib::Call& c) override { CoordinateSystem(c); }
  void AttributeBegin(const rib::Call&) override { ctm_.push_back(ctm_.back()); }
  void AttributeEnd(const rib::Call&) override { pop(); }
  void TransformBegin(const rib::Call&) override { ctm_.push_back(ctm_.back()); }
  void TransformEnd(const rib::Call&) override { pop(); }
  void Identity(const rib::Call&) override { ctm_.back().makeIdentity(); }
  void Transform(const rib::Call& c) override { ctm_.back() = matrix(c.args[0].floats); }
  void ConcatTransform(const rib::Call& c) override { concat(matrix(c.args[0].floats)); }
  void Translate(const rib::Call& c) override {
    Imath::M44f m;
    m.setTranslation(Imath::V3f(c.args[0].f, c.args[1].f, c.args[2].f));
    concat(m);
  }
  void Scale(const rib::Call& c) override {
    Imath::M44f m;
    m.setScale(Imath::V3f(c.args[0].f, c.args[1].f, c.args[2].f));
    concat(m);
  }
  void Rotate(const rib::Call& c) override {
    Imath::M44f m;
    Imath::V3f axis(c.args[1].f, c.args[2].f, c.args[3].f);
    m.setAxisAngle(axis.normalized(), c.args[0].f * static_cast<float>(M_PI) / 180.0f);
    concat(m);
  }

  const Imath::M44f& ctm() const { return ctm_.back(); }

 private:
  void attribute_shader(const std::string& kind, const rib::Call& c) {
    shaders[kind + ":" + c.args[0].s] = ShaderRequest{c.args[0].s, c.params, ctm_.back(), c.loc};
    if (kind != "lightsource") {
      shaders[kind] = ShaderRequest{c.args[0].s, c.params, ctm_.back(), c.loc};
    }
  }
  static Imath::M44f matrix(const std::vector<float>& f) {
    Imath::M44f m;
    if (f.size() == 16) {
      for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = f[k];
    }
    return m;
  }
  // RenderMan premultiplies: the new transform applies to points first.
  void concat(const Imath::M44f& m) { ctm_.back() = m * ctm_.back(); }
  void pop() {
    if (ctm_.size() > 1) ctm_.pop_back();
  }

  HarnessServices& services_;
  base::Diagnostics& diag_;
  std::vector<Imath::M44f> ctm_{Imath::M44f()};
};

// Forwards the parser's messages, except its warning that a shader parameter is undeclared:
// in the harness the shader's own declaration gives the type (instantiate checks it).
class SetupSink final : public base::DiagnosticSink {
 public:
  explicit SetupSink(base::Diagnostics& to) : to_(to) {}
  void report(const base::Diagnostic& d) override {
    if (d.severity == base::Severity::warning &&
        d.message.find("is not declared; taken as") != std::string::npos) {
      return;
    }
    to_.report(d.severity, d.code, d.loc, d.message);
  }

 private:
  base::Diagnostics& to_;
};

std::string_view slot_of(ShaderKind k) {
  switch (k) {
    case ShaderKind::displacement:
      return "displacement";
    case ShaderKind::volume:
      return "atmosphere";
    case ShaderKind::light:
      return "lightsource";
    case ShaderKind::imager:
      return "imager";
    default:
      return "surface";
  }
}

void fill(std::vector<float>& v, const std::vector<float>& rgb, int n) {
  if (rgb.size() < 3) return;
  for (int i = 0; i < n; ++i) std::copy_n(rgb.begin(), 3, v.begin() + 3 * i);
}

}  // namespace

bool run_harness(std::shared_ptr<const ir::Program> program, const HarnessSetup& setup,
                 const ShaderLoader& loader, base::Diagnostics& diagnostics, std::string& printed) {
  const size_t errors_before = diagnostics.error_count();
  HarnessServices services(printed);
  SetupHandler handler(services, diagnostics);
  rib::Declarations declarations;
  if (!setup.rib.empty()) {
    SetupSink sink(diagnostics);
    base::Diagnostics parse_diagnostics(sink);
    rib::parse_string(setup.rib, handler, declarations, parse_diagnostics, "<rib>");
  }
  const int w = std::max(1, setup.width), h = std::max(1, setup.height);
  services.object_space = handler.ctm();
  if (!services.options.count("Format")) {
    services.options["Format"] = floats_value({static_cast<float>(w), static_cast<float>(h), 1});
  }

  const ShaderKind kind = program->kind;
  const std::string slot(slot_of(kind));
  base::SourceLoc here;
  here.file = "<rib>";

  auto tested_shader = std::make_shared<const Shader>(program, diagnostics);
  if (!tested_shader->ok()) return false;

  // Instances: the tested shader with the parameters of the request naming it, the lights and
  // the other shaders of the set-up.
  std::vector<std::unique_ptr<Instance>> keep;
  auto make = [&](std::shared_ptr<const Shader> sh, const ShaderRequest* rq) -> Instance* {
    static const rib::ParamList kNone;
    services.shader_space = rq != nullptr ? rq->space : Imath::M44f();
    keep.push_back(instantiate(std::move(sh), rq != nullptr ? rq->params : kNone,
                               services.shader_space, &services, diagnostics,
                               rq != nullptr ? rq->loc : here));
    return keep.back().get();
  };
  auto load = [&](const std::string& name) -> std::shared_ptr<const Shader> {
    if (name == program->name) return tested_shader;
    std::shared_ptr<const ir::Program> p = loader ? loader(name, diagnostics) : nullptr;
    if (!p) return nullptr;
    auto sh = std::make_shared<const Shader>(p, diagnostics);
    return sh->ok() ? sh : nullptr;
  };

  auto it = handler.shaders.find(slot + ":" + program->name);
  Instance* tested = make(tested_shader, it != handler.shaders.end() ? &it->second : nullptr);

  ShaderSet set;
  int tested_light = -1;
  std::vector<const Instance*> lights;
  for (const ShaderRequest& rq : handler.lights) {
    if (kind == ShaderKind::light && rq.name == program->name) {
      tested_light = static_cast<int>(lights.size());
      lights.push_back(tested);
      continue;
    }
    std::shared_ptr<const Shader> sh = load(rq.name);
    if (sh) lights.push_back(make(sh, &rq));
  }
  if (kind == ShaderKind::light && tested_light < 0) {
    tested_light = static_cast<int>(lights.size());
    lights.push_back(tested);
  }
  set.lights = lights;
  auto other = [&](const char* which) -> const Instance* {
    if (slot == which) return tested;
    auto o = handler.shaders.find(which);
    if (o == handler.shaders.end()) return nullptr;
    std::shared_ptr<const Shader> sh = load(o->second.name);
    return sh ? make(sh, &o->second) : nullptr;
  };
  set.displacement = other("displacement");
  set.surface = other("surface");
  set.atmosphere = other("atmosphere");
  if (kind == ShaderKind::imager || kind == ShaderKind::transformation) set.surface = tested;
  services.shader_space = tested->shader_to_current;

  GridGlobals g = GridGlobals::harness_default(w, h);
  fill(g.Cs, handler.color, w * h);
  fill(g.Os, handler.opacity, w * h);

  RunOptions opt;
  opt.services = &services;
  opt.diagnostics = &diagnostics;
  opt.random_seed = 1;
  builtins::WarnOnce warnings;
  opt.warnings = &warnings;
  if (handler.specular_model == "ri") {
    opt.specular_model = builtins::SpecularModel::ri;
  } else if (handler.specular_model == "pixie") {
    opt.specular_model = builtins::SpecularModel::pixie;
  } else if (handler.specular_model != "prman") {
    diagnostics.error(base::ErrorCode::badtoken, here,
                      "Option \"shading\" \"specularmodel\": unknown model \"" +
                          handler.specular_model + "\" (prman, ri, pixie)");
  }
  GridRunner runner(set, w, h);
  runner.run(g, opt);
  Machine* machine = nullptr;
  if (kind == ShaderKind::light) {
    runner.evaluate_light(tested_light);
    machine = runner.light_machine(tested_light);
  } else if (kind == ShaderKind::displacement) {
    machine = runner.displacement_machine();
  } else if (kind == ShaderKind::volume) {
    machine = runner.atmosphere_machine();
  } else {
    machine = runner.surface_machine();
  }

  for (const auto& [name, file] : setup.outputs) {
    const int n = w * h;
    std::vector<float> data;
    int channels = 0;
    const bool result_var =
        kind != ShaderKind::light && (name == "Ci" || name == "Oi" || name == "P" || name == "N");
    if (result_var) {
      data = name == "Ci"   ? runner.Ci()
             : name == "Oi" ? runner.Oi()
             : name == "P"  ? runner.P()
                            : runner.N();
      channels = 3;
    } else if (machine != nullptr) {
      builtins::Value v = machine->named(name);
      if (v.f == nullptr) v = machine->global(name);
      if (v.f != nullptr) {
        channels = v.type.floats();
        for (int i = 0; i < n; ++i) data.insert(data.end(), v.at(i), v.at(i) + channels);
      }
    }
    if (channels == 0) {
      diagnostics.error(
          base::ErrorCode::badtoken, here,
          "--out " + name + ": no such numeric variable in shader \"" + program->name + "\"");
      continue;
    }
    image::Image img(w, h, channels);
    img.pixels = std::move(data);
    if (!setup.images) {
      diagnostics.error(base::ErrorCode::system, here,
                        "--out " + name + ": no image writer set up");
      continue;
    }
    try {
      setup.images->write(file, img, {});
    } catch (const image::ImageError& e) {
      diagnostics.error(base::ErrorCode::system, here, e.what());
    }
  }
  return diagnostics.error_count() == errors_before;
}

}  // namespace shading::vm
