#include "object/object_view.h"

#include "object/shader.h"

#include <chrono>

namespace vlf {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
} // namespace

ObjectView renderObjectView(const Scene& scene, const LightField& field, const Camera& camera,
                            const RenderOptions& options, const DynamicObject& object,
                            const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows) {
  ObjectView view;
  auto start = Clock::now();
  const EmbreeScene embree(scene);
  const FieldShading staticShading(scene, field, options.quiet);
  const ObjectShading objectShading(scene, field, embree);
  const FieldCoupling coupling(objectShading);
  view.staticSetupSeconds = since(start);

  start = Clock::now();
  view.placement = placeObjectInField(coupling, object, shading, shadows);
  view.moveSeconds = since(start);

  start = Clock::now();
  const ObjectInfluence influence(objectShading, object, view.placement.lighting, shadows);
  const Scene combined = placeObject(scene, object);
  const EmbreeScene combinedEmbree(combined);
  const ObjectShader shader(scene, staticShading, field, object, view.placement.lighting, influence,
                            view.placement.changes);
  view.image = render(combined, combinedEmbree, shader, camera, options);
  view.renderSeconds = since(start);
  return view;
}

} // namespace vlf
