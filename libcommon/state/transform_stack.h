// The current transformation and named coordinate systems (rib.md 4.6, 7.3; shading.md 1.7).
// Matrices take points from a space to camera space (row vectors, p' = p·M): the current
// transform is object → camera, so before WorldBegin it builds world → camera from the identity
// (camera space), and inside a world Identity returns it to world → camera.
#pragma once

#include <Imath/ImathMatrix.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "state/options.h"

namespace state {

// The matrices are kept and composed in double and rounded to float once per change: a scene
// whose camera and objects sit 10^7 units from the origin composes object → camera from
// translations that cancel, which float would leave off by whole units.
class TransformStack {
 public:
  // Object → camera.
  const Imath::M44f& current() const { return top_.current_f; }
  const Imath::M44d& current_precise() const { return top_.current; }
  // Camera space is left-handed; every mirroring transform flips it (rib.md 7.5).
  bool left_handed() const { return top_.left_handed; }
  // What Identity returns to: the identity (camera) before WorldBegin, world → camera after.
  const Imath::M44f& base() const { return top_.base_f; }

  void set_base(const Imath::M44f& base);  // and makes it current
  void set_base_to_current();              // WorldBegin: base := current, in full precision
  void identity();                         // current := base
  void set(const Imath::M44f& m);          // Transform: current := m · base
  void concat(const Imath::M44f& m);       // current := m · current (m acts first)
  // CoordSysTransform: current := the given space → camera matrix.
  void replace(const Imath::M44f& to_camera);

  void push() { saved_.push_back(top_); }
  // False (and nothing changes) when nothing was pushed.
  bool pop();
  size_t depth() const { return saved_.size(); }

 private:
  struct Entry {
    Imath::M44d current, base;
    Imath::M44f current_f, base_f;  // the same, rounded
    bool left_handed = true;
  };
  void changed();  // after current changes: rounds it and recomputes the handedness
  Entry top_;
  std::vector<Entry> saved_;
};

// Names given by CoordinateSystem (global until the enclosing world or frame ends) and
// ScopedCoordinateSystem (also removed by the AttributeEnd of the block that made it).
class CoordinateSystems {
 public:
  void define(std::string name, const Imath::M44f& to_camera, bool scoped);
  std::optional<Imath::M44f> find(std::string_view name) const;

  // AttributeBegin / AttributeEnd (and every block that saves attributes).
  void push_scope() { ++depth_; }
  void pop_scope();

 private:
  struct Entry {
    std::string name;
    Imath::M44f to_camera;
    bool scoped = false;
    size_t depth = 0;
  };
  std::vector<Entry> entries_;
  size_t depth_ = 0;
};

// Everything a named-space lookup needs.
struct SpaceContext {
  Imath::M44f object_to_camera;
  std::optional<Imath::M44f> shader_to_camera;  // "shader"; "object" is used when absent
  Imath::M44f world_to_camera;
  const Options* options = nullptr;          // "screen", "raster", "NDC"; unknown without it
  const CoordinateSystems* named = nullptr;  // user names
};

// The matrix taking points of the named space to camera space: "camera" and "current"
// (identity; shading happens in camera space), "world", "object", "shader", "screen",
// "raster", "NDC" and user names (which never shadow the standard ones). nullopt when unknown
// or singular.
std::optional<Imath::M44f> space_to_camera(std::string_view name, const SpaceContext& ctx);
// The inverse direction: camera (= current) space to the named space.
std::optional<Imath::M44f> camera_to_space(std::string_view name, const SpaceContext& ctx);

}  // namespace state
