#include "field/transport.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/blocked_range.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <span>
#include <utility>

namespace vlf {

Side sideFacing(const Scene& scene, const ElementMesh& elements, std::uint32_t element, const glm::dvec3& d) {
  return glm::dot(scene.normal(elements.parent(element)), d) >= 0.0 ? Front : Back;
}

namespace {
// One segment between consecutive crossings of a ray, with the number of
// identical neighbouring rays it stands for.
struct Segment {
  std::uint32_t from, to, count;
};

// Segments of one subfield; escapes and crossings added to the tallies.
// Neighbouring rays mostly cross the same elements (an element spans several
// rays), so runs of identical rays are counted once with their multiplicity.
std::vector<Segment> subfieldSegments(const std::vector<glm::dvec3>& triangleNormals, const ElementMesh& elements,
                                      const Subfield& field, std::vector<std::uint32_t>& escapes,
                                      std::vector<std::uint32_t>& crossings) {
  const glm::dvec3 w = field.grid.w;
  // The side of element e that faces along d.
  auto facing = [&](std::uint32_t e, const glm::dvec3& d) {
    return glm::dot(triangleNormals[elements.parent(e)], d) >= 0.0 ? Front : Back;
  };
  std::vector<Segment> segments;
  segments.reserve(field.crossings.size() / 2);
  auto emit = [&](std::uint32_t begin, std::uint32_t end, std::uint32_t multiplicity) {
    if (begin == end || multiplicity == 0) return;
    // Incoming side of the first crossing and outgoing side of the last see the background.
    escapes[sideIndex(field.crossings[begin], facing(field.crossings[begin], -w))] += multiplicity;
    escapes[sideIndex(field.crossings[end - 1], facing(field.crossings[end - 1], w))] += multiplicity;
    for (std::uint32_t k = begin; k < end; ++k) crossings[field.crossings[k]] += multiplicity;
    for (std::uint32_t k = begin; k + 1 < end; ++k)
      segments.push_back({sideIndex(field.crossings[k], facing(field.crossings[k], w)),
                          sideIndex(field.crossings[k + 1], facing(field.crossings[k + 1], -w)), multiplicity});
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
  return segments;
}

struct Entry {
  std::uint32_t column, count;
};

// Sums one row's entries by column, columns ascending, with no sort: counts
// go into a dense per-thread row, and the columns touched come out of a bit
// per column (or, for a row that touches few of very many columns, a sort of
// the touched ones: the bit scan would cost more than it saves).
class RowMerger {
public:
  explicit RowMerger(std::size_t columns) : sums_(columns, 0), touched_((columns + 63) / 64, 0) {}

  // Merges [first, last) into its front; returns the merged length.
  std::size_t merge(Entry* first, Entry* last) {
    columns_.clear();
    for (const Entry* in = first; in != last; ++in) {
      std::uint64_t& word = touched_[in->column / 64];
      const std::uint64_t bit = std::uint64_t(1) << (in->column % 64);
      if (!(word & bit)) {
        word |= bit;
        columns_.push_back(in->column);
      }
      sums_[in->column] += in->count;
    }
    if (columns_.size() * 16 < touched_.size()) std::sort(columns_.begin(), columns_.end());
    else {
      columns_.clear();
      for (std::size_t k = 0; k < touched_.size(); ++k)
        for (std::uint64_t word = touched_[k]; word; word &= word - 1)
          columns_.push_back(std::uint32_t(k * 64 + std::countr_zero(word)));
    }
    Entry* out = first;
    for (const std::uint32_t column : columns_) {
      *out++ = {column, sums_[column]};
      sums_[column] = 0;
      touched_[column / 64] = 0;
    }
    return std::size_t(out - first);
  }

private:
  std::vector<std::uint32_t> sums_;
  std::vector<std::uint64_t> touched_;
  std::vector<std::uint32_t> columns_;
};

// Sends each segment to the ranks that hold its two rows (once when one holds
// both); returns the segments that touch this rank's rows, from every rank.
// Subfields in parallel, each writing where its part of each message starts.
std::vector<Segment> routeSegments(std::vector<std::vector<Segment>>& perField, std::span<const std::size_t> rowParts,
                                   Communicator& communicator) {
  const std::size_t ranks = std::size_t(communicator.size()), fields = perField.size();
  const auto forEachDestination = [&](const Segment& s, auto&& body) {
    const auto owner = [&](std::uint32_t row) {
      return std::size_t(std::upper_bound(rowParts.begin(), rowParts.end(), std::size_t(row)) - rowParts.begin()) - 1;
    };
    const std::size_t a = owner(s.from), b = owner(s.to);
    body(a);
    if (b != a) body(b);
  };
  std::vector<std::size_t> at(fields * ranks, 0); // segments from field f to rank r, then where they start
  tbb::parallel_for(std::size_t(0), fields, [&](std::size_t f) {
    for (const Segment& s : perField[f]) forEachDestination(s, [&](std::size_t r) { ++at[f * ranks + r]; });
  });
  std::vector<std::size_t> sendStart(ranks + 1, 0);
  for (std::size_t r = 0, total = 0; r < ranks; ++r) {
    for (std::size_t f = 0; f < fields; ++f) total += std::exchange(at[f * ranks + r], total);
    sendStart[r + 1] = total;
  }
  std::vector<Segment> send(sendStart[ranks]);
  tbb::parallel_for(std::size_t(0), fields, [&](std::size_t f) {
    for (const Segment& s : perField[f]) forEachDestination(s, [&](std::size_t r) { send[at[f * ranks + r]++] = s; });
    std::vector<Segment>().swap(perField[f]);
  });
  return communicator.exchange(send, sendStart);
}

// The segments of every subfield, in parallel, and the tallies they add:
// integers, so the sums are exact and independent of the order, the thread
// count and the ranks.
struct SegmentTally {
  std::vector<std::vector<Segment>> perField;
  std::vector<std::uint32_t> escapes, crossings;
};
SegmentTally tallySegments(const Scene& scene, const ElementMesh& elements, std::span<const Subfield> subfields) {
  const std::size_t sides = 2 * elements.size();
  struct Tally {
    std::vector<std::uint32_t> escapes, crossings;
  };
  tbb::enumerable_thread_specific<Tally> tallies(
      [&] { return Tally{std::vector<std::uint32_t>(sides, 0), std::vector<std::uint32_t>(elements.size(), 0)}; });
  std::vector<glm::dvec3> triangleNormals(scene.triangleCount());
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) triangleNormals[t] = scene.normal(t);
  SegmentTally all{std::vector<std::vector<Segment>>(subfields.size()), std::vector<std::uint32_t>(sides, 0),
                   std::vector<std::uint32_t>(elements.size(), 0)};
  tbb::parallel_for(std::size_t(0), subfields.size(), [&](std::size_t f) {
    Tally& tally = tallies.local();
    all.perField[f] = subfieldSegments(triangleNormals, elements, subfields[f], tally.escapes, tally.crossings);
  });
  for (const Tally& tally : tallies) {
    for (std::size_t x = 0; x < sides; ++x) all.escapes[x] += tally.escapes[x];
    for (std::size_t e = 0; e < elements.size(); ++e) all.crossings[e] += tally.crossings[e];
  }
  return all;
}

// Rows [first, last) of T from the segments that touch them (both halves of
// the symmetric matrix), the other rows empty: bucketed by row (a counting
// sort), then each row merged on its own. Linear work, rows in parallel, and
// integer sums that do not depend on the order. Each thread buckets the
// entries of its own range of rows, reading every segment.
void assembleRows(std::vector<std::vector<Segment>>& perField, std::size_t sides, std::size_t first, std::size_t last,
                  TransportMatrix& T) {
  const std::size_t ranges = std::size_t(tbb::this_task_arena::max_concurrency());
  const auto forEachRowRange = [&](auto&& body) {
    tbb::parallel_for(std::size_t(0), ranges, [&](std::size_t r) {
      const std::uint32_t lo = std::uint32_t(first + (last - first) * r / ranges),
                          hi = std::uint32_t(first + (last - first) * (r + 1) / ranges);
      for (const auto& list : perField)
        for (const Segment& s : list) {
          if (s.from >= lo && s.from < hi) body(s.from, s.to, s.count);
          if (s.to >= lo && s.to < hi) body(s.to, s.from, s.count);
        }
    });
  };
  std::vector<std::uint64_t> bucketStart(sides + 1, 0);
  forEachRowRange([&](std::uint32_t row, std::uint32_t, std::uint32_t) { ++bucketStart[row + 1]; });
  for (std::size_t x = 0; x < sides; ++x) bucketStart[x + 1] += bucketStart[x];
  std::vector<Entry> buckets(bucketStart[sides]);
  {
    std::vector<std::uint64_t> cursor(bucketStart.begin(), bucketStart.end() - 1);
    forEachRowRange([&](std::uint32_t row, std::uint32_t column, std::uint32_t count) {
      buckets[cursor[row]++] = {column, count};
    });
    std::vector<std::vector<Segment>>().swap(perField);
  }
  std::vector<std::uint64_t> rowLength(sides, 0);
  tbb::enumerable_thread_specific<RowMerger> mergers([&] { return RowMerger(sides); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sides, 64), [&](const tbb::blocked_range<std::size_t>& rows) {
    RowMerger& merger = mergers.local();
    for (std::size_t x = rows.begin(); x != rows.end(); ++x)
      rowLength[x] = merger.merge(buckets.data() + bucketStart[x], buckets.data() + bucketStart[x + 1]);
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
}
} // namespace

TransportMatrix assembleTransport(const Scene& scene, const ElementMesh& elements, std::span<const Subfield> subfields,
                                  double fluxPerRay, Communicator& communicator) {
  const std::size_t sides = 2 * elements.size();
  TransportMatrix T;
  T.fluxPerRay = fluxPerRay;
  SegmentTally tally = tallySegments(scene, elements, subfields);
  communicator.sum(tally.escapes);
  communicator.sum(tally.crossings);
  T.escapes = std::move(tally.escapes);
  T.crossings = std::move(tally.crossings);
  const std::vector<std::size_t> rowParts = parts(sides, communicator.size());
  const std::size_t rank = std::size_t(communicator.rank());
  if (communicator.size() > 1) {
    std::vector<Segment> mine = routeSegments(tally.perField, rowParts, communicator);
    tally.perField.assign(1, std::move(mine));
  }
  assembleRows(tally.perField, sides, rowParts[rank], rowParts[rank + 1], T);
  return T;
}

} // namespace vlf
