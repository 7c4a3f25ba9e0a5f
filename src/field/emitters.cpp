#include "field/emitters.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <span>
#include <tuple>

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
  if (triangles_.size() <= maxAnalyticTriangles) addLamps(scene);
}

std::vector<std::vector<std::size_t>> joinLamps(const Scene& scene) {
  std::vector<std::size_t> emitting;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t)
    if (scene.material(t).emits()) emitting.push_back(t);
  // Union-find over the emitting triangles, joined where they share a vertex
  // position, a material and (their normals agreeing) a plane.
  constexpr double coplanarCosine = 1.0 - 1e-9;
  std::vector<std::size_t> root(emitting.size());
  std::iota(root.begin(), root.end(), std::size_t(0));
  const auto find = [&](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  std::map<std::tuple<double, double, double>, std::vector<std::size_t>> byVertex;
  for (std::size_t i = 0; i < emitting.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 p = scene.vertex(emitting[i], c);
      byVertex[{p.x, p.y, p.z}].push_back(i);
    }
  for (const auto& [position, sharing] : byVertex)
    for (std::size_t k = 1; k < sharing.size(); ++k)
      for (std::size_t j = 0; j < k; ++j) {
        const std::size_t a = emitting[sharing[j]], b = emitting[sharing[k]];
        if (scene.triangleMaterial[a] == scene.triangleMaterial[b] &&
            glm::dot(scene.normal(a), scene.normal(b)) > coplanarCosine)
          root[find(sharing[k])] = find(sharing[j]);
      }
  std::vector<std::vector<std::size_t>> lamps;
  std::vector<std::size_t> lampOfRoot(emitting.size(), SIZE_MAX);
  for (std::size_t i = 0; i < emitting.size(); ++i) {
    std::size_t& lamp = lampOfRoot[find(i)];
    if (lamp == SIZE_MAX) {
      lamp = lamps.size();
      lamps.emplace_back();
    }
    lamps[lamp].push_back(emitting[i]);
  }
  return lamps;
}

namespace {

// The boundary of a lamp's triangles (wound counter-clockwise about normal)
// as one convex loop without collinear corners, or empty when it is not one
// (a hole, two pieces, a notch) or has more than maxLampOutline corners.
// Convex, a horizon clips it to at most one corner more, which bounds
// unitIrradiance's buffer.
std::vector<glm::dvec3> convexOutline(const Scene& scene, const std::vector<std::size_t>& triangles,
                                      const glm::dvec3& normal) {
  std::map<std::tuple<double, double, double>, std::size_t> idOf;
  std::vector<glm::dvec3> positions;
  std::map<std::pair<std::size_t, std::size_t>, int> edges; // directed, with their count
  for (std::size_t t : triangles) {
    std::size_t id[3];
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 p = scene.vertex(t, c);
      const auto [entry, added] = idOf.try_emplace({p.x, p.y, p.z}, positions.size());
      if (added) positions.push_back(p);
      id[c] = entry->second;
    }
    for (int c = 0; c < 3; ++c) ++edges[{id[c], id[(c + 1) % 3]}];
  }
  // The boundary: the edges no other triangle runs back along. Interior ones
  // cancel in Lambert's sum.
  std::map<std::size_t, std::size_t> next;
  for (const auto& [edge, count] : edges) {
    if (count > 1) return {};
    if (edges.count({edge.second, edge.first})) continue;
    if (!next.emplace(edge.first, edge.second).second) return {}; // two boundary edges leave one corner
  }
  if (next.empty()) return {};
  std::vector<glm::dvec3> loop;
  std::size_t corner = next.begin()->first;
  do {
    loop.push_back(positions[corner]);
    const auto found = next.find(corner);
    if (found == next.end() || loop.size() > next.size()) return {};
    corner = found->second;
  } while (corner != next.begin()->first);
  if (loop.size() != next.size()) return {}; // another loop: a hole or a second piece
  std::vector<glm::dvec3> outline;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const glm::dvec3 &before = loop[(k + loop.size() - 1) % loop.size()], &here = loop[k],
                     &after = loop[(k + 1) % loop.size()];
    const glm::dvec3 in = here - before, out = after - here;
    const double turn = glm::dot(glm::cross(in, out), normal), scale = glm::length(in) * glm::length(out);
    if (turn < -1e-12 * scale) return {};                              // a notch
    if (turn <= 1e-12 * scale && glm::dot(in, out) > 0.0) continue; // on a straight side: its two terms are one
    outline.push_back(here);
  }
  if (outline.size() < 3 || outline.size() > maxLampOutline) return {};
  return outline;
}

