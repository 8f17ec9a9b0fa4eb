#pragma once
/// The bridge between a linear-Gaussian experiment file and the closed forms of
/// linear_gaussian_exact.h, for the tests that run the experiment's own samplers against the
/// exact posterior.

#include <cstdint>
#include <memory>
#include <string>

#include "experiment/experiment.h"
#include "rollout/episode_source.h"
#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_recursion.h"

namespace bps::testing {

/// The samplers' two-gain posterior problem (pmmh_adaptive_posterior_test.cpp,
/// pmmh_chains_test.cpp, pmmh_sbc_test.cpp): two states, one action, theta = K = (k_1, k_2),
/// s_{t+1} = [[1, 0.2], [0, 0.9]] s_t + (0.25, 0.5) a_t + w_t, W = 0.01 I, s_1 ~ N((1, 1),
/// 0.25 I), a_t = K s_t + 0.3 e_t, r = -(s' diag(1, 0.5) s + 0.1 a^2), n = 10, gamma = 1,
/// kappa = 0.5, and a PMMH section with the prior N(0, I) and initial theta (0, 0), into which
/// `algorithm` (a JSON object's text: the test's iterations, particles, Sigma_q, ...) is merged
/// (RFC 7386 merge patch). The exact posterior: mean (-0.717, -0.763), sd (0.772, 0.680),
/// correlation -0.256. Parsed and validated (ExperimentError for a bad patch).
Experiment TwoGainExperiment(const std::string& name, std::uint64_t seed,
                             const std::string& algorithm);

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
