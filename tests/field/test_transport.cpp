#include "field/transport.h"

#include "field/light_field.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <map>

using namespace vlf;

namespace {
LightField smallField(const Scene& scene, double elementSize) {
  FieldParameters p;
  p.directions = 108;
  p.resolution = 48;
  p.elementSize = elementSize;
  return fields::build(scene, p);
}
} // namespace

TEST(Transport, IsSymmetricAndEveryCrossingIsAccountedFor) {
  const Scene scene = scenes::squareEmitterOverFloor(0.5, 0.7, 1.0, 1.0);
  const LightField field = smallField(scene, 0.3);
  const TransportMatrix& T = *field.transport;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> entries;
  for (std::size_t x = 0; x < T.sides(); ++x)
    for (std::uint64_t k = T.rowStart[x]; k < T.rowStart[x + 1]; ++k) entries[{std::uint32_t(x), T.column[k]}] = T.count[k];
  for (const auto& [key, count] : entries) {
    const auto mirror = entries.find({key.second, key.first});
    ASSERT_NE(mirror, entries.end());
    EXPECT_EQ(mirror->second, count);
  }
  // Each ray crossing an element has one segment on either side: to another
  // element or out of the scene.
  for (std::size_t x = 0; x < T.sides(); ++x) {
    std::uint64_t sum = T.escapes[x];
    for (std::uint64_t k = T.rowStart[x]; k < T.rowStart[x + 1]; ++k) sum += T.count[k];
    EXPECT_EQ(sum, T.crossings[x / 2]) << "side " << x;
  }
}

TEST(Transport, AClosedBoxLosesNothingInside) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  const LightField field = smallField(box, 0.4);
  const TransportMatrix& T = *field.transport;
  for (std::size_t x = 0; x < T.sides(); ++x) {
    if (x % 2 == Front) {
      // Inner sides see only other inner sides.
      EXPECT_EQ(T.escapes[x], 0u) << x;
      for (std::uint64_t k = T.rowStart[x]; k < T.rowStart[x + 1]; ++k) EXPECT_EQ(T.column[k] % 2, std::uint32_t(Front));
    } else {
      // Outer sides see only the background.
      EXPECT_EQ(T.escapes[x], T.crossings[x / 2]) << x;
      EXPECT_EQ(T.rowStart[x + 1], T.rowStart[x]);
    }
  }
}
