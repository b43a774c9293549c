#include "metrics/two_proportions.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tts::metrics {
namespace {

double LogChoose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

}  // namespace

double FisherLowerP(int successes_a, int n_a, int successes_b, int n_b) {
  if (successes_a < 0 || successes_a > n_a || successes_b < 0 || successes_b > n_b)
    throw std::invalid_argument("FisherLowerP: expected 0 <= successes <= n, got " + std::to_string(successes_a) + "/" +
                                std::to_string(n_a) + " and " + std::to_string(successes_b) + "/" +
                                std::to_string(n_b));
  const int k = successes_a + successes_b, n = n_a + n_b;
  const double log_total = LogChoose(n, n_a);
  double p = 0.0;
  for (int x = std::max(0, k - n_b); x <= successes_a; ++x)
    p += std::exp(LogChoose(k, x) + LogChoose(n - k, n_a - x) - log_total);
  return std::min(1.0, p);
}

std::vector<double> HolmAdjust(const std::vector<double>& p) {
  const size_t m = p.size();
  std::vector<size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;  // adjusted p-values never decrease along the sorted order
  for (size_t r = 0; r < m; ++r) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - r) * p[order[r]]));
    adjusted[order[r]] = running;
  }
  return adjusted;
}

}  // namespace tts::metrics
