#include "metrics/wilson.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tts::metrics {

Interval Wilson(int successes, int n, double z) {
  if (n < 0 || successes < 0 || successes > n)
    throw std::invalid_argument("Wilson: expected 0 <= successes <= n, got successes = " + std::to_string(successes) +
                                ", n = " + std::to_string(n));
  if (!(z > 0) || !std::isfinite(z)) throw std::invalid_argument("Wilson: expected z > 0, got " + std::to_string(z));
  if (n == 0) return {0.0, 1.0};

  const double nn = n;
  const double p = successes / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double center = (p + z2 / (2.0 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  Interval ci{std::max(0.0, center - half), std::min(1.0, center + half)};
  // At the edges center == half analytically; pin them so rounding cannot leave 1e-17.
  if (successes == 0) ci.low = 0.0;
  if (successes == n) ci.high = 1.0;
  return ci;
}

}  // namespace tts::metrics
