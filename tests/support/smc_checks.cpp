#include "support/smc_checks.h"

#include <cmath>

#include "support/statistics.h"

namespace bps::testing {

bool SameSmcRun(const TemperedSmc& a, const TemperedSmc& b) {
  if (a.stages().size() != b.stages().size()) return false;
  for (std::size_t s = 0; s < a.stages().size(); ++s) {
    const SmcStageRecord &x = a.stages()[s], &y = b.stages()[s];
    if (x.beta != y.beta || x.ess_fraction != y.ess_fraction || x.accepted != y.accepted ||
        x.moves != y.moves || x.log_evidence != y.log_evidence || x.estimates != y.estimates) {
      return false;
    }
    const SmcPopulation &p = a.populations()[s], &q = b.populations()[s];
    if (p.theta != q.theta || p.weights != q.weights || p.log_j_hat != q.log_j_hat ||
        p.noise.rows() != q.noise.rows() || p.noise.cols() != q.noise.cols() ||
        p.noise != q.noise) {
      return false;
    }
  }
  return true;
}

QStringList EvidenceProblems(const QString& label, const std::vector<double>& ratios,
                             const std::vector<double>& log_zs, double exact_log_evidence) {
  const SampleMoments ratio = Moments(ratios);
  const SampleMoments log_z = Moments(log_zs);
  if (std::abs(ratio.mean - 1.0) <= 4.0 * ratio.standard_error) return {};
  return {QString("%1: Z / Z_exact %2 +- %3 (log Z %4, exact %5)")
              .arg(label)
              .arg(ratio.mean)
              .arg(ratio.standard_error)
              .arg(log_z.mean)
              .arg(exact_log_evidence)};
}

}  // namespace bps::testing
