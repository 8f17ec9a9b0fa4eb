#pragma once
/// Monte Carlo bookkeeping for the statistical tests (STYLE.md, "Tests that prove something"):
/// tolerances are a number of standard errors computed from the data, never tuned by hand.
/// Independent of the core's chain_summary on purpose, so the samplers' tests do not trust the
/// code they test.

#include <vector>

namespace bps::testing {

struct SampleMoments {
  int count = 0;
  double mean = 0.0;
  double variance = 0.0;        ///< unbiased, denominator count - 1
  double sd = 0.0;
  double standard_error = 0.0;  ///< sd / sqrt(count), of the mean of iid draws
};

SampleMoments Moments(const std::vector<double>& values);

/// The standard error of the variance estimate of iid draws, sqrt((m4 - v^2) / count) with m4 the
/// fourth central moment (delta method; no normality assumed).
double VarianceStandardError(const std::vector<double>& values);

/// The standard error of a correlated chain's mean by non-overlapping batch means: `batches`
/// batches (default floor(sqrt(n))), SE = sd(batch means) / sqrt(batches). Consistent when the
/// batch length is much longer than the chain's autocorrelation time.
double BatchMeansStandardError(const std::vector<double>& chain, int batches = 0);

/// Values [first, end) of a vector.
std::vector<double> Tail(const std::vector<double>& values, int first);

}  // namespace bps::testing
