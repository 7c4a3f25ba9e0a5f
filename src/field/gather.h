#pragma once
// Gathering from the field at a free point: the radiance arriving there from
// each direction, read off the subfield rays nearest the point, and the
// irradiance it adds up to (vlf-method.md, "Diffuse transport along rays").
#include "field/light_field.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <numbers>
#include <vector>

namespace vlf {

class FieldGather {
public:
  FieldGather(const Scene& scene, const LightField& field);

  // Radiance arriving at x travelling along direction `direction` of the set
  // (so coming from -direction(i)): the outgoing radiance of the nearest static
  // crossing upstream of x on the subfield ray through x, bilinearly weighted
  // over the four rays around x. Zero when nothing is upstream (background).
  glm::dvec3 incoming(const glm::dvec3& x, std::size_t direction) const;

  // Irradiance at x on the side with unit normal n, over the directions of that
  // hemisphere: E = pi * sum L_i cos_i Omega_i / sum cos_i Omega_i, which is exact
  // for a uniform environment. `stride` 2 samples every other direction.
  glm::dvec3 irradiance(const glm::dvec3& x, const glm::dvec3& n, int stride = 1) const;

  // Radiance arriving from every direction at a small patch of surface
  // around x, of mean unit normal n, that reaches `above` beyond x along n
  // and `below` beyond it along -n. Light arriving on n's side is read from
  // what lies beyond the plane through x + above n (each ray around x takes as
  // its source the last crossing before it meets that plane), light arriving
  // on the other side from beyond x - below n: so no ray beside x takes the
  // patch, or the surface it lies on, for its source. Without emission: only
  // what the sources reflect.
  std::vector<glm::dvec3> patchIncoming(const glm::dvec3& x, const glm::dvec3& n, double above, double below,
                                        bool withEmission) const;

  // Incoming radiance from every direction, for the probe view.
  std::vector<glm::dvec3> incomingAll(const glm::dvec3& x) const;

private:
  // How a gather reads its sources: where upstream ends on each ray (at x's
  // depth, or where the ray meets the plane through x normal to `plane`), and
  // whether the sources' emission counts.
  struct Reading {
    const glm::dvec3* plane = nullptr;
    bool withEmission = true;
  };
  // Radiance arriving at x along +w (forward) or -w on ray `cell` of pair p;
  // nothing when the ray has no crossing upstream of x. A cluster's crossing
  // within the clusters' thickness of x is x's own surface, not upstream.
  bool upstream(std::size_t pair, std::size_t cell, const glm::dvec3& x, bool forward, const Reading& reading,
                glm::dvec3& radiance) const;
  glm::dvec3 incoming(const glm::dvec3& x, std::size_t direction, const Reading& reading) const;

  const Scene& scene_;
  const LightField& field_;
  std::vector<glm::dvec3> normals_; // per triangle
};

// Irradiance on the side of unit normal n from `incoming(i)`, the radiance
// travelling along direction i: E = pi * sum L_i cos_i Omega_i / sum cos_i
// Omega_i over that hemisphere's directions, exact for a uniform environment.
// `stride` 2 takes every other direction.
template <class Incoming>
glm::dvec3 hemisphereIrradiance(const DirectionSet& directions, const glm::dvec3& n, int stride, Incoming&& incoming) {
  glm::dvec3 weighted(0.0);
  double cosines = 0.0;
  for (std::size_t i = 0; i < directions.size(); i += std::size_t(std::max(1, stride))) {
    // Light travelling along d_i arrives from -d_i.
    const double c = -glm::dot(directions.direction(i), n);
    if (c <= 0.0) continue;
    weighted += c * directions.solidAngle(i) * incoming(i);
    cosines += c * directions.solidAngle(i);
  }
  return cosines > 0.0 ? std::numbers::pi * weighted / cosines : glm::dvec3(0.0);
}

// Depth along +w, from the subfield's window plane, at which ray `cell` of
// grid meets the plane of the element's parent triangle, whose unit normal
// (Scene::normal, kept by the caller: a gather asks for it several times a
// ray, and it was a fifth of a build) is `normal`.
double crossingDepth(const Scene& scene, const ElementMesh& elements, const SubfieldGrid& grid, std::size_t cell,
                     std::uint32_t element, const glm::dvec3& normal);

} // namespace vlf
