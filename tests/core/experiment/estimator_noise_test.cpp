// The estimator's noise at the point estimate (issue 12, point 3): the sample variance of
// log J_hat agrees with the exact variance on the linear-Gaussian plant at N = 1 (where
// log J_hat = kappa R is minus a Gaussian quadratic form, whose cumulants are known) within the
// Monte Carlo error of R draws; the N suggestion's arithmetic and the advice follow the rules
// of estimator_noise.h; the run's estimator is the experiment's filter; and on a device no
// episode is run.

#include <QTest>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "core/rollout/fake_episode_source.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/estimator_noise.h"
#include "experiment/run/pmmh_run.h"
#include "filters/particle_filter.h"
#include "rollout/random.h"
#include "support/experiment_access.h"
#include "support/linear_gaussian_exact.h"

namespace bps {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The second and fourth cumulants of kappa R = -z'Mz, z ~ N(m, S) (linear_gaussian_exact.h):
// for a Gaussian quadratic form, kappa_r = 2^(r-1) (r-1)! (tr((SM)^r) + r m'M (SM)^(r-1) m)
// (Mathai and Provost 1992, Thm 3.2b.2); the sign of the form does not change even cumulants.
struct Cumulants {
  double second = 0.0;  // the variance
  double fourth = 0.0;
};

Cumulants QuadraticFormCumulants(const testing::LinearGaussianProblem& problem) {
  const testing::GaussianFactor z = testing::TrajectoryDistribution(problem);
  const Eigen::MatrixXd M = testing::RewardWeight(problem);
  const Eigen::MatrixXd SM = z.Covariance() * M;
  const Eigen::MatrixXd SM2 = SM * SM;
  const Eigen::MatrixXd SM3 = SM2 * SM;
  const Eigen::VectorXd Mm = M * z.mean;
  Cumulants result;
  result.second = 2.0 * (SM2.trace() + 2.0 * Mm.dot(SM * z.mean));
  result.fourth = 48.0 * ((SM2 * SM2).trace() + 4.0 * Mm.dot(SM3 * z.mean));
  return result;
}

// The sd of the unbiased sample variance of R independent draws: Var(s^2) = kappa_4 / R +
// 2 kappa_2^2 / (R - 1), exact for any distribution with those cumulants.
double SampleVarianceSd(const Cumulants& c, int repeats) {
  return std::sqrt(c.fourth / repeats + 2.0 * c.second * c.second / (repeats - 1));
}

}  // namespace

class EstimatorNoiseTest : public QObject {
  Q_OBJECT
 private slots:
  void TheExactCumulantsMatchADirectSimulation();
  void TheVarianceAtOneParticleIsTheExactOne();
  void SuggestedParticlesIsTheArithmetic();
  void TheAdviceFollowsTheVariance();
  void NonFiniteEstimatesMakeTheVarianceInfinite();
  void TheReportLineGivesTheFigureAndTheAdvice();
  void TheRunsEstimatorIsTheExperimentsFilter();
  void OnADeviceNoEpisodeRuns();
  void TheSeedIsNoChainsSeed();
  void TheCorrelatedLogRatioVarianceIsTheExactOne();
  void TheCorrelatedFigureAppearsWhereItMatters();
};

void EstimatorNoiseTest::TheExactCumulantsMatchADirectSimulation() {
  // The test's own formula, checked against draws of z = m + G xi made here (not through the
  // core): 200,000 draws of -z'Mz, whose sample variance has sd SampleVarianceSd; 4 sd with a
  // fixed seed.
  testing::LinearGaussianProblem problem =
      testing::ScalarSamplerProblem().WithTheta(Eigen::VectorXd::Constant(1, -1.0));
  const testing::GaussianFactor z = testing::TrajectoryDistribution(problem);
  const Eigen::MatrixXd M = testing::RewardWeight(problem);
  const Cumulants exact = QuadraticFormCumulants(problem);
  Rng rng(2024);
  constexpr int kDraws = 200000;
  std::vector<double> values(kDraws);
  Eigen::VectorXd xi(z.factor.cols());
  double sum = 0.0;
  for (double& value : values) {
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi[i] = StandardNormal(rng);
    const Eigen::VectorXd draw = z.mean + z.factor * xi;
    value = -draw.dot(M * draw);
    sum += value;
  }
  const double mean = sum / kDraws;
  double squares = 0.0;
  for (const double value : values) squares += (value - mean) * (value - mean);
  const double variance = squares / (kDraws - 1);
  const double sd = SampleVarianceSd(exact, kDraws);
  qInfo("exact Var(kappa R) %.5f, simulated %.5f (sd %.5f)", exact.second, variance, sd);
  QVERIFY(exact.second > 0.1);  // a problem with noise worth measuring
  QVERIFY(std::abs(variance - exact.second) < 4.0 * sd);
}

