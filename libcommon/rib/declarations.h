// Parameter declarations: the "[class] [type] ['[' n ']'] [name]" syntax (rib.md 6.2), the
// predeclared tokens (6.4) and the Declare dictionary (6.3).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace rib {

enum class StorageClass : uint8_t { constant, uniform, varying, vertex, facevarying, facevertex };
enum class ParamType : uint8_t {
  float_,
  integer,
  string,
  color,
  point,
  vector,
  normal,
  hpoint,
  matrix,
  mpoint,
  double_,
};

std::string_view class_name(StorageClass c);
std::string_view type_name(ParamType t);

// What kind of values a type takes in a parameter list.
enum class ValueKind : uint8_t { number, integer, string };
ValueKind value_kind(ParamType t);

struct Declaration {
  std::string name;  // empty for the declaration string of Declare
  StorageClass storage = StorageClass::uniform;
  ParamType type = ParamType::float_;
  uint32_t array_size = 1;

  // Numbers per value: 3 for point, 16 for matrix, `ncolor` for color, ...
  uint32_t components(uint32_t ncolor = 3) const;
  // "uniform float[2]" (without the name).
  std::string to_string() const;
};

// Parses a declaration. With `need_type` false (inline tokens), a bare word is not a declaration
// and nullopt is returned without an error, so the caller looks the word up instead. Any other
// failure returns nullopt and sets *error.
std::optional<Declaration> parse_declaration(std::string_view text, bool expect_name,
                                             std::string* error);

// The token dictionary of one RIB stream: predeclared tokens plus every Declare so far.
class Declarations {
 public:
  Declarations();  // with the predeclared tokens

  // Resolves a parameter-list token: an inline declaration ("uniform float Kd") when the token
  // has a type word, otherwise the dictionary entry for the bare name. nullopt with *error set
  // when neither works.
  std::optional<Declaration> resolve(std::string_view token, std::string* error) const;

  // Declare "name" "decl": replaces any earlier declaration. False with *error on bad syntax.
  bool declare(std::string_view name, std::string_view declaration, std::string* error);

  const Declaration* find(std::string_view name) const;

 private:
  std::unordered_map<std::string, Declaration> table_;
};

}  // namespace rib
