#pragma once
// The scene's emitters, sampled by area for direct light: the first bounce off
// the emitters is computed with shadow rays rather than carried by the field,
// which would alias small emitters over its few directions (vlf-method.md,
// "Where the accuracy goes").
#include "geometry/embree_scene.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vlf {

class Emitters {
public:
  explicit Emitters(const Scene& scene);
  bool empty() const { return triangles_.empty(); }
  // pi * area * Le summed over the emitting triangles: what they emit (front only).
  glm::dvec3 emittedPower() const { return emittedPower_; }

  // Irradiance at x on the side whose unit normal is n. With few emitter
  // triangles: the exact unoccluded irradiance (Lambert's polygon formula)
  // times the visible fraction of `samples` stratified shadow rays, weighted
  // by their contributions (Heitz et al. 2018's ratio estimator): exact where
  // nothing occludes, low-noise in penumbrae, and bounded next to an emitter
  // where plain area sampling has unbounded variance. Its rays go to the
  // lamps in proportion to what each gives x unoccluded (seenFrom). With
  // many emitter triangles: the plain area-sampling estimate. Deterministic
  // in (seed, samples).
  glm::dvec3 irradiance(const EmbreeScene& embree, const glm::dvec3& x, const glm::dvec3& n, int samples,
                        std::uint64_t seed) const;

  // The estimate irradiance() makes, from `rays` shadow rays through points
  // pointOnSquare(k), k = 0..rays-1, of the unit square (mapped onto the
  // emitters by samplePoint), and what they saw: how many reached an emitter
  // and how many were stopped (a ray that meets an emitter's back or x's
  // horizon counts for neither). exactSeen: the analytic term is used and
  // is not zero, so that a set in which no ray counted still saw a sliver.
  struct ShadowRays {
    glm::dvec3 irradiance{0.0};
    int visible = 0, hidden = 0;
    bool exactSeen = false;
  };
  template <class PointOnSquare>
  ShadowRays shadowRays(const EmbreeScene& occluders, const glm::dvec3& x, const glm::dvec3& n, int rays,
                        PointOnSquare&& pointOnSquare) const;

  // Lambert's formula over every emitter front that faces x, clipped to the
  // hemisphere of n: E = sum Le/2 |sum_k theta_k n . g_k|. A lamp that is one
  // flat convex polygon takes its outline's edges once: the edges its
  // triangles share cancel in the sum, so they are left out, which makes a
  // quad lamp's 6 edge terms 4.
  glm::dvec3 unoccludedIrradiance(const glm::dvec3& x, const glm::dvec3& n) const;

  // Above this many emitter triangles the analytic term costs more than it saves.
  static constexpr std::size_t maxAnalyticTriangles = 64;

  // A point on the emitters from two uniforms in [0, 1): the triangle picked
  // with probability proportional to its power (a), then uniformly on it (a
  // rescaled, and b). areaPdf is the density of the point per unit area.
  struct PointSample {
    glm::dvec3 position, normal, radiance;
    double areaPdf;
  };
  PointSample samplePoint(double a, double b) const; // not empty()
  // The density samplePoint gives to points of the scene's triangle t (per
  // unit area): zero unless t emits.
  double areaPdf(std::size_t sceneTriangle) const;

  // The emitters as the ratio estimator sees them from x on the side of n:
  // their unoccluded irradiance there, and the lamps (emitter triangles
  // joined as joinLamps does) picked in proportion to what each gives x.
  // Picked by power, every ray of a few could land on a lamp x cannot see
  // (another room's, behind a wall), and the ratio of such a set is 0 however
  // bright the lamp in view: a dark speck in one pixel of several, and a
  // direct light half as bright on average from one ray per point with two
  // lamps. Within a lamp the triangles are still picked by power, so a scene
  // with one lamp samples as before, stratified over it. Only with at most
  // maxAnalyticTriangles triangles.
  struct Seen {
    glm::dvec3 exact{0.0};                          // unoccludedIrradiance(x, n)
    std::array<double, maxAnalyticTriangles> cdf{}; // over lamps: cumulative selection probability
  };
  Seen seenFrom(const glm::dvec3& x, const glm::dvec3& n) const;
  // A point on the emitters seen from there (exact not zero): the lamp by
  // `seen` (a), its triangle by power (a rescaled), then uniformly on it (a
  // rescaled again, and b).
  PointSample samplePoint(const Seen& seen, double a, double b) const;

private:
  struct Emitter {
    glm::dvec3 p0, e1, e2, normal, radiance;
    double area;
    std::size_t sceneTriangle;
  };
  // Triangle e's unoccluded irradiance at x on the side of n.
  static glm::dvec3 triangleIrradiance(const Emitter& e, const glm::dvec3& x, const glm::dvec3& n);
  // Triangle t (of triangles_) at (u, b) of the unit square, picked with `probability`.
  PointSample pointOn(std::size_t t, double u, double b, double probability) const;

