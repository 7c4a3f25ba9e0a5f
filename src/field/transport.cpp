#include "field/transport.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/blocked_range.h>

#include <algorithm>

namespace vlf {

Side sideFacing(const Scene& scene, const ElementMesh& elements, std::uint32_t element, const glm::dvec3& d) {
  return glm::dot(scene.normal(elements.parent(element)), d) >= 0.0 ? Front : Back;
}

namespace {
using Key = std::uint64_t; // (lower side << 32) | higher side
struct Coupling {
  Key key;
  std::uint32_t count;
};

// Segments of one subfield, merged by side pair; escapes and crossings added
// to the tallies. Neighbouring rays mostly cross the same elements (an element
// spans several rays), so runs of identical rays are counted once with their
// multiplicity before the sort.
std::vector<Coupling> subfieldCouplings(const std::vector<glm::dvec3>& triangleNormals, const ElementMesh& elements,
                                        const Subfield& field, std::vector<std::uint32_t>& escapes,
                                        std::vector<std::uint32_t>& crossings) {
  const glm::dvec3 w = field.grid.w;
  // The side of element e that faces along d.
  auto facing = [&](std::uint32_t e, const glm::dvec3& d) {
    return glm::dot(triangleNormals[elements.parent(e)], d) >= 0.0 ? Front : Back;
  };
  std::vector<Coupling> segments;
  segments.reserve(field.crossings.size() / 2);
  auto emit = [&](std::uint32_t begin, std::uint32_t end, std::uint32_t multiplicity) {
    if (begin == end || multiplicity == 0) return;
    // Incoming side of the first crossing and outgoing side of the last see the background.
    escapes[sideIndex(field.crossings[begin], facing(field.crossings[begin], -w))] += multiplicity;
    escapes[sideIndex(field.crossings[end - 1], facing(field.crossings[end - 1], w))] += multiplicity;
    for (std::uint32_t k = begin; k < end; ++k) crossings[field.crossings[k]] += multiplicity;
    for (std::uint32_t k = begin; k + 1 < end; ++k) {
      const std::uint32_t from = sideIndex(field.crossings[k], facing(field.crossings[k], w));
      const std::uint32_t to = sideIndex(field.crossings[k + 1], facing(field.crossings[k + 1], -w));
      segments.push_back({from < to ? (Key(from) << 32 | to) : (Key(to) << 32 | from), multiplicity});
    }
  };
  std::uint32_t runBegin = 0, runEnd = 0, runLength = 0;
  for (std::size_t c = 0; c + 1 < field.rayStart.size(); ++c) {
    const std::uint32_t begin = field.rayStart[c], end = field.rayStart[c + 1];
    const bool same = end - begin == runEnd - runBegin &&
                      std::equal(field.crossings.begin() + begin, field.crossings.begin() + end,
                                 field.crossings.begin() + runBegin);
    if (same) {
      ++runLength;
      continue;
    }
    emit(runBegin, runEnd, runLength);
    runBegin = begin;
    runEnd = end;
    runLength = 1;
  }
  emit(runBegin, runEnd, runLength);

  std::sort(segments.begin(), segments.end(), [](const Coupling& a, const Coupling& b) { return a.key < b.key; });
  std::vector<Coupling> merged;
  for (const Coupling& segment : segments) {
    if (!merged.empty() && merged.back().key == segment.key) merged.back().count += segment.count;
    else merged.push_back(segment);
  }
  return merged;
}
} // namespace

TransportMatrix assembleTransport(const Scene& scene, const ElementMesh& elements,
                                  const std::vector<Subfield>& subfields, double fluxPerRay) {
  const std::size_t sides = 2 * elements.size();
  TransportMatrix T;
  T.fluxPerRay = fluxPerRay;

  // Per subfield in parallel; tallies are integers, so the sums are exact and
  // independent of the order and the thread count.
  struct Tally {
    std::vector<std::uint32_t> escapes, crossings;
  };
  tbb::enumerable_thread_specific<Tally> tallies([&] { return Tally{std::vector<std::uint32_t>(sides, 0), std::vector<std::uint32_t>(elements.size(), 0)}; });
  std::vector<glm::dvec3> triangleNormals(scene.triangleCount());
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) triangleNormals[t] = scene.normal(t);
  std::vector<std::vector<Coupling>> perField(subfields.size());
  tbb::parallel_for(std::size_t(0), subfields.size(), [&](std::size_t f) {
    Tally& tally = tallies.local();
    perField[f] = subfieldCouplings(triangleNormals, elements, subfields[f], tally.escapes, tally.crossings);
  });
  T.escapes.assign(sides, 0);
  T.crossings.assign(elements.size(), 0);
  for (const Tally& tally : tallies) {
    for (std::size_t x = 0; x < sides; ++x) T.escapes[x] += tally.escapes[x];
    for (std::size_t e = 0; e < elements.size(); ++e) T.crossings[e] += tally.crossings[e];
  }
  // Both halves of the symmetric matrix, bucketed by row (a counting sort),
  // then each row sorted by column and merged on its own: linear work, rows in
  // parallel, and integer sums that do not depend on the order.
  struct Entry {
    std::uint32_t column, count;
  };
  std::vector<std::uint64_t> bucketStart(sides + 1, 0);
  for (const auto& list : perField)
    for (const Coupling& c : list) {
      ++bucketStart[(c.key >> 32) + 1];
      ++bucketStart[(c.key & 0xFFFFFFFFu) + 1];
    }
  for (std::size_t x = 0; x < sides; ++x) bucketStart[x + 1] += bucketStart[x];
  std::vector<Entry> buckets(bucketStart[sides]);
  {
    std::vector<std::uint64_t> cursor(bucketStart.begin(), bucketStart.end() - 1);
    for (auto& list : perField) {
      for (const Coupling& c : list) {
        const auto lower = std::uint32_t(c.key >> 32), higher = std::uint32_t(c.key);
        buckets[cursor[lower]++] = {higher, c.count};
        buckets[cursor[higher]++] = {lower, c.count};
      }
      std::vector<Coupling>().swap(list);
    }
  }
  std::vector<std::uint64_t> rowLength(sides, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sides, 64), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t x = rows.begin(); x != rows.end(); ++x) {
      const auto first = buckets.begin() + std::ptrdiff_t(bucketStart[x]), last = buckets.begin() + std::ptrdiff_t(bucketStart[x + 1]);
      std::sort(first, last, [](const Entry& a, const Entry& b) { return a.column < b.column; });
      // Merge equal columns in place at the front of the bucket.
      auto out = first;
      for (auto in = first; in != last; ++in) {
        if (out != first && (out - 1)->column == in->column) (out - 1)->count += in->count;
        else *out++ = *in;
      }
      rowLength[x] = std::uint64_t(out - first);
    }
  });
  T.rowStart.assign(sides + 1, 0);
  for (std::size_t x = 0; x < sides; ++x) T.rowStart[x + 1] = T.rowStart[x] + rowLength[x];
  T.column.resize(T.rowStart[sides]);
  T.count.resize(T.rowStart[sides]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sides, 256), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t x = rows.begin(); x != rows.end(); ++x)
      for (std::uint64_t k = 0; k < rowLength[x]; ++k) {
        T.column[T.rowStart[x] + k] = buckets[bucketStart[x] + k].column;
        T.count[T.rowStart[x] + k] = buckets[bucketStart[x] + k].count;
      }
  });
  return T;
}

} // namespace vlf
