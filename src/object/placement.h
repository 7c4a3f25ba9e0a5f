#pragma once
// One placement of the dynamic object, in any combination of modes: the
// object's light and the change it makes to every static element side. What
// `vlf render`, `vlf view`, the VTK filter and the bench share.
//   shading field or shadows field: FieldCoupling::place (every bounce);
//   the field mode's lighting and changes are used where that mode is asked
//   for, the older modes' (object_shading, object_shadows) elsewhere.
#include "object/dynamic_object.h"
#include "object/field_update.h"
#include "object/shading.h"
#include "object/shadows.h"

#include <optional>

namespace vlf {

struct ObjectPlacement {
  ObjectLighting lighting;
  ElementChanges changes;
  std::optional<FieldUpdate> update; // with a field mode: its ledger, cut rays and timing
};

// InputError if the object emits and a mode other than field is asked for:
// only the field's transport carries the object's own light.
ObjectPlacement placeObjectInField(const FieldCoupling& coupling, const DynamicObject& object,
                                   const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows);

} // namespace vlf