void EstimatorNoiseTest::TheVarianceAtOneParticleIsTheExactOne() {
  // With N = 1 the filter's log J_hat is kappa R of one rollout, so Var(log J_hat) is the
  // exact Var(kappa R); the sample variance of R estimates is within 4 of its own sd
  // (SampleVarianceSd, which includes the quadratic form's heavier-than-Gaussian tail) of it,
  // at the default R and at a large one. Two problems: the scalar sampler problem near its
  // posterior mean (Var ~0.8) and the filter tests' two-state plant over 50 steps.
  const std::vector<testing::LinearGaussianProblem> problems = {
      testing::ScalarSamplerProblem().WithTheta(Eigen::VectorXd::Constant(1, -1.0)),
      testing::DampedDoubleIntegrator(50, 1.0)};
  int seed = 5;
  for (const testing::LinearGaussianProblem& problem : problems) {
    const testing::LinearGaussianRollout rollout(problem);
    ParticleFilterOptions options;
    options.particles = 1;
    ParticleFilter filter(rollout.model(), options);
    const Cumulants exact = QuadraticFormCumulants(problem);
    for (const int repeats : {kEstimatorNoiseRepeats, 4096}) {
      const EstimatorNoise noise =
          MeasureEstimatorNoise(filter, problem.kappa, problem.theta(), repeats, seed++);
      const double sd = SampleVarianceSd(exact, repeats);
      qInfo("R = %d: Var(log J_hat) %.4f, exact %.4f, sd %.4f (Gaussian rule %.4f)", repeats,
            noise.log_j_hat_variance, exact.second, sd, noise.MonteCarloSd());
      QVERIFY(noise.measured);
      QCOMPARE(noise.repeats, repeats);
      QCOMPARE(noise.finite, repeats);
      QCOMPARE(noise.particles, 1);
      QVERIFY(std::abs(noise.log_j_hat_variance - exact.second) < 4.0 * sd);
      // The reported Monte Carlo sd is the Gaussian rule var sqrt(2 / (R - 1)).
      QCOMPARE(noise.MonteCarloSd(), noise.log_j_hat_variance * std::sqrt(2.0 / (repeats - 1)));
    }
  }
}

void EstimatorNoiseTest::SuggestedParticlesIsTheArithmetic() {
  // ceil(N var / 1.5), at least 1, at most INT_MAX.
  QCOMPARE(SuggestedParticles(1, 1.27), 1);     // ceil(0.847)
  QCOMPARE(SuggestedParticles(10, 3.0), 20);    // exactly 20
  QCOMPARE(SuggestedParticles(10, 3.03), 21);   // ceil(20.2)
  QCOMPARE(SuggestedParticles(100, 0.75), 50);  // exactly 50 (0.75 and 1.5 are exact)
  QCOMPARE(SuggestedParticles(100, 0.0), 1);    // clamped to 1
  QCOMPARE(SuggestedParticles(1, 6.0), 4);
  QCOMPARE(SuggestedParticles(1, 1e300), std::numeric_limits<int>::max());
}

