#include "render/image_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace vlf;

namespace {
Image filled(int w, int h, float value) {
  Image image(w, h);
  for (glm::vec3& p : image.pixels) p = glm::vec3(value);
  return image;
}
} // namespace

TEST(ImageMetrics, BlockErrorForgivesNoiseThatAveragesOut) {
  // +-10% alternating per pixel: every 8x8 block mean is exact.
  const Image reference = filled(16, 16, 1.0f);
  Image noisy = reference;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) noisy.at(x, y) = glm::vec3((x + y) % 2 ? 1.1f : 0.9f);
  EXPECT_NEAR(blockError(reference, noisy).relativeMeanError, 0.0, 1e-7);
  EXPECT_NEAR(relativeRmse(reference, noisy), 0.1 / std::sqrt(1.0 + 0.05 * 0.05), 1e-6);
}

TEST(ImageMetrics, BlockErrorSeesBias) {
  const Image reference = filled(16, 16, 2.0f), biased = filled(16, 16, 2.1f);
  const BlockError e = blockError(reference, biased);
  EXPECT_NEAR(e.relativeMeanError, 0.05, 1e-6);
  EXPECT_NEAR(e.maxBlockError, 0.05, 1e-6);
}

TEST(ImageMetrics, WorstBlockIsLocated) {
  const Image reference = filled(32, 16, 1.0f);
  Image image = reference;
  image.at(20, 9) = glm::vec3(3.0f);
  const BlockError e = blockError(reference, image);
  EXPECT_EQ(e.worstX, 16);
  EXPECT_EQ(e.worstY, 8);
  EXPECT_NEAR(e.maxBlockError, 2.0 / 64.0, 1e-6);
}

TEST(ImageMetrics, ReferenceVarianceIsSubtracted) {
  // An image off by exactly the reference's standard deviation everywhere has
  // the expected squared error of a perfect image against that reference.
  const Image reference = filled(8, 8, 1.0f), image = filled(8, 8, 1.2f);
  const Image variance = filled(8, 8, 0.04f);
  EXPECT_NEAR(relativeRmse(reference, image, &variance), 0.0, 1e-3); // float rounding of 1.2 and 0.04
  const Image smaller = filled(8, 8, 0.01f);
  EXPECT_NEAR(relativeRmse(reference, image, &smaller), std::sqrt(0.03 / (1.0 + 0.0025)), 1e-5);
}

TEST(ImageMetrics, DarkPixelsCountAgainstTheFloor) {
  // A black reference pixel: its error is relative to 5% of the mean, not to zero.
  Image reference = filled(2, 1, 1.0f), image = reference;
  reference.at(1, 0) = glm::vec3(0.0f);
  image.at(1, 0) = glm::vec3(0.01f);
  const double floor = 0.05 * 0.5;
  EXPECT_NEAR(relativeRmse(reference, image), std::sqrt(0.5 * 0.01 * 0.01 / (floor * floor)), 1e-6);
}

TEST(ImageMetrics, NonFiniteIsFound) {
  Image image = filled(4, 4, 1.0f);
  EXPECT_TRUE(allFinite(image));
  image.at(3, 2).y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(allFinite(image));
  image.at(3, 2).y = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(allFinite(image));
}

TEST(ImageMetrics, SizesMustMatch) {
  EXPECT_THROW(blockError(filled(4, 4, 1.0f), filled(4, 5, 1.0f)), std::invalid_argument);
  EXPECT_THROW(relativeRmse(filled(4, 4, 1.0f), filled(5, 4, 1.0f)), std::invalid_argument);
}
