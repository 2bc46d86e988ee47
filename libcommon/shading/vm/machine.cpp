#include "shading/vm/machine.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shading/vm/ops.h"

namespace shading::vm {

namespace {

using ir::is_control;

// Three floats: std::copy_n of a constant 3 compiles to a call of memmove here, once per point.
inline void copy3(const float* from, float* to) {
  to[0] = from[0];
  to[1] = from[1];
  to[2] = from[2];
}

// The hidden globals every machine keeps (the lighting code and the runner need them even
// when the program does not name them).
struct HiddenGlobal {
  const char* name;
  Type type;
  Detail detail;
};
constexpr HiddenGlobal kHidden[] = {
    {"P", Type::point, Detail::varying},   {"N", Type::normal, Detail::varying},
    {"Ng", Type::normal, Detail::varying}, {"I", Type::vector, Detail::varying},
    {"E", Type::point, Detail::uniform},   {"du", Type::float_, Detail::varying},
    {"dv", Type::float_, Detail::varying}, {"L", Type::vector, Detail::varying},
    {"Cl", Type::color, Detail::varying},  {"Ol", Type::color, Detail::varying},
    {"Ps", Type::point, Detail::varying},  {"Ci", Type::color, Detail::varying},
    {"Oi", Type::color, Detail::varying},
};

constexpr const char* kGlobalNames[kKnownGlobalCount] = {
    "P", "N", "Ng", "dPdu", "dPdv",  "dPdtime", "I", "Cs", "Os", "u",  "v",  "du", "dv",
    "s", "t", "E",  "time", "dtime", "ncomps",  "L", "Cl", "Ol", "Ps", "Ci", "Oi"};

}  // namespace

const char* global_name(Global g) {
  return kGlobalNames[static_cast<int>(g)];
}

// ---------------------------------------------------------------------------------------------
// Shader

Shader::Shader(std::shared_ptr<const ir::Program> program, base::Diagnostics& diagnostics)
    : program_(std::move(program)) {
  ok_ = decode(program_->init, init_, diagnostics) && decode(program_->code, body_, diagnostics);
  directional_ = program_->is_directional_light();
  for (const Step& s : body_) {
    if (s.builtin != nullptr && s.builtin->reads_grid) uses_grid_ = true;
    if (s.op == ir::Op::solar && s.operands.size() < 2) solar_faces_surface_ = true;
    if (s.op == ir::Op::illuminate) has_illuminate_ = true;
  }
  for (const Step& s : init_) {
    if (s.builtin != nullptr && s.builtin->reads_grid) uses_grid_ = true;
  }
  for (int g = 0; g < kKnownGlobalCount; ++g) reads_[g] = reads(kGlobalNames[g]);
}

bool Shader::reads(std::string_view name) const {
  int k = program_->find_symbol(name);
  if (k < 0) return false;
  const ir::Symbol& sym = program_->symbols[k];
  return sym.kind != ir::SymbolKind::global || sym.read;
}

bool Shader::decode(const std::vector<ir::Instruction>& in, std::vector<Step>& out,
                    base::Diagnostics& diagnostics) {
  const ir::Program& p = *program_;
  const builtins::Catalogue& catalogue = builtins::standard_catalogue();
  bool good = true;
  out.resize(in.size());
  std::vector<int> open;  // indices of unmatched opening instructions
  auto fail = [&](size_t k, const std::string& message) {
    base::SourceLoc loc;
    if (in[k].loc >= 0 && in[k].loc < static_cast<int>(p.locations.size())) {
      loc = p.locations[in[k].loc];
    } else {
      loc.file = p.source_file;
    }
    std::string text = "shader ";
    text += p.name;
    text += ": ";
    text += message;
    diagnostics.error(base::ErrorCode::bug, loc, std::move(text));
    good = false;
  };
  for (size_t k = 0; k < in.size(); ++k) {
    const ir::Instruction& ins = in[k];
    Step& s = out[k];
    s.op = ins.op;
    s.operands = ins.operands;
    s.immediate = ins.immediate;
    s.loc = ins.loc;
    s.index = static_cast<int>(k);
    s.control = is_control(ins.op);
    bool bad_operand = false;
    for (int o : ins.operands) {
      if (o < 0 || o >= static_cast<int>(p.symbols.size())) {
        bad_operand = true;
      } else if (p.symbols[o].type.is_varying()) {
        s.any_varying = true;
      }
    }
    if (bad_operand) {
      fail(k, std::string(ir::op_name(ins.op)) + ": operand is not a symbol");
      continue;
    }
    using ir::Op;
    const int here = static_cast<int>(k);
    auto close = [&](std::initializer_list<Op> openers) -> int {
      if (open.empty() ||
          std::find(openers.begin(), openers.end(), out[open.back()].op) == openers.end()) {
        fail(k, std::string(ir::op_name(ins.op)) + " without its opening instruction");
        return -1;
      }
      int o = open.back();
      open.pop_back();
      return o;
    };
    switch (ins.op) {
      case Op::if_:
      case Op::loop:
      case Op::func_begin:
      case Op::illuminance:
      case Op::illuminate:
      case Op::solar:
        open.push_back(here);
        break;
      case Op::else_: {
        if (open.empty() || out[open.back()].op != Op::if_) {
          fail(k, "else without if");
          break;
        }
        out[open.back()].match = here;
        open.back() = here;  // endif closes the else, which points back to its if
        break;
      }
      case Op::endif: {
        int o = close({Op::if_, Op::else_});
        if (o < 0) break;
        out[o].match = here;
        if (out[o].op == Op::else_) {
          // Find the if of this else: the nearest earlier if whose match is o.
          for (int j = o - 1; j >= 0; --j) {
            if (out[j].op == Op::if_ && out[j].match == o) {
              out[j].step = here;
              break;
            }
          }
        } else {
          out[o].step = here;
        }
        break;
      }
      case Op::loop_test:
      case Op::loop_step:
        if (open.empty() || out[open.back()].op != Op::loop) {
          fail(k, std::string(ir::op_name(ins.op)) + " outside a loop");
          break;
        }
        (ins.op == Op::loop_test ? out[open.back()].test : out[open.back()].step) = here;
        break;
      case Op::endloop: {
        int o = close({Op::loop});
        if (o < 0) break;
        out[o].match = here;
        s.match = o;
        if (out[o].test >= 0) out[out[o].test].match = here;
        break;
      }
      case Op::func_end: {
        int o = close({Op::func_begin});
        if (o >= 0) out[o].match = here;
        break;
      }
      case Op::endilluminance: {
        int o = close({Op::illuminance});
        if (o >= 0) out[o].match = here, s.match = o;
        break;
      }
      case Op::endilluminate: {
        int o = close({Op::illuminate});
        if (o >= 0) out[o].match = here;
        break;
      }
      case Op::endsolar: {
        int o = close({Op::solar});
        if (o >= 0) out[o].match = here;
        break;
      }
      case Op::break_:
      case Op::continue_:
        if (s.immediate < 1) s.immediate = 1;
        break;
      case Op::call: {
        if (ins.builtin < 0 || ins.builtin >= catalogue.size()) {
          fail(k, "call of an unknown builtin #" + std::to_string(ins.builtin));
          break;
        }
        s.builtin = &catalogue.at(ins.builtin);
        break;
      }
      default:
        break;
    }
    if (!s.control) {
      std::string error;
      if (!select_executor(p, ins, s, &error)) fail(k, error);
    }
  }
  if (!open.empty()) {
    fail(static_cast<size_t>(open.back()),
         std::string(ir::op_name(out[open.back()].op)) + " is never closed");
  }
  return good;
}

// ---------------------------------------------------------------------------------------------
// Machine storage

struct Machine::Frame {
  Frame(ir::Op k, int at) : kind(k), start(at) {}
  ir::Op kind = ir::Op::if_;
  int start = 0;  // pc of the opening instruction
  // illuminance
  int light = -1;
  int position = -1, axis = -1, angle = -1;
  std::string category;
};

Machine::Machine(std::shared_ptr<const Shader> shader, int usize, int vsize)
    : shader_(std::move(shader)) {
  const ir::Program& p = shader_->program();
  // The hidden globals follow the program's symbols.
  for (const ir::Symbol& sym : p.symbols) types_.push_back(sym.type);
  for (const ir::Symbol& sym : p.symbols) {
    if (sym.kind == ir::SymbolKind::global) {
      globals_.emplace_back(sym.name, static_cast<int>(&sym - p.symbols.data()));
    }
  }
  for (const HiddenGlobal& h : kHidden) {
    if (p.find_symbol(h.name) >= 0) continue;
    globals_.emplace_back(h.name, static_cast<int>(types_.size()));
    types_.push_back(TypeSpec{h.type, 0, h.detail});
  }
  // Per-slot facts layout() and reset() use for every grid, found once.
  const bool clear_temps = shader_->uses_grid();
  for (size_t k = 0; k < types_.size(); ++k) {
    const TypeSpec& t = types_[k];
    per_point_.push_back(t.type == Type::string ? std::max(1, t.array_length) : t.floats());
    bool clear = true;
    if (k < p.symbols.size()) {
      // Temporaries are written before they are read at the same points, unless a derivative
      // reads neighbours: only then are they cleared too.
      const ir::SymbolKind kind = p.symbols[k].kind;
      if (kind == ir::SymbolKind::constant) {
        clear = false;
        constants_.push_back(static_cast<int>(k));
      }
      if (kind == ir::SymbolKind::temp && !clear_temps) clear = false;
    }
    cleared_.push_back(clear ? 1 : 0);
  }
  for (int g = 0; g < kKnownGlobalCount; ++g) {
    known_[g] = -1;
    for (const auto& [n, k] : globals_) {
      if (n == kGlobalNames[g]) known_[g] = k;
    }
  }
  // Oi and Ol start at 1 (set_initial fills every float of them), so zeroing them first is
  // work for nothing.
  for (Global one : {Global::Oi, Global::Ol}) {
    const int k = known_[static_cast<int>(one)];
    if (k >= 0) cleared_[static_cast<size_t>(k)] = 0;
  }
  // Nor are the hidden globals (those the program does not name) that nothing reads in a
  // shader of this kind: outside lights L, Cl, Ol and Ps (an illuminance loop only writes
  // them); in lights Ci, Oi and I, Ps unless an illuminate statement reads it, and Ng, du and dv
  // unless a builtin reads the grid (they reach builtins through the call context). A light's
  // hidden L is read only where the light reached (lit()), where illuminate or solar wrote it.
  const bool light = p.kind == ShaderKind::light;
  const Global unread_light[] = {Global::Ci, Global::Oi, Global::I, Global::L};
  const Global unread_light_grid[] = {Global::Ng, Global::du, Global::dv};
  const Global unread_other[] = {Global::L, Global::Cl, Global::Ol, Global::Ps};
  auto unread = [&](Global g) {
    const int k = known_[static_cast<int>(g)];
    if (k >= static_cast<int>(p.symbols.size())) cleared_[static_cast<size_t>(k)] = 0;
  };
  if (light) {
    for (Global g : unread_light) unread(g);
    if (!shader_->uses_grid())
      for (Global g : unread_light_grid) unread(g);
    if (!shader_->has_illuminate()) unread(Global::Ps);
  } else {
    for (Global g : unread_other) unread(g);
  }
  layout(usize, vsize);
}

void Machine::resize(int usize, int vsize) {
  layout(usize, vsize);
}

void Machine::layout(int usize, int vsize) {
  usize_ = std::max(1, usize);
  vsize_ = std::max(1, vsize);
  npoints_ = usize_ * vsize_;
  size_t nf = 0, ns = 0;
  for (size_t k = 0; k < types_.size(); ++k) {
    const size_t per = types_[k].is_varying() ? static_cast<size_t>(npoints_) : 1;
    (types_[k].type == Type::string ? ns : nf) += per * static_cast<size_t>(per_point_[k]);
  }
  // resize() keeps the capacity: a machine reused for a grid no larger allocates nothing. Only
  // the slots reset() clears are zeroed below: the temporaries of a shader without derivatives
  // are written before they are read at the same points, so what an earlier grid left in them
  // never shows (it was zeroed here before, ~3 GB of stores for the big teapot's 20 k grids).
  floats_.resize(nf);
  strings_.assign(ns, std::string());
  slots_.resize(types_.size());
  nf = ns = 0;
  for (size_t k = 0; k < types_.size(); ++k) {
    const TypeSpec& t = types_[k];
    Slot& sl = slots_[k];
    sl = Slot{};
    sl.type = t;
    const size_t per = t.is_varying() ? static_cast<size_t>(npoints_) : 1;
    const int len = per_point_[k];
    if (t.type == Type::string) {
      sl.s = strings_.data() + ns;
      sl.sstride = t.is_varying() ? len : 0;
      ns += per * static_cast<size_t>(len);
    } else {
      sl.f = floats_.data() + nf;
      sl.stride = t.is_varying() ? len : 0;
      nf += per * static_cast<size_t>(len);
    }
  }
  cur_.assign(npoints_, 1);
  lit_.assign(npoints_, 0);
  for (std::vector<uint8_t>& m : pool_) m.assign(static_cast<size_t>(npoints_), 0);
  nactive_ = npoints_;
  all_ = true;
  clean_ = false;
  set_initial();
  clean_ = true;
}

Machine::~Machine() = default;

builtins::Value Machine::value(int index) {
  clean_ = false;  // the caller may write through it
  const Slot& sl = slots_[index];
  builtins::Value v;
  v.f = sl.f;
  v.s = sl.s;
  v.stride = sl.stride;
  v.type = sl.type;
  return v;
}

builtins::Value Machine::global(std::string_view name) {
  for (const auto& [n, k] : globals_) {
    if (n == name) return value(k);
  }
  return {};
}

builtins::Value Machine::named(std::string_view name) {
  int k = program().find_symbol(name);
  return k < 0 ? builtins::Value{} : value(k);
}

void Machine::written_by_caller(Global g) {
  const int k = known_[static_cast<int>(g)];
  if (k >= 0) cleared_[static_cast<size_t>(k)] = 0;
}

void Machine::reset() {
  if (clean_) return;
  set_initial();
}

void Machine::set_initial() {
  const ir::Program& p = program();
  // Everything starts at zero, so no value of an earlier grid shows through (results must not
  // depend on the order grids are shaded in); cleared_ says which slots (see the constructor).
  for (size_t k = 0; k < slots_.size(); ++k) {
    if (!cleared_[k]) continue;
    const Slot& sl = slots_[k];
    const size_t len = (sl.type.is_varying() ? static_cast<size_t>(npoints_) : 1) *
                       static_cast<size_t>(per_point_[k]);
    if (sl.type.type == Type::string) {
      for (size_t i = 0; i < len; ++i) sl.s[i].clear();
    } else {
      std::fill_n(sl.f, len, 0.0f);
    }
  }
  for (int k : constants_) {
    const ir::Symbol& sym = p.symbols[k];
    const Slot& sl = slots_[k];
    const int copies = sym.type.is_varying() ? npoints_ : 1;
    for (int i = 0; i < copies; ++i) {
      if (sym.type.type == Type::string) {
        for (size_t c = 0; c < sym.strings.size(); ++c) sl.s[i * sl.sstride + c] = sym.strings[c];
      } else {
        const size_t n = std::min(sym.floats.size(), static_cast<size_t>(per_point_[k]));
        std::copy_n(sym.floats.begin(), n, sl.f + static_cast<ptrdiff_t>(i) * sl.stride);
      }
    }
  }
  for (Global one : {Global::Oi, Global::Ol}) {
    builtins::Value v = global(one);
    if (v.f == nullptr) continue;
    const int copies = v.type.is_varying() ? npoints_ : 1;
    if (v.stride == 3 || copies == 1) {  // contiguous: one fill
      std::fill_n(v.f, static_cast<size_t>(copies) * 3, 1.0f);
      continue;
    }
    for (int i = 0; i < copies; ++i) {
      float* q = v.at(i);
      q[0] = q[1] = q[2] = 1.0f;
    }
  }
  std::fill(lit_.begin(), lit_.end(), shader_->directional() ? 0 : 1);
  clean_ = false;
}

// ---------------------------------------------------------------------------------------------
// Running

void Machine::recount() {
  int n = 0;
  for (uint8_t b : cur_) n += b;
  nactive_ = n;
  all_ = n == npoints_;
}

void Machine::set_mask(const std::vector<uint8_t>& m) {
  std::copy(m.begin(), m.end(), cur_.begin());
  recount();
}

std::vector<uint8_t>& Machine::pool(int depth, int which) {
  const size_t k = static_cast<size_t>(depth) * 3 + static_cast<size_t>(which);
  while (pool_.size() <= k) pool_.emplace_back(static_cast<size_t>(npoints_), 0);
  return pool_[k];
}

void Machine::report(const Step& s, base::Severity severity, std::string message) {
  if (std::find(reported_.begin(), reported_.end(), &s) != reported_.end()) return;
  reported_.push_back(&s);
  if (severity >= base::Severity::error) failed_ = true;
  if (opt_.diagnostics == nullptr) return;
  const ir::Program& p = program();
  base::SourceLoc loc;
  if (s.loc >= 0 && s.loc < static_cast<int>(p.locations.size())) {
    loc = p.locations[s.loc];
  } else {
    loc.file = p.source_file;
  }
  opt_.diagnostics->report(severity, base::ErrorCode::range, loc, std::move(message));
}

void Machine::run_param_init(int param, const RunOptions& options) {
  opt_ = options;
  clean_ = false;
  const ir::Parameter& prm = program().params[param];
  const std::vector<Step>& init = shader_->init();
  std::fill(cur_.begin(), cur_.end(), 1);
  recount();
  frames_.clear();
  const int end = std::min<int>(prm.init_end, static_cast<int>(init.size()));
  for (int pc = std::max(0, prm.init_begin); pc < end; ++pc) {
    const Step& s = init[pc];
    if (!s.control && s.fn != nullptr) s.fn(*this, s);
  }
}

bool Machine::run(const RunOptions& options) {
  opt_ = options;
  clean_ = false;
  failed_ = false;
  reported_.clear();
  std::fill(cur_.begin(), cur_.end(), 1);
  recount();
  frames_.clear();
  current_light_ = nullptr;
  std::fill(lit_.begin(), lit_.end(), shader_->directional() ? 0 : 1);
  execute(shader_->body());
  current_light_ = nullptr;
  return !failed_;
}

namespace {

// Reads a uniform or varying float condition into a mask: out = in & (cond != 0).
void and_condition(const std::vector<uint8_t>& in, const Machine::Slot& cond,
                   std::vector<uint8_t>& out) {
  const size_t n = in.size();
  if (cond.stride == 0) {
    const uint8_t c = cond.f[0] != 0.0f;
    for (size_t i = 0; i < n; ++i) out[i] = in[i] & c;
  } else {
    for (size_t i = 0; i < n; ++i) {
      out[i] = in[i] & static_cast<uint8_t>(cond.f[i * static_cast<size_t>(cond.stride)] != 0.0f);
    }
  }
}

void and_not(std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  for (size_t i = 0; i < a.size(); ++i) a[i] &= static_cast<uint8_t>(!b[i]);
}

}  // namespace

void Machine::leave(int levels, bool is_continue) {
  const std::vector<uint8_t> x = cur_;
  int loops = 0;
  for (int k = static_cast<int>(frames_.size()) - 1; k >= 0; --k) {
    Frame& f = frames_[k];
    if (f.kind == ir::Op::func_begin) break;  // break/continue never leave a function
    if (f.kind == ir::Op::loop) {
      ++loops;
      if (loops == levels) {
        if (is_continue) {
          std::vector<uint8_t>& cont = pool(k, 2);
          for (size_t i = 0; i < x.size(); ++i) cont[i] |= x[i];
        } else {
          and_not(pool(k, 1), x);
          and_not(pool(k, 2), x);
        }
        break;
      }
    }
    and_not(pool(k, 0), x);
    and_not(pool(k, 1), x);
    and_not(pool(k, 2), x);
  }
  std::fill(cur_.begin(), cur_.end(), 0);
  nactive_ = 0;
  all_ = false;
}

void Machine::leave_function() {
  const std::vector<uint8_t> x = cur_;
  for (int k = static_cast<int>(frames_.size()) - 1; k >= 0; --k) {
    if (frames_[k].kind == ir::Op::func_begin) break;
    and_not(pool(k, 0), x);
    and_not(pool(k, 1), x);
    and_not(pool(k, 2), x);
  }
  std::fill(cur_.begin(), cur_.end(), 0);
  nactive_ = 0;
  all_ = false;
}

void Machine::execute(const std::vector<Step>& code) {
  using ir::Op;
  const int n = static_cast<int>(code.size());
  int pc = 0;
  while (pc < n) {
    const Step& s = code[pc];
    if (!s.control) {
      if (nactive_ > 0) s.fn(*this, s);
      ++pc;
      continue;
    }
    const int depth = static_cast<int>(frames_.size());
    switch (s.op) {
      case Op::if_: {
        if (nactive_ == 0) {
          pc = s.step + 1;
          break;
        }
        frames_.push_back(Frame(Op::if_, pc));
        std::vector<uint8_t>& entry = pool(depth, 0);
        std::vector<uint8_t>& then = pool(depth, 1);
        entry = cur_;
        and_condition(cur_, slots_[s.operands[0]], then);
        set_mask(then);
        pc = nactive_ > 0 ? pc + 1 : s.match;
        break;
      }
      case Op::else_: {
        std::vector<uint8_t>& entry = pool(depth - 1, 0);
        const std::vector<uint8_t>& then = pool(depth - 1, 1);
        for (size_t i = 0; i < cur_.size(); ++i) cur_[i] = entry[i] & !then[i];
        recount();
        pc = nactive_ > 0 ? pc + 1 : s.match;
        break;
      }
      case Op::endif:
        set_mask(pool(depth - 1, 0));
        frames_.pop_back();
        ++pc;
        break;
      case Op::loop: {
        if (nactive_ == 0) {
          pc = s.match + 1;
          break;
        }
        frames_.push_back(Frame(Op::loop, pc));
        pool(depth, 0) = cur_;
        pool(depth, 1) = cur_;
        std::fill(pool(depth, 2).begin(), pool(depth, 2).end(), 0);
        ++pc;
        break;
      }
      case Op::loop_test: {
        std::vector<uint8_t>& running = pool(depth - 1, 1);
        and_condition(cur_, slots_[s.operands[0]], running);
        set_mask(running);
        if (nactive_ == 0) {
          set_mask(pool(depth - 1, 0));
          frames_.pop_back();
          pc = s.match + 1;
        } else {
          ++pc;
        }
        break;
      }
      case Op::loop_step:
      case Op::endloop: {
        std::vector<uint8_t>& cont = pool(depth - 1, 2);
        if (s.op == Op::endloop) cur_ = pool(depth - 1, 1);
        for (size_t i = 0; i < cur_.size(); ++i) cur_[i] |= cont[i];
        std::fill(cont.begin(), cont.end(), 0);
        recount();
        if (s.op == Op::loop_step) {
          ++pc;
        } else if (nactive_ == 0) {
          set_mask(pool(depth - 1, 0));
          frames_.pop_back();
          ++pc;
        } else {
          pc = s.match + 1;
        }
        break;
      }
      case Op::break_:
      case Op::continue_:
        if (nactive_ > 0) leave(s.immediate, s.op == Op::continue_);
        ++pc;
        break;
      case Op::func_begin:
        if (nactive_ == 0) {
          pc = s.match + 1;
          break;
        }
        frames_.push_back(Frame(Op::func_begin, pc));
        pool(depth, 0) = cur_;
        ++pc;
        break;
      case Op::return_:
        if (nactive_ > 0) leave_function();
        ++pc;
        break;
      case Op::func_end:
        set_mask(pool(depth - 1, 0));
        frames_.pop_back();
        ++pc;
        break;
      case Op::illuminance: {
        if (nactive_ == 0 || opt_.environment == nullptr) {
          pc = s.match + 1;
          break;
        }
        Frame f(Op::illuminance, pc);
        size_t k = 0;
        if (k < s.operands.size() && slots_[s.operands[k]].type.type == Type::string) {
          f.category = slots_[s.operands[k]].s[0];
          ++k;
        }
        if (k < s.operands.size()) f.position = s.operands[k++];
        if (k + 1 < s.operands.size()) {
          f.axis = s.operands[k];
          f.angle = s.operands[k + 1];
        }
        if (f.position < 0) {
          report(s, base::Severity::error, "illuminance without a position");
          pc = s.match + 1;
          break;
        }
        frames_.push_back(f);
        pool(depth, 0) = cur_;
        if (next_light(frames_.back())) {
          ++pc;
        } else {
          set_mask(pool(depth, 0));
          frames_.pop_back();
          pc = s.match + 1;
        }
        break;
      }
      case Op::endilluminance:
        if (next_light(frames_.back())) {
          pc = s.match + 1;
        } else {
          set_mask(pool(depth - 1, 0));
          frames_.pop_back();
          current_light_ = nullptr;
          ++pc;
        }
        break;
      case Op::illuminate:
      case Op::solar:
        if (nactive_ == 0) {
          pc = s.match + 1;
          break;
        }
        frames_.push_back(Frame(s.op, pc));
        pool(depth, 0) = cur_;
        do_illuminate(s, s.op == Op::solar);
        pc = nactive_ > 0 ? pc + 1 : s.match;
        break;
      case Op::endilluminate:
      case Op::endsolar:
        set_mask(pool(depth - 1, 0));
        frames_.pop_back();
        ++pc;
        break;
      default:
        ++pc;
        break;
    }
  }
}

namespace {

// Whether a light whose `__category` list is `have` passes the illuminance filter `want`.
bool category_matches(std::string_view want, std::string_view have) {
  if (want.empty()) return true;
  const bool negate = want.front() == '-';
  if (negate) want.remove_prefix(1);
  bool found = false;
  size_t start = 0;
  while (start <= have.size()) {
    size_t end = have.find(',', start);
    if (end == std::string_view::npos) end = have.size();
    std::string_view item = have.substr(start, end - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == want) found = true;
    start = end + 1;
  }
  return negate ? !found : found;
}

}  // namespace

bool Machine::next_light(Frame& f) {
  Environment& env = *opt_.environment;
  const int depth = static_cast<int>(&f - frames_.data());
  const std::vector<uint8_t>& entry = pool(depth, 0);
  const builtins::Value position = value(f.position);
  const builtins::Value vL = global(Global::L), vCl = global(Global::Cl), vOl = global(Global::Ol);
  const int count = env.light_count();
  while (++f.light < count) {
    if (!category_matches(f.category, env.light_category(f.light))) continue;
    const LightSample* ls = env.light(f.light, position);
    if (ls == nullptr) continue;
    const Slot* axis = f.axis >= 0 ? &slots_[f.axis] : nullptr;
    const Slot* angle = f.angle >= 0 ? &slots_[f.angle] : nullptr;
    for (int i = 0; i < npoints_; ++i) {
      uint8_t on = entry[i] & ls->lit[i];
      if (on && axis != nullptr) {
        const float a = angle->f[static_cast<ptrdiff_t>(i) * angle->stride];
        if (a < static_cast<float>(M_PI)) {
          const float* ax = axis->f + static_cast<ptrdiff_t>(i) * axis->stride;
          const float* l = ls->L + 3 * i;
          // Surface-to-light direction is -L_light.
          const float d = -(l[0] * ax[0] + l[1] * ax[1] + l[2] * ax[2]);
          const float len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) *
                            std::sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
          on = d >= std::cos(a) * len;
        }
      }
      cur_[i] = on;
    }
    recount();
    if (nactive_ == 0) continue;
    for_points(true, [&](int i) {
      const float* l = ls->L + 3 * i;
      if (vL.f != nullptr) {
        float* q = vL.at(i);
        q[0] = -l[0];
        q[1] = -l[1];
        q[2] = -l[2];
      }
      if (vCl.f != nullptr) copy3(ls->Cl + 3 * i, vCl.at(i));
      if (vOl.f != nullptr) copy3(ls->Ol + 3 * i, vOl.at(i));
    });
    current_light_ = ls->machine;
    return true;
  }
  return false;
}

