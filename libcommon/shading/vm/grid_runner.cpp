#include "shading/vm/grid_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "base/default_init.h"

namespace shading::vm {

struct GridRunner::Light {
  const Instance* instance = nullptr;
  std::unique_ptr<Machine> machine;
  // Sized without being zeroed (evaluate writes every float): a runner lives for one grid.
  std::vector<float, base::DefaultInitAllocator<float>> position;  // the Ps of the cached run
  std::vector<float, base::DefaultInitAllocator<float>> unit;      // normalize(-L) per point
  bool valid = false;
  LightSample sample;
};

namespace {

// Whether load_globals gives `sh` the global `g`: one rule for loading and for needs(), so the
// two cannot disagree.
bool loads(const Shader& sh, Global g) {
  // The lighting functions read P and N of a surface or volume whether it names them or not;
  // the derivative builtins (and faceforward) read du, dv and Ng through the call context.
  const bool lit = sh.program().kind != ShaderKind::light;
  const bool grid = lit || sh.uses_grid();
  switch (g) {
    case Global::P:
    case Global::N:
      return lit || sh.reads(g);
    case Global::Ng:
    case Global::du:
    case Global::dv:
      return grid || sh.reads(g);
    default:
      return sh.reads(g);
  }
}

// The per-point globals load_globals gives a shader (those loads() says it reads), and where
// they come from.
struct LoadedGlobal {
  Global global;
  std::vector<float> GridGlobals::*data;
  int per;  // floats per point
};
constexpr LoadedGlobal kLoaded[] = {
    {Global::P, &GridGlobals::P, 3},       {Global::N, &GridGlobals::N, 3},
    {Global::Ng, &GridGlobals::Ng, 3},     {Global::dPdu, &GridGlobals::dPdu, 3},
    {Global::dPdv, &GridGlobals::dPdv, 3}, {Global::dPdtime, &GridGlobals::dPdtime, 3},
    {Global::I, &GridGlobals::I, 3},       {Global::Cs, &GridGlobals::Cs, 3},
    {Global::Os, &GridGlobals::Os, 3},     {Global::u, &GridGlobals::u, 1},
    {Global::v, &GridGlobals::v, 1},       {Global::du, &GridGlobals::du, 1},
    {Global::dv, &GridGlobals::dv, 1},     {Global::s, &GridGlobals::s, 1},
    {Global::t, &GridGlobals::t, 1}};

// Whether evaluate() gives a light Ps (the surface position): its illuminate statements read
// it, or the program names it.
bool gets_ps(const Shader& sh) {
  return sh.has_illuminate() || sh.reads(Global::Ps);
}

// Tells a new machine what the runner writes in full before each of its runs (put() writes
// every float), which its reset() therefore need not zero: the globals load_globals gives it
// and, for a surface or atmosphere (`results`), Ci and Oi.
void claim_written(Machine& m, bool results) {
  for (const LoadedGlobal& l : kLoaded) {
    if (loads(m.shader(), l.global)) m.written_by_caller(l.global);
  }
  if (results) {
    m.written_by_caller(Global::Ci);
    m.written_by_caller(Global::Oi);
  }
}

}  // namespace

GridGlobals GridGlobals::harness_default(int usize, int vsize) {
  GridGlobals g;
  g.usize = std::max(1, usize);
  g.vsize = std::max(1, vsize);
  const int n = g.npoints();
  const float du = g.usize > 1 ? 1.0f / static_cast<float>(g.usize - 1) : 1.0f;
  const float dv = g.vsize > 1 ? 1.0f / static_cast<float>(g.vsize - 1) : 1.0f;
  auto triple = [n](float x, float y, float z) {
    std::vector<float> r(static_cast<size_t>(n) * 3);
    for (int i = 0; i < n; ++i) {
      r[3 * i] = x;
      r[3 * i + 1] = y;
      r[3 * i + 2] = z;
    }
    return r;
  };
  g.dPdu = triple(1, 0, 0);
  g.dPdv = triple(0, 1, 0);
  g.N = triple(0, 0, -1);
  g.Ng = g.N;
  g.Cs = triple(1, 1, 1);
  g.Os = g.Cs;
  g.dPdtime = triple(0, 0, 0);
  g.P.resize(static_cast<size_t>(n) * 3);
  g.u.resize(n);
  g.v.resize(n);
  g.du.assign(n, du);
  g.dv.assign(n, dv);
  for (int j = 0; j < g.vsize; ++j) {
    for (int i = 0; i < g.usize; ++i) {
      const int k = j * g.usize + i;
      g.u[k] = g.usize > 1 ? static_cast<float>(i) * du : 0.0f;
      g.v[k] = g.vsize > 1 ? static_cast<float>(j) * dv : 0.0f;
      g.P[3 * k] = g.u[k];
      g.P[3 * k + 1] = g.v[k];
      g.P[3 * k + 2] = 1.0f;
    }
  }
  g.s = g.u;
  g.t = g.v;
  g.I = g.P;
  return g;
}

GridRunner::GridRunner(const ShaderSet& shaders, int usize, int vsize, MachineCache* cache)
    : set_(shaders), usize_(std::max(1, usize)), vsize_(std::max(1, vsize)), cache_(cache) {
  auto make = [&](const Instance* inst, bool results) -> std::unique_ptr<Machine> {
    if (inst == nullptr) return nullptr;
    std::unique_ptr<Machine> m = cache_ != nullptr
                                     ? cache_->take(inst->shader, usize_, vsize_)
                                     : std::make_unique<Machine>(inst->shader, usize_, vsize_);
    claim_written(*m, results);
    return m;
  };
  displacement_ = make(set_.displacement, false);
  surface_ = make(set_.surface, true);
  atmosphere_ = make(set_.atmosphere, true);
  for (const Instance* inst : set_.lights) {
    if (inst == nullptr) continue;
    auto l = std::make_unique<Light>();
    l->instance = inst;
    (inst->shader->directional() ? directional_ : ambient_)
        .push_back(static_cast<int>(lights_.size()));
    lights_.push_back(std::move(l));
  }
  for (int k = 0; k < kGlobalCount; ++k) {
    const Global g = static_cast<Global>(k);
    bool after = false;
    for (const Instance* inst : {set_.surface, set_.atmosphere}) {
      if (inst != nullptr && loads(*inst->shader, g)) after = true;
    }
    for (const auto& l : lights_) {
      if (loads(*l->instance->shader, g)) after = true;
    }
    needed_after_displacement_[k] = after;
    needed_[k] = after || (set_.displacement != nullptr && loads(*set_.displacement->shader, g));
  }
}

GridRunner::~GridRunner() {
  if (cache_ == nullptr) return;
  cache_->give(std::move(displacement_));
  cache_->give(std::move(surface_));
  cache_->give(std::move(atmosphere_));
  for (auto& l : lights_) cache_->give(std::move(l->machine));
}

std::vector<std::string> GridRunner::globals_read() const {
  static const char* const kNames[] = {"P",  "N",  "Ng", "dPdu", "dPdv", "dPdtime",
                                       "I",  "Cs", "Os", "u",    "v",    "du",
                                       "dv", "s",  "t",  "E",    "time", "dtime"};
  std::vector<std::string> out;
  for (const char* name : kNames) {
    bool any = false;
    for (const Instance* inst : {set_.displacement, set_.surface, set_.atmosphere}) {
      if (inst != nullptr && inst->shader->reads(name)) any = true;
    }
    for (const auto& l : lights_) {
      if (l->instance->shader->reads(name)) any = true;
    }
    // The lighting functions use P and N themselves; derivatives use du, dv, Ng.
    if (!lights_.empty() && (std::string_view(name) == "P" || std::string_view(name) == "N")) {
      any = true;
    }
    if (any) out.emplace_back(name);
  }
  return out;
}

Machine* GridRunner::light_machine(int k) {
  for (const auto& l : lights_) {
    if (k-- == 0) return l->machine.get();
  }
  return nullptr;
}

namespace {

// Three floats: std::copy_n of a constant 3 compiles to a call of memmove here, once per point.
inline void copy3(const float* from, float* to) {
  to[0] = from[0];
  to[1] = from[1];
  to[2] = from[2];
}

// Copies a per-point array (`per` floats per point) into a global's storage; a uniform global
// takes point 0. Every float of the storage is written: missing data (an empty array, or fewer
// floats per point than the global has) gives zeros, so the machine need not zero it first
// (Machine::written_by_caller).
template <typename Floats>
void put(builtins::Value v, const Floats& data, int per, int n) {
  if (v.f == nullptr) return;
  const int floats = v.type.floats();
  const int copies = v.type.is_varying() ? n : 1;
  if (data.size() < static_cast<size_t>(per)) {
    for (int i = 0; i < copies; ++i) std::fill_n(v.at(i), floats, 0.0f);
    return;
  }
  const bool full = data.size() >= static_cast<size_t>(per) * static_cast<size_t>(n);
  if (v.type.is_varying() && full && floats == per) {
    std::memcpy(v.f, data.data(), sizeof(float) * static_cast<size_t>(per) * n);
    return;
  }
  const int take = std::min(per, floats);
  for (int i = 0; i < copies; ++i) {
    const float* src = data.data() + (full ? static_cast<size_t>(i) * per : 0);
    float* to = v.at(i);
    std::copy_n(src, take, to);
    std::fill(to + take, to + floats, 0.0f);
  }
}

void put_uniform(builtins::Value v, const float* data, int per, int n) {
  if (v.f == nullptr) return;
  const int copies = v.type.is_varying() ? n : 1;
  const int take = std::min(per, v.type.floats());
  if (take == 3) {
    // The three values in locals: `data` might alias the storage, and would be read again.
    const float x = data[0], y = data[1], z = data[2];
    for (int i = 0; i < copies; ++i) {
      float* q = v.at(i);
      q[0] = x;
      q[1] = y;
      q[2] = z;
    }
    return;
  }
  for (int i = 0; i < copies; ++i) std::copy_n(data, take, v.at(i));
}

void get(builtins::Value v, std::vector<float>& out, int n) {
  out.resize(static_cast<size_t>(n) * 3);
  if (v.f == nullptr) {
    std::fill(out.begin(), out.end(), 0.0f);
  } else if (v.stride == 3) {
    std::memcpy(out.data(), v.f, sizeof(float) * 3 * static_cast<size_t>(n));
  } else {
    for (int i = 0; i < n; ++i) copy3(v.at(i), out.data() + 3 * i);
  }
}

}  // namespace

void GridRunner::load_globals(Machine& m, const GridGlobals& g) {
  const int n = g.npoints();
  const Shader& sh = m.shader();
  // Only what the shader reads (see loads()); the rest of its storage stays zero.
  for (const LoadedGlobal& l : kLoaded) {
    if (loads(sh, l.global)) put(m.global(l.global), g.*l.data, l.per, n);
  }
  put_uniform(m.global(Global::E), g.E, 3, n);
  put_uniform(m.global(Global::time), &g.time, 1, n);
  put_uniform(m.global(Global::dtime), &g.dtime, 1, n);
  const float ncomps = 3;
  put_uniform(m.global(Global::ncomps), &ncomps, 1, n);
}

// After displacement: dPdu, dPdv by the grid differences of 6.2 (centred, one-sided edges of
// second order), Ng = dPdu ^ dPdv oriented like the old Ng, I = P - E. dPdu, dPdv and I are
// stored only when a later shader reads them (Ng always: lighting reads it); otherwise they
// are left empty, which reads as zero.
void GridRunner::recompute_geometry(GridGlobals& g) {
  const int nu = g.usize, nv = g.vsize, n = g.npoints();
  auto diff = [&](int i, int j, bool along_u, int c) -> float {
    const int len = along_u ? nu : nv;
    const int k = along_u ? i : j;
    auto at = [&](int kk) {
      const int ii = along_u ? kk : i, jj = along_u ? j : kk;
      return g.P[3 * (jj * nu + ii) + c];
    };
    if (len < 2) return 0.0f;
    if (len == 2 || !opt_.centered_derivatives) {
      return k + 1 < len ? at(k + 1) - at(k) : at(k) - at(k - 1);
    }
    if (k == 0) return -1.5f * at(0) + 2.0f * at(1) - 0.5f * at(2);
    if (k == len - 1) return 1.5f * at(k) - 2.0f * at(k - 1) + 0.5f * at(k - 2);
    return 0.5f * (at(k + 1) - at(k - 1));
  };
  std::vector<float> old_ng = g.Ng;
  const size_t floats = static_cast<size_t>(n) * 3;
  auto keep = [&](Global which, std::vector<float>& out) {
    if (needed_after_displacement_[static_cast<int>(which)]) {
      out.assign(floats, 0.0f);
      return true;
    }
    out.clear();
    stats_.geometry_skipped += static_cast<uint64_t>(n);
    return false;
  };
  const bool want_dpdu = keep(Global::dPdu, g.dPdu);
  const bool want_dpdv = keep(Global::dPdv, g.dPdv);
  const bool want_i = keep(Global::I, g.I);
  g.Ng.assign(floats, 0.0f);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int k = j * nu + i;
      const float du = g.du.empty() ? 1.0f : g.du[g.du.size() > 1 ? k : 0];
      const float dv = g.dv.empty() ? 1.0f : g.dv[g.dv.size() > 1 ? k : 0];
      float a[3], b[3];
      for (int c = 0; c < 3; ++c) {
        a[c] = du != 0 ? diff(i, j, true, c) / du : 0.0f;
        b[c] = dv != 0 ? diff(i, j, false, c) / dv : 0.0f;
        if (want_dpdu) g.dPdu[3 * k + c] = a[c];
        if (want_dpdv) g.dPdv[3 * k + c] = b[c];
        if (want_i) g.I[3 * k + c] = g.P[3 * k + c] - g.E[c];
      }
      float ng[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]};
      if (old_ng.size() >= static_cast<size_t>(3 * k + 3)) {
        const float d =
            ng[0] * old_ng[3 * k] + ng[1] * old_ng[3 * k + 1] + ng[2] * old_ng[3 * k + 2];
        if (d < 0) ng[0] = -ng[0], ng[1] = -ng[1], ng[2] = -ng[2];
      }
      std::copy_n(ng, 3, g.Ng.data() + 3 * k);
    }
  }
}

