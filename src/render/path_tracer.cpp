#include "render/path_tracer.h"

#include "geometry/embree_scene.h"
#include "field/emitters.h"
#include "util/error.h"
#include "render/sampling.h"
#include "util/seconds.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace vlf {

namespace {

constexpr int tileSize = 16;
constexpr double maxSurvival = 0.95; // Russian roulette: paths end with at least this probability left over
constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int maxBatches = 16; // independent batches per pixel, for its variance

// Power heuristic weight of the strategy with density a against b.
double powerHeuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

// A direction about unit n with density cos(theta) / pi (Malley: a uniform
// point on the disc lifted to the hemisphere).
glm::dvec3 cosineDirection(const glm::dvec3& n, glm::dvec2 u) {
  const glm::dvec3 helper = std::abs(n.x) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 t = glm::normalize(glm::cross(helper, n)), b = glm::cross(n, t);
  const double r = std::sqrt(u.x), phi = 2.0 * std::numbers::pi * u.y;
  return r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0, 1.0 - u.x)) * n;
}

// The uniforms of one camera path: pair 0 places the sample in the pixel,
// pairs 1, 2, ... serve the path's vertices; each pair is stratified over the
// pixel's samples (padded stratification), the rest are plain uniforms.
class PathSampler {
public:
  PathSampler(std::uint32_t pixel, int sample, int samples, std::uint32_t seed)
      : pixelKey_(pcgHash(pixel ^ pcgHash(seed))), sample_(sample), samples_(samples),
        random_(pixelKey_, std::uint32_t(sample)) {}

  glm::dvec2 pair(std::uint32_t dimension) {
    const std::uint32_t index =
        dimension == 0 ? std::uint32_t(sample_)
                       : permutedIndex(std::uint32_t(sample_), std::uint32_t(samples_), pcgHash(pixelKey_ + dimension));
    const Stratum cell = stratum(int(index), samples_);
    return cell.lower + cell.size * glm::dvec2(random_.uniform(), random_.uniform());
  }
  double uniform() { return random_.uniform(); }
  // The weight of this sample in the pixel's estimate: its pixel stratum's area.
  double weight() const { return stratum(sample_, samples_).weight; }

private:
  std::uint32_t pixelKey_;
  int sample_, samples_;
  SampleRandom random_;
};

class Tracer {
public:
  Tracer(const Scene& scene, const EmbreeScene& embree, const Emitters& emitters)
      : scene_(scene), embree_(embree), emitters_(emitters), epsilon_(rayOffset * embree.scale()) {}

  // Radiance arriving at the eye along `direction`; counts the rays traced.
  glm::dvec3 radiance(const glm::dvec3& eye, const glm::dvec3& direction, PathSampler& sampler, int minBounces,
                      std::uint64_t& rays) const {
    ++rays;
    auto hit = embree_.intersect(eye, direction, 0.0, infinity);
    if (!hit) return glm::dvec3(0.0);
    glm::dvec3 origin = eye, wi = direction;
    glm::dvec3 total(0.0), throughput(1.0);
    double bouncePdf = 0.0; // solid-angle density of the bounce that found the hit; 0 for the camera ray
    for (int bounce = 0;; ++bounce) {
      const std::uint32_t t = hit->triangle;
      const Material& material = scene_.material(t);
      const glm::dvec3 ng = scene_.normal(t);
      const glm::dvec3 x = origin + hit->t * wi;
      const double cosFront = -glm::dot(ng, wi);
      if (material.emits() && cosFront > 0.0) {
        if (bouncePdf == 0.0) {
          total += throughput * material.emission;
        } else {
          const double lightPdf = emitters_.areaPdf(t) * hit->t * hit->t / cosFront;
          total += throughput * material.emission * powerHeuristic(bouncePdf, lightPdf);
        }
      }
      const glm::dvec3& rho = material.reflectance;
      if (std::max({rho.x, rho.y, rho.z}) <= 0.0) break;
      const glm::dvec3 n = cosFront >= 0.0 ? ng : -ng; // the side the path arrived on
      const glm::dvec3 brdf = rho / std::numbers::pi;
      const std::uint32_t dimension = 1 + 2 * std::uint32_t(bounce);

      if (!emitters_.empty()) {
        const glm::dvec2 u = sampler.pair(dimension);
        const Emitters::PointSample light = emitters_.samplePoint(u.x, u.y);
        glm::dvec3 toLight = light.position - x;
        const double r2 = glm::dot(toLight, toLight);
        if (r2 > 0.0) {
          toLight /= std::sqrt(r2);
          const double cosX = glm::dot(n, toLight), cosY = -glm::dot(light.normal, toLight);
          if (cosX > 0.0 && cosY > 0.0) {
            const glm::dvec3 from = x + epsilon_ * n, to = light.position + epsilon_ * light.normal;
            const double distance = glm::length(to - from);
            ++rays;
            if (!embree_.occluded(from, (to - from) / distance, 0.0, distance)) {
              const double lightPdf = light.areaPdf * r2 / cosY; // per solid angle at x
              total += throughput * brdf * light.radiance * (cosX / lightPdf) *
                       powerHeuristic(lightPdf, cosX / std::numbers::pi);
            }
          }
        }
      }

      // f cos / pdf = (rho / pi) cos / (cos / pi) = rho.
      wi = cosineDirection(n, sampler.pair(dimension + 1));
      bouncePdf = std::max(glm::dot(n, wi), 0.0) / std::numbers::pi;
      if (bouncePdf <= 0.0) break;
      throughput *= rho;
      if (bounce + 1 >= minBounces) {
        // Survival by the surface's albedo: a grey surface's reflection and
        // the roulette's 1/q cancel, so surviving paths keep their weight and
        // no rare path carries a large one.
        const double survival = std::min(maxSurvival, std::max({rho.x, rho.y, rho.z}));
        if (sampler.uniform() >= survival) break;
        throughput /= survival;
      }
      origin = x + epsilon_ * n;
      ++rays;
      hit = embree_.intersect(origin, wi, 0.0, infinity);
      if (!hit) break; // the black background
    }
    return total;
  }

private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const Emitters& emitters_;
  double epsilon_;
};

} // namespace

