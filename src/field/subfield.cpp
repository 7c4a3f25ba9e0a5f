#include "field/subfield.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vlf {

SubfieldGrid::SubfieldGrid(const glm::dvec3& direction, const glm::dvec3& centre_, double radius_, int resolution_)
    : w(glm::normalize(direction)), centre(centre_), radius(radius_), resolution(resolution_) {
  // Any orthonormal frame will do; take the axis least aligned with w.
  const glm::dvec3 a = std::abs(w.x) < 0.6 ? glm::dvec3(1, 0, 0) : (std::abs(w.y) < 0.6 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  u = glm::normalize(glm::cross(a, w));
  v = glm::cross(w, u);
}

glm::dvec3 SubfieldGrid::rayOrigin(int i, int j) const {
  const double d = spacing();
  return centre + ((i + 0.5) * d - radius) * u + ((j + 0.5) * d - radius) * v - radius * w;
}

glm::dvec2 SubfieldGrid::cellPosition(const glm::dvec3& point) const {
  const glm::dvec3 p = point - centre;
  return (glm::dvec2(glm::dot(p, u), glm::dot(p, v)) + radius) / spacing();
}

SubfieldGrid::RaysAround SubfieldGrid::raysAround(const glm::dvec3& point) const {
  const glm::dvec2 cell = cellPosition(point) - 0.5;
  const int i0 = int(std::floor(cell.x)), j0 = int(std::floor(cell.y));
  const double fx = cell.x - i0, fy = cell.y - j0;
  RaysAround around;
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= resolution || j >= resolution) continue;
      around.rays[std::size_t(around.count++)] = {std::size_t(j) * resolution + i,
                                                   (di ? fx : 1.0 - fx) * (dj ? fy : 1.0 - fy),
                                                   ((i - cell.x) * u + (j - cell.y) * v) * spacing()};
    }
  return around;
}

namespace {

constexpr int tileWidth = 4, tileHeight = 2; // one 8-ray packet
constexpr int maskTile = 8;                  // footprint mask granularity, in cells

// Cells whose tile is touched by some triangle's projected bounding box; the
// rest see no geometry and are skipped.
std::vector<bool> footprintMask(const Scene& scene, const SubfieldGrid& grid, int tilesPerSide) {
  std::vector<bool> mask(std::size_t(tilesPerSide) * tilesPerSide, false);
  const double tileSize = maskTile * grid.spacing();
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    glm::dvec2 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 p = scene.vertex(t, c) - grid.centre;
      const glm::dvec2 q(glm::dot(p, grid.u) + grid.radius, glm::dot(p, grid.v) + grid.radius);
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    // Half a cell of slack: rays are at cell centres, float hits at the edges.
    const int i0 = std::max(0, int(std::floor((lo.x - grid.spacing()) / tileSize)));
    const int j0 = std::max(0, int(std::floor((lo.y - grid.spacing()) / tileSize)));
    const int i1 = std::min(tilesPerSide - 1, int(std::floor((hi.x + grid.spacing()) / tileSize)));
    const int j1 = std::min(tilesPerSide - 1, int(std::floor((hi.y + grid.spacing()) / tileSize)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) mask[std::size_t(j) * tilesPerSide + i] = true;
  }
  return mask;
}

} // namespace

Subfield traceSubfield(const EmbreeScene& embree, const Scene& scene, const ElementMesh& elements,
                       const SubfieldGrid& grid) {
  Subfield field;
  field.grid = grid;
  const int n = grid.resolution;
  const int tilesPerSide = (n + maskTile - 1) / maskTile;
  const std::vector<bool> mask = footprintMask(scene, grid, tilesPerSide);

  // Per ray, the crossings found so far; gathered into CSR at the end.
  std::vector<std::uint32_t> count(grid.cellCount(), 0);
  std::vector<std::uint32_t> hits;
  std::vector<std::uint32_t> hitRay;
  hits.reserve(grid.cellCount());
  hitRay.reserve(grid.cellCount());

  // Step past a crossing (rayOffset of the scene's radius). Shared edges are
  // then counted once, and surfaces closer than this merge.
  const float step = float(rayOffset);
  const float tEnd = float(2.0 * grid.radius / embree.scale()) * 1.0001f;

  RTCIntersectContext context;
  alignas(32) RTCRayHit8 packet;
  alignas(32) int valid[8];
  int cellOf[8];

  for (int tj = 0; tj < n; tj += tileHeight) {
    for (int ti = 0; ti < n; ti += tileWidth) {
      if (!mask[std::size_t(tj / maskTile) * tilesPerSide + ti / maskTile]) {
        for (int dj = 0; dj < tileHeight; ++dj)
          for (int di = 0; di < tileWidth; ++di)
            if (ti + di < n && tj + dj < n) ++field.skippedCells;
        continue;
      }
      int active = 0;
      for (int k = 0; k < 8; ++k) {
        const int i = ti + k % tileWidth, j = tj + k / tileWidth;
        valid[k] = (i < n && j < n) ? -1 : 0;
        cellOf[k] = j * n + i;
        if (!valid[k]) continue;
        ++active;
        embree.startRay(packet.ray, k, grid.rayOrigin(i, j), grid.w);
      }
      field.tracedRays += active;
      while (active > 0) {
        for (int k = 0; k < 8; ++k) {
          packet.ray.tfar[k] = tEnd;
          packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect8(valid, embree.handle(), &context, &packet);
        active = 0;
        for (int k = 0; k < 8; ++k) {
          if (!valid[k]) continue;
          if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
            valid[k] = 0;
            continue;
          }
          const std::uint32_t triangle = packet.hit.primID[k];
          hits.push_back(elements.elementAt(triangle, packet.hit.u[k], packet.hit.v[k]));
          hitRay.push_back(std::uint32_t(cellOf[k]));
          ++count[cellOf[k]];
          packet.ray.tnear[k] = packet.ray.tfar[k] + step;
          ++active;
        }
      }
    }
  }

  // Hits arrive per ray in depth order, rays interleaved by packet: a stable
  // counting sort by ray keeps the depth order.
  field.rayStart.assign(grid.cellCount() + 1, 0);
  for (std::size_t c = 0; c < grid.cellCount(); ++c) field.rayStart[c + 1] = field.rayStart[c] + count[c];
  field.crossings.resize(hits.size());
  std::vector<std::uint32_t> cursor(field.rayStart.begin(), field.rayStart.end() - 1);
  for (std::size_t h = 0; h < hits.size(); ++h) field.crossings[cursor[hitRay[h]]++] = hits[h];
  return field;
}

} // namespace vlf
