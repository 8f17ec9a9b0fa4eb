// Simulation-based calibration (Talts, Betancourt, Simpson, Vehtari and Gelman 2018, "Validating
// Bayesian inference algorithms with simulation-based calibration") of the PMMH samplers an
// experiment file builds (MakePmmhSampler: plain and adaptive, with the exact log J and with the
// particle filter, and correlated pseudo-marginal with the filter), on the two-gain linear-Gaussian plant (SPEC.md 3.4), issue 12 point 6.
//
// The target pi(theta) ~ mu(theta) J(theta), J = E[exp(kappa R)], has no data vector; the
// control-as-inference construction makes it an exact posterior of a generative model. The
// quadratic reward r = -(s'Qs + a'Ca) is <= 0 (Q and C are positive semi-definite, which the
// experiment's validation enforces, and the failure reward is negative), so R <= 0 and
// exp(kappa R) is in (0, 1]: it is P(O = 1 | trajectory) of a binary "optimality" event O, and
// p(theta | O = 1) = mu(theta) J(theta) / Z with Z = E_mu[J]. The generator draws theta* ~ mu,
// runs one episode under theta*, draws O ~ Bernoulli(exp(kappa R)) and keeps theta* when O = 1
// (rejection): the kept theta* are exact posterior draws. initTestCase checks the generator: its
// acceptance fraction against the grid's Z and the kept draws' mean against the grid's posterior
// mean (support/grid_posterior.h), each within 4 standard errors.
//
// For each kept theta*_s (s = 1..S) a fresh chain (its own seed, started at the prior mean, never
// at theta*) runs `burn-in + L thin` iterations; every thin-th draw after the burn-in gives L = 99
// draws, and the rank of each component of theta*_s among them (0..L) is uniform on 0..L when the
// chain's draws are posterior draws. The thinning is 2 tau, tau = n / ESS (minimum over the two
// gains) of a pilot chain of the same case (its own seed, n = 20,000 after the burn-in): draws 2
// tau apart are close to independent (an AR(1)-like chain's correlation there is ~e^-4), which
// SBC needs, since strongly correlated draws pile ranks up at 0 and L even for an exact sampler.
// The L + 1 = 100 ranks fall in B = 10 bins of 10; uniformity is a chi-square test with B - 1 = 9
// degrees of freedom at alpha = 0.001 per parameter and case. With 2 parameters and the cases
// that must pass (plain and adaptive, exact and filter, and correlated: 5), Bonferroni bounds the
// chance of any false alarm by 10 alpha = 1% (the seeds are fixed, so the test is deterministic;
// alpha says how unlucky a seed would have to be to fail a correct sampler).
//
// Power: the same sampler targeting a wrong posterior (the prior ignored) must fail the same
// test (RanksAreUniform_data says why not kappa doubled). Every case prints its chi-square
// statistics, p-values and rank histograms, its thinning, acceptance and time (qDebug), and the
// mean over replicates of the sd of a chain's L draws over the posterior's sd (about 1 for a
// calibrated chain; below 1 for chains that do not cover the posterior, above for too wide a
// target).
#include <QElapsedTimer>
#include <QTest>

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "experiment/run/pmmh_run.h"
#include "rollout/random.h"
#include "samplers/adaptive_metropolis.h"
#include "samplers/chain_summary.h"
#include "support/experiment_access.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_experiment.h"
#include "support/statistics.h"

