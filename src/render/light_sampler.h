#pragma once
// The renderer's direct light: shadow rays to the emitters through a pixel's
// stratified pattern (render/sampling.h), and what they saw, so that the
// renderer can spend more rays where a shadow's edge crosses a pixel.
#include "field/emitters.h"
#include "geometry/embree_scene.h"
#include "geometry/scene.h"
#include "render/sampling.h"

#include <glm/glm.hpp>

namespace vlf {

class LightSampler {
public:
  explicit LightSampler(const Scene& scene);
  const Emitters& emitters() const { return emitters_; }

  struct Estimate {
    glm::dvec3 irradiance{0.0};
    Visibility visibility = Visibility::Unlit;
  };
  // Irradiance at x on the side of unit normal n from `rays` shadow rays
  // through points 0..rays-1 of `pattern`, each mapped onto the emitters by
  // Emitters::samplePoint (with few triangles, the lamps in proportion to
  // what each gives x unoccluded: Emitters::seenFrom). With few emitter triangles (as
  // Emitters::irradiance): Lambert's exact unoccluded irradiance times the
  // visible fraction of the rays' contributions (exact where nothing
  // occludes, 0 where everything does); with many, the plain area-sampling
  // estimate. Rays that meet an emitter's back or the point's horizon count
  // for neither visibility.
  Estimate irradiance(const EmbreeScene& occluders, const glm::dvec3& x, const glm::dvec3& n,
                      const LightPattern& pattern, int rays) const;

private:
  Emitters emitters_;
};

} // namespace vlf
