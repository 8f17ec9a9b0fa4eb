// Adaptive Metropolis (samplers/adaptive_metropolis.h) on a correlated Gaussian posterior known
// exactly: started from a proposal 100 times too small in one direction and 10^4 in the other,
// the adaptation must reach the target acceptance and the posterior's shape, and the chain must
// still sample the exact posterior; a saved and restored proposal continues bit for bit; aborted
// iterations teach it nothing; degenerate histories keep its covariance definite; freezing stops
// it; invalid options name the field. In ten dimensions (a correlated Gaussian whose sds span
// two decades) every entry of the learned covariance must match the exact one within the Monte
// Carlo error of the Robbins-Monro average, and the acceptance must end at its target.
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
#include "support/statistics.h"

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

// The ten-dimensional target N(m, S): sd_k = 10^(-1 + 2k/9) (0.1 to 10), correlation
// 0.8^|i - j| with the sign of every third coordinate flipped (positive and negative
// correlations), m_k = k - 4.5. With the prior N(0, 10^6 I) the exact posterior is
// N(P^-1 S^-1 m, P^-1), P = S^-1 + 10^-6 I.
constexpr int kTen = 10;
constexpr double kWidePrior = 1e6;

Eigen::MatrixXd TenTargetCov() {
  Eigen::MatrixXd cov(kTen, kTen);
  for (int i = 0; i < kTen; ++i) {
    for (int j = 0; j < kTen; ++j) {
      const double sign = ((i % 3 == 0) == (j % 3 == 0)) ? 1.0 : -1.0;
      cov(i, j) = sign * std::pow(0.8, std::abs(i - j)) * std::pow(10.0, -1.0 + 2.0 * i / 9.0) *
                  std::pow(10.0, -1.0 + 2.0 * j / 9.0);
    }
  }
  return cov;
}

struct TenTarget {
  Eigen::VectorXd mean;
  Eigen::MatrixXd precision;  // S^-1 of the likelihood
  Eigen::VectorXd exact_mean;
  Eigen::MatrixXd exact_cov;
};

