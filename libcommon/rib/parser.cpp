#include "rib/parser.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace rib {
namespace {

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::integer:
      return "integer " + std::to_string(t.integer);
    case TokenKind::real: {
      char text[32];
      auto [end, ec] = std::to_chars(text, text + sizeof text, t.real);
      (void)ec;
      return "number " + std::string(text, end);
    }
    case TokenKind::string: {
      std::string s = t.text.size() > 40 ? t.text.substr(0, 40) + "..." : t.text;
      return "string \"" + s + "\"";
    }
    case TokenKind::request:
      return "request " + t.text;
    default:
      return std::string(token_kind_name(t.kind));
  }
}

bool is_number(const Token& t) {
  return t.kind == TokenKind::integer || t.kind == TokenKind::real;
}
float number_value(const Token& t) {
  return t.kind == TokenKind::integer ? static_cast<float>(t.integer) : static_cast<float>(t.real);
}

// "Sphere" suggests itself for "sphere": request names are case-sensitive (rib.md 2.2).
std::string suggestion(const std::string& name) {
  auto lower = [](std::string_view s) {
    std::string out(s);
    for (char& c : out)
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
  };
  std::string l = lower(name);
  for (size_t i = 0; i < kRequestCount; ++i) {
    std::string_view candidate = request_name(static_cast<RequestId>(i));
    if (lower(candidate) == l) return " (did you mean " + std::string(candidate) + "?)";
  }
  return "";
}

bool integer_value(const Token& t, bool lenient, int32_t* out, std::string* why, bool* warn);

bool takes_shader_parameters(RequestId id) {
  switch (id) {
    case RequestId::Surface:
    case RequestId::Displacement:
    case RequestId::Atmosphere:
    case RequestId::Interior:
    case RequestId::Exterior:
    case RequestId::Deformation:
    case RequestId::LightSource:
    case RequestId::AreaLightSource:
    case RequestId::Imager:
    case RequestId::Shader:
    case RequestId::VPSurface:
    case RequestId::VPInterior:
    case RequestId::VPAtmosphere:
    case RequestId::Bxdf:
    case RequestId::Pattern:
    case RequestId::Light:
    case RequestId::Integrator:
    case RequestId::DisplayFilter:
    case RequestId::SampleFilter:
    case RequestId::ShaderLayer:
      return true;
    default:
      return false;
  }
}

}  // namespace

Parser::Parser(Lexer& lexer, Handler& handler, Declarations& declarations,
               base::Diagnostics& diagnostics, ParserOptions options)
    : lexer_(lexer),
      handler_(handler),
      declarations_(declarations),
      diag_(diagnostics),
      options_(options) {}

bool Parser::next() {
  for (;;) {
    lexer_.next(tok_);
    if (tok_.kind == TokenKind::comment || tok_.kind == TokenKind::hint) {
      comments_.push_back({tok_.kind == TokenKind::hint, tok_.text, lexer_.location(tok_)});
      continue;
    }
    if (tok_.kind == TokenKind::string) {
      // Defined strings can be referenced again and again for two bytes each: bound what one
      // request may hold, whatever the encoding.
      string_bytes_ += tok_.text.size();
      if (string_bytes_ > options_.max_request_string_bytes) {
        if (!string_budget_reported_)
          diag_.error(base::ErrorCode::limit, lexer_.location(tok_),
                      std::string(call_.name()) + ": strings of one request exceed " +
                          std::to_string(options_.max_request_string_bytes) + " bytes");
        string_budget_reported_ = true;
        tok_.text.clear();
        tok_.kind = TokenKind::error;
      }
    }
    return tok_.kind != TokenKind::end;
  }
}

void Parser::flush_comments() {
  for (const PendingComment& c : comments_) {
    if (c.hint) {
      handler_.hint(c.text, c.loc);
    } else {
      handler_.comment(c.text, c.loc);
    }
  }
  comments_.clear();
}

void Parser::error(base::ErrorCode code, const std::string& message) {
  diag_.error(code, call_.loc, std::string(call_.name()) + ": " + message);
}

void Parser::error_at_token(base::ErrorCode code, const std::string& message) {
  if (tok_.kind == TokenKind::error) return;  // the lexer has said what is wrong
  diag_.error(code, lexer_.location(tok_), std::string(call_.name()) + ": " + message);
}

