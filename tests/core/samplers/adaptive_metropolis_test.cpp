// Adaptive Metropolis (samplers/adaptive_metropolis.h) on a correlated Gaussian posterior known
// exactly: started from a proposal 100 times too small in one direction and 10^4 in the other,
// the adaptation must reach the target acceptance and the posterior's shape, and the chain must
// still sample the exact posterior; a saved and restored proposal continues bit for bit; aborted
// iterations teach it nothing; degenerate histories keep its covariance definite; freezing stops
// it; invalid options name the field.
//
// The target: log J(theta) = log N(theta; m, C) up to a constant, with m = (1, -2) and
// C = [[1, 9], [9, 100]] (sd 1 and 10, correlation 0.9), and the prior N(0, 10^4 I). The exact
// posterior is N(P^-1 C^-1 m, P^-1) with P = C^-1 + 10^-4 I.

#include <QTest>

#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "samplers/adaptive_metropolis.h"
#include "samplers/metropolis_hastings.h"

namespace bps {
namespace {

const Eigen::Matrix2d kTargetCov = (Eigen::Matrix2d() << 1.0, 9.0, 9.0, 100.0).finished();
const Eigen::Vector2d kTargetMean(1.0, -2.0);
constexpr double kPriorVariance = 1e4;

double LogTarget(const Eigen::VectorXd& theta, Rng&) {
  const Eigen::Vector2d d = theta - kTargetMean;
  return -0.5 * d.dot(kTargetCov.ldlt().solve(d));
}

struct ExactPosterior {
  Eigen::Matrix2d cov;
  Eigen::Vector2d mean;
};

ExactPosterior Exact() {
  const Eigen::Matrix2d precision =
      kTargetCov.inverse() + Eigen::Matrix2d::Identity() / kPriorVariance;
  ExactPosterior exact;
  exact.cov = precision.inverse();
  exact.mean = exact.cov * (kTargetCov.inverse() * kTargetMean);
  return exact;
}

MetropolisHastingsOptions Options(int iterations) {
  MetropolisHastingsOptions options;
  options.iterations = iterations;
  options.prior_mean = Eigen::VectorXd::Zero(2);
  options.prior_cov = Eigen::MatrixXd::Identity(2, 2) * kPriorVariance;
  options.initial_theta = Eigen::VectorXd::Zero(2);
  return options;
}

const Eigen::MatrixXd kPoorSigmaQ = Eigen::MatrixXd::Identity(2, 2) * 0.01;

AdaptiveMetropolisOptions Adaptive(int pre_run) {
  AdaptiveMetropolisOptions options;
  options.pre_run = pre_run;
  return options;
}

std::unique_ptr<MetropolisHastings> Chain(int iterations, const AdaptiveMetropolisOptions& a,
                                          std::uint64_t seed) {
  return std::make_unique<MetropolisHastings>(
      Options(iterations), LogTarget, std::make_unique<AdaptiveMetropolis>(kPoorSigmaQ, a), seed);
}

const AdaptiveMetropolis& ProposalOf(const MetropolisHastings& chain) {
  return static_cast<const AdaptiveMetropolis&>(chain.proposal());
}

class AdaptiveMetropolisTest : public QObject {
  Q_OBJECT

