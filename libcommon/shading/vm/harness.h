// The renderer-free shader harness (like OSL's testshade): runs one compiled shader over a
// W×H grid with the default globals of GridGlobals::harness_default(), set up from a few RIB
// requests, and collects its printf output and chosen variables as images.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.h"
#include "shading/ir/program.h"

namespace image {
class Backend;
}

namespace shading::vm {

// Finds and compiles the shader `name` (the shader search path, then the standard shaders).
// Null after reporting to the diagnostics when it cannot.
using ShaderLoader = std::function<std::shared_ptr<const ir::Program>(
    const std::string& name, base::Diagnostics& diagnostics)>;

struct HarnessSetup {
  int width = 1, height = 1;
  // Set-up requests, parsed as RIB: LightSource (adds a light), Surface / Displacement /
  // Atmosphere / Imager / LightSource naming the tested shader (its parameters), the same
  // naming another shader (that shader of the primitive, for message passing), Color, Opacity,
  // Attribute, Option (Option "shading" "string specularmodel" ["prman"|"ri"|"pixie"]),
  // Declare, ShadingRate, Sides, Orientation, Clipping, Format, CoordinateSystem, transforms
  // (Identity, Translate, Rotate, Scale, Transform, ConcatTransform, TransformBegin/End,
  // AttributeBegin/End). Anything else is an error.
  std::string rib;
  // (variable, file): after the run, the variable (Ci, Oi, P, N, a global or a parameter of
  // the tested shader; for a light also L, Cl, Ol) is written as a W×H image.
  std::vector<std::pair<std::string, std::string>> outputs;
  // What writes `outputs` (must outlive the run; required when there are outputs).
  const image::Backend* images = nullptr;
};

// Runs `program`. Its printf output is appended to `printed` in order. A light shader runs on
// the grid with Ps = P (after the surface of the set-up, if one is named). Returns false when
// anything was reported as an error.
bool run_harness(std::shared_ptr<const ir::Program> program, const HarnessSetup& setup,
                 const ShaderLoader& loader, base::Diagnostics& diagnostics, std::string& printed);

}  // namespace shading::vm