void Machine::do_illuminate(const Step& s, bool solar) {
  const builtins::Value vL = global(Global::L), vPs = global(Global::Ps), vN = global(Global::N);
  const Slot* from = nullptr;
  const Slot* axis = nullptr;
  const Slot* angle = nullptr;
  size_t k = 0;
  if (!solar && k < s.operands.size()) from = &slots_[s.operands[k++]];
  if (k + 1 < s.operands.size()) {
    axis = &slots_[s.operands[k]];
    angle = &slots_[s.operands[k + 1]];
  }
  if (solar && all_ && vL.stride == 3 && (axis != nullptr || vN.stride == 3)) {
    // Every point runs and stays running (solar has no cone test): the loop below without the
    // per-point tests.
    float* l = vL.f;
    if (axis != nullptr) {
      const float* ax = axis->f;
      const ptrdiff_t st = axis->stride;
      for (int i = 0; i < npoints_; ++i) {
        l[3 * i] = ax[i * st];
        l[3 * i + 1] = ax[i * st + 1];
        l[3 * i + 2] = ax[i * st + 2];
      }
    } else {
      const float* nv = vN.f;
      for (int i = 0; i < 3 * npoints_; ++i) l[i] = -nv[i];
    }
    std::fill(lit_.begin(), lit_.end(), 1);
    return;
  }
  for (int i = 0; i < npoints_; ++i) {
    if (!cur_[i]) continue;
    float* l = vL.at(i);
    if (solar) {
      if (axis != nullptr) {
        copy3(axis->f + static_cast<ptrdiff_t>(i) * axis->stride, l);
      } else {
        const float* n = vN.at(i);
        l[0] = -n[0];
        l[1] = -n[1];
        l[2] = -n[2];
      }
      continue;  // a directional light reaches every point along its axis
    }
    const float* ps = vPs.at(i);
    const float* fr = from->f + static_cast<ptrdiff_t>(i) * from->stride;
    l[0] = ps[0] - fr[0];
    l[1] = ps[1] - fr[1];
    l[2] = ps[2] - fr[2];
    if (axis != nullptr) {
      const float a = angle->f[static_cast<ptrdiff_t>(i) * angle->stride];
      if (a < static_cast<float>(M_PI)) {
        const float* ax = axis->f + static_cast<ptrdiff_t>(i) * axis->stride;
        const float d = l[0] * ax[0] + l[1] * ax[1] + l[2] * ax[2];
        const float len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) *
                          std::sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
        if (d < std::cos(a) * len) cur_[i] = 0;
      }
    }
  }
  recount();
  for (int i = 0; i < npoints_; ++i) lit_[i] |= cur_[i];
}

