#include "metrics/wilson.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace tts::metrics {
namespace {

// Hand-computed: centre (p + z²/2n) / (1 + z²/n), half-width
// z / (1 + z²/n) · sqrt(p(1−p)/n + z²/4n²), z = 1.959964.
TEST(Wilson, MatchesHandComputedValues) {
  struct Case {
    int k, n;
    double low, high;
  };
  const Case cases[] = {{0, 10, 0.0, 0.2775},
                        {10, 10, 0.7225, 1.0},
                        {5, 10, 0.2366, 0.7634},
                        {19, 20, 0.7639, 0.9911},
                        {11, 14, 0.5241, 0.9243}};
  for (const Case& c : cases) {
    const Interval ci = Wilson(c.k, c.n);
    EXPECT_NEAR(ci.low, c.low, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.high, c.high, 5e-5) << c.k << "/" << c.n;
  }
}

TEST(Wilson, EdgesAreExact) {
  EXPECT_EQ(Wilson(0, 7).low, 0.0);
  EXPECT_EQ(Wilson(7, 7).high, 1.0);
  const Interval none = Wilson(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(Wilson, IsSymmetricAndNarrowsWithN) {
  const Interval a = Wilson(3, 10), b = Wilson(7, 10);
  EXPECT_NEAR(a.low, 1.0 - b.high, 1e-12);
  EXPECT_NEAR(a.high, 1.0 - b.low, 1e-12);
  const Interval big = Wilson(300, 1000);
  EXPECT_LT(big.high - big.low, a.high - a.low);
  EXPECT_LT(big.low, 0.3);
  EXPECT_GT(big.high, 0.3);
}

TEST(Wilson, OtherZ) {
  // z = 1: 5/10 -> 0.5 ± (1/1.1)·sqrt(0.025 + 0.0025) = [0.34924, 0.65076].
  const Interval ci = Wilson(5, 10, 1.0);
  EXPECT_NEAR(ci.low, 0.349244, 1e-6);
  EXPECT_NEAR(ci.high, 0.650756, 1e-6);
}

TEST(Wilson, RejectsBadArguments) {
  EXPECT_THROW(Wilson(-1, 10), std::invalid_argument);
  EXPECT_THROW(Wilson(11, 10), std::invalid_argument);
  EXPECT_THROW(Wilson(1, -1), std::invalid_argument);
  EXPECT_THROW(Wilson(1, 10, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tts::metrics
