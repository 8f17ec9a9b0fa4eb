#include "experiment/run/pmmh_adaptation.h"

#include <cmath>
#include <limits>

#include "experiment/run/report_text.h"

namespace bps {

namespace {

double Rate(int accepted, int decided) {
  return decided > 0 ? static_cast<double>(accepted) / decided
                     : std::numeric_limits<double>::quiet_NaN();
}

// "23.2%", or "-" for an empty phase.
std::string Percent(double rate) {
  return std::isnan(rate) ? std::string("-") : internal::Format("%.1f%%", 100.0 * rate);
}

}  // namespace

AdaptationSnapshot SnapshotAdaptation(const AdaptiveMetropolis& proposal,
                                      const std::vector<ChainSample>& samples) {
  AdaptationSnapshot snapshot;
  snapshot.options = proposal.options();
  snapshot.iterations = samples.empty() ? 0 : static_cast<int>(samples.size()) - 1;
  snapshot.adapting = proposal.adapting();
  snapshot.scale = proposal.scale();
  snapshot.mean = proposal.mean();
  snapshot.proposal_covariance = proposal.proposal_covariance();
  int accepted_pre = 0, accepted_after = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].aborted) continue;
    if (snapshot.decided_pre_run < snapshot.options.pre_run) {
      ++snapshot.decided_pre_run;
      accepted_pre += samples[i].accepted;
    } else {
      ++snapshot.decided_after_pre_run;
      accepted_after += samples[i].accepted;
    }
  }
  snapshot.in_pre_run = snapshot.decided_pre_run < snapshot.options.pre_run;
  snapshot.acceptance_pre_run = Rate(accepted_pre, snapshot.decided_pre_run);
  snapshot.acceptance_after_pre_run = Rate(accepted_after, snapshot.decided_after_pre_run);
  return snapshot;
}

std::string AdaptationReportLine(const AdaptationSnapshot& snapshot) {
  const AdaptiveMetropolisOptions& options = snapshot.options;
  return internal::Format(
      "adaptive MCMC: final scale %.4g (from %.4g), acceptance %s in the %d-iteration pre-run, "
      "%s after (target %.1f%%)%s\n",
      snapshot.scale, options.initial_scale, Percent(snapshot.acceptance_pre_run).c_str(),
      options.pre_run, Percent(snapshot.acceptance_after_pre_run).c_str(),
      100.0 * options.target_acceptance,
      snapshot.in_pre_run ? "; the run ended in the pre-run" : "");
}

}  // namespace bps
