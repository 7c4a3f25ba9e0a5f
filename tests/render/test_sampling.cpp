#include "render/sampling.h"

#include <gtest/gtest.h>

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