void EstimatorNoiseTest::TheAdviceFollowsTheVariance() {
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(2);
  // {-a, a}: mean 0, sample variance 2 a^2.
  const EstimatorNoise fine = SummarizeEstimates({-0.5, 0.5}, 1, 0.05, theta);
  QCOMPARE(fine.log_j_hat_variance, 0.5);
  QCOMPARE(*fine.suggested_particles, 1);
  QVERIFY2(fine.advice.find("N = 1 is fine") == 0, fine.advice.c_str());
  QVERIFY(fine.advice.find("less cost") == std::string::npos);
  // Well below 1.5 with many particles: fine, and fewer would do.
  const EstimatorNoise cheaper = SummarizeEstimates({-0.5, 0.5}, 100, 1.0, theta);
  QCOMPARE(*cheaper.suggested_particles, 34);  // ceil(100 * 0.5 / 1.5)
  QVERIFY2(cheaper.advice.find("N = 100 is fine") == 0, cheaper.advice.c_str());
  QVERIFY(cheaper.advice.find("N = 34 would give ~1.5 at less cost") != std::string::npos);
  // Exactly 2 is no longer fine.
  const EstimatorNoise two = SummarizeEstimates({-1.0, 1.0}, 10, 1.0, theta);
  QCOMPARE(two.log_j_hat_variance, 2.0);
  QCOMPARE(*two.suggested_particles, 14);  // ceil(13.33)
  QVERIFY2(two.advice.find("use N = 14 particles") == 0, two.advice.c_str());
  // Beyond 1000: the start or kappa, with kappa scaled by sqrt(1.5 / var).
  const EstimatorNoise wild = SummarizeEstimates({-100.0, 100.0}, 1, 0.05, theta);
  QCOMPARE(wild.log_j_hat_variance, 20000.0);
  QCOMPARE(*wild.suggested_particles, 13334);
  QVERIFY2(wild.advice.find("far beyond what particles mend") == 0, wild.advice.c_str());
  QVERIFY(wild.advice.find("N = 13334") != std::string::npos);
  char kappa[32];
  std::snprintf(kappa, sizeof kappa, "kappa = %.3g", 0.05 * std::sqrt(1.5 / 20000.0));
  QVERIFY2(wild.advice.find(kappa) != std::string::npos, wild.advice.c_str());
  QVERIFY(wild.advice.find("initial_theta") != std::string::npos);
  // Fewer than 2 estimates is not a variance.
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SummarizeEstimates({1.0}, 1, 1.0, theta));
}

void EstimatorNoiseTest::NonFiniteEstimatesMakeTheVarianceInfinite() {
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(1);
  const EstimatorNoise noise = SummarizeEstimates(
      {-kInf, 1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}, 1, 1.0, theta);
  QCOMPARE(noise.repeats, 4);
  QCOMPARE(noise.finite, 2);
  QCOMPARE(noise.log_j_hat_mean, 1.5);
  QVERIFY(std::isinf(noise.log_j_hat_variance));
  QVERIFY(!noise.suggested_particles.has_value());
  QVERIFY2(noise.advice.find("2 of 4 estimates were not finite") == 0, noise.advice.c_str());
  QVERIFY(noise.advice.find("lower kappa") != std::string::npos);
  const nlohmann::json json = EstimatorNoiseJson(noise);
  QVERIFY(json.at("log_j_hat_variance").is_null());
  QVERIFY(json.at("suggested_particles").is_null());
  QVERIFY(json.at("monte_carlo_sd").is_null());
  QCOMPARE(json.at("finite").get<int>(), 2);
  QCOMPARE(json.at("measured").get<bool>(), true);
}

void EstimatorNoiseTest::TheReportLineGivesTheFigureAndTheAdvice() {
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(1);
  const EstimatorNoise noise = SummarizeEstimates({-0.5, 0.5}, 1, 1.0, theta);
  const std::string line = EstimatorNoiseReportLine(noise);
  QVERIFY2(line.find("estimator noise at the point estimate: Var(log J_hat) = 0.5 +- 0.71 "
                     "over 2 estimates with N = 1: N = 1 is fine") == 0,
           line.c_str());
  QVERIFY(line.back() == '\n');
  QVERIFY(line.find('\n') == line.size() - 1);  // one line
  const std::string infinite =
      EstimatorNoiseReportLine(SummarizeEstimates({-kInf, 0.0}, 1, 1.0, theta));
  QVERIFY2(infinite.find("Var(log J_hat) infinite over 2 estimates") != std::string::npos,
           infinite.c_str());
  const std::string hardware = EstimatorNoiseReportLine(EstimatorNoiseNotMeasured(1, 1.0, theta));
  QCOMPARE(hardware, std::string("estimator noise at the point estimate: not measured on "
                                 "hardware: each estimate would drive the robot through 64 "
                                 "more episodes\n"));
}