 private slots:
  void ReachesTheTargetAcceptanceAndTheShape() {
    constexpr int kIterations = 40000;
    auto chain = Chain(kIterations, Adaptive(500), 17);
    chain->Initialize();
    while (!chain->done()) chain->Step();
    const auto& samples = chain->samples();
    // Acceptance over the last 10,000 iterations. The Robbins-Monro scale drives the expected
    // acceptance to 0.234; the realised rate over 10,000 correlated indicators has a standard
    // error of about sqrt(0.234 * 0.766 / 10000) * sqrt(2 tau) ~ 0.004 * 3 for the few-step
    // autocorrelation of an accept indicator, so 0.03 is about 2.5 of them, plus the scale's
    // own remaining wander (its step is 4e-3 here).
    int accepted = 0;
    for (int i = kIterations - 9999; i <= kIterations; ++i) accepted += samples[i].accepted;
    const double acceptance = accepted / 10000.0;
    qInfo("acceptance over the last 10,000: %.3f, scale %.3f", acceptance,
          ProposalOf(*chain).scale());
    QVERIFY(std::abs(acceptance - 0.234) < 0.03);
    // The adapted covariance has the posterior's shape: the Robbins-Monro average over the
    // last ~1/lambda = 600 steps of a chain with ESS ~1/20 of its length estimates each
    // variance to about sqrt(2 / 30) ~ 26 % (one sd); 60 % is over two sd. The correlation is
    // estimated far better (0.9 +- 0.05).
    const AdaptiveMetropolis& proposal = ProposalOf(*chain);
    const Eigen::MatrixXd adapted = proposal.proposal_covariance() / proposal.scale();
    const ExactPosterior exact = Exact();
    qInfo("adapted Sigma: [%.3g %.3g; %.3g %.3g]", adapted(0, 0), adapted(0, 1), adapted(1, 0),
          adapted(1, 1));
    QVERIFY(std::abs(adapted(0, 0) / exact.cov(0, 0) - 1.0) < 0.6);
    QVERIFY(std::abs(adapted(1, 1) / exact.cov(1, 1) - 1.0) < 0.6);
    const double correlation = adapted(0, 1) / std::sqrt(adapted(0, 0) * adapted(1, 1));
    QVERIFY(std::abs(correlation - 0.9) < 0.05);
    // From a start 10^4 times too small in the long direction, the pre-run alone cannot have
    // found that shape.
    QVERIFY(adapted(1, 1) > 100.0 * kPoorSigmaQ(1, 1));
  }

  void SamplesTheExactPosterior() {
    // Mean of the second half against the exact posterior mean, within 4 Monte Carlo standard
    // errors (sd / sqrt(ESS), ESS from the chain's own autocorrelation, samplers/chain_summary.h).
    constexpr int kIterations = 40000;
    auto chain = Chain(kIterations, Adaptive(500), 23);
    chain->Initialize();
    while (!chain->done()) chain->Step();
    Eigen::MatrixXd draws(kIterations + 1, 2);
    for (int i = 0; i <= kIterations; ++i) draws.row(i) = chain->samples()[i].theta.transpose();
    const ChainSummary summary = SummarizeDraws(draws, kIterations / 2);
    const ExactPosterior exact = Exact();
    for (int k = 0; k < 2; ++k) {
      const double mcse = summary.posterior_sd[k] / std::sqrt(summary.ess[k]);
      qInfo("theta_%d: mean %.4f, exact %.4f, MCSE %.4f, ESS %.0f", k + 1,
            summary.posterior_mean[k], exact.mean[k], mcse, summary.ess[k]);
      QVERIFY(std::abs(summary.posterior_mean[k] - exact.mean[k]) < 4.0 * mcse);
      // The sd within 15 %: its relative standard error is about 1 / sqrt(2 ESS) < 3 % here.
      QVERIFY(std::abs(summary.posterior_sd[k] / std::sqrt(exact.cov(k, k)) - 1.0) < 0.15);
    }
  }

  void SavedStateContinuesBitForBit() {
    constexpr int kIterations = 1500;
    auto whole = Chain(kIterations, Adaptive(300), 5);
    whole->Initialize();
    while (!whole->done()) whole->Step();
    // The same chain saved at 200 (in the pre-run) and at 900 (adapting), restored into fresh
    // objects and run on.
    for (const int cut : {200, 900}) {
      auto first = Chain(kIterations, Adaptive(300), 5);
      first->Initialize();
      while (first->iterations_done() < cut) first->Step();
      const MetropolisHastingsState saved = first->SaveState();
      auto second = Chain(kIterations, Adaptive(300), 5);
      second->Restore(saved);
      while (!second->done()) second->Step();
      for (int i = 0; i <= kIterations; ++i) {
        QCOMPARE(second->samples()[i].theta, whole->samples()[i].theta);
        QCOMPARE(second->samples()[i].accepted, whole->samples()[i].accepted);
      }
      QCOMPARE(ProposalOf(*second).SaveState(), ProposalOf(*whole).SaveState());
    }
  }

