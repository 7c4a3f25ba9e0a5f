#include "render/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vlf;

TEST(Stratum, CoversTheSquareWithWeightsSummingToOneForAnyCount) {
  for (int n : {1, 2, 3, 4, 5, 7, 16, 17, 30}) {
    double weights = 0.0, area = 0.0;
    for (int k = 0; k < n; ++k) {
      const Stratum c = stratum(k, n);
      weights += c.weight;
      area += c.size.x * c.size.y;
      EXPECT_GE(c.lower.x, 0.0);
      EXPECT_GE(c.lower.y, 0.0);
      EXPECT_LE(c.lower.x + c.size.x, 1.0 + 1e-12);
      EXPECT_LE(c.lower.y + c.size.y, 1.0 + 1e-12);
      // Strata do not overlap: each one's centre lies in no other.
      const glm::dvec2 centre = c.lower + 0.5 * c.size;
      for (int j = 0; j < n; ++j) {
        if (j == k) continue;
        const Stratum o = stratum(j, n);
        EXPECT_FALSE(glm::all(glm::greaterThan(centre, o.lower)) && glm::all(glm::lessThan(centre, o.lower + o.size)))
            << n << ": " << k << " in " << j;
      }
    }
    EXPECT_NEAR(weights, 1.0, 1e-12) << n;
    EXPECT_NEAR(area, 1.0, 1e-12) << n;
  }
}

TEST(SampleRandom, DependsOnlyOnItsKey) {
  SampleRandom a(7, 3), b(7, 3), c(7, 4);
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_NE(x, c.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    sum += x;
  }
  EXPECT_NEAR(sum / 1000, 0.5, 0.03);
}

TEST(ScrambledSobol, EveryRunOfTwoToTheMIsANetWhateverTheSeed) {
  // Each of the 2^m rectangles of 2^k x 2^(m-k) strata holds exactly one of
  // the points j 2^m ... (j + 1) 2^m - 1, for every shape k.
  for (int m = 0; m <= 8; ++m)
    for (std::uint32_t seed : {0u, 1u, 77u, 123456789u})
      for (std::uint32_t j : {0u, 1u, 5u}) {
        const std::uint32_t n = 1u << m;
        for (int k = 0; k <= m; ++k) {
          std::vector<int> count(n, 0);
          for (std::uint32_t i = 0; i < n; ++i) {
            const glm::dvec2 p = scrambledSobol(j * n + i, seed);
            ASSERT_GE(p.x, 0.0);
            ASSERT_LT(p.x, 1.0);
            ASSERT_GE(p.y, 0.0);
            ASSERT_LT(p.y, 1.0);
            const auto column = std::uint32_t(p.x * double(1u << k)), row = std::uint32_t(p.y * double(1u << (m - k)));
            ++count[row * (1u << k) + column];
          }
          for (std::uint32_t c = 0; c < n; ++c)
            ASSERT_EQ(count[c], 1) << "m " << m << " k " << k << " seed " << seed << " run " << j << " cell " << c;
        }
      }
}

TEST(ScrambledSobol, EachPointIsUniformOverSeeds) {
  // Over 4096 seeds, the mean of each coordinate is 1/2 (standard deviation
  // of the mean 0.0045) and its variance 1/12 (0.0012).
  for (std::uint32_t index : {0u, 1u, 6u, 1000u}) {
    const int seeds = 4096;
    glm::dvec2 sum(0.0), squares(0.0);
    for (int s = 0; s < seeds; ++s) {
      const glm::dvec2 p = scrambledSobol(index, pcgHash(std::uint32_t(s)));
      sum += p;
      squares += p * p;
    }
    const glm::dvec2 mean = sum / double(seeds), variance = squares / double(seeds) - mean * mean;
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(mean[c], 0.5, 0.02) << index << " " << c;
      EXPECT_NEAR(variance[c], 1.0 / 12.0, 0.005) << index << " " << c;
    }
  }
}

TEST(ScrambledSobol, SeedsGiveIndependentPatterns) {
  // The same seed, the same points. Neighbouring seeds (neighbouring
  // pixels') give uncorrelated points: over 4096 pairs of seeds s, s + 1, the
  // correlation of one point's coordinates is that of chance (standard
  // deviation 0.016).
  EXPECT_EQ(scrambledSobol(5, 3), scrambledSobol(5, 3));
  for (std::uint32_t index : {0u, 3u, 100u}) {
    double product = 0.0;
    const int n = 4096;
    for (int s = 0; s < n; ++s) {
      const glm::dvec2 a = scrambledSobol(index, std::uint32_t(s)), b = scrambledSobol(index, std::uint32_t(s + 1));
      EXPECT_NE(a, b);
      product += (a.x - 0.5) * (b.x - 0.5) + (a.y - 0.5) * (b.y - 0.5);
    }
    EXPECT_LT(std::abs(product / (2.0 * n) * 12.0), 0.07) << index;
  }
}

TEST(LightPattern, ThePixelsSamplesTakeConsecutiveRunsOfOneNet) {
  // Four samples of four rays: each sample's rays are a net of 4 and the
  // pixel's 16 a net of 16.
  const std::uint32_t seed = 99;
  std::vector<int> pixel(16, 0);
  for (std::uint32_t k = 0; k < 4; ++k) {
    const LightPattern run{seed, 4 * k};
    std::vector<int> own(4, 0);
    for (std::uint32_t i = 0; i < 4; ++i) {
      const glm::dvec2 p = run.point(i);
      ++own[std::size_t(p.y * 2) * 2 + std::size_t(p.x * 2)];
      ++pixel[std::size_t(p.y * 4) * 4 + std::size_t(p.x * 4)];
    }
    for (int c : own) EXPECT_EQ(c, 1);
  }
  for (int c : pixel) EXPECT_EQ(c, 1);
}