void Parser::skip_to_next_request() {
  while (!at_request_boundary()) next();
}

bool Parser::parse() {
  errors_at_start_ = diag_.error_count();
  next();
  while (tok_.kind != TokenKind::end) {
    flush_comments();
    if (tok_.kind == TokenKind::error) {
      next();  // already reported by the lexer
      skip_to_next_request();
      continue;
    }
    if (tok_.kind != TokenKind::request) {
      diag_.error(base::ErrorCode::syntax, lexer_.location(tok_),
                  "expected a request, found " + describe(tok_));
      next();
      skip_to_next_request();
      continue;
    }
    if (tok_.request == RequestId::unknown) {
      diag_.error(base::ErrorCode::badtoken, lexer_.location(tok_),
                  "unknown request \"" + tok_.text + "\"" + suggestion(tok_.text));
      next();
      skip_to_next_request();
      continue;
    }
    if (parse_request() && apply_declare()) {
      dispatch(handler_, call_);
      update_state();
    } else {
      skip_to_next_request();
    }
  }
  flush_comments();
  return diag_.error_count() == errors_at_start_;
}

// Arrays of one request are kept, emptied, for the next, so that large meshes do not pay for
// fresh allocations (and the page faults behind them) on every request.
void Parser::recycle() {
  // In reverse, so that the next request's first array gets this one's first array back: the
  // same position usually needs the same size.
  for (auto a = call_.args.rbegin(); a != call_.args.rend(); ++a)
    arg_pool_.push_back(std::move(*a));
  for (auto p = call_.params.rbegin(); p != call_.params.rend(); ++p)
    param_pool_.push_back(std::move(*p));
  call_.args.clear();
  call_.params.clear();
}

Arg Parser::take_arg() {
  if (arg_pool_.empty()) return Arg{};
  Arg a = std::move(arg_pool_.back());
  arg_pool_.pop_back();
  a.i = 0;
  a.f = 0;
  a.s.clear();
  a.ints.clear();
  a.floats.clear();
  a.strings.clear();
  return a;
}

Param Parser::take_param() {
  if (param_pool_.empty()) return Param{};
  Param p = std::move(param_pool_.back());
  param_pool_.pop_back();
  p.token.clear();
  p.floats.clear();
  p.ints.clear();
  p.strings.clear();
  return p;
}

bool Parser::parse_request() {
  call_.id = tok_.request;
  call_.loc = lexer_.location(tok_);
  recycle();
  values_ = 0;
  string_bytes_ = 0;
  string_budget_reported_ = false;
  const RequestInfo& info = call_.info();
  next();
  for (size_t a = 0; a < info.args.size(); ++a) {
    const ArgSpec& spec = info.args[a];
    // An optional tail is all there or not at all: once its first part is read, the rest is
    // required (SubdivisionMesh's four tag arrays, DepthOfField's three numbers).
    if (a == info.required_args) {
      // Optional tail: absent at a request boundary, or where the parameter list starts.
      if (at_request_boundary()) break;
      bool takes_string = spec.kind == ArgSpecKind::string || spec.kind == ArgSpecKind::handle;
      if (tok_.kind == TokenKind::string && !takes_string && info.has_params) break;
    }
    call_.args.push_back(take_arg());
    if (!parse_arg(spec, call_.args.back())) return false;
  }
  if (info.has_params) {
    if (!parse_params()) return false;
  } else if (!at_request_boundary()) {
    error_at_token(base::ErrorCode::syntax, "unexpected " + describe(tok_) + " after arguments");
    return false;
  }
  return check_counts();
}

