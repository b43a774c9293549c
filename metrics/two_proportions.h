#pragma once
// Comparing two success rates: Fisher's exact test (exact at the small n of a sweep cell, where
// the z-test's normal approximation is poor) and Holm's step-down correction across cells.

#include <vector>

namespace tts::metrics {

// One-sided Fisher's exact test of "rate a is lower than rate b": the probability, with both
// margins fixed, of a table with at most `successes_a` successes in a (the hypergeometric lower
// tail). Throws std::invalid_argument unless 0 <= successes <= n for both.
double FisherLowerP(int successes_a, int n_a, int successes_b, int n_b);

// Holm's step-down adjusted p-values (same order as given), each in [0, 1]: reject where the
// adjusted p is below alpha, controlling the family-wise error rate across all the tests.
std::vector<double> HolmAdjust(const std::vector<double>& p);

}  // namespace tts::metrics