// The irradiance a flat convex polygon of unit radiance, facing x, gives x
// on the side of n: Lambert's formula over the polygon seen from x
// (`corners`, relative to x, counter-clockwise about its normal) clipped to
// the upper hemisphere of n. Seen from far away (size / distance below
// 1e-4) it is a point: that form is off by (size / distance)^2, while the
// edge terms, of the order of the polygon's angle, cancel down to its square
// and leave rounding of 1e-16 / angle^2.
double unitIrradiance(const glm::dvec3* corners, std::size_t count, const glm::dvec3& toCentroid, double area,
                      double size2, const glm::dvec3& normal, const glm::dvec3& n) {
  const double r2 = glm::dot(toCentroid, toCentroid);
  if (size2 < 1e-8 * r2) {
    const double cosReceiver = glm::dot(n, toCentroid), cosEmitter = -glm::dot(normal, toCentroid);
    return cosReceiver > 0.0 && cosEmitter > 0.0 ? area * cosReceiver * cosEmitter / (r2 * r2) : 0.0;
  }
  glm::dvec3 polygon[maxLampOutline + 1];
  std::size_t kept = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const glm::dvec3 &a = corners[k], &b = corners[(k + 1) % count];
    const double ha = glm::dot(n, a), hb = glm::dot(n, b);
    if (ha > 0.0) polygon[kept++] = a;
    if ((ha > 0.0) != (hb > 0.0)) polygon[kept++] = a + (ha / (ha - hb)) * (b - a);
  }
  if (kept < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < kept; ++k) {
    // The angle between the corners' directions and the unit normal of the
    // plane through them and x: the lengths of a and b cancel in both.
    const glm::dvec3 &a = polygon[k], &b = polygon[(k + 1) % kept];
    const glm::dvec3 axb = glm::cross(a, b);
    const double sine = glm::length(axb);
    if (sine <= 0.0) continue;
    sum += std::atan2(sine, glm::dot(a, b)) * (glm::dot(n, axb) / sine);
  }
  return 0.5 * std::abs(sum);
}

} // namespace

void Emitters::addLamps(const Scene& scene) {
  for (const std::vector<std::size_t>& members : joinLamps(scene)) {
    Lamp lamp;
    const Material& material = scene.material(members.front());
    lamp.normal = scene.normal(members.front());
    lamp.radiance = material.emission;
    double power = 0.0;
    for (std::size_t t : members) {
      // triangles_ is in scene order.
      const auto found = std::lower_bound(triangles_.begin(), triangles_.end(), t,
                                          [](const Emitter& e, std::size_t s) { return e.sceneTriangle < s; });
      const Emitter& e = *found;
      lamp.triangles.push_back(std::size_t(found - triangles_.begin()));
      power += e.area * (e.radiance.x + e.radiance.y + e.radiance.z);
      lamp.cdf.push_back(power);
      lamp.area += e.area;
      lamp.centroid += e.area * (e.p0 + (e.e1 + e.e2) / 3.0);
    }
    for (double& c : lamp.cdf) c /= power;
    lamp.cdf.back() = 1.0;
    lamp.centroid /= lamp.area;
    lamp.outline = convexOutline(scene, members, lamp.normal);
    for (const glm::dvec3& a : lamp.outline)
      for (const glm::dvec3& b : lamp.outline) lamp.diameter2 = std::max(lamp.diameter2, glm::dot(a - b, a - b));
    lamps_.push_back(std::move(lamp));
  }
}

