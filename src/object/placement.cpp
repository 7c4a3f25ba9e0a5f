#include "object/placement.h"

#include "util/error.h"

namespace vlf {

ObjectPlacement placeObjectInField(const FieldCoupling& coupling, const DynamicObject& object,
                                   const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows) {
  shading.validate();
  shadows.validate();
  const bool fieldShading = shading.mode == ObjectShadingMode::Field;
  const bool fieldShadows = shadows.mode == ObjectShadowMode::Field;
  if (object.emits() && !(fieldShading && fieldShadows))
    throw ParameterError("object", object.name() +
                         ": the object emits light, which only the field shading and shadow modes carry");
  const ObjectShading& statics = coupling.statics();
  ObjectPlacement placement;
  if (fieldShading || fieldShadows) {
    FieldUpdateSettings settings;
    settings.lightSamples = shading.lightSamples;
    placement.update = coupling.place(object, settings);
  }
  if (fieldShading) {
    placement.lighting = placement.update->lighting;
  } else {
    // Full shading folds the scene's response back once; with field shadows
    // that response is soft's direct change (the field's is the field mode's).
    ObjectShadowSettings response = shadows;
    if (fieldShadows) response.mode = ObjectShadowMode::Soft;
    placement.lighting = shadeWithSceneResponse(statics, object, shading, response);
  }
  placement.changes = fieldShadows ? placement.update->changes
                                   : ObjectInfluence(statics, object, placement.lighting, shadows).elementChanges();
  return placement;
}

} // namespace vlf