namespace bps {
namespace {

// The samplers' two-gain problem (support/linear_gaussian_experiment.h): prior N(0, I), kappa
// 0.5; exact posterior mean (-0.717, -0.763), sd (0.772, 0.680): shifted by about 0.75 prior sds
// and narrower, so a sampler of the prior alone would fail. Each case merges its algorithm
// fragment into this section (Sigma_q here only for initTestCase's generator, which needs none);
// "iterations" is set per case from the pilot.
constexpr char kAlgorithm[] =
    R"({"chains": 1, "iterations": 1, "particles": 1, "proposal_cov": [[1, 0], [0, 1]]})";

constexpr int kDraws = 99;        // L: ranks 0..99
constexpr int kBins = 10;         // B: 10 ranks a bin
constexpr int kReplicates = 300;  // S: 30 expected per bin
constexpr double kAlpha = 0.001;  // per parameter and case (see the file comment)
constexpr int kBurnIn = 1000;     // covers the adaptive cases' pre-run of 500 and as many again
constexpr int kPilot = 20000;     // the pilot's iterations after the burn-in
constexpr std::uint64_t kGeneratorSeed = 2018;
constexpr std::uint64_t kPilotSeed = 99;
constexpr std::uint64_t kFirstReplicateSeed = 1000;

Experiment WithAlgorithm(const std::string& fragment) {
  nlohmann::json algorithm = nlohmann::json::parse(kAlgorithm);
  algorithm.merge_patch(nlohmann::json::parse(fragment));
  return testing::TwoGainExperiment("sbc", 1, algorithm.dump());
}

std::unique_ptr<ExperimentModel> ModelOf(const Experiment& experiment, bool exact) {
  if (exact) return std::make_unique<ExperimentModel>(experiment, testing::MakeExactLogJSource);
  return std::make_unique<ExperimentModel>(experiment);
}

struct Chain {
  std::vector<ChainSample> samples;
  double scale = 1.0;  // the adaptive proposal's final global scale s (1 for the random walk)
};

Chain RunChain(const ExperimentModel& model, std::uint64_t seed) {
  std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(model, seed);
  sampler->Initialize();
  while (!sampler->done()) sampler->Step();
  Chain chain;
  chain.samples = sampler->samples();
  if (const auto* adaptive = dynamic_cast<const AdaptiveMetropolis*>(&sampler->proposal())) {
    chain.scale = adaptive->scale();
  }
  return chain;
}

struct ChiSquare {
  double statistic = 0.0;
  double p_value = 1.0;
  std::array<int, kBins> counts{};
};

// Pearson's statistic of rank counts against the uniform S / B per bin, B - 1 degrees of freedom.
ChiSquare UniformityTest(const std::vector<int>& ranks) {
  ChiSquare test;
  for (int rank : ranks) ++test.counts[rank / ((kDraws + 1) / kBins)];
  const double expected = static_cast<double>(ranks.size()) / kBins;
  for (int count : test.counts) {
    test.statistic += (count - expected) * (count - expected) / expected;
  }
  test.p_value = boost::math::cdf(
      boost::math::complement(boost::math::chi_squared(kBins - 1), test.statistic));
  return test;
}

QString Histogram(const ChiSquare& test) {
  QString text;
  for (int count : test.counts) text += QString::number(count) + " ";
  return text.trimmed();
}

}  // namespace

class PmmhSbcTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void ChiSquareOfKnownCounts();
  void RanksAreUniform_data();
  void RanksAreUniform();

 private:
  std::vector<Eigen::Vector2d> truths_;  // the kept theta*, exact posterior draws
  testing::GridPosterior exact_;
};

void PmmhSbcTest::initTestCase() {
  const Experiment experiment = WithAlgorithm("{}");
  const PmmhSpec& spec = testing::PmmhOf(experiment);
  exact_ = testing::ExactGridPosterior(
      testing::ProblemOf(experiment), spec.mh.prior_mean, spec.mh.prior_cov,
      testing::PriorBox(spec.mh.prior_mean, spec.mh.prior_cov, 8.0), 0.05);
  const testing::GridPosterior& exact = exact_;
  const double z = std::exp(exact.log_evidence);
  qInfo("exact posterior: mean (%.4f, %.4f), sd (%.4f, %.4f); prior mean (0, 0), sd (1, 1); "
        "Z = E_prior[J] = %.4f",
        exact.mean[0], exact.mean[1], std::sqrt(exact.cov(0, 0)), std::sqrt(exact.cov(1, 1)), z);

  {
    // Var(log J_hat) of one rollout (N = 1) at the posterior mean, for the report.
    const ExperimentModel model(experiment);
    Rng rng(5);
    std::vector<double> log_j_hat;
    for (int i = 0; i < 20000; ++i) {
      log_j_hat.push_back(experiment.kappa *
                          model.episode_source().Run(exact.mean.data(), rng).discounted_return);
    }
    qInfo("Var(log J_hat), N = 1, at the posterior mean: %.3f",
          testing::Moments(log_j_hat).variance);
  }
  // The generator: theta* ~ N(m_mu, Sigma_mu), one simulated episode, kept with probability
  // exp(kappa R).
  const ExperimentModel model(experiment);
  const Eigen::MatrixXd factor = spec.mh.prior_cov.llt().matrixL();
  Rng rng(kGeneratorSeed);
  long long proposed = 0;
  double largest_return = -INFINITY;
  while (static_cast<int>(truths_.size()) < kReplicates) {
    Eigen::Vector2d z_draw(StandardNormal(rng), StandardNormal(rng));
    const Eigen::Vector2d theta = spec.mh.prior_mean + factor * z_draw;
    const EpisodeOutcome outcome = model.episode_source().Run(theta.data(), rng);
    ++proposed;
    largest_return = std::max(largest_return, outcome.discounted_return);
    if (Uniform01(rng) < std::exp(experiment.kappa * outcome.discounted_return)) {
      truths_.push_back(theta);
    }
  }
  // exp(kappa R) is a probability only when R <= 0 (the file comment).
  QVERIFY2(largest_return <= 0.0, qPrintable(QString::number(largest_return)));
  const double fraction = static_cast<double>(kReplicates) / proposed;
  qInfo("generator: kept %d of %lld proposed (%.4f; Z %.4f)", kReplicates, proposed, fraction, z);
  // The fraction kept estimates Z; the number proposed until S are kept is negative-binomial, so
  // S / proposed has a relative sd of about sqrt((1 - Z) / S); 4 sd.
  QVERIFY2(std::abs(fraction / z - 1.0) < 4.0 * std::sqrt((1.0 - z) / kReplicates),
           qPrintable(QString::asprintf("kept %.4f, Z %.4f", fraction, z)));
  // The kept draws' mean against the posterior's, 4 SE of the mean of S iid draws.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& theta : truths_) mean += theta / kReplicates;
  for (int j = 0; j < 2; ++j) {
    const double se = std::sqrt(exact.cov(j, j) / kReplicates);
    qInfo("kept theta*, k_%d: mean %.4f, exact %.4f, SE %.4f", j + 1, mean[j], exact.mean[j], se);
    QVERIFY(std::abs(mean[j] - exact.mean[j]) < 4.0 * se);
  }
}

