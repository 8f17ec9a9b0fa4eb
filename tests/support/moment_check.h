#pragma once
/// A chain's estimate against an exact value, within Monte Carlo error: the check the sampler
/// tests make of means, variances and covariances against a grid posterior.

#include <QString>

#include <vector>

namespace bps::testing {

/// 4 standard errors: a 6e-5 chance per check (two-sided, Gaussian) of a false alarm.
inline constexpr double kMomentStandardErrors = 4.0;

/// "" when |estimate - exact| < kMomentStandardErrors * standard_error, else the message
/// naming `label`; logs "label: chain E, exact X, SE S" with qInfo either way.
QString WithinStandardErrors(double estimate, double exact, double standard_error,
                             const QString& label);

/// The same for the mean of correlated chain draws `values`, its standard error by batch means
/// (statistics.h). A variance or covariance is checked as the mean of (x - m)^2 or
/// (x1 - m1)(x2 - m2) centred at the exact mean.
QString MomentProblem(const std::vector<double>& values, double exact, const QString& label);

}  // namespace bps::testing