  // One lamp: its triangles, their cumulative share of its power, and its
  // outline when it is one flat convex polygon (else empty).
  struct Lamp {
    std::vector<std::size_t> triangles;
    std::vector<double> cdf;
    std::vector<glm::dvec3> outline; // counter-clockwise seen from the front
    glm::dvec3 normal{0.0}, radiance{0.0}, centroid{0.0};
    double area = 0.0, diameter2 = 0.0; // diameter2: the longest distance between corners, squared
  };
  void addLamps(const Scene& scene);
  glm::dvec3 lampIrradiance(const Lamp& lamp, const glm::dvec3& x, const glm::dvec3& n) const;
  std::vector<Emitter> triangles_;
  std::vector<double> cdf_; // cumulative selection probability, last = 1
  std::vector<Lamp> lamps_; // with at most maxAnalyticTriangles triangles
  glm::dvec3 emittedPower_{0.0};
  double sceneRadius_ = 1.0;
};

template <class PointOnSquare>
Emitters::ShadowRays Emitters::shadowRays(const EmbreeScene& occluders, const glm::dvec3& x, const glm::dvec3& n,
                                          int rays, PointOnSquare&& pointOnSquare) const {
  ShadowRays result;
  if (triangles_.empty() || rays <= 0) return result;
  const bool analytic = !lamps_.empty();
  Seen seen;
  if (analytic) {
    seen = seenFrom(x, n);
    if (seen.exact == glm::dvec3(0.0)) return result;
    result.exactSeen = true;
  }
  const double epsilon = rayOffset * sceneRadius_;
  glm::dvec3 visibleSum(0.0), total(0.0);
  for (int k = 0; k < rays; ++k) {
    const glm::dvec2 u = pointOnSquare(k);
    const PointSample light = analytic ? samplePoint(seen, u.x, u.y) : samplePoint(u.x, u.y);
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
    const glm::dvec3 origin = x + epsilon * n, toSample = light.position + epsilon * light.normal - origin;
    const double distance = glm::length(toSample);
    if (occluders.occluded(origin, toSample / distance, 0.0, distance)) {
      ++result.hidden;
    } else {
      ++result.visible;
      visibleSum += contribution;
    }
  }
  if (!analytic) {
    result.irradiance = visibleSum / double(rays);
    return result;
  }
  for (int c = 0; c < 3; ++c)
    // No ray landed where the emitters are seen: the visible part is a
    // sliver too thin to sample, take it as unoccluded.
    result.irradiance[c] = total[c] > 0.0 ? seen.exact[c] * visibleSum[c] / total[c] : seen.exact[c];
  return result;
}

// The scene's emitting triangles joined into lamps: those that share a vertex
// position, a material and a plane, each lamp in the order of its first
// triangle. A quad lamp is one lamp, not two triangles.
std::vector<std::vector<std::size_t>> joinLamps(const Scene& scene);

// The longest outline a lamp is taken whole with; longer ones go by triangle.
inline constexpr std::size_t maxLampOutline = 16;

// A 64-bit mix of its inputs (PCG-style), for deterministic sample patterns.
std::uint64_t hashMix(std::uint64_t a, std::uint64_t b);
// Uniform in [0, 1) from a hash.
// Van der Corput in base 2: the bits of k mirrored behind the binary point.
double radicalInverse2(std::uint32_t k);
inline double unitFromHash(std::uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

} // namespace vlf
