#include "field/emitters.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vlf {

std::uint64_t hashMix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t h = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull + (a << 6) + (a >> 2));
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return h;
}

double radicalInverse2(std::uint32_t k) {
  k = (k << 16) | (k >> 16);
  k = ((k & 0x00FF00FFu) << 8) | ((k & 0xFF00FF00u) >> 8);
  k = ((k & 0x0F0F0F0Fu) << 4) | ((k & 0xF0F0F0F0u) >> 4);
  k = ((k & 0x33333333u) << 2) | ((k & 0xCCCCCCCCu) >> 2);
  k = ((k & 0x55555555u) << 1) | ((k & 0xAAAAAAAAu) >> 1);
  return double(k) * (1.0 / 4294967296.0);
}

Emitters::Emitters(const Scene& scene) : sceneRadius_(std::max(scene.bounds().radius(), 1e-300)) {
  double total = 0.0;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    const Material& m = scene.material(t);
    if (!m.emits()) continue;
    const glm::dvec3 p0 = scene.vertex(t, 0);
    Emitter e{p0, scene.vertex(t, 1) - p0, scene.vertex(t, 2) - p0, scene.normal(t), m.emission, scene.area(t), t};
    triangles_.push_back(e);
    emittedPower_ += std::numbers::pi * e.area * e.radiance;
    total += e.area * (e.radiance.x + e.radiance.y + e.radiance.z);
    cdf_.push_back(total);
  }
  for (double& c : cdf_) c /= total;
  if (!cdf_.empty()) cdf_.back() = 1.0;
}

glm::dvec3 Emitters::irradiance(const EmbreeScene& embree, const glm::dvec3& x, const glm::dvec3& n, int samples,
                                std::uint64_t seed) const {
  if (triangles_.empty() || samples <= 0) return glm::dvec3(0.0);
  // A Hammersley set shifted by a per-seed random offset (Cranley-Patterson
  // rotation): stratified for any count and unbiased. The first coordinate
  // picks the emitter through the CDF and, rescaled, serves on it as well.
  const double epsilon = rayOffset * sceneRadius_;
  const double shiftA = unitFromHash(hashMix(seed, 0x51)), shiftB = unitFromHash(hashMix(seed, 0x52));
  const bool analytic = triangles_.size() <= maxAnalyticTriangles;
  glm::dvec3 sum(0.0), unoccludedSum(0.0);
  for (int k = 0; k < samples; ++k) {
    const double a = std::fmod((k + 0.5) / samples + shiftA, 1.0);
    const double b = std::fmod(radicalInverse2(std::uint32_t(k)) + shiftB, 1.0);
    const PointSample light = samplePoint(a, b);
    const glm::dvec3& y = light.position;
    glm::dvec3 toLight = y - x;
    const double r2 = glm::dot(toLight, toLight);
    if (r2 <= 0.0) continue;
    const double r = std::sqrt(r2);
    toLight /= r;
    const double cosReceiver = glm::dot(n, toLight);
    const double cosEmitter = -glm::dot(light.normal, toLight); // one-sided: the front must face x
    if (cosReceiver <= 0.0 || cosEmitter <= 0.0) continue;
    // E = integral Le cos_x cos_y / r^2 dA
    const glm::dvec3 contribution = light.radiance * (cosReceiver * cosEmitter / (r2 * light.areaPdf));
    unoccludedSum += contribution;
    // Both ends leave their surfaces along the normals: a ray grazing either
    // surface would otherwise meet it within float rounding over a long stretch.
    const glm::dvec3 origin = x + epsilon * n, toSample = y + epsilon * light.normal - origin;
    const double distance = glm::length(toSample);
    if (!embree.occluded(origin, toSample / distance, 0.0, distance)) sum += contribution;
  }
  if (!analytic) return sum / double(samples);
  const glm::dvec3 exact = unoccludedIrradiance(x, n);
  glm::dvec3 result;
  for (int c = 0; c < 3; ++c)
    // No sample landed where the emitters are seen: the visible part is a
    // sliver too thin to sample, take it as unoccluded.
    result[c] = unoccludedSum[c] > 0.0 ? exact[c] * sum[c] / unoccludedSum[c] : exact[c];
  return result;
}

