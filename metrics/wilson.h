#pragma once
// Wilson score interval for a binomial proportion: the confidence interval for a success rate
// from few episodes (it stays inside [0, 1] and is sensible at 0/n and n/n, unlike the normal
// approximation).

namespace tts::metrics {

// A closed interval of success rates, 0 <= low <= high <= 1.
struct Interval {
  double low = 0.0;
  double high = 1.0;
};

// z of a two-sided 95% interval: the 0.975 quantile of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

// Wilson score interval of `successes` out of `n` at z (default 95%). n = 0 gives [0, 1].
// 0/n has low exactly 0 and n/n has high exactly 1. Throws std::invalid_argument unless
// 0 <= successes <= n and z > 0.
Interval Wilson(int successes, int n, double z = kZ95);

}  // namespace tts::metrics
