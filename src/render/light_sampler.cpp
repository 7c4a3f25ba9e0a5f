#include "render/light_sampler.h"

#include <algorithm>
#include <cmath>

namespace vlf {

namespace {

std::size_t emittingTriangles(const Scene& scene) {
  std::size_t count = 0;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) count += scene.material(t).emits();
  return count;
}

} // namespace

LightSampler::LightSampler(const Scene& scene)
    : emitters_(scene), analytic_(emittingTriangles(scene) <= Emitters::maxAnalyticTriangles),
      epsilon_(rayOffset * std::max(scene.bounds().radius(), 1e-300)) {}

LightSampler::Estimate LightSampler::irradiance(const EmbreeScene& occluders, const glm::dvec3& x, const glm::dvec3& n,
                                              const LightPattern& pattern, int rays) const {
  Estimate result;
  if (emitters_.empty() || rays <= 0) return result;
  Emitters::Seen seen;
  if (analytic_) {
    seen = emitters_.seenFrom(x, n);
    if (seen.exact == glm::dvec3(0.0)) return result;
  }
  glm::dvec3 visibleSum(0.0), total(0.0);
  int visible = 0, hidden = 0;
  for (int k = 0; k < rays; ++k) {
    const glm::dvec2 u = pattern.point(std::uint32_t(k));
    const Emitters::PointSample light =
        analytic_ ? emitters_.samplePoint(seen, u.x, u.y) : emitters_.samplePoint(u.x, u.y);
    glm::dvec3 toLight = light.position - x;
    const double r2 = glm::dot(toLight, toLight);
    if (r2 <= 0.0) continue;
    toLight /= std::sqrt(r2);
    const double cosReceiver = glm::dot(n, toLight);
    const double cosEmitter = -glm::dot(light.normal, toLight); // one-sided: the front must face x
    if (cosReceiver <= 0.0 || cosEmitter <= 0.0) continue;
    // E = integral Le cos_x cos_y / r^2 dA
    const glm::dvec3 contribution = light.radiance * (cosReceiver * cosEmitter / (r2 * light.areaPdf));
    total += contribution;
    // Both ends leave their surfaces along the normals: a ray grazing either
    // surface would otherwise meet it within float rounding over a long stretch.
    const glm::dvec3 origin = x + epsilon_ * n, toSample = light.position + epsilon_ * light.normal - origin;
    const double distance = glm::length(toSample);
    if (occluders.occluded(origin, toSample / distance, 0.0, distance)) {
      ++hidden;
    } else {
      ++visible;
      visibleSum += contribution;
    }
  }
  // No ray counted: with the analytic term, the emitters are seen in a
  // sliver the rays missed; without it, they may not be seen at all.
  result.visibility = visible > 0 && hidden > 0 ? Visibility::Partial
                      : visible > 0             ? Visibility::Visible
                      : hidden > 0              ? Visibility::Hidden
                      : analytic_               ? Visibility::Partial
                                                : Visibility::Unlit;
  if (!analytic_) {
    result.irradiance = visibleSum / double(rays);
    return result;
  }
  for (int c = 0; c < 3; ++c)
    // No ray landed where the emitters are seen: the visible part is a
    // sliver too thin to sample, take it as unoccluded.
    result.irradiance[c] = total[c] > 0.0 ? seen.exact[c] * visibleSum[c] / total[c] : seen.exact[c];
  return result;
}

} // namespace vlf
