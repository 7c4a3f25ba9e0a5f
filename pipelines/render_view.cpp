#include "render_view.h"

#include "geometry/embree_scene.h"
#include "render/field_shading.h"
#include "object/energy.h"
#include "object/object_view.h"
#include "util/seconds.h"

namespace vlf::cli {

RenderedView renderView(const Scene& scene, const LightField& field, const Camera& camera, const RenderOptions& options,
                        const std::optional<DynamicObject>& object, const ObjectOptions& objectOptions) {
  RenderedView view;
  if (!object) {
    const EmbreeScene embree(scene);
    const FieldShading shading(scene, field, options.quiet);
    const auto start = SteadyClock::now();
    view.image = render(scene, embree, shading, camera, options);
    view.renderSeconds = secondsSince(start);
    return view;
  }
  const ObjectView placed = renderObjectView(scene, field, camera, options, *object, objectOptions.shadingSettings(),
                                            objectOptions.shadowSettings());
  view.image = placed.image;
  view.objectSeconds = placed.moveSeconds;
  view.objectSetupSeconds = placed.staticSetupSeconds;
  view.renderSeconds = placed.renderSeconds;
  const ObjectPlacement& placement = placed.placement;
  view.objectReport = {{"object", objectOptions.object},
                       {"shading", objectOptions.shading},
                       {"shadows", objectOptions.shadows},
                       {"seconds_per_move", view.objectSeconds},
                       {"seconds_static_setup", placed.staticSetupSeconds},
                       {"energy", objectEnergy(*object, placement.lighting, scene, field.elements, placement.changes).toJson()}};
  if (placement.update) view.objectReport["field"] = fieldUpdateJson(*placement.update);
  return view;
}

} // namespace vlf::cli
