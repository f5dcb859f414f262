#pragma once
// Significance tests for comparing methods on the same trials and policies across training
// seeds: exact McNemar test (success), Student-t intervals and tests (smoothness, means over
// seeds) and the Holm-Bonferroni correction for a family of comparisons. Pure functions;
// docs/LEARNING.md, "Statistics".
#include <cstddef>
#include <vector>

namespace sfgm {

// Exact two-sided McNemar test on the discordant pairs of a paired binary outcome:
// b = pairs where only the first method succeeds, c = only the second. Under the null,
// b ~ Binomial(b + c, 1/2); p = min(1, 2 P(X <= min(b, c))). p = 1 when b + c = 0.
double mcnemar_exact_p(int b, int c);

// Student's t distribution with `degrees` > 0 degrees of freedom.
double student_t_cdf(double t, double degrees);
// Two-sided (1 - alpha) quantile: P(|T| <= q) = 1 - alpha.
double student_t_quantile(double degrees, double alpha = 0.05);

// Mean of `values` with the half-width of its (1 - alpha) Student-t interval (n - 1
// degrees of freedom) and the two-sided p-value of "mean = 0". With n < 2 or no spread the
// half-width is 0 and p is 1: the t test is undefined, so no evidence is claimed (two seeds
// that gave identical figures are not proof of anything).
struct MeanInterval {
  std::size_t n = 0;
  double mean = 0.0;
  double stddev = 0.0;      // sample standard deviation
  double half_width = 0.0;  // mean +- half_width
  double p_value = 1.0;     // two-sided one-sample t test of mean 0
  double low() const { return mean - half_width; }
  double high() const { return mean + half_width; }
};
MeanInterval mean_interval(const std::vector<double>& values, double alpha = 0.05);

// Wilson score interval of a binomial proportion, successes of n at the (1 - alpha) level
// (z = 1.96 for the default): [low, high] within [0, 1]; [0, 1] when n is 0.
struct Proportion {
  double share = 0.0, low = 0.0, high = 1.0;
};
Proportion wilson_interval(int successes, int n, double z = 1.959963984540054);
// Holm-Bonferroni step-down correction of m = p_values.size() comparisons: the adjusted
// p-values (in the input order), p_adj(i) = max over the j ranked no later than i of
// min(1, (m - rank_j) p_j). A comparison is significant at family-wise level alpha when its
// adjusted p-value is < alpha.
std::vector<double> holm_adjusted(const std::vector<double>& p_values);

}  // namespace sfgm
