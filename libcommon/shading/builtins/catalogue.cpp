#include "shading/builtins/catalogue.h"

#include <algorithm>

#include "shading/builtins/families.h"

namespace shading::builtins {

int Catalogue::add(Signature s) {
  int index = static_cast<int>(entries_.size());
  auto it = std::lower_bound(by_name_.begin(), by_name_.end(), s.name,
                             [](const auto& e, const std::string& n) { return e.first < n; });
  if (it == by_name_.end() || it->first != s.name) it = by_name_.insert(it, {s.name, {}});
  it->second.push_back(index);
  entries_.push_back(std::move(s));
  return index;
}

std::span<const int> Catalogue::overloads(std::string_view name) const {
  auto it = std::lower_bound(by_name_.begin(), by_name_.end(), name,
                             [](const auto& e, std::string_view n) { return e.first < n; });
  if (it == by_name_.end() || it->first != name) return {};
  return it->second;
}

bool WarnOnce::first(std::string_view key) {
  std::lock_guard lock(mutex_);
  auto it = std::lower_bound(seen_.begin(), seen_.end(), key,
                             [](const std::string& e, std::string_view k) { return e < k; });
  if (it != seen_.end() && *it == key) return false;
  seen_.insert(it, std::string(key));
  return true;
}

}  // namespace shading::builtins

namespace shading::builtins {

const Catalogue& standard_catalogue() {
  static const Catalogue catalogue = [] {
    Catalogue c;
    register_math(c);
    register_derivatives(c);
    register_noise(c);
    register_spline(c);
    register_geometric(c);
    register_transforms(c);
    register_color(c);
    register_matrix(c);
    register_string(c);
    register_lighting(c);
    register_maps(c);
    register_messages(c);
    register_raytrace(c);
    return c;
  }();
  return catalogue;
}

}  // namespace shading::builtins
