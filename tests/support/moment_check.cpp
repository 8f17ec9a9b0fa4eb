#include "support/moment_check.h"

#include <QtGlobal>

#include <cmath>

#include "support/statistics.h"

namespace bps::testing {

QString WithinStandardErrors(double estimate, double exact, double standard_error,
                             const QString& label) {
  qInfo("%s: chain %.4f, exact %.4f, SE %.4f", qPrintable(label), estimate, exact,
        standard_error);
  if (std::abs(estimate - exact) < kMomentStandardErrors * standard_error) return QString();
  return QString::asprintf("%s: chain %.4f vs exact %.4f, %g SE = %.4f", qPrintable(label),
                           estimate, exact, kMomentStandardErrors,
                           kMomentStandardErrors * standard_error);
}

QString MomentProblem(const std::vector<double>& values, double exact, const QString& label) {
  return WithinStandardErrors(Moments(values).mean, exact, BatchMeansStandardError(values),
                              label);
}

}  // namespace bps::testing
