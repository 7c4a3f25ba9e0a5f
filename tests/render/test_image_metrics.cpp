#include "render/image_metrics.h"

#include <gtest/gtest.h>

#include <random>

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

TEST(ImageMetrics, BlockNoiseIsTheBlockMeansStandardDeviation) {
  // Per-pixel variance 0.04 over 8x8 blocks: each block mean's deviation is
  // sqrt(0.04 / 64) = 0.025, an eightieth of the block mean 2. The short
  // bottom row of 8x2 blocks has sqrt(0.04 / 16) = 0.05 of its mean.
  const Image reference = filled(16, 18, 2.0f), variance = filled(16, 18, 0.04f);
  const double expected = (4 * 0.025 + 2 * 0.05) / (6 * 2.0);
  EXPECT_NEAR(blockNoise(reference, variance), expected, 1e-7);
  EXPECT_THROW(blockNoise(reference, filled(16, 16, 0.04f)), std::invalid_argument);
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

TEST(ImageMetrics, AMaskRestrictsTheErrorToItsPixels) {
  // Half the pixels 10% off, the other half exact: the mask picks either
  // half, the floor staying 5% of the whole reference's mean.
  const Image reference = filled(8, 4, 1.0f);
  Image image = reference;
  std::vector<bool> off(32, false), exact(32, true);
  for (int i = 0; i < 16; ++i) {
    image.pixels[std::size_t(2 * i)] = glm::vec3(1.1f);
    off[std::size_t(2 * i)] = true;
    exact[std::size_t(2 * i)] = false;
  }
  const double scale = std::sqrt(1.0 + 0.05 * 0.05);
  EXPECT_NEAR(relativeRmse(reference, image, nullptr, 0.05, &off), 0.1 / scale, 1e-6);
  EXPECT_NEAR(relativeRmse(reference, image, nullptr, 0.05, &exact), 0.0, 1e-12);
  EXPECT_NEAR(relativeRmse(reference, image), 0.1 / scale / std::sqrt(2.0), 1e-6);
  const std::vector<bool> none(32, false), wrongSize(31, true);
  EXPECT_EQ(relativeRmse(reference, image, nullptr, 0.05, &none), 0.0);
  EXPECT_THROW(relativeRmse(reference, image, nullptr, 0.05, &wrongSize), std::invalid_argument);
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

TEST(ImageMetrics, DeltaErrorComparesTheChangesNotTheImages) {
  // A 16x16 scene of radiance 1; the object darkens a 8x8 corner by 0.1 in
  // the reference and by 0.15 in the image: the change is 50% off while the
  // images differ by 0.3% on average.
  Image without(16, 16), referenceWith(16, 16), with(16, 16), zero(16, 16);
  for (glm::vec3& p : without.pixels) p = glm::vec3(1.0f);
  referenceWith = without;
  with = without;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      referenceWith.at(x, y) = glm::vec3(0.9f);
      with.at(x, y) = glm::vec3(0.85f);
    }
  const DeltaError e = deltaError(referenceWith, without, zero, zero, with, without);
  EXPECT_NEAR(e.relativeError, 0.5, 1e-5);
  EXPECT_NEAR(e.referenceChange, 0.1 / 4.0, 1e-6);
  EXPECT_EQ(e.noiseFloor, 0.0);
  EXPECT_NEAR(deltaError(referenceWith, without, zero, zero, referenceWith, without).relativeError, 0.0, 1e-7);
}

TEST(ImageMetrics, DeltaErrorTakesTheReferencesNoiseOut) {
  // A reference change seen through noise of known variance: the image with
  // the exact change scores near zero, not near the noise.
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  const int n = 256;
  Image without(n, n), referenceWith(n, n), referenceWithout(n, n), with(n, n), variance(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float exact = x < n / 2 ? 0.8f : 1.0f;
      without.at(x, y) = glm::vec3(1.0f);
      with.at(x, y) = glm::vec3(exact);
      referenceWith.at(x, y) = glm::vec3(exact + noise(random), exact + noise(random), exact + noise(random));
      referenceWithout.at(x, y) = glm::vec3(1.0f + noise(random), 1.0f + noise(random), 1.0f + noise(random));
      variance.at(x, y) = glm::vec3(0.05f * 0.05f);
    }
  const DeltaError corrected = deltaError(referenceWith, referenceWithout, variance, variance, with, without);
  const DeltaError naive = deltaError(referenceWith, referenceWithout, Image(n, n), Image(n, n), with, without);
  EXPECT_GT(naive.relativeError, 0.02); // the noise alone
  // Per block the subtraction removes about half of what pure noise shows.
  EXPECT_LT(corrected.relativeError, 0.5 * naive.relativeError);
  EXPECT_GT(corrected.noiseFloor, 0.02);
}