void PathTracerOptions::validate() const {
  if (samplesPerPixel < 2)
    throw ParameterError("samplesPerPixel", std::to_string(samplesPerPixel) +
                                                ": the reference needs at least 2 samples per pixel to estimate its variance");
  if (minBounces < 1) throw ParameterError("minBounces", std::to_string(minBounces) + ": must be at least 1");
}

ReferenceImage pathTrace(const Scene& scene, const Camera& camera, const PathTracerOptions& options) {
  camera.validate();
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  const EmbreeScene embree(scene);
  const Emitters emitters(scene);
  const Tracer tracer(scene, embree, emitters);

  ReferenceImage result{Image(camera.width, camera.height), Image(camera.width, camera.height)};
  const int spp = options.samplesPerPixel, batches = std::min(spp, maxBatches);
  const int tilesX = (camera.width + tileSize - 1) / tileSize, tilesY = (camera.height + tileSize - 1) / tileSize;
  std::atomic<std::uint64_t> rays{0};
  Progress progress("path tracing", std::size_t(camera.width) * camera.height, "pixels", options.quiet,
                    options.observer);
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1), [&](const tbb::blocked_range<int>& tiles) {
    std::uint64_t tileRays = 0;
    for (int tile = tiles.begin(); tile != tiles.end(); ++tile) {
      const int x0 = tile % tilesX * tileSize, y0 = tile / tilesX * tileSize;
      const int x1 = std::min(x0 + tileSize, camera.width), y1 = std::min(y0 + tileSize, camera.height);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const auto pixel = std::uint32_t(y) * std::uint32_t(camera.width) + std::uint32_t(x);
          // Independent batches, each stratified on its own: the mean of
          // their means is the estimate, and the spread of the batch means
          // gives its variance without the overestimate a sample variance of
          // stratified samples would make: E[s^2] / B = Var(mean) for
          // independent batches with one expectation, whatever their sizes.
          glm::dvec3 sum(0.0), sumSquares(0.0);
          for (int batch = 0; batch < batches; ++batch) {
            const int count = spp / batches + (batch < spp % batches ? 1 : 0);
            const std::uint32_t batchSeed = pcgHash(options.seed * std::uint32_t(maxBatches) + std::uint32_t(batch));
            glm::dvec3 batchMean(0.0);
            for (int k = 0; k < count; ++k) {
              PathSampler sampler(pixel, k, count, batchSeed);
              const glm::dvec2 offset = sampler.pair(0);
              const glm::dvec3 direction = camera.rayDirection(x + offset.x, y + offset.y);
              batchMean += sampler.weight() *
                           tracer.radiance(camera.eye, direction, sampler, options.minBounces, tileRays);
            }
            sum += batchMean;
            sumSquares += batchMean * batchMean;
          }
          const glm::dvec3 mean = sum / double(batches);
          const glm::dvec3 spread = glm::max(sumSquares - double(batches) * mean * mean, glm::dvec3(0.0));
          result.radiance.at(x, y) = glm::vec3(mean);
          result.variance.at(x, y) = glm::vec3(spread / (double(batches) * (batches - 1)));
        }
      progress.advance(std::size_t(x1 - x0) * (y1 - y0));
    }
    rays += tileRays;
  });
  progress.finish();
  result.rays = rays.load();
  result.seconds = secondsSince(start);
  return result;
}

} // namespace vlf
