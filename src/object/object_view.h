#pragma once
// One view of a static scene with the dynamic object placed in it: the
// placement (what one move costs), then the render through ObjectShader.
// What `vlf render`, `vlf demo`, the bench and the analytic tests share.
#include "object/placement.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace vlf {

struct ObjectView {
  Image image;
  ObjectPlacement placement;
  double moveSeconds = 0.0;        // the placement: the object's light and its effect on the scene
  double staticSetupSeconds = 0.0; // once per field: the object-side machinery of the static scene
  double renderSeconds = 0.0;
};

ObjectView renderObjectView(const Scene& scene, const LightField& field, const Camera& camera,
                            const RenderOptions& options, const DynamicObject& object,
                            const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows);

} // namespace vlf
