#pragma once
// Gathering the static field's indirect light at a point with the dynamic
// object in the way. As FieldGather::incoming, the radiance arriving at x
// along a direction of the set is read off the four subfield rays around x,
// bilinearly; here each ray's static source also has its distance from x, so
// that an object met at distance t along the ray from x stands in front of
// the sources farther than t and behind the nearer ones.
//
// Only the light the field carries after the first bounce is gathered: the
// emitters' own emission is left out of their radiance, since the direct light
// is computed apart (object_lights), exactly, with the object's shadow.
//
// At a point on a surface, a neighbouring ray that passes x behind the
// surface has met the surface's plane upstream of x, or come from outside the
// scene: given the surface's normal, the gather keeps to the rays in front,
// which meet nothing of it upstream.
#include "object/dynamic_object.h"
#include "geometry/elements.h"
#include "field/light_field.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <array>
#include <limits>
#include <optional>
#include <vector>

namespace vlf {

class ObjectGather {
public:
  // Keeps references to both, which must outlive it.
  ObjectGather(const Scene& staticScene, const LightField& field);

  const DirectionSet& directions() const { return field_.directions; }

  // Indirect radiance travelling along direction `direction` to x, from the
  // rays whose static source is nearer than `obstruction` and from the others
  // (farther, or background), with the share of the bilinear weight the
  // latter have. Without the object the radiance is nearer + farther; with an
  // object of radiance L at distance `obstruction`, nearer + fartherWeight L.
  struct Incoming {
    glm::dvec3 nearer{0.0}, farther{0.0};
    double fartherWeight = 0.0;
  };
  // For a point on a surface, `surfaceNormal` (unit, towards the side
  // gathered) leaves out the rays that pass x behind the surface: near a
  // corner and at grazing angles those come from outside, or from nowhere.
  Incoming incoming(const glm::dvec3& x, std::size_t direction,
                    double obstruction = std::numeric_limits<double>::infinity(),
                    const std::optional<glm::dvec3>& surfaceNormal = std::nullopt) const;

  // What incoming() sums: the static element sides upstream of x, each with
  // its bilinear weight and whether it is nearer than the obstruction, so
  // that a caller can weigh other radiance than the field's by the same rays.
  struct Source {
    std::uint32_t side;
    double weight;
    bool nearer;
  };
  struct Sources {
    std::array<Source, 4> source;
    int count = 0;
    double fartherWeight = 0.0; // as Incoming's (sources beyond, and the background)
  };
  Sources sources(const glm::dvec3& x, std::size_t direction,
                  double obstruction = std::numeric_limits<double>::infinity(),
                  const std::optional<glm::dvec3>& surfaceNormal = std::nullopt) const;

  // The object seen along direction `direction` from x. A single ray would
  // see it or not and alias its outline over the few directions of the set,
  // so `rays` rays spread over the direction's cell (a disk of the cell's
  // solid angle about it, a Vogel spiral) measure the share of the cell the
  // object covers. Where it does, it hides the field's sources beyond it:
  // with in = incoming(x, direction, nearest), the radiance arriving is
  //   in.nearer + (1 - coverage) in.farther + coverage in.fartherWeight L_object,
  // L_object the object's radiance averaged over the hits.
  static constexpr int maxObjectRays = 16;
  struct ObjectHit {
    std::uint32_t triangle;
    double u, v;
    Side side; // of the object's surface, facing x
  };
  struct ObjectCover {
    int rays = 0, hitCount = 0;
    double nearest = std::numeric_limits<double>::infinity(); // distance of the nearest hit
    std::array<ObjectHit, maxObjectRays> hits;
    double coverage() const { return double(hitCount) / rays; }
  };
  // `tnear` keeps rays from x off the surface x lies on. rays in [1, maxObjectRays].
  ObjectCover cover(const DynamicObject& object, const glm::dvec3& x, std::size_t direction, int rays,
                    double tnear) const;

  // The field's indirect radiance leaving each element side: radiance minus
  // emission.
  const std::vector<glm::dvec3>& indirectRadiance() const { return indirect_; }

private:
  struct Plane {
    glm::dvec3 normal;
    double offset; // normal . p for every point p of the plane
  };
  // The static source upstream of x on ray `cell` of pair p: its element side
  // and distance from x; false for the background.
  bool upstream(std::size_t pair, std::size_t cell, const glm::dvec3& x, bool forward, std::uint32_t& side,
                double& distance) const;

  const Scene& scene_;
  const LightField& field_;
  std::vector<Plane> planes_; // per static triangle
  std::vector<glm::dvec3> indirect_;
  std::vector<std::vector<glm::dvec2>> spirals_; // spirals_[k]: the k ray offsets over the unit disk
};

} // namespace vlf