Emitters::PointSample Emitters::samplePoint(double a, double b) const {
  const auto pick = std::size_t(std::lower_bound(cdf_.begin(), cdf_.end(), a) - cdf_.begin());
  const std::size_t t = std::min(pick, triangles_.size() - 1);
  const double lo = t == 0 ? 0.0 : cdf_[t - 1];
  const double probability = cdf_[t] - lo;
  const double u = std::clamp((a - lo) / probability, 0.0, 1.0);
  const Emitter& e = triangles_[t];
  // Uniform on the triangle: the square-to-triangle map (sqrt warp).
  const double s = std::sqrt(u);
  return {e.p0 + s * (1.0 - b) * e.e1 + s * b * e.e2, e.normal, e.radiance, probability / e.area};
}

double Emitters::areaPdf(std::size_t sceneTriangle) const {
  // triangles_ is in scene order.
  const auto found = std::lower_bound(triangles_.begin(), triangles_.end(), sceneTriangle,
                                      [](const Emitter& e, std::size_t t) { return e.sceneTriangle < t; });
  if (found == triangles_.end() || found->sceneTriangle != sceneTriangle) return 0.0;
  const std::size_t k = std::size_t(found - triangles_.begin());
  return (cdf_[k] - (k == 0 ? 0.0 : cdf_[k - 1])) / found->area;
}

glm::dvec3 Emitters::unoccludedIrradiance(const glm::dvec3& x, const glm::dvec3& n) const {
  glm::dvec3 total(0.0);
  for (const Emitter& e : triangles_) {
    if (glm::dot(e.normal, x - e.p0) <= 0.0) continue; // x is behind the emitter's front
    // Seen from far away (size / distance below 1e-4) the triangle is a
    // point: that form is off by (size / distance)^2, while the edge terms of
    // Lambert's formula, of the order of the triangle's angle, cancel down to
    // its square and leave rounding of 1e-16 / angle^2.
    const glm::dvec3 centroid = e.p0 + (e.e1 + e.e2) / 3.0, toCentroid = centroid - x;
    const double r2 = glm::dot(toCentroid, toCentroid);
    const double size2 = std::max({glm::dot(e.e1, e.e1), glm::dot(e.e2, e.e2), glm::dot(e.e2 - e.e1, e.e2 - e.e1)});
    if (size2 < 1e-8 * r2) {
      const double cosReceiver = glm::dot(n, toCentroid), cosEmitter = -glm::dot(e.normal, toCentroid);
      if (cosReceiver > 0.0 && cosEmitter > 0.0) total += e.radiance * (e.area * cosReceiver * cosEmitter / (r2 * r2));
      continue;
    }
    // The triangle as seen from x, clipped to the upper hemisphere of n.
    const glm::dvec3 corners[3] = {e.p0 - x, e.p0 + e.e1 - x, e.p0 + e.e2 - x};
    glm::dvec3 polygon[4];
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 &a = corners[k], &b = corners[(k + 1) % 3];
      const double ha = glm::dot(n, a), hb = glm::dot(n, b);
      if (ha > 0.0) polygon[count++] = a;
      if ((ha > 0.0) != (hb > 0.0)) polygon[count++] = a + (ha / (ha - hb)) * (b - a);
    }
    if (count < 3) continue;
    double sum = 0.0;
    for (int k = 0; k < count; ++k) {
      const glm::dvec3 a = glm::normalize(polygon[k]), b = glm::normalize(polygon[(k + 1) % count]);
      const glm::dvec3 axb = glm::cross(a, b);
      const double sine = glm::length(axb);
      if (sine <= 0.0) continue;
      sum += std::atan2(sine, glm::dot(a, b)) * glm::dot(n, axb / sine);
    }
    total += e.radiance * (0.5 * std::abs(sum));
  }
  return total;
}

} // namespace vlf
