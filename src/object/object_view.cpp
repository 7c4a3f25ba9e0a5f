#include "object/object_view.h"

#include "object/shader.h"
#include "util/seconds.h"

namespace vlf {

ObjectView renderObjectView(const Scene& scene, const LightField& field, const Camera& camera,
                            const RenderOptions& options, const DynamicObject& object,
                            const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows) {
  ObjectView view;
  auto start = SteadyClock::now();
  const EmbreeScene embree(scene);
  const FieldShading staticShading(scene, field, options.quiet);
  const ObjectShading objectShading(scene, field, embree);
  const FieldCoupling coupling(objectShading);
  view.staticSetupSeconds = secondsSince(start);

  start = SteadyClock::now();
  view.placement = placeObjectInField(coupling, object, shading, shadows);
  view.moveSeconds = secondsSince(start);

  start = SteadyClock::now();
  const ObjectInfluence influence(objectShading, object, view.placement.lighting, shadows);
  const Scene combined = placeObject(scene, object);
  const EmbreeScene combinedEmbree(combined);
  const ObjectShader shader(scene, staticShading, field, object, view.placement.lighting, influence,
                            view.placement.changes);
  view.image = render(combined, combinedEmbree, shader, camera, options);
  view.renderSeconds = secondsSince(start);
  return view;
}

} // namespace vlf
