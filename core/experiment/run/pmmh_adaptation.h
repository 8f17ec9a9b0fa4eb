#pragma once
/// What adaptive MCMC (thesis Alg. 8, samplers/adaptive_metropolis.h) has learned in a PMMH
/// run so far: the state a view shows beside the trace plots and summary.json's "adaptation"
/// object. PmmhRunner::adaptation() returns it; plain PMMH runs have none.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "samplers/adaptive_metropolis.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

struct AdaptationSnapshot {
  AdaptiveMetropolisOptions options;  ///< as run (initial_scale resolved)
  int iterations = 0;       ///< iterations done (aborted ones included)
  bool in_pre_run = true;   ///< the next proposal still uses the fixed Sigma_q
  bool adapting = false;    ///< the adaptation is running (after the pre-run, before freezing)
  /// s, the global scale. In the pre-run (where proposals use Sigma_q) its starting value.
  double scale = 0.0;
  /// mu, the adaptation's running mean (d); the initial theta until the pre-run ends (then
  /// the pre-run's mean).
  Eigen::VectorXd mean;
  /// The covariance the next proposal is drawn with (d x d): Sigma_q in the pre-run, s Sigma
  /// after it.
  Eigen::MatrixXd proposal_covariance;
  /// Accepted / decided (not aborted) iterations among the pre-run's first `pre_run` decided
  /// ones, and among those after them; NaN while a phase has no iteration.
  double acceptance_pre_run = 0.0;
  double acceptance_after_pre_run = 0.0;
  int decided_pre_run = 0;        ///< decided iterations counted in the pre-run
  int decided_after_pre_run = 0;  ///< and after it
};

/// The snapshot of a chain whose proposal is `proposal`. The phases are split as the proposal
/// splits them: the first options.pre_run decided iterations (aborted ones teach it nothing).
AdaptationSnapshot SnapshotAdaptation(const AdaptiveMetropolis& proposal,
                                      const std::vector<ChainSample>& samples);

/// One line for `bps run`'s report (ends with '\n'): "adaptive MCMC: final scale 0.41 (from
/// 0.566), acceptance 3.1% in the 5000-iteration pre-run, 23.2% after (target 23.4%)".
std::string AdaptationReportLine(const AdaptationSnapshot& snapshot);

}  // namespace bps
