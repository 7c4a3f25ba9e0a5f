#include "render_view.h"

#include "geometry/embree_scene.h"
#include "render/field_shading.h"
#include "object/energy.h"
#include "object/placement.h"
#include "object/shader.h"

#include <chrono>

namespace vlf::cli {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
} // namespace

RenderedView renderView(const Scene& scene, const LightField& field, const Camera& camera, const RenderOptions& options,
                        const std::optional<DynamicObject>& object, const ObjectOptions& objectOptions) {
  RenderedView view;
  const EmbreeScene embree(scene);
  const FieldShading shading(scene, field);
  if (!object) {
    const auto start = Clock::now();
    view.image = render(scene, embree, shading, camera, options);
    view.renderSeconds = since(start);
    return view;
  }
  // What one move of the object costs: its light, then its shadow and bounce.
  auto start = Clock::now();
  const ObjectShading objectShading(scene, field, embree);
  const FieldCoupling coupling(objectShading);
  const double staticSeconds = since(start); // once per field, not per move
  start = Clock::now();
  const ObjectPlacement placement =
      placeObjectInField(coupling, *object, objectOptions.shadingSettings(), objectOptions.shadowSettings());
  const ObjectLighting& lighting = placement.lighting;
  const ElementChanges& changes = placement.changes;
  const ObjectInfluence influence(objectShading, *object, lighting, objectOptions.shadowSettings());
  view.objectSeconds = since(start);

  start = Clock::now();
  const Scene combined = placeObject(scene, *object);
  const EmbreeScene combinedEmbree(combined);
  const ObjectShader objectShader(scene, shading, field, *object, lighting, influence, changes);
  view.image = render(combined, combinedEmbree, objectShader, camera, options);
  view.renderSeconds = since(start);

  view.objectReport = {{"object", objectOptions.object},
                       {"shading", objectOptions.shading},
                       {"shadows", objectOptions.shadows},
                       {"seconds_per_move", view.objectSeconds},
                       {"seconds_static_setup", staticSeconds},
                       {"energy", objectEnergy(*object, lighting, scene, field.elements, changes).toJson()}};
  if (placement.update) view.objectReport["field"] = fieldUpdateJson(*placement.update);
  return view;
}

} // namespace vlf::cli