TenTarget MakeTenTarget() {
  TenTarget target;
  target.mean = Eigen::VectorXd::LinSpaced(kTen, -4.5, 4.5);
  target.precision = TenTargetCov().inverse();
  const Eigen::MatrixXd posterior_precision =
      target.precision + Eigen::MatrixXd::Identity(kTen, kTen) / kWidePrior;
  target.exact_cov = posterior_precision.inverse();
  target.exact_mean = target.exact_cov * (target.precision * target.mean);
  return target;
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

  void LearnsATenDimensionalCorrelatedCovariance() {
    // From Sigma_q = 0.01 I (the long direction's sd is 10, the short one's 0.1) and the
    // default options (alpha* 0.234, lambda_k = (k + 1)^-0.6, s from 2.38^2 / 10).
    const TenTarget target = MakeTenTarget();
    constexpr int kIterations = 1000000;
    constexpr int kPreRun = 1000;
    MetropolisHastingsOptions options;
    options.iterations = kIterations;
    options.prior_mean = Eigen::VectorXd::Zero(kTen);
    options.prior_cov = Eigen::MatrixXd::Identity(kTen, kTen) * kWidePrior;
    options.initial_theta = Eigen::VectorXd::Zero(kTen);
    const auto log_target = [&target](const Eigen::VectorXd& theta, Rng&) {
      const Eigen::VectorXd d = theta - target.mean;
      return -0.5 * d.dot(target.precision * d);
    };
    AdaptiveMetropolisOptions adaptive;
    adaptive.pre_run = kPreRun;
    MetropolisHastings chain(options, log_target,
                             std::make_unique<AdaptiveMetropolis>(
                                 Eigen::MatrixXd::Identity(kTen, kTen) * 0.01, adaptive),
                             41);
    const AdaptiveMetropolis& proposal = ProposalOf(chain);
    // The window the checks average over: the last 200,000 iterations.
    constexpr int kWindow = 200000;
    constexpr int kWindowStart = kIterations - kWindow;
    chain.Initialize();
    double log_scale_at_window = 0.0;
    while (!chain.done()) {
      if (chain.iterations_done() == kWindowStart) log_scale_at_window = std::log(proposal.scale());
      chain.Step();
    }
    const std::vector<ChainSample>& samples = chain.samples();

    // Robbins-Monro step at the end; every k counts (nothing aborted).
    const double lambda_end = std::pow(kIterations - kPreRun + 1.0, -adaptive.step_exponent);
    double lambda_sum = 0.0;
    for (int i = kWindowStart + 1; i <= kIterations; ++i) {
      lambda_sum += std::pow(i - kPreRun + 1.0, -adaptive.step_exponent);
    }

    // Acceptance over the window. Summing the scale's update over it, sum_k lambda_k (alpha_k -
    // alpha*) = the change of log s, so the lambda-weighted mean of alpha_k = min(1, ratio) is
    // alpha* + (change of log s) / sum lambda exactly; the accept indicators average alpha_k
    // with a Monte Carlo error whose standard error comes from batch means (they are
    // autocorrelated through the chain). Tolerance: that bias plus 4 standard errors.
    std::vector<double> accepted(kWindow);
    for (int i = 0; i < kWindow; ++i) accepted[i] = samples[kWindowStart + 1 + i].accepted;
    const double acceptance = testing::Moments(accepted).mean;
    const double acceptance_se = testing::BatchMeansStandardError(accepted);
    const double drift =
        std::abs(std::log(proposal.scale()) - log_scale_at_window) / lambda_sum;
    qInfo("10-d: acceptance over the last %d: %.4f (SE %.4f, scale drift %.4f), scale %.4f",
          kWindow, acceptance, acceptance_se, drift, proposal.scale());
    QVERIFY(std::abs(acceptance - adaptive.target_acceptance) < drift + 4.0 * acceptance_se);

    // The learned Sigma (proposals are s Sigma) against the exact posterior covariance S,
    // entry by entry. Sigma is the Robbins-Monro average of y_t = (theta_i - mu_i)(theta_j -
    // mu_j) with weights lambda (1 - lambda)^age, lambda = lambda_end over its memory of
    // ~1/lambda = 4000 steps; for independent draws that average has the variance of a mean of
    // n_eff = (2 - lambda) / lambda draws, and for the chain's correlated draws n_eff is that
    // divided by y's integrated autocorrelation time tau_ij. The sd of the entry is then
    // sqrt((S_ii S_jj + S_ij^2) / n_eff) (the variance of y for a Gaussian), with tau_ij
    // measured by batch means of y over the window: tau = n SE^2 / Var(y). Tolerance 4 sd per
    // entry (55 entries: a false alarm about 0.3 % of seeds).
    const Eigen::MatrixXd learned = proposal.proposal_covariance() / proposal.scale();
    const Eigen::MatrixXd& exact = target.exact_cov;
    int checked = 0;
    double worst = 0.0;
    Eigen::MatrixXd sds = Eigen::MatrixXd::Zero(kTen, kTen);
    double fewest = 1e300, most = 0.0;  // n_eff's range, for the log
    for (int i = 0; i < kTen; ++i) {
      for (int j = 0; j <= i; ++j) {
        std::vector<double> y(kWindow);
        for (int t = 0; t < kWindow; ++t) {
          const Eigen::VectorXd& theta = samples[kWindowStart + 1 + t].theta;
          y[t] = (theta[i] - target.exact_mean[i]) * (theta[j] - target.exact_mean[j]);
        }
        const double variance_y = exact(i, i) * exact(j, j) + exact(i, j) * exact(i, j);
        const double se = testing::BatchMeansStandardError(y);
        const double tau = kWindow * se * se / variance_y;
        const double n_eff = (2.0 - lambda_end) / lambda_end / tau;
        const double sd = std::sqrt(variance_y / n_eff);
        sds(i, j) = sd;
        fewest = std::min(fewest, n_eff);
        most = std::max(most, n_eff);
        const double error = std::abs(learned(i, j) - exact(i, j));
        worst = std::max(worst, error / sd);
        QVERIFY2(error < 4.0 * sd,
                 qPrintable(QString::asprintf("Sigma(%d, %d) = %.5g, exact %.5g, sd %.3g "
                                              "(tau %.1f, n_eff %.0f)",
                                              i, j, learned(i, j), exact(i, j), sd, tau, n_eff)));
        ++checked;
      }
    }
    QCOMPARE(checked, 55);
    // The check has power: an uncorrelated Sigma with the right variances would fail every
    // neighbouring entry (correlation +-0.8), and Sigma_q = 0.01 I every variance but the
    // smallest (0.01 exactly: its tolerance is 4 sd of it).
    for (int i = 1; i < kTen; ++i) QVERIFY(std::abs(exact(i, i - 1)) > 4.0 * sds(i, i - 1));
    for (int i = 1; i < kTen; ++i) QVERIFY(std::abs(exact(i, i) - 0.01) > 4.0 * sds(i, i));
    qInfo("10-d: worst entry %.2f sd, n_eff %.0f .. %.0f; learned sd range %.3g .. %.3g (exact "
          "%.3g .. %.3g)", worst, fewest, most,
          std::sqrt(learned(0, 0)), std::sqrt(learned(9, 9)), std::sqrt(exact(0, 0)),
          std::sqrt(exact(9, 9)));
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