bool Parser::parse_number_array(std::vector<float>& out) {
  // tok_ is '[' or a binary float array.
  out.clear();
  if (tok_.kind == TokenKind::float_array) {
    values_ += tok_.floats.size();
    if (values_ > options_.max_request_values) {
      error_at_token(
          base::ErrorCode::limit,
          "more than " + std::to_string(options_.max_request_values) + " values in one request");
      return false;
    }
    out.swap(tok_.floats);
    next();
    return true;
  }
  // Inside the brackets: runs of numbers in bulk, anything else (a comment, say) by token.
  for (;;) {
    size_t room = options_.max_request_values - std::min(values_, options_.max_request_values);
    values_ += lexer_.read_floats(out, room);
    next();
    if (tok_.kind == TokenKind::array_end) break;
    if (is_number(tok_)) {
      if (++values_ > options_.max_request_values) {
        error_at_token(
            base::ErrorCode::limit,
            "more than " + std::to_string(options_.max_request_values) + " values in one request");
        return false;
      }
      out.push_back(number_value(tok_));
      continue;
    }
    if (tok_.kind == TokenKind::float_array) {
      error_at_token(base::ErrorCode::syntax, "binary float array inside an array");
    } else if (tok_.kind == TokenKind::array_begin) {
      error_at_token(base::ErrorCode::syntax, "nested arrays are not allowed");
    } else if (tok_.kind == TokenKind::string) {
      error_at_token(base::ErrorCode::syntax, "mixed numbers and strings in one array");
    } else if (tok_.kind != TokenKind::error) {
      error_at_token(base::ErrorCode::syntax, "unterminated array (found " + describe(tok_) + ")");
    }
    return false;
  }
  next();
  return true;
}

bool Parser::parse_int_array(std::vector<int32_t>& out, bool lenient, const std::string& what) {
  // tok_ is '['.
  for (;;) {
    size_t room = options_.max_request_values - std::min(values_, options_.max_request_values);
    values_ += lexer_.read_ints(out, room);
    next();
    if (tok_.kind == TokenKind::array_end) break;
    if (!is_number(tok_)) {
      if (tok_.kind != TokenKind::error)
        error_at_token(base::ErrorCode::syntax,
                       what + "expected an integer or ']', found " + describe(tok_));
      return false;
    }
    if (++values_ > options_.max_request_values) {
      error_at_token(base::ErrorCode::limit, "too many values in one request");
      return false;
    }
    int32_t v;
    std::string why;
    bool warn = false;
    if (!integer_value(tok_, lenient, &v, &why, &warn)) {
      error_at_token(
          tok_.kind == TokenKind::integer ? base::ErrorCode::range : base::ErrorCode::syntax,
          what + why);
      return false;
    }
    if (warn)
      diag_.warning(base::ErrorCode::syntax, lexer_.location(tok_),
                    std::string(call_.name()) + ": " + what + "real value used as an integer");
    out.push_back(v);
  }
  next();
  return true;
}

namespace {

// Converts an integer token for an integer slot; reals only when lenient and integral.
bool integer_value(const Token& t, bool lenient, int32_t* out, std::string* why, bool* warn) {
  if (t.kind == TokenKind::integer) {
    if (t.integer < std::numeric_limits<int32_t>::min() ||
        t.integer > std::numeric_limits<int32_t>::max()) {
      *why = "integer " + std::to_string(t.integer) + " out of range";
      return false;
    }
    *out = static_cast<int32_t>(t.integer);
    return true;
  }
  if (t.kind == TokenKind::real && lenient && std::nearbyint(t.real) == t.real &&
      std::fabs(t.real) <= std::numeric_limits<int32_t>::max()) {
    *out = static_cast<int32_t>(t.real);
    *warn = true;
    return true;
  }
  *why = "expected an integer, found " + describe(t);
  return false;
}

}  // namespace