void PmmhSbcTest::ChiSquareOfKnownCounts() {
  // The test's own statistic before it judges the samplers. Ranks spread evenly: 0. All in one
  // bin of S = 300: (270^2 + 9 * 30^2) / 30 = 2700. Counts 40, 20, then 30s: (100 + 100) / 30.
  std::vector<int> even, one_bin, two_off;
  for (int i = 0; i < 300; ++i) {
    even.push_back(i % 100);
    one_bin.push_back(5);
    two_off.push_back(i < 40 ? 0 : i < 60 ? 10 : 20 + (i - 60) % 80);
  }
  QCOMPARE(UniformityTest(even).statistic, 0.0);
  QCOMPARE(UniformityTest(even).p_value, 1.0);
  QVERIFY(std::abs(UniformityTest(one_bin).statistic - 2700.0) < 1e-9);
  QVERIFY(std::abs(UniformityTest(two_off).statistic - 200.0 / 30.0) < 1e-12);
  // The critical value of chi-square(9) at 0.001, 27.877 in the published tables (to 3 decimals).
  const double critical =
      boost::math::quantile(boost::math::complement(boost::math::chi_squared(9), 0.001));
  QVERIFY(std::abs(critical - 27.877) < 5e-4);
}

void PmmhSbcTest::RanksAreUniform_data() {
  QTest::addColumn<QString>("algorithm");  // merged into kAlgorithm
  QTest::addColumn<bool>("exact");         // the exact log J (else the particle filter)
  QTest::addColumn<bool>("uniform");       // the ranks must be uniform (else: must be rejected)
  // One case a line. The plain chains' Sigma_q: 1.5 I with the exact log J (about 2.38^2 / 2
  // times the posterior's covariance), 0.5 I with the filter (smaller steps suit a noisy
  // estimate). The adaptive exact chain starts from 0.01 I, 8 times too small in sd, and must
  // adapt. The adaptive N = 1 chain targets an acceptance of 0.1, not the default 0.234: with
  // Var(log J_hat) ~ 3.9 at N = 1 (printed by initTestCase) even tiny steps are accepted only
  // ~20% of the time, so Robbins-Monro chasing 0.234 shrinks the scale without end, and the
  // chains do not cover the posterior at this length. Measured here (S = 300, thin 2 tau): the
  // default target from 0.01 I gave chi-square 95.7 (a chain's draws' sd 0.70 of the
  // posterior's, final scale 0.68), from 0.5 I 36.9 (sd 0.82); target 0.1 from 0.01 I 28.1
  // (sd 0.89), from 0.5 I the case below, which passes (sd 0.98).
  // The correlated chain ("rho": 0.9, the estimator's normals moved by a Crank-Nicolson step;
  // needs a simulated plant, so the filter only) with N = 1. With N = 10 it passes too
  // (chi-square 15.0 and 6.3) but takes 17-21 s, half of the rest of this test, so it is
  // left to pmmh_correlated_test.cpp's moment checks.
  // The power case: the prior ignored (N(0, 100 I), flat where J lives), so the sampler's
  // posterior is J alone, some 2-3 times wider. (Doubling kappa is no test here: this
  // problem's posterior barely moves with kappa -- mean (-0.68, -0.78), sd (0.79, 0.66) at
  // kappa 1 against (-0.72, -0.76), (0.77, 0.68) at 0.5 -- and such a sampler passed.)
  QTest::newRow("plain, exact") << R"({"proposal_cov": [[1.5, 0], [0, 1.5]]})" << true << true;
  QTest::newRow("plain, filter N = 1") << R"({"proposal_cov": [[0.5, 0], [0, 0.5]]})" << false << true;
  QTest::newRow("adaptive, exact") << R"({"adaptive": true, "pre_run": 500, "proposal_cov": [[0.01, 0], [0, 0.01]]})" << true << true;
  QTest::newRow("adaptive, filter N = 1") << R"({"adaptive": true, "pre_run": 500, "target_acceptance": 0.1, "proposal_cov": [[0.5, 0], [0, 0.5]]})" << false << true;
  QTest::newRow("correlated rho 0.9, filter N = 1") << R"({"rho": 0.9, "proposal_cov": [[0.5, 0], [0, 0.5]]})" << false << true;
  QTest::newRow("power: plain, exact, prior ignored") << R"({"prior_cov": [[100, 0], [0, 100]], "proposal_cov": [[6, 0], [0, 6]]})" << true << false;
}

