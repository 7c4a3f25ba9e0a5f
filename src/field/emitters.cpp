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
  if (triangles_.size() <= maxAnalyticTriangles) joinLamps(scene);
}

void Emitters::joinLamps(const Scene& scene) {
  // Union-find over the emitter triangles, joined where they share a vertex.
  std::vector<std::size_t> root(triangles_.size());
  for (std::size_t t = 0; t < root.size(); ++t) root[t] = t;
  const auto find = [&](std::size_t t) {
    while (root[t] != t) t = root[t] = root[root[t]];
    return t;
  };
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const glm::uvec3 &a = scene.triangles[triangles_[i].sceneTriangle], &b = scene.triangles[triangles_[j].sceneTriangle];
      bool shared = false;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) shared = shared || a[p] == b[q];
      if (shared) root[find(i)] = find(j);
    }
  std::vector<std::size_t> lampOf(triangles_.size(), SIZE_MAX);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    std::size_t& lamp = lampOf[find(t)];
    if (lamp == SIZE_MAX) {
      lamp = lamps_.size();
      lamps_.emplace_back();
    }
    lamps_[lamp].triangles.push_back(t);
  }
  for (Lamp& lamp : lamps_) {
    double power = 0.0;
    for (std::size_t t : lamp.triangles) {
      const Emitter& e = triangles_[t];
      power += e.area * (e.radiance.x + e.radiance.y + e.radiance.z);
      lamp.cdf.push_back(power);
    }
    for (double& c : lamp.cdf) c /= power;
    lamp.cdf.back() = 1.0;
  }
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
  Seen seen;
  if (analytic) {
    seen = seenFrom(x, n);
    if (seen.exact == glm::dvec3(0.0)) return seen.exact;
  }
  glm::dvec3 sum(0.0), unoccludedSum(0.0);
  for (int k = 0; k < samples; ++k) {
    const double a = std::fmod((k + 0.5) / samples + shiftA, 1.0);
    const double b = std::fmod(radicalInverse2(std::uint32_t(k)) + shiftB, 1.0);
    const PointSample light = analytic ? samplePoint(seen, a, b) : samplePoint(a, b);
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
  glm::dvec3 result;
  for (int c = 0; c < 3; ++c)
    // No sample landed where the emitters are seen: the visible part is a
    // sliver too thin to sample, take it as unoccluded.
    result[c] = unoccludedSum[c] > 0.0 ? seen.exact[c] * sum[c] / unoccludedSum[c] : seen.exact[c];
  return result;
}

Emitters::PointSample Emitters::samplePoint(double a, double b) const {
  const auto pick = std::size_t(std::lower_bound(cdf_.begin(), cdf_.end(), a) - cdf_.begin());
  const std::size_t t = std::min(pick, triangles_.size() - 1);
  const double lo = t == 0 ? 0.0 : cdf_[t - 1];
  return pointOn(t, (a - lo) / (cdf_[t] - lo), b, cdf_[t] - lo);
}

Emitters::PointSample Emitters::samplePoint(const Seen& seen, double a, double b) const {
  const auto last = seen.cdf.begin() + std::ptrdiff_t(lamps_.size());
  // The first lamp whose cumulative share passes a: never one of share 0.
  const std::size_t l =
      std::min(std::size_t(std::upper_bound(seen.cdf.begin(), last, a) - seen.cdf.begin()), lamps_.size() - 1);
  const double lo = l == 0 ? 0.0 : seen.cdf[l - 1], share = seen.cdf[l] - lo;
  const Lamp& lamp = lamps_[l];
  const double within = std::clamp((a - lo) / share, 0.0, 1.0);
  const std::size_t k =
      std::min(std::size_t(std::lower_bound(lamp.cdf.begin(), lamp.cdf.end(), within) - lamp.cdf.begin()),
               lamp.triangles.size() - 1);
  const double below = k == 0 ? 0.0 : lamp.cdf[k - 1], part = lamp.cdf[k] - below;
  return pointOn(lamp.triangles[k], (within - below) / part, b, share * part);
}

Emitters::PointSample Emitters::pointOn(std::size_t t, double u, double b, double probability) const {
  const Emitter& e = triangles_[t];
  // Uniform on the triangle: the square-to-triangle map (sqrt warp).
  const double s = std::sqrt(std::clamp(u, 0.0, 1.0));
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
  for (const Emitter& e : triangles_) total += triangleIrradiance(e, x, n);
  return total;
}

Emitters::Seen Emitters::seenFrom(const glm::dvec3& x, const glm::dvec3& n) const {
  Seen seen;
  double cumulative = 0.0;
  std::size_t lastSeen = 0;
  for (std::size_t l = 0; l < lamps_.size(); ++l) {
    glm::dvec3 lamp(0.0);
    for (std::size_t t : lamps_[l].triangles) lamp += triangleIrradiance(triangles_[t], x, n);
    seen.exact += lamp;
    if (lamp.x + lamp.y + lamp.z > 0.0) lastSeen = l;
    cumulative += lamp.x + lamp.y + lamp.z;
    seen.cdf[l] = cumulative;
  }
  if (cumulative > 0.0)
    for (std::size_t l = 0; l < lamps_.size(); ++l)
      // 1 from the last lamp seen on, so that rounding cannot pick one unseen.
      seen.cdf[l] = l >= lastSeen ? 1.0 : seen.cdf[l] / cumulative;
  return seen;
}

glm::dvec3 Emitters::triangleIrradiance(const Emitter& e, const glm::dvec3& x, const glm::dvec3& n) {
  if (glm::dot(e.normal, x - e.p0) <= 0.0) return glm::dvec3(0.0); // x is behind the emitter's front
  // Seen from far away (size / distance below 1e-4) the triangle is a
  // point: that form is off by (size / distance)^2, while the edge terms of
  // Lambert's formula, of the order of the triangle's angle, cancel down to
  // its square and leave rounding of 1e-16 / angle^2.
  const glm::dvec3 centroid = e.p0 + (e.e1 + e.e2) / 3.0, toCentroid = centroid - x;
  const double r2 = glm::dot(toCentroid, toCentroid);
  const double size2 = std::max({glm::dot(e.e1, e.e1), glm::dot(e.e2, e.e2), glm::dot(e.e2 - e.e1, e.e2 - e.e1)});
  if (size2 < 1e-8 * r2) {
    const double cosReceiver = glm::dot(n, toCentroid), cosEmitter = -glm::dot(e.normal, toCentroid);
    if (cosReceiver > 0.0 && cosEmitter > 0.0) return e.radiance * (e.area * cosReceiver * cosEmitter / (r2 * r2));
    return glm::dvec3(0.0);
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
  if (count < 3) return glm::dvec3(0.0);
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    const glm::dvec3 a = glm::normalize(polygon[k]), b = glm::normalize(polygon[(k + 1) % count]);
    const glm::dvec3 axb = glm::cross(a, b);
    const double sine = glm::length(axb);
    if (sine <= 0.0) continue;
    sum += std::atan2(sine, glm::dot(a, b)) * glm::dot(n, axb / sine);
  }
  return e.radiance * (0.5 * std::abs(sum));
}

} // namespace vlf