  void AbortedIterationsTeachNothing() {
    AdaptiveMetropolis proposal(kPoorSigmaQ, Adaptive(0));
    const Eigen::VectorXd current = Eigen::VectorXd::Zero(2);
    const Eigen::VectorXd proposed = Eigen::VectorXd::Constant(2, 3.0);
    const std::string before = proposal.SaveState();
    IterationInfo info{0, 1, current, proposed, std::nan(""), false, true};
    for (int i = 0; i < 50; ++i) proposal.Observe(info);
    QCOMPARE(proposal.SaveState(), before);
    // The same proposal outcome, decided, does change it.
    IterationInfo decided{0, 1, current, proposed, -0.5, true, false};
    proposal.Observe(decided);
    QVERIFY(proposal.SaveState() != before);
  }

  void DegenerateHistoryKeepsSigmaDefinite() {
    // A stuck chain (every proposal rejected, the same state 5000 times) shrinks Sigma towards
    // zero; the jitter must keep it positive definite and the proposals finite.
    AdaptiveMetropolis proposal(kPoorSigmaQ, Adaptive(0));
    const Eigen::VectorXd current = Eigen::VectorXd::Constant(2, 1.0);
    Eigen::VectorXd proposed(2);
    Rng rng(3);
    for (int i = 1; i <= 5000; ++i) {
      proposal.Propose(current, rng, &proposed);
      QVERIFY(proposed.allFinite());
      IterationInfo info{0, i, current, proposed, -50.0, false, false};
      proposal.Observe(info);
    }
    const Eigen::MatrixXd cov = proposal.proposal_covariance();
    QCOMPARE(Eigen::LLT<Eigen::MatrixXd>(cov).info(), Eigen::Success);
    QVERIFY(proposal.scale() < 2.38 * 2.38 / 2);  // rejections shrank the scale
  }

  void FreezingStopsTheAdaptation() {
    AdaptiveMetropolisOptions options = Adaptive(10);
    options.freeze_after = 100;
    auto chain = Chain(400, options, 9);
    chain->Initialize();
    while (chain->iterations_done() < 100) chain->Step();
    const AdaptiveMetropolis& proposal = ProposalOf(*chain);
    QVERIFY(!proposal.adapting());
    const Eigen::MatrixXd frozen = proposal.proposal_covariance();
    const double scale = proposal.scale();
    while (!chain->done()) chain->Step();
    QCOMPARE(proposal.proposal_covariance(), frozen);
    QCOMPARE(proposal.scale(), scale);
  }

  void InvalidOptionsNameTheField() {
    const auto error_of = [](AdaptiveMetropolisOptions o) {
      std::string error;
      return o.IsValid(&error) ? std::string() : error;
    };
    AdaptiveMetropolisOptions o;
    QVERIFY(error_of(o).empty());
    o = {};
    o.target_acceptance = 1.0;
    QVERIFY(error_of(o).rfind("target_acceptance", 0) == 0);
    o = {};
    o.step_exponent = 0.5;
    QVERIFY(error_of(o).rfind("step_exponent", 0) == 0);
    o = {};
    o.pre_run = -1;
    QVERIFY(error_of(o).rfind("pre_run", 0) == 0);
    o = {};
    o.jitter = 0.0;
    QVERIFY(error_of(o).rfind("jitter", 0) == 0);
    o = {};
    o.freeze_after = 10;  // before the end of the 5000-iteration pre-run
    QVERIFY(error_of(o).rfind("freeze_after", 0) == 0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             AdaptiveMetropolis(Eigen::MatrixXd::Zero(2, 2), {}));
  }
};

}  // namespace
}  // namespace bps

QTEST_APPLESS_MAIN(bps::AdaptiveMetropolisTest)
#include "adaptive_metropolis_test.moc"