bool Parser::parse_arg(const ArgSpec& spec, Arg& out) {
  auto take_integer = [&](int32_t* v) {
    std::string why;
    bool warn = false;
    if (!integer_value(tok_, options_.lenient_integers, v, &why, &warn)) {
      error_at_token(
          tok_.kind == TokenKind::integer ? base::ErrorCode::range : base::ErrorCode::syntax, why);
      return false;
    }
    if (warn)
      diag_.warning(base::ErrorCode::syntax, lexer_.location(tok_),
                    std::string(call_.name()) + ": real number used as an integer");
    next();
    return true;
  };
  auto grouped = [&](size_t n, const char* what) {
    out.kind = ArgKind::float_array;
    if (tok_.kind == TokenKind::array_begin || tok_.kind == TokenKind::float_array) {
      if (!parse_number_array(out.floats)) return false;
      if (n != 0 && out.floats.size() != n) {
        error(base::ErrorCode::syntax, "expected " + std::to_string(n) + " " + what + ", got " +
                                           std::to_string(out.floats.size()));
        return false;
      }
      return true;
    }
    out.floats.clear();
    while (out.floats.size() < n && is_number(tok_)) {
      out.floats.push_back(number_value(tok_));
      next();
    }
    if (out.floats.size() != n) {
      if (tok_.kind == TokenKind::array_begin) {
        error_at_token(base::ErrorCode::syntax,
                       "give all " + std::to_string(n) + " " + what +
                           " bare or all in one array, not partly bracketed");
      } else {
        error_at_token(base::ErrorCode::syntax, "expected " + std::to_string(n) + " " + what +
                                                    ", got " + std::to_string(out.floats.size()));
      }
      return false;
    }
    values_ += n;
    return true;
  };

  switch (spec.kind) {
    case ArgSpecKind::integer:
      out.kind = ArgKind::integer;
      return take_integer(&out.i);
    case ArgSpecKind::number:
      if (!is_number(tok_)) {
        error_at_token(base::ErrorCode::syntax, "expected a number, found " + describe(tok_));
        return false;
      }
      out.kind = ArgKind::real;
      out.f = number_value(tok_);
      next();
      return true;
    case ArgSpecKind::string:
      if (tok_.kind != TokenKind::string) {
        error_at_token(base::ErrorCode::syntax,
                       tok_.kind == TokenKind::array_begin
                           ? std::string("a string argument may not be bracketed")
                           : "expected a string, found " + describe(tok_));
        return false;
      }
      out.kind = ArgKind::string;
      out.s.swap(tok_.text);
      next();
      return true;
    case ArgSpecKind::handle:
      if (tok_.kind == TokenKind::string) {
        out.kind = ArgKind::string;
        out.s.swap(tok_.text);
        next();
        return true;
      }
      if (tok_.kind == TokenKind::integer) {
        out.kind = ArgKind::integer;
        return take_integer(&out.i);
      }
      error_at_token(base::ErrorCode::syntax,
                     tok_.kind == TokenKind::array_begin
                         ? std::string("a handle may not be bracketed")
                         : "expected a handle (integer or string), found " + describe(tok_));
      return false;
    case ArgSpecKind::int_array: {
      out.kind = ArgKind::int_array;
      out.ints.clear();
      if (tok_.kind == TokenKind::float_array && tok_.floats.empty()) {
        next();  // an empty binary array is an empty integer array too
        return true;
      }
      if (tok_.kind != TokenKind::array_begin) {
        error_at_token(base::ErrorCode::syntax,
                       "expected an integer array, found " + describe(tok_));
        return false;
      }
      if (!parse_int_array(out.ints, options_.lenient_integers, "")) return false;
      if (spec.count && out.ints.size() != spec.count) {
        error(base::ErrorCode::syntax, "expected " + std::to_string(spec.count) +
                                           " integers, got " + std::to_string(out.ints.size()));
        return false;
      }
      return true;
    }
    case ArgSpecKind::float_array:
      out.kind = ArgKind::float_array;
      if (tok_.kind != TokenKind::array_begin && tok_.kind != TokenKind::float_array) {
        error_at_token(base::ErrorCode::syntax, "expected an array, found " + describe(tok_));
        return false;
      }
      if (!parse_number_array(out.floats)) return false;
      if (spec.count && out.floats.size() != spec.count) {
        error(base::ErrorCode::syntax, "expected " + std::to_string(spec.count) + " numbers, got " +
                                           std::to_string(out.floats.size()));
        return false;
      }
      return true;
    case ArgSpecKind::string_array:
      out.kind = ArgKind::string_array;
      out.strings.clear();
      if (tok_.kind == TokenKind::float_array && tok_.floats.empty()) {
        next();
        return true;
      }
      if (tok_.kind != TokenKind::array_begin) {
        error_at_token(base::ErrorCode::syntax, "expected a string array, found " + describe(tok_));
        return false;
      }
      next();
      while (tok_.kind == TokenKind::string) {
        out.strings.push_back(std::move(tok_.text));
        next();
      }
      if (tok_.kind != TokenKind::array_end) {
        error_at_token(base::ErrorCode::syntax,
                       "expected a string or ']', found " + describe(tok_));
        return false;
      }
      next();
      return true;
    case ArgSpecKind::group:
      return grouped(spec.count, "numbers");
    case ArgSpecKind::color:
      return grouped(state_.scopes.back().ncolor, "colour components");
    case ArgSpecKind::basis:
      if (tok_.kind == TokenKind::string) {
        out.kind = ArgKind::string;
        out.s.swap(tok_.text);
        next();
        return true;
      }
      if (tok_.kind == TokenKind::array_begin || tok_.kind == TokenKind::float_array) {
        out.kind = ArgKind::float_array;
        if (!parse_number_array(out.floats)) return false;
        if (out.floats.size() != 16) {
          error(base::ErrorCode::syntax,
                "a basis matrix needs 16 numbers, got " + std::to_string(out.floats.size()));
          return false;
        }
        return true;
      }
      error_at_token(base::ErrorCode::syntax,
                     "expected a basis name or 16 numbers, found " + describe(tok_));
      return false;
    case ArgSpecKind::motion_times:
      out.kind = ArgKind::float_array;
      if (tok_.kind == TokenKind::array_begin || tok_.kind == TokenKind::float_array)
        return parse_number_array(out.floats);
      out.floats.clear();
      while (is_number(tok_)) {
        out.floats.push_back(number_value(tok_));
        next();
      }
      if (out.floats.empty()) {
        error_at_token(base::ErrorCode::syntax, "expected motion times, found " + describe(tok_));
        return false;
      }
      return true;
  }
  return false;
}

