#pragma once
// One view of a static scene from its field, with the dynamic object placed in
// it when one is given: what `vlf render` and `vlf demo` share.
#include "render/camera.h"
#include "io/image.h"
#include "field/light_field.h"
#include "object_options.h"
#include "render/renderer.h"

#include <nlohmann/json.hpp>

namespace vlf::cli {

struct RenderedView {
  Image image;
  double renderSeconds = 0.0;  // primary rays and shading
  double objectSeconds = 0.0;  // the object's light and its influence on the scene: the cost of one move
  double objectSetupSeconds = 0.0; // once per field, before the first move: the object-side machinery of the scene
  nlohmann::json objectReport; // modes, energy and skipped work; null without an object
};

// `object` is objectOptions.resolve(), done by the caller before any long work
// so that bad object options are refused at once.
RenderedView renderView(const Scene& scene, const LightField& field, const Camera& camera, const RenderOptions& options,
                        const std::optional<DynamicObject>& object, const ObjectOptions& objectOptions);

} // namespace vlf::cli