glm::dvec3 Emitters::irradiance(const EmbreeScene& embree, const glm::dvec3& x, const glm::dvec3& n, int samples,
                                std::uint64_t seed) const {
  // A Hammersley set shifted by a per-seed random offset (Cranley-Patterson
  // rotation): stratified for any count and unbiased. The first coordinate
  // picks the emitter through the CDF and, rescaled, serves on it as well.
  const double shiftA = unitFromHash(hashMix(seed, 0x51)), shiftB = unitFromHash(hashMix(seed, 0x52));
  return shadowRays(embree, x, n, samples, [&](int k) {
           return glm::dvec2(std::fmod((k + 0.5) / samples + shiftA, 1.0),
                             std::fmod(radicalInverse2(std::uint32_t(k)) + shiftB, 1.0));
         })
      .irradiance;
}

namespace {

// Where u falls in a cumulative distribution (non-decreasing, last 1): the
// entry, its share, and u rescaled to [0, 1] within it. With skipEmpty the
// first entry above u, so that one of share 0 is never picked; otherwise
// the first not below it.
struct Pick {
  std::size_t index;
  double share, within;
};
Pick pick(std::span<const double> cdf, double u, bool skipEmpty) {
  const auto found =
      skipEmpty ? std::upper_bound(cdf.begin(), cdf.end(), u) : std::lower_bound(cdf.begin(), cdf.end(), u);
  const std::size_t k = std::min(std::size_t(found - cdf.begin()), cdf.size() - 1);
  const double lo = k == 0 ? 0.0 : cdf[k - 1], share = cdf[k] - lo;
  return {k, share, std::clamp((u - lo) / share, 0.0, 1.0)};
}

} // namespace

Emitters::PointSample Emitters::samplePoint(double a, double b) const {
  const Pick triangle = pick(cdf_, a, false);
  return pointOn(triangle.index, triangle.within, b, triangle.share);
}

Emitters::PointSample Emitters::samplePoint(const Seen& seen, double a, double b) const {
  const Pick lamp = pick(std::span(seen.cdf.data(), lamps_.size()), a, true);
  const Lamp& picked = lamps_[lamp.index];
  const Pick triangle = pick(picked.cdf, lamp.within, false);
  return pointOn(picked.triangles[triangle.index], triangle.within, b, lamp.share * triangle.share);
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
  if (!lamps_.empty())
    for (const Lamp& lamp : lamps_) total += lampIrradiance(lamp, x, n);
  else
    for (const Emitter& e : triangles_) total += triangleIrradiance(e, x, n);
  return total;
}

Emitters::Seen Emitters::seenFrom(const glm::dvec3& x, const glm::dvec3& n) const {
  Seen seen;
  double cumulative = 0.0;
  std::size_t lastSeen = 0;
  for (std::size_t l = 0; l < lamps_.size(); ++l) {
    const glm::dvec3 lamp = lampIrradiance(lamps_[l], x, n);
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

glm::dvec3 Emitters::lampIrradiance(const Lamp& lamp, const glm::dvec3& x, const glm::dvec3& n) const {
  if (lamp.outline.empty()) {
    glm::dvec3 sum(0.0);
    for (std::size_t t : lamp.triangles) sum += triangleIrradiance(triangles_[t], x, n);
    return sum;
  }
  if (glm::dot(lamp.normal, x - lamp.outline.front()) <= 0.0) return glm::dvec3(0.0); // x is behind the front
  glm::dvec3 corners[maxLampOutline];
  for (std::size_t k = 0; k < lamp.outline.size(); ++k) corners[k] = lamp.outline[k] - x;
  return lamp.radiance *
         unitIrradiance(corners, lamp.outline.size(), lamp.centroid - x, lamp.area, lamp.diameter2, lamp.normal, n);
}

glm::dvec3 Emitters::triangleIrradiance(const Emitter& e, const glm::dvec3& x, const glm::dvec3& n) {
  if (glm::dot(e.normal, x - e.p0) <= 0.0) return glm::dvec3(0.0); // x is behind the emitter's front
  const glm::dvec3 corners[3] = {e.p0 - x, e.p0 + e.e1 - x, e.p0 + e.e2 - x};
  const double size2 = std::max({glm::dot(e.e1, e.e1), glm::dot(e.e2, e.e2), glm::dot(e.e2 - e.e1, e.e2 - e.e1)});
  return e.radiance * unitIrradiance(corners, 3, e.p0 + (e.e1 + e.e2) / 3.0 - x, e.area, size2, e.normal, n);
}

} // namespace vlf
