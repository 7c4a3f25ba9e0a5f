#include "object/gather.h"

#include "util/error.h"
#include "field/gather.h"
#include "field/propagation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vlf {

ObjectGather::ObjectGather(const Scene& scene, const LightField& field)
    : scene_(scene), field_(field) {
  const std::size_t sides = 2 * field.elements.size();
  if (field.sceneHash != scene.hash() || field.solution.radiance.size() != sides)
    throw InputError("the light field was built for another scene, or holds no solution");
  const std::vector<glm::dvec3> normals = triangleNormals(scene);
  planes_.reserve(scene.triangleCount());
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) planes_.push_back({normals[t], glm::dot(normals[t], scene.vertex(t, 0))});
  // Vogel spirals of k points over the unit disk, uniform in area: point j at
  // radius sqrt((j + 1/2) / k), turned by the golden angle from the last; one
  // point sits at the centre.
  const double goldenAngle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  spirals_.resize(maxObjectRays + 1);
  spirals_[1] = {glm::dvec2(0.0)};
  for (int k = 2; k <= maxObjectRays; ++k)
    for (int j = 0; j < k; ++j)
      spirals_[std::size_t(k)].push_back(std::sqrt((j + 0.5) / k) * glm::dvec2(std::cos(j * goldenAngle), std::sin(j * goldenAngle)));
  indirect_.resize(sides);
  for (std::size_t s = 0; s < sides; ++s)
    indirect_[s] = field.solution.radiance[s] - sideEmission(scene, field.elements, s);
}

bool ObjectGather::upstream(std::size_t pair, std::size_t cell, const glm::dvec3& x, bool forward,
                            std::uint32_t& side, double& distance) const {
  const Subfield& s = (*field_.subfields)[pair];
  const SubfieldGrid& g = s.grid;
  const glm::dvec3 origin = g.rayOrigin(int(cell % g.resolution), int(cell / g.resolution));
  const double depth = glm::dot(x - origin, g.w);
  // Crossings are sorted along +w: travelling +w the source is the last one
  // before x, travelling -w the first one after it.
  std::int64_t found = -1;
  double foundDepth = 0.0;
  for (std::uint32_t k = s.rayStart[cell]; k < s.rayStart[cell + 1]; ++k) {
    const std::uint32_t element = s.crossings[k];
    const Plane& plane = planes_[field_.elements.parent(element)];
    const double facing = glm::dot(plane.normal, g.w);
    const double d = facing != 0.0 ? (plane.offset - glm::dot(plane.normal, origin)) / facing
                                   : crossingDepth(scene_, field_.elements, g, cell, element, plane.normal);
    if (forward && d >= depth) break; // this and all after are downstream
    if (!forward && d <= depth) continue;
    found = k;
    foundDepth = d;
    if (!forward) break;
  }
  if (found < 0) return false;
  const std::uint32_t element = s.crossings[std::size_t(found)];
  // The source sends light along the travel direction from its side facing that way.
  const double facingTravel = glm::dot(planes_[field_.elements.parent(element)].normal, forward ? g.w : -g.w);
  side = sideIndex(element, facingTravel >= 0.0 ? Front : Back);
  distance = std::abs(depth - foundDepth);
  return true;
}

ObjectGather::Incoming ObjectGather::incoming(const glm::dvec3& x, std::size_t direction, double obstruction,
                                              const std::optional<glm::dvec3>& surfaceNormal) const {
  const Sources found = sources(x, direction, obstruction, surfaceNormal);
  Incoming result;
  result.fartherWeight = found.fartherWeight;
  for (int k = 0; k < found.count; ++k) {
    const Source& source = found.source[std::size_t(k)];
    (source.nearer ? result.nearer : result.farther) += source.weight * indirect_[source.side];
  }
  return result;
}

