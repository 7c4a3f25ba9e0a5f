#pragma once
// The energy ledger of the dynamic object: the power it intercepts, absorbs
// and re-emits, and the change it makes to the power the static surfaces
// receive and absorb (first order: the static field is not updated).
//
// Power in scene units^2 * radiance * sr per channel, as the build's ledger.
//   intercepted = sum over the object's samples and sides of E * area
//   absorbed    = sum (1 - rho) E * area,  reemitted = sum rho E * area
//   staticReceivedChange = sum over element sides of Delta E * area
//   staticAbsorbedChange = sum (1 - rho) Delta E * area
// What balances: the static surfaces lose the light the object intercepts
// (its shadows, direct and indirect) and gain what it re-emits that reaches
// them. In a closed scene, where every ray through the object runs between
// static surfaces, that is
//   staticReceivedChange = -intercepted + reemitted = -absorbed,
// whatever the static albedo; closedImbalance() measures the departure from
// it. In an open scene it also counts the light the object sends out of the
// scene, and the light it intercepts that would have escaped.
#include "object/dynamic_object.h"
#include "object/shading.h"
#include "object/shadows.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace vlf {

struct ObjectEnergy {
  glm::dvec3 intercepted{0.0}, absorbed{0.0}, reemitted{0.0};
  glm::dvec3 staticReceivedChange{0.0}, staticAbsorbedChange{0.0};
  std::size_t evaluatedSides = 0, skippedSides = 0;

  // max over channels of |staticReceivedChange + absorbed| / intercepted:
  // zero in a closed scene.
  double closedImbalance() const;
  nlohmann::json toJson() const;
};

ObjectEnergy objectEnergy(const DynamicObject& object, const ObjectLighting& lighting, const Scene& staticScene,
                          const ElementMesh& elements, const ElementChanges& changes);

} // namespace vlf
