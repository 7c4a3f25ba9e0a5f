#pragma once
// Shading of surface points from a built light field: the radiance a point
// sends towards the eye. Lambertian on both sides; emission from the front
// (counter-clockwise) side only.
#include "render/light_sampler.h"
#include "render/sampling.h"
#include "geometry/embree_scene.h"
#include "field/light_field.h"
#include "geometry/scene.h"
#include "util/progress.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vlf {

// How the radiance of a surface point is read from the field.
enum class FieldMode {
  Elements, // element radiance, interpolated smoothly across elements
  Lookup,   // the original VLF lookup: the subfield rays nearest the eye direction
  Hybrid,   // Le + rho / pi (exact direct irradiance + the field's smooth indirect irradiance)
};

struct ShadingSettings {
  FieldMode mode = FieldMode::Hybrid;
  int lightSamples = 4; // shadow rays per shading point (Hybrid)
};

// A point on triangle `triangle` of the rendered scene.
struct SurfacePoint {
  std::uint32_t triangle;
  double u, v;         // barycentric: position = (1-u-v) p0 + u p1 + v p2
  glm::dvec3 position; // in double, from the barycentrics
};

// What the renderer asks of a scene's surfaces. The static scene is shaded by
// FieldShading; a dynamic object can wrap it, adding its own triangles (after
// the static ones) to the rendered geometry and to `occluders`, so that it
// casts shadows on the static surfaces' direct light.
class SurfaceShader {
public:
  virtual ~SurfaceShader() = default;
  // Radiance leaving `point` towards the eye (toEye: unit, from the point).
  // `occluders` is the geometry that casts shadows; `random` is the state of
  // this image sample: its stream, its shadow-ray pattern, and (for a shader
  // that reportsVisibility) what its shadow rays saw.
  virtual glm::dvec3 radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                              const ShadingSettings& settings, SampleRandom& random) const = 0;
  // Whether radiance() sets random.visibility and takes its shadow rays from
  // random.light(): the renderer then spends rays where shadows' edges are.
  virtual bool reportsVisibility() const { return false; }
};

class FieldShading : public SurfaceShader {
public:
  using Mode = FieldMode;

  // Keeps references to both, which must outlive it. Precomputes the smooth
  // per-vertex values, O(elements), with progress unless quiet. InputError
  // if the field was built for another scene.
  FieldShading(const Scene& scene, const LightField& field, bool quiet = true);

  glm::dvec3 radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                      const ShadingSettings& settings, SampleRandom& random) const override;
  bool reportsVisibility() const override { return true; }

  // The parts the modes are made of, for shaders that build on this one.
  // Element radiance of `side`, interpolated across elements: each lattice
  // vertex holds the area-weighted mean of the elements around it, over every
  // triangle of the same material and normal whose lattice vertex coincides
  // with it (so the two halves of a quad show no seam); within an element,
  // barycentric interpolation of its corners. A cluster's triangles are
  // pieces of their own, so each is shaded from its corners' values (its
  // cluster's inside the cluster, a mean with the neighbours' at its edge). Where neighbouring triangles
  // are cut differently (lattice T-junctions) it is continuous within each
  // triangle only.
  glm::dvec3 smoothRadiance(const SurfacePoint& point, Side side) const;
  // The field's irradiance minus its direct part on `side`, interpolated alike.
  glm::dvec3 smoothIndirectIrradiance(const SurfacePoint& point, Side side) const;
  // The original lookup: over the four directions interpolating toEye and,
  // bilinearly, the four rays of each around the point, the radiance towards
  // the eye of the crossing nearest the point's depth (within 1.5 ray
  // spacings; rays without one are left out and the weights renormalised).
  // The point's own element where no ray has one.
  glm::dvec3 lookupRadiance(const SurfacePoint& point, const glm::dvec3& toEye) const;

  // Any per-side quantity of the elements (2 per element, e.g. a dynamic
  // object's changes), averaged onto the welded lattice vertices the way
  // smoothRadiance's are, then interpolated at a point: continuous across
  // elements, with no element blocks.
  struct VertexField {
    std::vector<std::array<glm::vec3, 2>> values; // per welded vertex, per side
    // Per part of a cell that contacts cut or touch, per side: what makes
    // the interpolation's mean over the part its own value (the part next to
    // a wall is darker than the cell's corners say).
    std::vector<std::array<glm::vec3, 2>> partOffsets;
  };
  VertexField smoothed(const std::vector<glm::dvec3>& perSide) const;
  glm::dvec3 interpolate(const VertexField& field, const SurfacePoint& point, Side side) const;

