#include "render/light_sampler.h"

namespace vlf {

LightSampler::LightSampler(const Scene& scene) : emitters_(scene) {}

LightSampler::Estimate LightSampler::irradiance(const EmbreeScene& occluders, const glm::dvec3& x, const glm::dvec3& n,
                                              const LightPattern& pattern, int rays) const {
  const Emitters::ShadowRays seen =
      emitters_.shadowRays(occluders, x, n, rays, [&](int k) { return pattern.point(std::uint32_t(k)); });
  // No ray counted: with the analytic term, the emitters are seen in a
  // sliver the rays missed; without it, they may not be seen at all.
  const Visibility visibility = seen.visible > 0 && seen.hidden > 0 ? Visibility::Partial
                                : seen.visible > 0                   ? Visibility::Visible
                                : seen.hidden > 0                    ? Visibility::Hidden
                                : seen.exactSeen                     ? Visibility::Partial
                                                                     : Visibility::Unlit;
  return {seen.irradiance, visibility};
}

} // namespace vlf
