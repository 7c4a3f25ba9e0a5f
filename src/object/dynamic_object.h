#pragma once
// The dynamic object (Wither 2005): a triangle mesh that moves through the
// static scene's light field without the field being rebuilt. It receives
// light from the field (object_shading), and takes light from and gives light
// to the static surfaces (object_shadows).
//
// Its light is kept at shading samples: the vertices of a barycentric lattice
// on each triangle (ElementMesh's, so a ray hit maps to its lattice cell in
// constant time), welded across triangles where the surface is smooth, so
// shading is continuous over a curved mesh and still flat on a cube's faces.
#include "geometry/elements.h"
#include "geometry/embree_scene.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vlf {

// Where the object is: scale, then rotation (degrees about x, then y, then z),
// then translation. A uniform positive scale keeps the mesh's shape and
// winding, so the shading samples only move with it.
struct ObjectTransform {
  double scale = 1.0;
  glm::dvec3 rotationDegrees{0.0};
  glm::dvec3 translation{0.0};

  glm::dmat4 matrix() const;   // T * Rz * Ry * Rx * S
  glm::dmat3 rotation() const; // Rz * Ry * Rx
  // InputError naming --object-scale, --object-rotate or --object-translate.
  void validate() const;
};

class DynamicObject {
public:
  // `name` says where the mesh came from, for messages. `colour` replaces the
  // reflectance of every material. `sampleSpacing` is the shading lattice's
  // spacing as a fraction of the object's bounding radius (so it does not
  // change when the object is scaled). InputError if the mesh is empty, or
  // for a bad transform, colour or spacing. An emitting object's light is
  // carried only by the field mode (object/placement.h).
  DynamicObject(Scene mesh, const std::string& name, const ObjectTransform& transform = {},
                std::optional<glm::dvec3> colour = std::nullopt, double sampleSpacing = 0.25);

  // Places the object anew: world mesh, shading samples and Embree scene.
  void moveTo(const ObjectTransform& transform);

  const std::string& name() const { return name_; }
  const ObjectTransform& transform() const { return transform_; }
  const Scene& mesh() const { return world_; } // in world space
  const glm::dvec3& triangleNormal(std::uint32_t triangle) const { return triangleNormals_[triangle]; } // world, unit
  const EmbreeScene& embree() const { return *embree_; }
  glm::dvec3 centre() const { return centre_; } // bounding sphere, world space
  double radius() const { return radius_; }
  // A closed, consistently wound mesh shows only its front (outer) sides;
  // an open one (a sheet, two facing quads) shows both.
  bool closed() const { return closed_; }
  bool emits() const { return emits_; }
  int sides() const { return closed_ ? 1 : 2; }
  // Closed, and no vertex in front of any face's plane: then no ray that
  // leaves the surface above its tangent plane meets the object again, and
  // self-occlusion need not be traced. Not tested (taken as false) above
  // convexityTestLimit triangle-vertex pairs.
  bool convex() const { return convex_; }
  static constexpr double convexityTestLimit = 1e8;

  // Shading samples; values of sample s on side k are stored at 2 s + k.
  std::size_t sampleCount() const { return samples_.size(); }
  const glm::dvec3& samplePosition(std::size_t s) const { return samples_[s].position; }
  // Unit, world space, of the front side: the area-weighted normal of the
  // welded triangles.
  const glm::dvec3& sampleNormal(std::size_t s) const { return samples_[s].normal; }
  const glm::dvec3& sampleReflectance(std::size_t s) const { return samples_[s].reflectance; }
  // The share of the surface a sample stands for (a third of each lattice
  // cell around it), world units: sum over samples = the mesh's area.
  double sampleArea(std::size_t s) const { return samples_[s].localArea * transform_.scale * transform_.scale; }

  // The samples at the corners of the lattice cell holding (u, v) of
  // `triangle`, with barycentric weights summing to 1.
  struct Interpolation {
    std::array<std::uint32_t, 3> sample;
    std::array<double, 3> weight;
  };
  Interpolation interpolation(std::uint32_t triangle, double u, double v) const;

  // The lattice cells: the object's elements in the field's transport
  // (object/cut_rays.h), in world space over mesh(); cell areas in world units.
  const ElementMesh& cells() const { return lattice_; }
  double cellArea(std::size_t cell) const { return lattice_.area(cell) * transform_.scale * transform_.scale; }
  // The samples at a cell's three lattice corners.
  std::array<std::uint32_t, 3> cellSamples(std::size_t cell) const;

private:
  struct Sample {
    glm::dvec3 localPosition, localNormal, position, normal, reflectance;
    double localArea;
  };
  void buildSamples(double sampleSpacing);

  std::string name_;
  Scene local_, world_;
  std::vector<glm::dvec3> localTriangleNormals_, triangleNormals_;
  ObjectTransform transform_;
  std::unique_ptr<EmbreeScene> embree_;
  glm::dvec3 localCentre_{0.0}, centre_{0.0};
  double localRadius_ = 0.0, radius_ = 0.0;
  bool closed_ = false, convex_ = false, emits_ = false;
  ElementMesh lattice_;
  std::vector<std::uint64_t> firstLatticeVertex_; // per triangle, into latticeSample_
  std::vector<std::uint32_t> latticeSample_;      // lattice vertex -> sample
  std::vector<Sample> samples_;
};

// The static scene with the object's world mesh appended (its triangles after
// the static ones, static triangle t stays t): what the renderer traces.
Scene placeObject(const Scene& staticScene, const DynamicObject& object);

} // namespace vlf