ObjectGather::Sources ObjectGather::sources(const glm::dvec3& x, std::size_t direction, double obstruction,
                                            const std::optional<glm::dvec3>& surfaceNormal) const {
  const std::size_t pair = field_.directions.pairOf(direction);
  const bool forward = field_.directions.isForward(direction);
  const SubfieldGrid& g = (*field_.subfields)[pair].grid;
  // Bilinear over the four rays around x, as FieldGather::incoming; rays off
  // the grid, or behind the surface x lies on, are left out and the others'
  // weights renormalised.
  struct Ray {
    std::size_t cell;
    double weight;
    bool inFront;
  };
  std::array<Ray, 4> rays;
  int count = 0;
  bool anyInFront = false;
  for (const SubfieldGrid::RayAround& around : g.raysAround(x)) {
    const bool inFront = !surfaceNormal || glm::dot(*surfaceNormal, around.offset) >= 0.0;
    anyInFront = anyInFront || inFront;
    rays[std::size_t(count++)] = {around.ray, around.weight, inFront};
  }
  // At a grazing angle all four rays may pass behind the surface: then all count.
  double weightSum = 0.0;
  int used = 0;
  for (int k = 0; k < count; ++k)
    if (rays[std::size_t(k)].inFront || !anyInFront) {
      weightSum += rays[std::size_t(k)].weight;
      ++used;
    }
  Sources result;
  // Off the grid, x is outside the scene: only the background lies upstream.
  if (used == 0) {
    result.fartherWeight = 1.0;
    return result;
  }
  for (int k = 0; k < count; ++k) {
    const Ray& ray = rays[std::size_t(k)];
    if (!ray.inFront && anyInFront) continue;
    // Rays of zero bilinear weight count alike when they are all that is left.
    const double w = weightSum > 0.0 ? ray.weight / weightSum : 1.0 / used;
    std::uint32_t side = 0;
    double distance = 0.0;
    const bool seen = upstream(pair, ray.cell, x, forward, side, distance);
    const bool nearer = seen && distance < obstruction;
    if (seen) result.source[std::size_t(result.count++)] = {side, w, nearer};
    if (!nearer) result.fartherWeight += w;
  }
  return result;
}

ObjectGather::ObjectCover ObjectGather::cover(const DynamicObject& object, const glm::dvec3& x,
                                               std::size_t direction, int rays, double tnear) const {
  const glm::dvec3 source = -field_.directions.direction(direction); // from x towards where the light comes from
  const glm::dvec3 a = std::abs(source.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(a, source)), v = glm::cross(source, u);
  // The disk of the cell's solid angle: pi radius^2 = Omega (small angles).
  const double cellRadius = std::sqrt(field_.directions.solidAngle(direction) / std::numbers::pi);
  // Rays outside the cone of the object's bounding sphere cannot meet it.
  const glm::dvec3 toObject = object.centre() - x;
  const double distance = glm::length(toObject);
  const double coneCosine =
      distance > object.radius() ? std::sqrt(1.0 - object.radius() * object.radius() / (distance * distance)) : -1.0;
  ObjectCover result;
  result.rays = std::clamp(rays, 1, maxObjectRays);
  const std::vector<glm::dvec2>& spiral = spirals_[std::size_t(result.rays)];
  for (int j = 0; j < result.rays; ++j) {
    const glm::dvec3 d = glm::normalize(source + cellRadius * (spiral[std::size_t(j)].x * u + spiral[std::size_t(j)].y * v));
    if (glm::dot(d, toObject) < coneCosine * distance) continue;
    const auto hit = object.embree().intersect(x, d, tnear, std::numeric_limits<double>::infinity());
    if (!hit) continue;
    result.nearest = std::min(result.nearest, hit->t);
    const Side side = glm::dot(object.triangleNormal(hit->triangle), d) <= 0.0 ? Front : Back;
    result.hits[std::size_t(result.hitCount++)] = {hit->triangle, hit->u, hit->v, side};
  }
  return result;
}

} // namespace vlf