bool GridRunner::run(const GridGlobals& globals, const RunOptions& options) {
  opt_ = options;
  opt_.environment = this;
  bool ok = true;
  const int n = usize_ * vsize_;
  ++stats_.grids;
  stats_.points += static_cast<uint64_t>(n);
  for (bool needed : needed_) {
    if (!needed) stats_.globals_skipped += static_cast<uint64_t>(n);
  }
  // The caller's globals are used in place; a displacement works on a copy.
  const GridGlobals* gp = &globals;
  if (displacement_) {
    last_ = globals;
    gp = &last_;
  }
  cur_ = gp;
  for (auto& l : lights_) l->valid = false;
  ci_.assign(static_cast<size_t>(n) * 3, 0.0f);
  oi_.assign(static_cast<size_t>(n) * 3, 1.0f);
  // Every machine holds its parameters before any runs, so message passing sees them.
  const std::pair<Machine*, const Instance*> shaders[] = {{displacement_.get(), set_.displacement},
                                                          {surface_.get(), set_.surface},
                                                          {atmosphere_.get(), set_.atmosphere}};
  for (const auto& [m, inst] : shaders) {
    if (m == nullptr) continue;
    m->reset();
    bind_parameters(*inst, *m, gp->primvars);
  }
  if (displacement_) {
    GridGlobals& g = last_;
    load_globals(*displacement_, g);
    caller_ = displacement_.get();
    ok = displacement_->run(opt_) && ok;
    get(displacement_->global(Global::P), g.P, n);
    get(displacement_->global(Global::N), g.N, n);
    recompute_geometry(g);
  }
  if (surface_) {
    load_globals(*surface_, *gp);
    put(surface_->global(Global::Ci), ci_, 3, n);
    put(surface_->global(Global::Oi), oi_, 3, n);
    caller_ = surface_.get();
    ok = surface_->run(opt_) && ok;
    get(surface_->global(Global::Ci), ci_, n);
    get(surface_->global(Global::Oi), oi_, n);
  }
  if (atmosphere_) {
    load_globals(*atmosphere_, *gp);
    put(atmosphere_->global(Global::Ci), ci_, 3, n);
    put(atmosphere_->global(Global::Oi), oi_, 3, n);
    caller_ = atmosphere_.get();
    ok = atmosphere_->run(opt_) && ok;
    get(atmosphere_->global(Global::Ci), ci_, n);
    get(atmosphere_->global(Global::Oi), oi_, n);
  }
  // P and N as the last of displacement and surface left them (copied out on request).
  result_machine_ = surface_ ? surface_.get() : displacement_.get();
  have_pn_ = false;
  caller_ = surface_ ? surface_.get() : nullptr;
  return ok;
}