bool Parser::parse_value(Param& p) {
  // A bracketed array, a binary float array, or bare values (one, or several bare numbers as
  // Pixie and RiCPP accept them).
  ValueKind kind = value_kind(p.decl.type);
  if (tok_.kind == TokenKind::array_begin || tok_.kind == TokenKind::float_array) {
    if (kind == ValueKind::number) return parse_number_array(p.floats);
    if (tok_.kind == TokenKind::float_array) {
      if (tok_.floats.empty()) {
        next();
        return true;
      }
      if (kind == ValueKind::string) {
        error_at_token(base::ErrorCode::syntax, "\"" + p.token + "\" takes strings, found numbers");
        return false;
      }
    }
    if (kind == ValueKind::integer) {
      if (tok_.kind == TokenKind::float_array) {
        // Binary writers may encode integer parameters as floats; accept integral values.
        for (float f : tok_.floats) {
          if (std::nearbyint(f) != f || !(std::fabs(f) < 2147483648.0f)) {
            error_at_token(base::ErrorCode::syntax,
                           "\"" + p.token + "\" takes integers, found " + std::to_string(f));
            return false;
          }
          p.ints.push_back(static_cast<int32_t>(f));
        }
        next();
        return true;
      }
      return parse_int_array(p.ints, true, "\"" + p.token + "\": ");
    }
    // Strings.
    next();
    while (tok_.kind == TokenKind::string) {
      p.strings.push_back(std::move(tok_.text));
      next();
    }
    if (tok_.kind != TokenKind::array_end) {
      error_at_token(base::ErrorCode::syntax,
                     "\"" + p.token + "\" takes strings, found " + describe(tok_));
      return false;
    }
    next();
    return true;
  }
  if (kind == ValueKind::string) {
    if (tok_.kind != TokenKind::string) {
      error_at_token(base::ErrorCode::syntax,
                     "\"" + p.token + "\" takes strings, found " + describe(tok_));
      return false;
    }
    p.strings.push_back(std::move(tok_.text));
    next();
    return true;
  }
  if (!is_number(tok_)) {
    error_at_token(base::ErrorCode::syntax,
                   "missing value for \"" + p.token + "\" (found " + describe(tok_) + ")");
    return false;
  }
  while (is_number(tok_)) {
    if (kind == ValueKind::number) {
      p.floats.push_back(number_value(tok_));
    } else {
      int32_t v;
      std::string why;
      bool warn = false;
      if (!integer_value(tok_, true, &v, &why, &warn)) {
        error_at_token(base::ErrorCode::syntax, "\"" + p.token + "\": " + why);
        return false;
      }
      p.ints.push_back(v);
    }
    if (++values_ > options_.max_request_values) {
      error_at_token(base::ErrorCode::limit, "too many values in one request");
      return false;
    }
    next();
  }
  return true;
}

