#include "object/energy.h"

#include <algorithm>
#include <cmath>

namespace vlf {

double ObjectEnergy::closedImbalance() const {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    if (intercepted[c] > 0.0) worst = std::max(worst, std::abs(staticReceivedChange[c] + absorbed[c]) / intercepted[c]);
  return worst;
}

nlohmann::json ObjectEnergy::toJson() const {
  auto rgb = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  return {{"object", {{"intercepted", rgb(intercepted)}, {"absorbed", rgb(absorbed)}, {"reemitted", rgb(reemitted)}}},
          {"static", {{"received_change", rgb(staticReceivedChange)}, {"absorbed_change", rgb(staticAbsorbedChange)},
                      {"evaluated_sides", evaluatedSides}, {"skipped_sides", skippedSides}}},
          {"closed_imbalance", closedImbalance()}};
}

ObjectEnergy objectEnergy(const DynamicObject& object, const ObjectLighting& lighting, const Scene& staticScene,
                          const ElementMesh& elements, const ElementChanges& changes) {
  ObjectEnergy energy;
  for (std::size_t s = 0; s < object.sampleCount(); ++s) {
    const glm::dvec3 rho = object.sampleReflectance(s);
    for (int side = 0; side < object.sides(); ++side) {
      const glm::dvec3 power = lighting.irradiance[2 * s + side] * object.sampleArea(s);
      energy.intercepted += power;
      energy.absorbed += (1.0 - rho) * power;
      energy.reemitted += rho * power;
    }
  }
  for (std::size_t x = 0; x < changes.directIrradiance.size(); ++x) {
    const std::size_t e = x / 2;
    const glm::dvec3 power = (changes.directIrradiance[x] + changes.indirectIrradiance[x]) * elements.area(e);
    energy.staticReceivedChange += power;
    energy.staticAbsorbedChange += (1.0 - staticScene.material(elements.parent(e)).reflectance) * power;
  }
  energy.evaluatedSides = changes.evaluated;
  energy.skippedSides = changes.skipped;
  return energy;
}

} // namespace vlf
