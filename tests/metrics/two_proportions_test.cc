// Fisher's exact test and Holm's correction against values computed independently (exact
// binomial sums in Python's integer arithmetic, and the textbook Holm example).

#include "metrics/two_proportions.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace tts::metrics {
namespace {

TEST(FisherLowerP, MatchesExactHypergeometricSums) {
  EXPECT_NEAR(FisherLowerP(1, 10, 9, 10), 0.000546666955335686, 1e-12);
  EXPECT_NEAR(FisherLowerP(10, 20, 18, 20), 0.006907073925983826, 1e-12);
  EXPECT_NEAR(FisherLowerP(15, 20, 16, 20), 0.5, 1e-12);
  EXPECT_NEAR(FisherLowerP(5, 5, 0, 5), 1.0, 1e-12);  // a higher rate is no evidence of a drop
}

TEST(FisherLowerP, EqualRatesAreNeverSignificant) {
  for (int s : {0, 7, 20}) EXPECT_GT(FisherLowerP(s, 20, s, 20), 0.5) << s;
}

TEST(FisherLowerP, RefusesImpossibleCounts) {
  EXPECT_THROW(FisherLowerP(3, 2, 0, 1), std::invalid_argument);
  EXPECT_THROW(FisherLowerP(0, 1, -1, 1), std::invalid_argument);
}

TEST(HolmAdjust, StepsDownAndStaysMonotone) {
  // Sorted p 0.01, 0.02, 0.03, 0.04 of m = 4: 0.04, 0.06, 0.06 (monotone), 0.06 ... min(1, ...).
  const std::vector<double> adjusted = HolmAdjust({0.03, 0.01, 0.04, 0.02});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[1], 0.04, 1e-12);
  EXPECT_NEAR(adjusted[3], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[0], 0.06, 1e-12);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-12);
  EXPECT_EQ(HolmAdjust({0.9, 0.8})[0], 1.0);
  EXPECT_TRUE(HolmAdjust({}).empty());
}

}  // namespace
}  // namespace tts::metrics
