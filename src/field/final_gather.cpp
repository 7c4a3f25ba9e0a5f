#include "field/final_gather.h"

#include "field/gather.h"
#include "geometry/embree_scene.h"
#include "util/progress.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace vlf {

namespace {
// Elements of one smooth surface within a patch turn by less than this; the
// shared reading's planes then sit within a few degrees of each element's.
const double sameSurfaceCosine = std::cos(25.0 * std::numbers::pi / 180.0);

// A patch's first element: what the others must agree with to join it.
struct Seed {
  glm::dvec3 point, normal;
};

constexpr std::uint32_t none = UINT32_MAX;

// No ray crosses it, or few do and it is smaller than a quarter of a
// patch's cell.
bool gathered(const ElementMesh& elements, std::span<const std::uint32_t> crossings, std::size_t e,
              double cellSize) {
  return crossings[e] == 0 || (crossings[e] < finalGatherBelow && elements.area(e) < cellSize * cellSize / 4);
}

// Each gathered element's patch, in element order so that the patches do not
// depend on the thread count; `none` for the others.
std::vector<std::uint32_t> assignPatches(const Scene& scene, const ElementMesh& elements,
                                         std::span<const std::uint32_t> crossings,
                                         const std::vector<glm::dvec3>& centroids, double cellSize,
                                         std::size_t& patchCount) {
  const glm::dvec3 lower = scene.bounds().lower;
  // 21 bits a coordinate: a cell is half a ray spacing, and a subfield has at
  // most a few thousand rays a side.
  const auto cellOf = [&](const glm::dvec3& p) {
    const glm::uvec3 c = glm::uvec3(glm::clamp(glm::floor((p - lower) / cellSize), 0.0, double((1 << 21) - 1)));
    return std::uint64_t(c.x) | std::uint64_t(c.y) << 21 | std::uint64_t(c.z) << 42;
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> patchesInCell;
  std::vector<Seed> seeds;
  std::vector<std::uint32_t> patchOf(elements.size(), none);
  for (std::uint32_t e = 0; e < elements.size(); ++e) {
    if (!gathered(elements, crossings, e, cellSize)) continue;
    const glm::dvec3& p = centroids[e];
    const glm::dvec3 n = scene.normal(elements.parent(e));
    if (!elements.contactsOf(elements.cell(e)).empty()) {
      if (crossings[e] > 0) continue;
      patchOf[e] = std::uint32_t(seeds.size());
      seeds.push_back({p, n});
      continue;
    }
    std::vector<std::uint32_t>& inCell = patchesInCell[cellOf(p)];
    const auto joined = std::find_if(inCell.begin(), inCell.end(), [&](std::uint32_t q) {
      return glm::dot(n, seeds[q].normal) >= sameSurfaceCosine &&
             std::abs(glm::dot(p - seeds[q].point, seeds[q].normal)) <= cellSize / 4;
    });
    if (joined != inCell.end()) {
      patchOf[e] = *joined;
      continue;
    }
    patchOf[e] = std::uint32_t(seeds.size());
    inCell.push_back(patchOf[e]);
    seeds.push_back({p, n});
  }
  patchCount = seeds.size();
  return patchOf;
}

// The patch's centre, mean normal and reach, from its elements.
GatherPatches::Patch describePatch(const Scene& scene, const ElementMesh& elements,
                                      std::span<const std::uint32_t> members,
                                      const std::vector<glm::dvec3>& centroids) {
  GatherPatches::Patch patch;
  double area = 0.0;
  for (std::uint32_t e : members) {
    patch.centre += elements.area(e) * centroids[e];
    patch.normal += elements.area(e) * scene.normal(elements.parent(e));
    area += elements.area(e);
  }
  patch.centre /= area;
  // Every normal is within 25 degrees of the first's, so the sum is not small.
  patch.normal = glm::normalize(patch.normal);
  for (std::uint32_t e : members)
    for (const glm::dvec3& corner : elements.corners(scene, e)) {
      const double height = glm::dot(corner - patch.centre, patch.normal);
      patch.above = std::max(patch.above, height);
      patch.below = std::max(patch.below, -height);
    }
  return patch;
}
} // namespace

GatherPatches gatherPatches(const Scene& scene, const ElementMesh& elements, std::span<const std::uint32_t> crossings,
                            double cellSize) {
  std::vector<glm::dvec3> centroids(elements.size());
  tbb::parallel_for(std::size_t(0), elements.size(), [&](std::size_t e) {
    if (gathered(elements, crossings, e, cellSize)) centroids[e] = elements.centroid(scene, e);
  });
  std::size_t count = 0;
  const std::vector<std::uint32_t> patchOf = assignPatches(scene, elements, crossings, centroids, cellSize, count);

  GatherPatches result;
  // Members grouped by patch, each group in element order (a counting sort).
  result.start.assign(count + 1, 0);
  for (std::uint32_t p : patchOf)
    if (p != none) ++result.start[p + 1];
  for (std::size_t p = 0; p < count; ++p) result.start[p + 1] += result.start[p];
  result.members.resize(result.start.back());
  std::vector<std::uint32_t> next(result.start.begin(), result.start.end() - 1);
  for (std::uint32_t e = 0; e < patchOf.size(); ++e)
    if (patchOf[e] != none) result.members[next[patchOf[e]]++] = e;

  result.patches.resize(count);
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t p) {
    result.patches[p] = describePatch(scene, elements, result.elementsOf(p), centroids);
  });
  return result;
}

