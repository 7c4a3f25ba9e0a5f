#pragma once
// A field file made on purpose, for the tests that what its checksum cannot
// stop is still refused when the subfields are decoded: a crossing of an
// element that does not exist, written into pair_00000 of a field saved
// uncompressed, the checksum made right (fuzz/field_fuzz.h).
#include "field/light_field.h"
#include "fuzz/field_fuzz.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

namespace vlf::tests {

// The bytes of the first leaf of pair_00000 in a file saved uncompressed, as
// OpenVDB 10 writes them (LeafNode::writeBuffers with active values only):
// the value mask, layout 0 (no inactive values), then the element of each
// active voxel in offset order. Leaves run x-major over the 8 x 8 tiles of
// rays, and k is the crossing's order along its ray.
inline std::string firstLeafOfTheFirstPair(const Subfield& subfield) {
  const int n = subfield.grid.resolution;
  auto count = [&](int i, int j) {
    const std::size_t ray = std::size_t(j) * n + i;
    return int(subfield.rayStart[ray + 1] - subfield.rayStart[ray]);
  };
  for (int ti = 0; ti < n; ti += 8)
    for (int tj = 0; tj < n; tj += 8) {
      std::string mask(64, '\0'), values;
      for (int offset = 0; offset < 512; ++offset) {
        const int i = ti + (offset >> 6), j = tj + ((offset >> 3) & 7), k = offset & 7;
        if (i >= n || j >= n || k >= count(i, j)) continue;
        mask[std::size_t(offset / 8)] = char(mask[std::size_t(offset / 8)] | (1 << (offset % 8)));
        const auto element = std::int32_t(subfield.crossings[subfield.rayStart[std::size_t(j) * n + i] + k]);
        values.append(reinterpret_cast<const char*>(&element), 4);
      }
      if (!values.empty()) return mask + '\0' + values;
    }
  return "";
}

// `file`, the bytes of `field` saved uncompressed, with the first crossing of
// pair_00000 naming element `missing`, resealed; nullopt when that leaf is not
// where OpenVDB 10 writes it.
inline std::optional<std::string> withACrossingOf(std::int32_t missing, std::string file, const LightField& field) {
  const std::string leaf = firstLeafOfTheFirstPair((*field.subfields)[0]);
  const std::size_t at = leaf.empty() ? std::string::npos : file.find(leaf);
  if (at == std::string::npos) return std::nullopt;
  std::memcpy(file.data() + at + 65, &missing, 4);
  return fuzz::resealed(file);
}

} // namespace vlf::tests