const LightSample* GridRunner::evaluate(Light& l, const builtins::Value& position) {
  const int n = usize_ * vsize_;
  // The cache holds while the position is the same (it is P unless the shader says otherwise).
  bool same = l.valid && position.f != nullptr;
  if (same && position.stride == 3) {
    // Bitwise equality is enough for a cache (equal bits give equal results).
    same = std::memcmp(position.f, l.position.data(), sizeof(float) * 3 * n) == 0;
  }
  for (int i = 0; same && position.stride != 3 && i < n; ++i) {
    const float* a = position.at(i);
    const float* b = l.position.data() + 3 * i;
    same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  if (same) return &l.sample;
  auto& pos = l.position;
  pos.resize(static_cast<size_t>(n) * 3);
  if (position.f == nullptr) {
    std::fill(pos.begin(), pos.end(), 0.0f);
  } else {
    if (position.stride == 3) {
      std::memcpy(pos.data(), position.f, sizeof(float) * 3 * static_cast<size_t>(n));
    } else {
      for (int i = 0; i < n; ++i) copy3(position.at(i), pos.data() + 3 * i);
    }
  }
  if (!l.machine) {
    l.machine = cache_ != nullptr ? cache_->take(l.instance->shader, usize_, vsize_)
                                  : std::make_unique<Machine>(l.instance->shader, usize_, vsize_);
    // Written below before every run: the loaded globals, P and (when it is put) Ps.
    claim_written(*l.machine, false);
    l.machine->written_by_caller(Global::P);
    if (gets_ps(l.machine->shader())) l.machine->written_by_caller(Global::Ps);
  }
  Machine& m = *l.machine;
  m.reset();
  bind_parameters(*l.instance, m, {});
  if (cur_ != nullptr) {
    load_globals(m, *cur_);
  } else {
    // No grid ran yet (evaluate_light before run()): the globals it would load are zero.
    for (const LoadedGlobal& g : kLoaded) {
      if (loads(m.shader(), g.global)) put(m.global(g.global), std::vector<float>{}, g.per, n);
    }
  }
  if (gets_ps(m.shader())) put(m.global(Global::Ps), pos, 3, n);
  // P of a non-area light: its origin in "current" space (shading.md 1.6).
  const Imath::M44f& sm = l.instance->shader_to_current;
  const float origin[3] = {sm[3][0], sm[3][1], sm[3][2]};
  put_uniform(m.global(Global::P), origin, 3, n);
  // solar() without arguments faces the surface: L = -N of the surface point.
  if (caller_ != nullptr && (m.shader().reads(Global::N) || m.shader().solar_faces_surface())) {
    builtins::Value sn = caller_->global(Global::N);
    builtins::Value ln = m.global(Global::N);
    if (sn.f != nullptr && ln.f != nullptr) {
      for (int i = 0; i < (ln.type.is_varying() ? n : 1); ++i) copy3(sn.at(i), ln.at(i));
    }
  }
  Machine* saved = caller_;
  m.run(opt_);
  caller_ = saved;
  l.valid = true;
  l.sample.L = m.global(Global::L).f;
  l.unit.resize(static_cast<size_t>(n) * 3);
  if (l.sample.L == nullptr) {
    std::fill(l.unit.begin(), l.unit.end(), 0.0f);
  } else {
    // Every point without branches (the compiler vectorizes it): k = len > 0 ? -1 / len : 0
    // as a bit mask over the quotient, which is computed everywhere.
    const float* __restrict a = l.sample.L;
    float* __restrict u = l.unit.data();
    for (int i = 0; i < n; ++i) {
      const float x = a[3 * i], y = a[3 * i + 1], z = a[3 * i + 2];
      const float len = std::sqrt(x * x + y * y + z * z);
      const float q = -1.0f / len;
      uint32_t bits;
      std::memcpy(&bits, &q, sizeof bits);
      bits &= 0u - static_cast<uint32_t>(len > 0.0f);
      float k;
      std::memcpy(&k, &bits, sizeof bits);
      u[3 * i] = x * k;
      u[3 * i + 1] = y * k;
      u[3 * i + 2] = z * k;
    }
  }
  l.sample.Ln = l.unit.data();
  l.sample.Cl = m.global(Global::Cl).f;
  l.sample.Ol = m.global(Global::Ol).f;
  l.sample.lit = m.lit().data();
  l.sample.machine = &m;
  // L, Cl, Ol are read as 3 floats per point; a light whose program holds them uniform
  // (it cannot: they are varying globals) would need broadcasting here.
  return &l.sample;
}

void GridRunner::fetch_pn() const {
  if (have_pn_) return;
  const int n = usize_ * vsize_;
  if (result_machine_ != nullptr) {
    get(result_machine_->global(Global::P), p_, n);
    get(result_machine_->global(Global::N), n_, n);
  } else if (cur_ != nullptr) {
    p_ = cur_->P;
    n_ = cur_->N;
  }
  p_.resize(static_cast<size_t>(n) * 3, 0.0f);
  n_.resize(static_cast<size_t>(n) * 3, 0.0f);
  have_pn_ = true;
}

const LightSample* GridRunner::evaluate_light(int k) {
  if (k < 0 || k >= static_cast<int>(lights_.size())) return nullptr;
  fetch_pn();
  builtins::Value position;
  if (p_.size() < static_cast<size_t>(usize_ * vsize_) * 3) return nullptr;
  position.f = p_.data();
  position.stride = 3;
  position.type = TypeSpec{Type::point, 0, Detail::varying};
  return evaluate(*lights_[k], position);
}

const LightSample* GridRunner::light(int index, const builtins::Value& position) {
  if (index < 0 || index >= static_cast<int>(directional_.size())) return nullptr;
  return evaluate(*lights_[directional_[index]], position);
}

std::string_view GridRunner::light_category(int index) {
  return lights_[directional_[index]]->instance->category;
}
float GridRunner::light_diffuse_weight(int index) {
  return lights_[directional_[index]]->instance->diffuse_weight;
}
float GridRunner::light_specular_weight(int index) {
  return lights_[directional_[index]]->instance->specular_weight;
}

bool GridRunner::ambient(const builtins::Value& position, const uint8_t* mask, float* out) {
  if (ambient_.empty()) return false;
  const int n = usize_ * vsize_;
  std::fill(out, out + static_cast<size_t>(n) * 3, 0.0f);
  for (int k : ambient_) {
    const LightSample* ls = evaluate(*lights_[k], position);
    if (ls == nullptr || ls->Cl == nullptr) continue;
    for (int i = 0; i < n; ++i) {
      if (mask != nullptr && !mask[i]) continue;
      for (int c = 0; c < 3; ++c) out[3 * i + c] += ls->Cl[3 * i + c];
    }
  }
  return true;
}

Machine* GridRunner::shader(std::string_view type) {
  if (type == "surface") return surface_.get();
  if (type == "displacement") return displacement_.get();
  if (type == "atmosphere") return atmosphere_.get();
  return nullptr;
}

}  // namespace shading::vm