private:
  struct Interpolation {
    std::uint32_t element;
    std::array<double, 3> weights; // of the element's corners, as in latticeCorners
  };
  Interpolation interpolation(const SurfacePoint& point) const;
  struct Term {
    std::uint32_t element;
    double weight;
  };
  // `progress` counts three passes over the elements: welding their
  // vertices, the reconstruction terms, and smoothing the solution.
  void computeVertexValues(Progress& progress);
  // Gives the elements on each side of a contact their own copy of the
  // vertices they share; returns the new vertex count.
  std::size_t splitVerticesAtContacts(std::size_t vertexCount);
  void reconstructionTerms(std::size_t vertexCount, Progress& progress);
  // The pieces around each vertex, each piece's centroid and area, and each
  // vertex's position.
  struct VertexRings {
    std::vector<std::uint32_t> start, ring; // per vertex, into ring; one more at the end
    std::vector<glm::dvec3> centroid, position;
    std::vector<double> area;
    std::span<const std::uint32_t> around(std::uint32_t v) const {
      return {ring.data() + start[v], ring.data() + start[v + 1]};
    }
  };
  VertexRings vertexRings(std::size_t vertexCount) const;
  // Vertex v's terms before those of one element are summed, in element
  // order; `wide` is scratch space.
  void vertexTerms(std::uint32_t v, const VertexRings& rings, std::vector<Term>& terms,
                   std::vector<std::uint32_t>& wide) const;
  // Appends the terms that move a vertex's ring mean by `offset` along the
  // gradient that `pieces` fit.
  void addGradientTerms(std::span<const std::uint32_t> pieces, const VertexRings& rings, const glm::dvec3& offset,
                        std::vector<Term>& terms) const;
  // The shaded pieces: piece e is element e in its parent triangle; after
  // the elements come the further triangles of each cluster.
  void numberPieces();
  std::size_t pieceCount() const { return field_.elements.size() + extraElement_.size(); }
  std::uint32_t pieceElement(std::uint32_t piece) const {
    return piece < field_.elements.size() ? piece : extraElement_[piece - field_.elements.size()];
  }
  std::uint32_t pieceTriangle(std::uint32_t piece) const {
    return piece < field_.elements.size() ? field_.elements.parent(piece)
                                          : extraTriangle_[piece - field_.elements.size()];
  }
  std::uint32_t pieceAt(std::uint32_t triangle, std::uint32_t element) const;
  glm::dvec3 pieceCentroid(std::uint32_t piece) const;
  // Weights of the element's lattice corners at (u, v).
  std::array<double, 3> cellWeights(std::uint32_t element, const glm::dvec2& uv) const;

  const Scene& scene_;
  const LightField& field_;
  LightSampler light_;
  std::vector<glm::dvec3> normals_; // per triangle, unit, front side
  std::vector<std::uint32_t> extraElement_, extraTriangle_; // per piece after the elements
  std::vector<std::uint32_t> extraPieceOf_;                 // per triangle: its piece after the elements, or none
  std::vector<std::array<std::uint32_t, 3>> pieceVertices_; // welded vertex of each corner
  // Each vertex's value as a weighted sum of element values: the
  // area-weighted mean of the elements around it, moved along the gradient
  // that the elements around those fit (see reconstructionTerms).
  std::vector<std::uint32_t> termStart_; // per vertex, into terms_; one more at the end
  std::vector<Term> terms_;
  // The parts of cells that contacts cut or touch, with their centroid's weights.
  struct PartCentroid {
    std::uint32_t element;
    std::array<double, 3> weights;
  };
  std::vector<PartCentroid> partCentroids_;
  std::vector<std::uint32_t> partOf_; // per element: index into partCentroids_, or none
  VertexField radiance_, indirectIrradiance_; // the solution's, smoothed
};

} // namespace vlf
