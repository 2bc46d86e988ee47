#include "rib/declarations.h"

#include <charconv>
#include <vector>

namespace rib {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::optional<StorageClass> parse_class(std::string_view word) {
  std::string w = lower(word);
  if (w == "constant") return StorageClass::constant;
  if (w == "uniform") return StorageClass::uniform;
  if (w == "varying") return StorageClass::varying;
  if (w == "vertex") return StorageClass::vertex;
  if (w == "facevarying") return StorageClass::facevarying;
  if (w == "facevertex") return StorageClass::facevertex;
  return std::nullopt;
}

std::optional<ParamType> parse_type(std::string_view word) {
  std::string w = lower(word);
  if (w == "float") return ParamType::float_;
  if (w == "integer" || w == "int") return ParamType::integer;
  if (w == "string") return ParamType::string;
  if (w == "color") return ParamType::color;
  if (w == "point") return ParamType::point;
  if (w == "vector") return ParamType::vector;
  if (w == "normal") return ParamType::normal;
  if (w == "hpoint" || w == "htpoint") return ParamType::hpoint;
  if (w == "matrix") return ParamType::matrix;
  if (w == "mpoint") return ParamType::mpoint;
  if (w == "double") return ParamType::double_;
  return std::nullopt;
}

// Splits into words, keeping a "[n]" group as its own word even when it touches the type.
std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size()) break;
    size_t start = i;
    if (text[i] == '[') {
      while (i < text.size() && text[i] != ']') ++i;
      if (i < text.size()) ++i;
    } else {
      while (i < text.size() && !is_space(text[i]) && text[i] != '[') ++i;
    }
    words.push_back(text.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::string_view class_name(StorageClass c) {
  switch (c) {
    case StorageClass::constant:
      return "constant";
    case StorageClass::uniform:
      return "uniform";
    case StorageClass::varying:
      return "varying";
    case StorageClass::vertex:
      return "vertex";
    case StorageClass::facevarying:
      return "facevarying";
    case StorageClass::facevertex:
      return "facevertex";
  }
  return "uniform";
}

std::string_view type_name(ParamType t) {
  switch (t) {
    case ParamType::float_:
      return "float";
    case ParamType::integer:
      return "integer";
    case ParamType::string:
      return "string";
    case ParamType::color:
      return "color";
    case ParamType::point:
      return "point";
    case ParamType::vector:
      return "vector";
    case ParamType::normal:
      return "normal";
    case ParamType::hpoint:
      return "hpoint";
    case ParamType::matrix:
      return "matrix";
    case ParamType::mpoint:
      return "mpoint";
    case ParamType::double_:
      return "double";
  }
  return "float";
}

ValueKind value_kind(ParamType t) {
  if (t == ParamType::string) return ValueKind::string;
  if (t == ParamType::integer) return ValueKind::integer;
  return ValueKind::number;
}

uint32_t Declaration::components(uint32_t ncolor) const {
  switch (type) {
    case ParamType::color:
      return ncolor;
    case ParamType::point:
    case ParamType::vector:
    case ParamType::normal:
      return 3;
    case ParamType::hpoint:
      return 4;
    case ParamType::matrix:
    case ParamType::mpoint:
      return 16;
    default:
      return 1;
  }
}

std::string Declaration::to_string() const {
  std::string out(class_name(storage));
  out += ' ';
  out += type_name(type);
  if (array_size != 1) out += '[' + std::to_string(array_size) + ']';
  return out;
}

std::optional<Declaration> parse_declaration(std::string_view text, bool expect_name,
                                             std::string* error) {
  std::vector<std::string_view> words = split_words(text);
  Declaration d;
  size_t i = 0;
  bool have_class = false, have_type = false;
  if (i < words.size()) {
    if (auto c = parse_class(words[i])) {
      d.storage = *c;
      have_class = true;
      ++i;
    }
  }
  if (i < words.size()) {
    if (auto t = parse_type(words[i])) {
      d.type = *t;
      have_type = true;
      ++i;
    }
  }
  if (!have_type) {
    // An inline token without a type word is a plain name, to be looked up by the caller.
    if (expect_name && !have_class) return std::nullopt;
    if (error) *error = "declaration \"" + std::string(text) + "\" has no type";
    return std::nullopt;
  }
  if (i < words.size() && words[i].front() == '[') {
    std::string_view n = words[i].substr(1);
    if (!n.empty() && n.back() == ']') n.remove_suffix(1);
    while (!n.empty() && is_space(n.front())) n.remove_prefix(1);
    while (!n.empty() && is_space(n.back())) n.remove_suffix(1);
    uint32_t size = 0;
    auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), size);
    if (ec != std::errc() || p != n.data() + n.size() || size == 0 || size > (1u << 20)) {
      if (error) *error = "bad array size in declaration \"" + std::string(text) + "\"";
      return std::nullopt;
    }
    d.array_size = size;
    ++i;
  }
  if (expect_name) {
    if (i + 1 != words.size()) {
      if (error) *error = "inline declaration \"" + std::string(text) + "\" needs one name";
      return std::nullopt;
    }
    d.name = std::string(words[i]);
  } else if (i != words.size()) {
    if (error) *error = "unexpected \"" + std::string(words[i]) + "\" in declaration";
    return std::nullopt;
  }
  if (d.type == ParamType::double_) d.type = ParamType::float_;
  return d;
}

