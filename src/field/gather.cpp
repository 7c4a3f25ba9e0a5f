#include "field/gather.h"


#include <algorithm>
#include <cmath>

namespace vlf {

double crossingDepth(const Scene& scene, const ElementMesh& elements, const SubfieldGrid& grid, std::size_t cell,
                     std::uint32_t element, const glm::dvec3& n) {
  const std::uint32_t t = elements.parent(element);
  const int n_ = grid.resolution;
  const glm::dvec3 origin = grid.rayOrigin(int(cell % n_), int(cell / n_));
  const double facing = glm::dot(grid.w, n);
  if (facing == 0.0) return glm::dot(elements.centroid(scene, element) - origin, grid.w);
  return glm::dot(scene.vertex(t, 0) - origin, n) / facing;
}

FieldGather::FieldGather(const Scene& scene, const LightField& field)
    : scene_(scene), field_(field), normals_(triangleNormals(scene)) {}

bool FieldGather::upstream(std::size_t pair, std::size_t cell, const glm::dvec3& x, bool forward,
                           const Reading& reading, glm::dvec3& radiance) const {
  const Subfield& s = (*field_.subfields)[pair];
  const SubfieldGrid& g = s.grid;
  const glm::dvec3 toX = x - g.rayOrigin(int(cell % g.resolution), int(cell / g.resolution));
  // A ray parallel to the plane meets it nowhere; its weight, the cosine, is nil.
  const double facing = reading.plane ? glm::dot(g.w, *reading.plane) : 0.0;
  const double depth = facing != 0.0 ? glm::dot(toX, *reading.plane) / facing : glm::dot(toX, g.w);
  // Crossings are sorted along +w: travelling +w, the source is the last one
  // before x; travelling -w, the first one after it. A ray through a deep
  // scene crosses hundreds of surfaces, so the search halves.
  const auto first = s.crossings.begin() + s.rayStart[cell], last = s.crossings.begin() + s.rayStart[cell + 1];
  const auto depthOf = [&](std::uint32_t element) {
    return crossingDepth(scene_, field_.elements, g, cell, element, normals_[field_.elements.parent(element)]);
  };
  auto beyond = forward ? std::partition_point(first, last, [&](std::uint32_t e) { return depthOf(e) < depth; })
                        : std::partition_point(first, last, [&](std::uint32_t e) { return depthOf(e) <= depth; });
  // Where a ray crosses a cluster is known to its thickness over its
  // parent's plane: a cluster's crossing that close to x is x's own
  // surface (curving under that plane), not its source.
  const auto ownSurface = [&](std::uint32_t e) {
    if (!field_.elements.clustered(e)) return false;
    const double across = std::abs(glm::dot(normals_[field_.elements.parent(e)], g.w));
    return std::abs(depthOf(e) - depth) * across <= field_.elements.clusterThickness();
  };
  if (forward) {
    while (beyond != first && ownSurface(*(beyond - 1))) --beyond;
  } else {
    while (beyond != last && ownSurface(*beyond)) ++beyond;
  }
  if (forward ? beyond == first : beyond == last) return false;
  const std::uint32_t element = forward ? *(beyond - 1) : *beyond;
  const glm::dvec3 travel = forward ? g.w : -g.w;
  // The source sends light along `travel` from its side facing that way.
  const Side side = glm::dot(normals_[field_.elements.parent(element)], travel) >= 0.0 ? Front : Back;
  radiance = field_.radiance(element, side);
  if (!reading.withEmission) radiance -= sideEmission(scene_, field_.elements, sideIndex(element, side));
  return true;
}

glm::dvec3 FieldGather::incoming(const glm::dvec3& x, std::size_t direction) const { return incoming(x, direction, {}); }

glm::dvec3 FieldGather::incoming(const glm::dvec3& x, std::size_t direction, const Reading& reading) const {
  const std::size_t pair = field_.directions.pairOf(direction);
  const bool forward = field_.directions.isForward(direction);
  const SubfieldGrid& g = (*field_.subfields)[pair].grid;
  // Bilinear over the four rays around x; a ray that sees nothing upstream
  // contributes the black background.
  glm::dvec3 sum(0.0);
  double weightSum = 0.0;
  for (const SubfieldGrid::RayAround& ray : g.raysAround(x)) {
    glm::dvec3 L(0.0);
    upstream(pair, ray.ray, x, forward, reading, L);
    sum += ray.weight * L;
    weightSum += ray.weight;
  }
  return weightSum > 0.0 ? sum / weightSum : glm::dvec3(0.0);
}

glm::dvec3 FieldGather::irradiance(const glm::dvec3& x, const glm::dvec3& n, int stride) const {
  return hemisphereIrradiance(field_.directions, n, stride, [&](std::size_t i) { return incoming(x, i); });
}

std::vector<glm::dvec3> FieldGather::patchIncoming(const glm::dvec3& x, const glm::dvec3& n, double above,
                                                   double below, bool withEmission) const {
  const Reading reading{&n, withEmission};
  const glm::dvec3 front = x + above * n, back = x - below * n;
  std::vector<glm::dvec3> result(field_.directions.size());
  for (std::size_t i = 0; i < result.size(); ++i)
    result[i] = incoming(glm::dot(field_.directions.direction(i), n) <= 0.0 ? front : back, i, reading);
  return result;
}

std::vector<glm::dvec3> FieldGather::incomingAll(const glm::dvec3& x) const {
  std::vector<glm::dvec3> result(field_.directions.size());
  for (std::size_t i = 0; i < result.size(); ++i) result[i] = incoming(x, i);
  return result;
}

} // namespace vlf