void finalGather(const Scene& scene, LightField& field, bool directSampled, bool quiet) {
  const auto& crossings = field.transport->crossings;
  const double cellSize = subfieldGrid(scene.bounds(), field.directions, 0, field.parameters.resolution).spacing() / 2;
  const GatherPatches patches = gatherPatches(scene, field.elements, crossings, cellSize);
  Progress progress("gathering the light of thinly crossed elements", patches.members.size(), "elements",
                    quiet || patches.members.empty());
  const FieldGather gather(scene, field);
  const double offset = rayOffset * scene.bounds().radius(); // the tracer's step past a crossing
  Radiosity& solution = field.solution;
  // The gather reads the solve's radiance, so the new radiance waits here
  // until every patch has read: two sides per member.
  std::vector<glm::dvec3> gatheredRadiance(2 * patches.members.size());
  tbb::parallel_for(std::size_t(0), patches.size(), [&](std::size_t p) {
    const GatherPatches::Patch& patch = patches.patches[p];
    const auto read = [&](bool withEmission) {
      return gather.patchIncoming(patch.centre, patch.normal, patch.above + offset, patch.below + offset,
                                  withEmission);
    };
    // The field carries the light the surfaces reflect, and the emitters' too
    // unless that is sampled apart.
    const std::vector<glm::dvec3> reflected = read(false);
    const std::vector<glm::dvec3> all = directSampled ? std::vector<glm::dvec3>{} : read(true);
    for (std::size_t k = patches.start[p]; k < patches.start[p + 1]; ++k) {
      const std::uint32_t e = patches.members[k];
      const glm::dvec3 n = scene.normal(field.elements.parent(e));
      for (Side side : {Front, Back}) {
        const std::size_t x = sideIndex(e, side);
        const glm::dvec3 facing = side == Front ? n : -n;
        const glm::dvec3 reflectedIrradiance =
            hemisphereIrradiance(field.directions, facing, 1, [&](std::size_t i) { return reflected[i]; });
        if (directSampled) {
          solution.irradiance[x] = solution.directIrradiance[x] + reflectedIrradiance;
        } else {
          solution.irradiance[x] =
              hemisphereIrradiance(field.directions, facing, 1, [&](std::size_t i) { return all[i]; });
          solution.directIrradiance[x] = solution.irradiance[x] - reflectedIrradiance;
        }
        gatheredRadiance[2 * k + side] =
            sideEmission(scene, field.elements, x) +
            sideReflectance(scene, field.elements, x) / std::numbers::pi * solution.irradiance[x];
      }
    }
    progress.advance(patches.elementsOf(p).size());
  });
  tbb::parallel_for(std::size_t(0), patches.members.size(), [&](std::size_t k) {
    for (Side side : {Front, Back})
      solution.radiance[sideIndex(patches.members[k], side)] = gatheredRadiance[2 * k + side];
  });
}

} // namespace vlf