Declarations::Declarations() {
  struct Pre {
    const char* name;
    const char* decl;
  };
  static constexpr Pre kPredeclared[] = {
      // Geometric primitive variables
      {"P", "vertex point"},
      {"Pz", "vertex float"},
      {"Pw", "vertex hpoint"},
      {"N", "varying normal"},
      {"Np", "uniform normal"},
      {"Ng", "varying normal"},
      {"Cs", "varying color"},
      {"Os", "varying color"},
      {"s", "varying float"},
      {"t", "varying float"},
      {"st", "varying float[2]"},
      {"width", "varying float"},
      {"constantwidth", "constant float"},
      // Standard shaders and requests
      {"fov", "uniform float"},
      {"intensity", "uniform float"},
      {"lightcolor", "uniform color"},
      {"from", "uniform point"},
      {"to", "uniform point"},
      {"coneangle", "uniform float"},
      {"conedeltaangle", "uniform float"},
      {"beamdistribution", "uniform float"},
      {"Ka", "uniform float"},
      {"Kd", "uniform float"},
      {"Ks", "uniform float"},
      {"Kr", "uniform float"},
      {"Km", "uniform float"},
      {"roughness", "uniform float"},
      {"specularcolor", "uniform color"},
      {"texturename", "uniform string"},
      // The standard shadow lights' parameters (shading.md 3.2).
      {"shadowname", "uniform string"},
      {"samples", "uniform float"},
      {"sfpx", "uniform string"},
      {"sfnx", "uniform string"},
      {"sfpy", "uniform string"},
      {"sfny", "uniform string"},
      {"sfpz", "uniform string"},
      {"sfnz", "uniform string"},
      {"mindistance", "uniform float"},
      {"maxdistance", "uniform float"},
      {"background", "uniform color"},
      {"distance", "uniform float"},
      {"amplitude", "uniform float"},
      // Implementation options and attributes open renderers predeclare
      {"shader", "uniform string"},
      {"texture", "uniform string"},
      {"archive", "uniform string"},
      {"procedural", "uniform string"},
      {"display", "uniform string"},
      {"resource", "uniform string"},
      {"bucketsize", "uniform integer[2]"},
      {"gridsize", "uniform integer"},
      {"texturememory", "uniform integer"},
      {"eyesplits", "uniform integer"},
      {"zthreshold", "uniform color"},
      {"othreshold", "uniform color"},
      {"endofframe", "uniform integer"},
      {"offset", "uniform float"},
      {"jitter", "uniform integer"},
      {"depthfilter", "uniform string"},
      {"specularmodel", "uniform string"},
      {"hidden", "uniform integer"},
      {"backfacing", "uniform integer"},
      {"sphere", "uniform float"},
      {"coordinatesystem", "uniform string"},
      {"name", "uniform string"},
      {"shadinggroup", "uniform string"},
      {"sense", "uniform string"},
      {"bias0", "uniform float"},
      {"bias1", "uniform float"},
      {"bias", "uniform float"},
      {"quantize", "uniform float[4]"},
      {"dither", "uniform float"},
      {"compression", "uniform string"},
      {"binary", "uniform integer"},
  };
  for (const Pre& p : kPredeclared) {
    std::string error;
    auto d = parse_declaration(p.decl, false, &error);
    d->name = p.name;
    table_[p.name] = *d;
  }
}

const Declaration* Declarations::find(std::string_view name) const {
  auto it = table_.find(std::string(name));
  return it == table_.end() ? nullptr : &it->second;
}

std::optional<Declaration> Declarations::resolve(std::string_view token, std::string* error) const {
  std::string inline_error;
  if (auto d = parse_declaration(token, true, &inline_error)) return d;
  if (!inline_error.empty()) {
    if (error) *error = inline_error;
    return std::nullopt;
  }
  // A bare name, possibly with surrounding blanks.
  std::string_view name = token;
  while (!name.empty() && is_space(name.front())) name.remove_prefix(1);
  while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
  if (const Declaration* d = find(name)) return *d;
  if (error) *error = "undeclared parameter \"" + std::string(token) + "\"";
  return std::nullopt;
}

bool Declarations::declare(std::string_view name, std::string_view declaration,
                           std::string* error) {
  if (name.empty()) {
    if (error) *error = "Declare: empty name";
    return false;
  }
  auto d = parse_declaration(declaration, false, error);
  if (!d) return false;
  d->name = std::string(name);
  table_[d->name] = *d;
  return true;
}

}  // namespace rib
