#pragma once
// The reference: an unbiased Monte Carlo path tracer with the field's material
// model (Lambertian on both sides, emitters one-sided, black background), to
// measure the field's error against. It shares nothing with the field but the
// scene, Embree and the emitters' point sampling.
//
// Estimator (per pixel, per sample): the radiance along a camera path, with
//   - emission seen directly by the camera counted in full;
//   - next-event estimation at each vertex: one point on the emitters
//     (Emitters::samplePoint) and a shadow ray;
//   - a cosine-distributed bounce, whose hit counts emission too; the two
//     estimates of emitted light are combined by multiple importance sampling
//     (power heuristic, Veach 1997), so neither the small emitter far away nor
//     the wall next to the emitter has large variance;
//   - Russian roulette after `minBounces`: the path goes on with probability
//     q = min(0.95, largest albedo of the surface), its throughput divided by
//     q, which keeps the estimate unbiased for any q > 0.
// Sampling: a pixel's samples are split into up to 16 independent batches,
// each padded stratified: dimension pair d of sample k of a batch of N uses
// stratum permutedIndex(k, N, key(pixel, batch, d)) of N, jittered, so every
// pair is stratified and the pairs are independent. The batches give the
// variance. Everything is keyed by (pixel, batch, sample, seed), so images do
// not depend on the thread count.
#include "render/camera.h"
#include "io/image.h"
#include "util/progress.h"
#include "geometry/scene.h"

#include <cstdint>

namespace vlf {

struct PathTracerOptions {
  int samplesPerPixel = 256;
  int minBounces = 3;     // Russian roulette starts after this many bounces
  std::uint32_t seed = 0; // independent images for independent seeds
  bool quiet = false;
  Progress::Observer observer = {};
  // ParameterError naming samplesPerPixel or minBounces.
  void validate() const;
};

struct ReferenceImage {
  Image radiance; // the estimate per pixel
  // The variance of each pixel's estimate, per channel, from the spread of
  // its independent batch means: an unbiased estimate (with B - 1 degrees of
  // freedom for B = min(spp, 16) batches).
  Image variance;
  std::uint64_t rays = 0; // camera, bounce and shadow rays traced
  double seconds = 0.0;
};

// `scene` is everything that is seen and reflects (a dynamic object already
// placed in it with placeObject). InputError for an invalid camera or options.
ReferenceImage pathTrace(const Scene& scene, const Camera& camera, const PathTracerOptions& options);

} // namespace vlf