void EstimatorNoiseTest::TheRunsEstimatorIsTheExperimentsFilter() {
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  testing::PmmhOf(experiment).filter.particles = 7;
  const ExperimentModel model(experiment);
  const Eigen::VectorXd theta = Eigen::Vector2d(-1.0, -1.0);
  const EstimatorNoise noise = EstimatorNoiseOfRun(model, theta, 7);
  QVERIFY(noise.measured);
  QCOMPARE(noise.particles, 7);
  QCOMPARE(noise.kappa, experiment.kappa);
  QCOMPARE(noise.repeats, kEstimatorNoiseRepeats);
  QVERIFY(noise.at == theta);
  // The same numbers as the filter a chain gets (pmmh_run.cpp), from the noise's own seed.
  ParticleFilter filter(model.episode_source(), experiment.kappa, testing::PmmhOf(experiment).filter);
  const EstimatorNoise direct = MeasureEstimatorNoise(filter, experiment.kappa, theta,
                                                      kEstimatorNoiseRepeats,
                                                      EstimatorNoiseSeed(7));
  QCOMPARE(noise.log_j_hat_variance, direct.log_j_hat_variance);
  QCOMPARE(noise.log_j_hat_mean, direct.log_j_hat_mean);
  // Another seed, other estimates.
  QVERIFY(EstimatorNoiseOfRun(model, theta, 8).log_j_hat_variance != noise.log_j_hat_variance);
  // Bad input: a theta of the wrong size, a policy-gradient experiment.
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           EstimatorNoiseOfRun(model, Eigen::VectorXd::Zero(3), 7));
  const ExperimentModel enac(ParseExperiment(*PresetJson("cartpole-quadratic-enac")));
  QVERIFY_THROWS_EXCEPTION(ExperimentError,
                           EstimatorNoiseOfRun(enac, Eigen::VectorXd::Zero(4), 7));
}

void EstimatorNoiseTest::OnADeviceNoEpisodeRuns() {
  Experiment experiment = ParseExperiment(*PresetJson("cartpole-quadratic-default"));
  experiment.horizon = 50;
  const ExperimentModel simulated(experiment);
  auto device = std::make_unique<testing::ScriptedDeviceSource>(simulated.episode());
  testing::ScriptedDeviceSource* source = device.get();
  const ExperimentModel model(experiment, std::move(device));
  const EstimatorNoise noise = EstimatorNoiseOfRun(model, Eigen::VectorXd::Zero(4), 1);
  QCOMPARE(source->calls(), 0);
  QVERIFY(!noise.measured);
  QVERIFY(!noise.suggested_particles.has_value());
  QVERIFY(noise.advice.find("not measured on hardware") == 0);
  const nlohmann::json json = EstimatorNoiseJson(noise);
  QCOMPARE(json.at("measured").get<bool>(), false);
  QVERIFY(!json.contains("log_j_hat_variance"));
  QVERIFY(json.at("advice").get<std::string>().find("not measured on hardware") == 0);
}