builtins::CallContext Machine::context(bool varying, int pc, const Step* s) {
  builtins::CallContext ctx;
  ctx.npoints = npoints_;
  ctx.count = varying ? npoints_ : 1;
  ctx.mask = varying ? mask() : nullptr;
  ctx.usize = usize_;
  ctx.vsize = vsize_;
  ctx.centered_derivatives = opt_.centered_derivatives;
  ctx.flip_normals = opt_.flip_normals;
  ctx.du = global(Global::du);
  ctx.dv = global(Global::dv);
  ctx.Ng = global(Global::Ng);
  ctx.services = opt_.services;
  ctx.hooks = this;
  ctx.diagnostics = opt_.diagnostics;
  const ir::Program& p = program();
  if (s != nullptr && s->loc >= 0 && s->loc < static_cast<int>(p.locations.size())) {
    ctx.loc = &p.locations[s->loc];
  }
  ctx.random_seed = opt_.random_seed;
  ctx.call_site = static_cast<uint32_t>(pc);
  ctx.specular_model = opt_.specular_model;
  ctx.warnings = opt_.warnings;
  return ctx;
}

void Machine::call_builtin(const Step& s, int) {
  const builtins::Signature& sig = *s.builtin;
  if (sig.kernel == nullptr) {
    report(s, base::Severity::error, "builtin " + sig.name + " has no implementation");
    return;
  }
  const size_t n = s.operands.size();
  builtins::Value args[32];
  std::vector<builtins::Value> many;
  builtins::Value* a = args;
  if (n > 32) {
    many.resize(n);
    a = many.data();
  }
  for (size_t k = 0; k < n; ++k) a[k] = value(s.operands[k]);
  builtins::CallContext ctx = context(s.any_varying, s.index, &s);
  const bool has_result = sig.result != Type::void_ && n > 0;
  if (sig.reads_grid && ctx.mask != nullptr && has_result && a[0].type.is_varying() &&
      a[0].f != nullptr) {
    // Neighbours are read from the whole grid; only the running points keep the result.
    const size_t len = static_cast<size_t>(npoints_) * static_cast<size_t>(a[0].stride);
    std::vector<float> saved(a[0].f, a[0].f + len);
    const uint8_t* m = ctx.mask;
    ctx.mask = nullptr;
    sig.kernel(ctx, a, static_cast<int>(n));
    for (int i = 0; i < npoints_; ++i) {
      if (!m[i])
        std::copy_n(saved.data() + static_cast<size_t>(i) * a[0].stride, a[0].stride, a[0].at(i));
    }
    return;
  }
  sig.kernel(ctx, a, static_cast<int>(n));
}

// ---------------------------------------------------------------------------------------------
// MachineCache

std::unique_ptr<Machine> MachineCache::take(const std::shared_ptr<const Shader>& shader, int usize,
                                            int vsize) {
  for (size_t k = kept_.size(); k-- > 0;) {
    if (&kept_[k]->shader() != shader.get()) continue;
    std::unique_ptr<Machine> m = std::move(kept_[k]);
    kept_.erase(kept_.begin() + static_cast<ptrdiff_t>(k));
    m->resize(usize, vsize);
    return m;
  }
  return std::make_unique<Machine>(shader, usize, vsize);
}

void MachineCache::give(std::unique_ptr<Machine> m) {
  if (m == nullptr) return;
  // A grid's shaders come back together; a few dozen cover the shaders of many primitives
  // without keeping a machine for every shader of a large scene.
  constexpr size_t kKeep = 32;
  if (kept_.size() >= kKeep) kept_.erase(kept_.begin());
  kept_.push_back(std::move(m));
}

}  // namespace shading::vm