bool Parser::parse_params() {
  while (!at_request_boundary()) {
    if (tok_.kind != TokenKind::string) {
      if (tok_.kind != TokenKind::error)
        error_at_token(base::ErrorCode::syntax,
                       "expected a parameter name (a string), found " + describe(tok_));
      return false;
    }
    std::string why;
    std::optional<Declaration> decl = declarations_.resolve(tok_.text, &why);
    if (!decl && takes_shader_parameters(call_.id) && why.rfind("undeclared", 0) == 0) {
      // The shader's own parameter list decides the type (PRMan reads it from the compiled
      // shader); keep the pair with the type its value shows, so nothing is lost on the way.
      std::string token = tok_.text;
      base::SourceLoc at = lexer_.location(tok_);
      next();
      Param p = take_param();
      p.token = token;
      p.decl = Declaration{};
      p.decl.name = token;
      p.decl.type = tok_.kind == TokenKind::string ? ParamType::string : ParamType::float_;
      if (tok_.kind == TokenKind::array_begin) {
        // An array of strings or numbers: decide from its first element.
        next();
        if (tok_.kind == TokenKind::string) {
          p.decl.type = ParamType::string;
          while (tok_.kind == TokenKind::string) {
            p.strings.push_back(std::move(tok_.text));
            next();
          }
        } else {
          while (is_number(tok_)) {
            if (++values_ > options_.max_request_values) {
              error_at_token(base::ErrorCode::limit, "too many values in one request");
              return false;
            }
            p.floats.push_back(number_value(tok_));
            next();
          }
        }
        if (tok_.kind != TokenKind::array_end) {
          error_at_token(base::ErrorCode::syntax,
                         "bad value for \"" + token + "\" (found " + describe(tok_) + ")");
          return false;
        }
        next();
      } else if (!parse_value(p)) {
        return false;
      }
      p.decl.array_size = static_cast<uint32_t>(std::max<size_t>(1, p.value_count()));
      diag_.warning(base::ErrorCode::badtoken, at,
                    std::string(call_.name()) + ": \"" + token + "\" is not declared; taken as " +
                        std::string(type_name(p.decl.type)) + " from its value");
      call_.params.push_back(std::move(p));
      continue;
    }
    if (!decl) {
      // Drop this pair and go on with the rest of the list (rib.md 10.3, item 4).
      error_at_token(base::ErrorCode::badtoken, why);
      next();
      if (tok_.kind == TokenKind::array_begin) {
        while (!at_request_boundary() && tok_.kind != TokenKind::array_end) next();
        if (tok_.kind == TokenKind::array_end) next();
      } else if (tok_.kind == TokenKind::string || tok_.kind == TokenKind::float_array) {
        next();  // one bare string, or one binary array
      } else {
        while (is_number(tok_)) next();
      }
      continue;
    }
    Param p = take_param();
    p.token.swap(tok_.text);
    p.decl = std::move(*decl);
    next();
    if (!parse_value(p)) return false;
    call_.params.push_back(std::move(p));
  }
  return true;
}

bool Parser::check_counts() {
  const RequestInfo& info = call_.info();
  const ParseState::Scope& scope = state_.scopes.back();
  uint32_t ncolor = scope.ncolor;

  if (call_.id == RequestId::ColorSamples) {
    size_t n = call_.args[0].floats.size();
    if (n == 0 || n % 3 != 0 || call_.args[1].floats.size() != n) {
      error(base::ErrorCode::consistency, "nRGB and RGBn need 3 x N numbers each, got " +
                                              std::to_string(n) + " and " +
                                              std::to_string(call_.args[1].floats.size()));
      return false;
    }
  }

  std::optional<ClassCounts> counts;
  if (info.kind == RequestKind::geometry) {
    std::string why;
    base::ErrorCode code = base::ErrorCode::consistency;
    counts = primitive_counts(call_, scope.steps, &why, &code);
    if (!why.empty()) {
      error(code, why);
      return false;
    }
  }
  // Geometry with a wrong count is dropped whole; elsewhere only the pair is dropped.
  bool drop_request = false;
  for (size_t i = 0; i < call_.params.size();) {
    const Param& p = call_.params[i];
    int64_t per = 1;
    if (counts) {
      per = counts->of(p.decl.storage);
      if (per < 0) {
        ++i;
        continue;  // unknown for this primitive: no check
      }
    }
    int64_t expected;
    if (__builtin_mul_overflow(per, int64_t{p.decl.components(ncolor)} * p.decl.array_size,
                               &expected))
      expected = INT64_MAX;  // no file holds that many values: reported as a mismatch
    int64_t got = static_cast<int64_t>(p.value_count());
    bool ok = got == expected;
    if (!counts && !ok && p.decl.storage != StorageClass::constant &&
        p.decl.storage != StorageClass::uniform) {
      ok = true;  // varying data outside a primitive (e.g. Attribute "user"): not checkable
    }
    if (!ok) {
      std::string message = "\"" + p.token + "\" needs " + std::to_string(expected);
      message += " values (" + p.decl.to_string() + "), got " + std::to_string(got);
      error(base::ErrorCode::consistency, message);
      if (counts) {
        drop_request = true;
        ++i;
      } else {
        call_.params.erase(call_.params.begin() + static_cast<ptrdiff_t>(i));
      }
      continue;
    }
    ++i;
  }
  return !drop_request;
}

