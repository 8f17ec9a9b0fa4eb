#pragma once
/// The bridge between a linear-Gaussian experiment file and the closed forms of
/// linear_gaussian_exact.h, for the tests that run the experiment's own samplers against the
/// exact posterior.

#include <memory>

#include "experiment/experiment.h"
#include "rollout/episode_source.h"
#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_recursion.h"

namespace bps::testing {

/// The closed forms' problem with the experiment's numbers (plant, sigma, Q, C, horizon,
/// gamma, kappa) and K = 0. Throws std::logic_error unless the experiment has a
/// linear_gaussian plant, a linear Gaussian policy and a quadratic reward.
LinearGaussianProblem ProblemOf(const Experiment& experiment);

/// An episode source whose "return" is log J(theta) / kappa exactly (the closed form by the
/// backward recursion of linear_gaussian_recursion.h, nothing simulated; -infinity where J
/// underflows), so that the one-particle estimate kappa R of the experiment's filter is the exact
/// log J: the runner's code path unchanged, only the estimate exact (SPEC.md 6.4, MH with an
/// exact log-target, through the PMMH runner). `problem` gives the numbers (its kappa must be
/// the experiment's); `policy` is the experiment model's.
class ExactLogJSource final : public EpisodeSource {
 public:
  ExactLogJSource(LinearGaussianProblem problem, const Policy& policy)
      : problem_(std::move(problem)), log_j_(problem_), policy_(policy) {}
  double gamma() const override { return problem_.gamma; }
  int horizon() const override { return problem_.horizon; }
  const Policy& policy() const override { return policy_; }

 private:
  EpisodeOutcome DoRun(const double* theta, const EpisodeRequest&, Rng&, Trajectory*) override;

  LinearGaussianProblem problem_;
  LogJRecursion log_j_;
  const Policy& policy_;
};

/// The factory for ExperimentModel that makes an ExactLogJSource of ProblemOf(experiment).
std::unique_ptr<EpisodeSource> MakeExactLogJSource(const ExperimentModel& model);

}  // namespace bps::testing