void PmmhSbcTest::RanksAreUniform() {
  QFETCH(QString, algorithm);
  QFETCH(bool, exact);
  QFETCH(bool, uniform);
  QElapsedTimer timer;
  timer.start();

  // The pilot: tau of the case's chain, hence the thinning.
  Experiment experiment = WithAlgorithm(algorithm.toStdString());
  testing::PmmhOf(experiment).mh.iterations = kBurnIn + kPilot;
  std::unique_ptr<ExperimentModel> model = ModelOf(experiment, exact);
  const std::vector<ChainSample> pilot = RunChain(*model, kPilotSeed).samples;
  double ess = INFINITY;
  for (int j = 0; j < 2; ++j) {
    std::vector<double> values;
    for (std::size_t i = kBurnIn + 1; i < pilot.size(); ++i) values.push_back(pilot[i].theta[j]);
    ess = std::min(ess, EffectiveSampleSize(values));
  }
  const double tau = kPilot / ess;
  const int thin = static_cast<int>(std::ceil(2.0 * tau));

  // The replicates.
  testing::PmmhOf(experiment).mh.iterations = kBurnIn + kDraws * thin;
  model = ModelOf(experiment, exact);
  std::vector<int> ranks[2];
  long long accepted = 0;
  double sd_ratio[2] = {0.0, 0.0};  // mean over replicates of sd(kept draws) / posterior sd
  double scale = 0.0;               // mean final adaptive scale
  for (int s = 0; s < kReplicates; ++s) {
    const Chain run = RunChain(*model, kFirstReplicateSeed + s);
    const std::vector<ChainSample>& chain = run.samples;
    for (int j = 0; j < 2; ++j) {
      int rank = 0;
      std::vector<double> kept;
      for (int l = 1; l <= kDraws; ++l) {
        const double draw = chain[kBurnIn + l * thin].theta[j];
        rank += draw < truths_[s][j];
        kept.push_back(draw);
      }
      ranks[j].push_back(rank);
      sd_ratio[j] += testing::Moments(kept).sd / std::sqrt(exact_.cov(j, j)) / kReplicates;
    }
    for (const ChainSample& sample : chain) accepted += sample.accepted;
    scale += run.scale / kReplicates;
  }
  const double seconds = timer.nsecsElapsed() * 1e-9;
  const double acceptance = static_cast<double>(accepted) /
                            (static_cast<double>(kReplicates) * (kBurnIn + kDraws * thin));
  qDebug("%s: pilot ESS %.0f of %d (tau %.1f), thin %d, %d iterations a chain, acceptance %.3f, "
         "sd of a chain's draws / posterior sd %.3f, %.3f, final scale %.3g, %.1f s",
         QTest::currentDataTag(), ess, kPilot, tau, thin, kBurnIn + kDraws * thin, acceptance,
         sd_ratio[0], sd_ratio[1], scale, seconds);
  const double critical =
      boost::math::quantile(boost::math::complement(boost::math::chi_squared(kBins - 1), kAlpha));
  bool any_rejected = false;
  for (int j = 0; j < 2; ++j) {
    const ChiSquare test = UniformityTest(ranks[j]);
    qDebug("%s, k_%d: chi-square %.2f (critical %.2f at alpha %g, 9 dof), p %.3g, bins [%s]",
           QTest::currentDataTag(), j + 1, test.statistic, critical, kAlpha, test.p_value,
           qPrintable(Histogram(test)));
    const bool rejected = test.statistic > critical;
    any_rejected = any_rejected || rejected;
    if (uniform) {
      QVERIFY2(!rejected, qPrintable(QString::asprintf("k_%d: chi-square %.2f > %.2f", j + 1,
                                                       test.statistic, critical)));
    }
  }
  if (!uniform) QVERIFY2(any_rejected, "the wrong posterior passed the uniformity test");
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhSbcTest)
#include "pmmh_sbc_test.moc"