bool Parser::apply_declare() {
  if (call_.id != RequestId::Declare) return true;
  std::string why;
  if (!declarations_.declare(call_.args[0].s, call_.args[1].s, &why)) {
    error(base::ErrorCode::syntax, why);
    return false;
  }
  return true;
}

void Parser::update_state() {
  auto& scopes = state_.scopes;
  auto open = [&](BlockKind kind) {
    ParseState::Scope inner = scopes.back();
    inner.opened_by = kind;
    if (kind == BlockKind::frame) inner.in_frame = true;
    if (kind == BlockKind::world) inner.in_world = true;
    // A whole scene: the default basis holds unless one was set.
    if (kind == BlockKind::frame || kind == BlockKind::world) {
      scopes.back().steps.known = true;
      inner.steps.known = true;
    }
    scopes.push_back(inner);
  };
  auto close = [&](BlockKind kind) {
    if (scopes.size() > 1 && scopes.back().opened_by == kind) scopes.pop_back();
  };
  switch (call_.id) {
    case RequestId::Basis:
      scopes.back().steps = {call_.args[1].i, call_.args[3].i, true};
      break;
    case RequestId::ColorSamples:
      if (!scopes.back().in_world)  // an option: refused inside a world
        scopes.back().ncolor = static_cast<uint32_t>(call_.args[0].floats.size() / 3);
      break;
    case RequestId::WorldBegin:
      if (!scopes.back().in_world) open(BlockKind::world);
      break;
    case RequestId::FrameBegin:
      if (!scopes.back().in_frame && !scopes.back().in_world) open(BlockKind::frame);
      break;
    case RequestId::AttributeBegin:
      open(BlockKind::attribute);
      break;
    case RequestId::AttributeEnd:
      close(BlockKind::attribute);
      break;
    case RequestId::WorldEnd:
      close(BlockKind::world);
      break;
    case RequestId::FrameEnd:
      close(BlockKind::frame);
      break;
    default:
      break;
  }
}

bool parse_files(const std::vector<std::string>& paths, Handler& handler,
                 Declarations& declarations, base::Diagnostics& diagnostics,
                 ParserOptions options) {
  size_t errors = diagnostics.error_count();
  ParseState state;
  for (const std::string& path : paths) {
    std::unique_ptr<base::ByteSource> source;
    try {
      source = base::open_input(path);
    } catch (const base::StreamError& e) {
      diagnostics.report(base::Severity::error, base::ErrorCode::nofile,
                         base::SourceLoc{path, 0, 0, 0, false, nullptr}, e.what());
      continue;
    }
    Lexer lexer(*source, diagnostics, options.lexer);
    Parser parser(lexer, handler, declarations, diagnostics, options);
    parser.set_state(state);
    parser.parse();
    state = parser.state();
  }
  return diagnostics.error_count() == errors;
}

bool parse_file(const std::string& path, Handler& handler, Declarations& declarations,
                base::Diagnostics& diagnostics, ParserOptions options) {
  return parse_files({path}, handler, declarations, diagnostics, options);
}

bool parse_string(std::string bytes, Handler& handler, Declarations& declarations,
                  base::Diagnostics& diagnostics, const std::string& name, ParserOptions options) {
  auto source = base::decompress_if_gzip(base::open_memory(std::move(bytes), name));
  Lexer lexer(*source, diagnostics, options.lexer);
  Parser parser(lexer, handler, declarations, diagnostics, options);
  return parser.parse();
}

}  // namespace rib
