#pragma once
// Surface elements: each triangle is cut into m x m congruent sub-triangles on
// a barycentric lattice, so that a hit (triangle, u, v) maps to its element in
// constant time. Lattice cells that a contact line crosses (geometry/contacts:
// a wall standing on a floor, an emitter just below the ceiling) are cut
// along it into one element per side, so that no element averages light
// from both sides of a contact. Neighbouring triangles smaller than an
// element, of one smooth surface (a finely tessellated sphere), are grouped
// into one element of about an element's area, so that the element count
// follows the surface area rather than the tessellation. The diffuse
// radiance of each element side is the solution.
#include "geometry/scene.h"
#include "util/progress.h"

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace vlf {

struct Contact;

enum Side : std::uint32_t { Front = 0, Back = 1 };
// Element sides are numbered 2 * element + side.
inline std::uint32_t sideIndex(std::uint32_t element, Side side) { return 2 * element + side; }

// What the mesh is for. A field's elements are cut along contact lines and
// group small triangles; a dynamic object's sample lattice is the bare
// lattice, one cell per sub-triangle.
enum class ElementUse { Field, Lattice };

// The line through a contact, perpendicular to its triangle: a point p is on
// its positive side when dot(normal, p) > offset.
struct ContactPlane {
  glm::dvec3 normal;
  double offset;
  double side(const glm::dvec3& p) const { return glm::dot(normal, p) - offset; }
};

// An element's outline in its triangle's barycentric coordinates: the lattice
// cell, or the part of it on one side of each line cutting it.
struct ElementOutline {
  static constexpr int capacity = 8;
  std::array<glm::dvec2, capacity> points;
  int count = 0;
};

// A point of an element's direct-light quadrature, the unit front normal of
// the triangle it lies on, and its share of the area.
struct QuadraturePoint {
  glm::dvec3 position, normal;
  double weight;
};

// The area an element of size elementSize aims at: an equilateral triangle
// of that side.
inline double elementArea(double elementSize) { return std::sqrt(3.0) / 4.0 * elementSize * elementSize; }

class ElementMesh {
public:
  // At most this many contact lines cut one lattice cell (the longest kept).
  static constexpr int maxCuts = 3;

  ElementMesh() = default;
  // Subdivides every triangle so that its elements have about the area of an
  // equilateral triangle of side elementSize (by area rather than edge length,
  // so slivers are not cut into thousands of slivers). For a field, then
  // cuts the cells along contacts found within elementSize / 8 of each
  // triangle and groups the triangles left whole and uncut into clusters:
  // grown edge to edge from the lowest-numbered triangle not yet taken, in
  // rings, over triangles of its material whose normals are within 3
  // degrees of its own and whose corners are within elementSize / 64 of its
  // plane, up to an element's area and an element size away. `progress`,
  // if given, advances progressTotal(scene) times: once per triangle searched
  // for contacts, once per triangle grouped.
  ElementMesh(const Scene& scene, double elementSize, ElementUse use = ElementUse::Field, Progress* progress = nullptr);
  static std::size_t progressTotal(const Scene& scene) { return 2 * scene.triangleCount(); }

  std::size_t size() const { return parent_.size(); }
  double elementSize() const { return elementSize_; }
  std::uint32_t subdivision(std::size_t triangle) const { return subdivision_[triangle]; }
  std::uint32_t firstElement(std::size_t triangle) const { return firstElement_[triangle]; }
  // The triangle whose material, normal and plane stand for the element:
  // its own, or a cluster's first (the one it was grown from).
  std::uint32_t parent(std::size_t element) const { return parent_[element]; }
  double area(std::size_t element) const { return area_[element]; }
  // The triangles an element covers: its parent, or a cluster's members in
  // the order they joined (the parent first).
  std::span<const std::uint32_t> triangles(std::size_t element) const;
  // Whether the element is a cluster of whole triangles (more than one).
  bool clustered(std::size_t element) const { return !clusterOf_.empty() && clusterOf_[element] != none; }
  std::size_t clusters() const { return clusterStart_.empty() ? 0 : clusterStart_.size() - 1; }
  // The area of the element within one of its triangles: a cluster's
  // triangle's own, the element's otherwise.
  double areaIn(const Scene& scene, std::size_t element, std::size_t triangle) const {
    return clustered(element) ? scene.area(triangle) : area_[element];
  }
  std::size_t clusteredTriangles() const { return clusterTriangles_.size(); }
  // How far a cluster's triangles reach off its parent's plane, at most
  // (element size / 64): where a ray crosses a cluster is known to this.
  double clusterThickness() const { return clusterThickness_; }
  // Triangles that needed no subdivision (one element each).
  std::size_t unsubdividedTriangles() const { return unsubdivided_; }
  // Lattice cells cut along contacts, and the elements they became.
  std::size_t cutCells() const { return cuts_.size(); }
  std::size_t latticeCells() const { return latticeCells_; }

  // The element containing barycentric position (u, v) of a triangle.
  std::uint32_t elementAt(std::size_t triangle, double u, double v) const;
  // The lattice cell an element lies in: itself, unless it is one part of a
  // cut cell (elements from latticeCells() on are such parts).
  std::uint32_t cell(std::size_t element) const;
  // Barycentric corners (u, v) of the element's lattice cell within its
  // triangle (within each of a cluster's triangles: the whole triangle).
  std::array<glm::dvec2, 3> latticeCorners(std::size_t element) const;
  ElementOutline outline(std::size_t element) const;
  // The outline's corners in space, counter-clockwise like the triangle; a
  // cluster's are the corners of each of its triangles in turn.
  std::vector<glm::dvec3> corners(const Scene& scene, std::size_t element) const;
  glm::dvec2 centroidUV(std::size_t element) const; // of the outline's area, barycentric
  // Of the area: a cluster's is the area-weighted mean of its triangles'
  // centroids, a little off a curved surface.
  glm::dvec3 centroid(const Scene& scene, std::size_t element) const;
  // Four points that split the element into pieces of known area: the
  // centroids of a triangle's midpoint subdivision's corner triangles and its
  // own centroid (a quarter each); a cut polygon's fan, each fan triangle cut
  // in two through its longest edge, weighted by area; for a cluster, the
  // centroid of the triangle at the middle of each quarter of its area (in
  // joining order, so a quarter is a patch of neighbours), on the surface.
  std::array<QuadraturePoint, 4> quadrature(const Scene& scene, std::size_t element) const;
  // The contact planes that cut or touch a lattice cell (empty for most).
  std::vector<ContactPlane> contactsOf(std::size_t cell) const;

private:
  // A cut cell: its lines (a + b u + c v > 0 is the positive side), the
  // element of each sign pattern (bit i set: positive of line i), and the
  // lines' planes for the renderer.
  struct Cut {
    int lineCount = 0;
    std::array<glm::dvec3, maxCuts> lines;
    std::array<ContactPlane, maxCuts> planes;
    std::array<std::uint32_t, 1 << maxCuts> elementOf;
  };
  void cutAlongContacts(const Scene& scene, Progress* progress);
  // Groups the triangles left whole and uncut (see the constructor), then
  // renumbers the elements without the cells that joined a cluster.
  void clusterSmallTriangles(const Scene& scene, Progress* progress);
  // Cluster members' triangle lists, grown edge to edge, and the largest
  // height of a member's corner over its cluster's plane.
  std::vector<std::vector<std::uint32_t>> growClusters(const Scene& scene, Progress* progress, double& thickness) const;
  void renumberClusters(const Scene& scene, const std::vector<std::vector<std::uint32_t>>& groups);
  // The lines of the first contacts (up to maxCuts, collinear ones once).
  Cut linesThrough(const Scene& scene, std::uint32_t cell, const std::vector<const Contact*>& longestFirst) const;
  // The cell's parts: new elements for all but the first, their areas and outlines.
  void addParts(std::uint32_t cell, Cut& cut);
  std::uint32_t signature(const Cut& cut, double u, double v) const;

  double elementSize_ = 0.0;
  std::vector<std::uint32_t> subdivision_, firstElement_, parent_;
  std::vector<double> area_;
  std::size_t unsubdivided_ = 0, latticeCells_ = 0;
  std::vector<std::uint32_t> cutOf_;       // per lattice cell: index into cuts_, or none
  std::vector<Cut> cuts_;
  std::vector<std::uint32_t> partCell_;    // per element from latticeCells_ on: its cell
  std::vector<std::uint32_t> outlineOf_;   // per element: index into outlines_, or none (whole cell)
  std::vector<ElementOutline> outlines_;
  static constexpr std::uint32_t none = 0xffffffffu;
  std::vector<std::uint32_t> clusterOf_;   // per element: index of its cluster, or none (empty: no cluster)
  std::vector<std::uint32_t> clusterStart_, clusterTriangles_; // per cluster, into clusterTriangles_; one more at the end
  double clusterThickness_ = 0.0;
};

} // namespace vlf