void EstimatorNoiseTest::TheSeedIsNoChainsSeed() {
  // Distinct from the seed and the start seed of chains 0..999 for a few run seeds (the
  // streams are then unrelated mt19937_64 seeds, pmmh_run.h).
  for (const std::uint64_t seed : {0ULL, 1ULL, 7ULL, 11ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    const std::uint64_t noise = EstimatorNoiseSeed(seed);
    for (int chain = 0; chain < 1000; ++chain) {
      QVERIFY(noise != PmmhChainSeed(seed, chain));
      QVERIFY(noise != SplitMix64(PmmhChainSeed(seed, chain)));
    }
  }
}

void EstimatorNoiseTest::TheCorrelatedLogRatioVarianceIsTheExactOne() {
  // At N = 1 on the linear-Gaussian plant, kappa R = c + b'u + u'Au is a quadratic form of the
  // estimator's normals u (any linear map of u with the trajectory's covariance S gives the same
  // |b|^2 = 4 m'MSMm and tr(A^2) = tr((SM)^2)). For a Crank-Nicolson move u' (Cov(u, u') =
  // rho I): Var(f(u') - f(u)) = 2 (1 - rho) 4 m'MSMm + 2 (1 - rho^2) 2 tr((SM)^2). The
  // measured figure over R = 4096 pairs within 4 x twice the Gaussian rule's sd (sqrt(2 / R)
  // relative; the quadratic form's heavier tail makes the true sd 1.2-1.6 times that, see
  // TheVarianceAtOneParticleIsTheExactOne), at rho 0.5, 0.9, 0.99, whose exact values differ
  // by factors of 5 to 10.
  const testing::LinearGaussianProblem problem = testing::DampedDoubleIntegrator(50, 1.0);
  const testing::LinearGaussianRollout rollout(problem);
  ParticleFilterOptions options;
  options.particles = 1;
  ParticleFilter filter(rollout.model(), options);
  const testing::GaussianFactor z = testing::TrajectoryDistribution(problem);
  const Eigen::MatrixXd M = testing::RewardWeight(problem);
  const Eigen::MatrixXd SM = z.Covariance() * M;
  const double linear = 4.0 * (M * z.mean).dot(SM * z.mean);
  const double quadratic = 2.0 * (SM * SM).trace();
  const std::vector<double> rhos = {0.5, 0.9, 0.99};
  const int repeats = 4096;
  EstimatorNoise noise;
  MeasureCorrelatedNoise(filter, problem.theta(), rhos, repeats, 21, &noise);
  QCOMPARE(static_cast<int>(noise.correlated.size()), 3);
  for (std::size_t k = 0; k < rhos.size(); ++k) {
    const double rho = rhos[k];
    const double exact = 2.0 * (1.0 - rho) * linear + 2.0 * (1.0 - rho * rho) * quadratic;
    const double measured = noise.correlated[k].log_ratio_variance;
    const double tolerance = 4.0 * 2.0 * exact * std::sqrt(2.0 / (repeats - 1));
    qInfo("rho %.2f: Var(log-ratio) %.4f, exact %.4f, tolerance %.4f", rho, measured, exact,
          tolerance);
    QCOMPARE(noise.correlated[k].rho, rho);
    QVERIFY(std::abs(measured - exact) < tolerance);
  }
  // The suggestion is the smallest rho whose variance is at most 1 (Var(log J_hat) is about
  // 23 here, so rho 0.5 and 0.9 are above and 0.99 below).
  QVERIFY(noise.suggested_rho.has_value());
  QCOMPARE(*noise.suggested_rho, 0.99);
  QVERIFY(QString::fromStdString(noise.advice).contains("rho = 0.99 would bring"));
}

void EstimatorNoiseTest::TheCorrelatedFigureAppearsWhereItMatters() {
  // An ordinary run with Var(log J_hat) < 2 has no correlated figure; a correlated run has it,
  // its rho among the candidates, in the JSON and the report line.
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  const Eigen::VectorXd theta = Eigen::Vector2d(-1.0, -1.0);
  {
    const ExperimentModel model(experiment);
    const EstimatorNoise noise = EstimatorNoiseOfRun(model, theta, 3);
    QVERIFY(noise.log_j_hat_variance < kEfficientLogJVariance);
    QVERIFY(noise.correlated.empty());
    QVERIFY(EstimatorNoiseJson(noise)["correlated"].is_null());
  }
  testing::PmmhOf(experiment).rho = 0.95;
  ValidateExperiment(experiment);
  const ExperimentModel model(experiment);
  const EstimatorNoise noise = EstimatorNoiseOfRun(model, theta, 3);
  QCOMPARE(noise.run_rho, 0.95);
  std::vector<double> rhos;
  for (const CorrelatedNoise& entry : noise.correlated) rhos.push_back(entry.rho);
  QCOMPARE(rhos, (std::vector<double>{0.9, 0.95, 0.99, 0.999}));
  const nlohmann::json json = EstimatorNoiseJson(noise)["correlated"];
  QCOMPARE(json["run_rho"].get<double>(), 0.95);
  QCOMPARE(json["log_ratio_variance"].size(), std::size_t{4});
  QVERIFY(QString::fromStdString(EstimatorNoiseReportLine(noise))
              .contains("Var(log-ratio) of a correlated move at rho 0.9:"));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EstimatorNoiseTest)
#include "estimator_noise_test.moc"
