// Metropolis-Hastings with an exact log target (thesis Alg. 4) and pseudo-marginal MH with the
// particle filter's estimate (Alg. 6) on a one-parameter linear-Gaussian problem whose posterior
// pi(theta) ~ N(theta; m_mu, s_mu^2) J(theta) is known on a fine grid from the closed-form J
// (SPEC.md 3.4). Both must recover the grid posterior's mean and sd within Monte Carlo error;
// PMMH is exact for any N because J_hat is unbiased.

#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "filters/particle_filter.h"
#include "samplers/metropolis_hastings.h"
#include "support/linear_gaussian_exact.h"
#include "support/statistics.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;

// s_{t+1} = s_t + 0.5 u_t + w_t, u_t = theta s_t + 0.3 e_t, r = -(s^2 + 0.1 u^2), n = 10,
// gamma = 1. kappa = 0.5 keeps Var(log J_hat) for N = 1 near 0.8 at the posterior mean
// (measured), so the N = 1 chain mixes; the prior N(0, 1) and J pull the posterior to a mean
// near -0.85 with sd near 0.65, far from both the prior's (0, 1) and a likelihood-only answer.
LinearGaussianProblem ScalarProblem() { return testing::ScalarSamplerProblem(); }

constexpr double kPriorMean = 0.0;
constexpr double kPriorSd = 1.0;

struct GridPosterior {
  double mean = 0.0;
  double sd = 0.0;
};

// Trapezoid rule on [-8, 6] with h = 0.002: the log posterior is smooth, so the quadrature error
// is O(h^2) ~ 1e-6 relative, far below the Monte Carlo error; the mass at the ends is checked
// to be negligible.
GridPosterior ComputeGridPosterior(const LinearGaussianProblem& problem) {
  const double lower = -8.0, upper = 6.0;
  const int intervals = 7000;
  const double h = (upper - lower) / intervals;
  std::vector<double> theta(intervals + 1), log_density(intervals + 1);
  double largest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= intervals; ++i) {
    theta[i] = lower + i * h;
    const double z = (theta[i] - kPriorMean) / kPriorSd;
    log_density[i] = -0.5 * z * z + testing::ExactLogJ(problem.WithTheta(
                                        Eigen::VectorXd::Constant(1, theta[i])));
    largest = std::max(largest, log_density[i]);
  }
  double mass = 0.0, first = 0.0, second = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double end_weight = (i == 0 || i == intervals) ? 0.5 : 1.0;
    const double weight = end_weight * std::exp(log_density[i] - largest);
    mass += weight;
    first += weight * theta[i];
    second += weight * theta[i] * theta[i];
  }
  if (log_density.front() - largest > -30.0 || log_density.back() - largest > -30.0) {
    throw std::runtime_error("grid too narrow for the posterior");
  }
  GridPosterior posterior;
  posterior.mean = first / mass;
  posterior.sd = std::sqrt(second / mass - posterior.mean * posterior.mean);
  return posterior;
}

MetropolisHastingsOptions ScalarOptions(int iterations) {
  MetropolisHastingsOptions options;
  options.iterations = iterations;
  // About 2.4 posterior sd, the usual random-walk scale for one dimension.
  options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, 1.5 * 1.5);
  options.prior_mean = Eigen::VectorXd::Constant(1, kPriorMean);
  options.prior_cov = Eigen::MatrixXd::Constant(1, 1, kPriorSd * kPriorSd);
  options.initial_theta = Eigen::VectorXd::Constant(1, 0.0);
  return options;
}

LogTarget ExactTarget(const LinearGaussianProblem& problem) {
  return [problem](const Eigen::VectorXd& theta, Rng&) {
    return testing::ExactLogJ(problem.WithTheta(theta));
  };
}

// Holds the model objects alive for a PMMH target.
struct FilterTarget {
  explicit FilterTarget(const LinearGaussianProblem& problem, int particles)
      : rollout(problem), filter(rollout.model(), Options(particles)) {}
  static ParticleFilterOptions Options(int particles) {
    ParticleFilterOptions options;
    options.particles = particles;
    return options;
  }
  LogTarget Target() {
    return [this](const Eigen::VectorXd& theta, Rng& rng) {
      return filter.EstimateLogJ(theta.data(), rng);
    };
  }
  testing::LinearGaussianRollout rollout;
  ParticleFilter filter;
};

std::vector<double> Coordinate(const std::vector<ChainSample>& samples, int k, int first) {
  std::vector<double> values;
  for (std::size_t i = first; i < samples.size(); ++i) values.push_back(samples[i].theta[k]);
  return values;
}

void RunChain(MetropolisHastings& chain) {
  chain.Initialize();
  while (!chain.done()) chain.Step();
}

// The chain's mean and sd against the grid. Mean: within 4 batch-means standard errors. Sd:
// the delta method, SE(sd) = SE(mean of (x - xbar)^2) / (2 sd), that SE again by batch means
// of the squared deviations (for a Gaussian-like posterior this is about sd / sqrt(2 ESS)).
void CheckAgainstGrid(const std::vector<double>& draws, const GridPosterior& grid,
                      const char* label) {
  const testing::SampleMoments moments = testing::Moments(draws);
  const double mean_se = testing::BatchMeansStandardError(draws);
  std::vector<double> squares(draws.size());
  for (std::size_t i = 0; i < draws.size(); ++i) {
    squares[i] = (draws[i] - moments.mean) * (draws[i] - moments.mean);
  }
  const double sd_se = testing::BatchMeansStandardError(squares) / (2.0 * moments.sd);
  qInfo("%s: mean %.4f (grid %.4f, SE %.4f), sd %.4f (grid %.4f, SE %.4f), %d draws", label,
        moments.mean, grid.mean, mean_se, moments.sd, grid.sd, sd_se,
        static_cast<int>(draws.size()));
  QVERIFY2(std::abs(moments.mean - grid.mean) < 4.0 * mean_se,
           qPrintable(QString::asprintf("%s: mean %.4f vs grid %.4f, 4 SE = %.4f", label,
                                        moments.mean, grid.mean, 4.0 * mean_se)));
  QVERIFY2(std::abs(moments.sd - grid.sd) < 4.0 * sd_se,
           qPrintable(QString::asprintf("%s: sd %.4f vs grid %.4f, 4 SE = %.4f", label,
                                        moments.sd, grid.sd, 4.0 * sd_se)));
}

}  // namespace

class MetropolisHastingsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void exactMhRecoversGridPosterior();
  void pmmhRecoversGridPosterior_data();
  void pmmhRecoversGridPosterior();
  void flatTargetSamplesCorrelatedPrior();
  void proposalIsGaussianRandomWalkWithFullCovariance();
  void sameSeedSameChain();
  void stepNumberingAndDone();
  void storedEstimateNeverRecomputed();
  void summarizeUsesLastQuarter();
  void logPriorIsNormalisedGaussian();
  void invalidOptionsNameTheField_data();
  void invalidOptionsNameTheField();
  void nanTargetIsCountedAndRejected();

 private:
  GridPosterior grid_;
};

void MetropolisHastingsTest::initTestCase() {
  grid_ = ComputeGridPosterior(ScalarProblem());
  qInfo("grid posterior: mean %.5f, sd %.5f", grid_.mean, grid_.sd);
  // The posterior must differ clearly from the prior, or recovering it proves little.
  QVERIFY(std::abs(grid_.mean - kPriorMean) > 0.5 && grid_.sd < 0.8 * kPriorSd);
}

void MetropolisHastingsTest::exactMhRecoversGridPosterior() {
  const int iterations = 40000;
  const int burn_in = 1000;  // the chain starts at the prior mean, about 1.3 sd from the mode
  MetropolisHastings chain(ScalarOptions(iterations), ExactTarget(ScalarProblem()), 101);
  RunChain(chain);
  const double acceptance = static_cast<double>(chain.accepted_count()) / iterations;
  QVERIFY2(acceptance > 0.0 && acceptance < 1.0, qPrintable(QString::number(acceptance)));
  CheckAgainstGrid(Coordinate(chain.samples(), 0, burn_in), grid_, "exact MH");
}

void MetropolisHastingsTest::pmmhRecoversGridPosterior_data() {
  QTest::addColumn<int>("particles");
  QTest::addColumn<int>("iterations");
  // N = 100: Var(log J_hat) ~ 0.004, so the chain mixes almost like exact MH. N = 1:
  // Var(log J_hat) ~ 0.8, stickier, so a longer (and per iteration 100 times cheaper) chain.
  QTest::newRow("N=100") << 100 << 20000;
  QTest::newRow("N=1") << 1 << 150000;
}

void MetropolisHastingsTest::pmmhRecoversGridPosterior() {
  QFETCH(int, particles);
  QFETCH(int, iterations);
  FilterTarget target(ScalarProblem(), particles);
  MetropolisHastings chain(ScalarOptions(iterations), target.Target(), 200 + particles);
  RunChain(chain);
  const double acceptance = static_cast<double>(chain.accepted_count()) / iterations;
  qInfo("acceptance %.3f", acceptance);
  QVERIFY2(acceptance > 0.0 && acceptance < 1.0, qPrintable(QString::number(acceptance)));
  CheckAgainstGrid(Coordinate(chain.samples(), 0, iterations / 20), grid_,
                   particles == 1 ? "PMMH N=1" : "PMMH N=100");
}

void MetropolisHastingsTest::flatTargetSamplesCorrelatedPrior() {
  // log J = 0: the chain's stationary law is the prior itself, here a correlated 2-D Gaussian,
  // which checks LogPrior's precision matrix and the full-covariance proposal together.
  MetropolisHastingsOptions options;
  options.iterations = 60000;
  options.prior_mean = Eigen::Vector2d(1.0, -2.0);
  options.prior_cov.resize(2, 2);
  options.prior_cov << 1.0, 0.6, 0.6, 0.5;
  options.proposal_cov = 2.0 * options.prior_cov;  // ~ (2.38^2 / d) Sigma, the usual scaling
  options.initial_theta = options.prior_mean;
  MetropolisHastings chain(options, [](const Eigen::VectorXd&, Rng&) { return 0.0; }, 7);
  RunChain(chain);
  const std::vector<double> x = Coordinate(chain.samples(), 0, 0);
  const std::vector<double> y = Coordinate(chain.samples(), 1, 0);
  std::vector<double> xy(x.size()), xx(x.size()), yy(x.size());
  const double mx = testing::Moments(x).mean, my = testing::Moments(y).mean;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xy[i] = (x[i] - mx) * (y[i] - my);
    xx[i] = (x[i] - mx) * (x[i] - mx);
    yy[i] = (y[i] - my) * (y[i] - my);
  }
  // Each moment within 4 batch-means standard errors of the prior's.
  const struct {
    const std::vector<double>* chain;
    double truth;
    const char* name;
  } checks[] = {{&x, 1.0, "mean x"},       {&y, -2.0, "mean y"}, {&xx, 1.0, "var x"},
                {&yy, 0.5, "var y"},       {&xy, 0.6, "cov xy"}};
  for (const auto& check : checks) {
    const double value = testing::Moments(*check.chain).mean;
    const double se = testing::BatchMeansStandardError(*check.chain);
    QVERIFY2(std::abs(value - check.truth) < 4.0 * se,
             qPrintable(QString::asprintf("%s: %.4f vs %.4f, 4 SE %.4f", check.name, value,
                                          check.truth, 4.0 * se)));
  }
}

void MetropolisHastingsTest::proposalIsGaussianRandomWalkWithFullCovariance() {
  // Record every proposal; its increment from the current state must have mean 0 and
  // covariance Sigma_q (each entry within 4 SE of iid products; the increments are iid).
  MetropolisHastingsOptions options;
  options.iterations = 40000;
  options.prior_mean = Eigen::Vector2d(0.0, 0.0);
  options.prior_cov = Eigen::Matrix2d::Identity();
  options.proposal_cov.resize(2, 2);
  options.proposal_cov << 0.04, -0.03, -0.03, 0.09;
  options.initial_theta = Eigen::Vector2d(0.3, -0.2);
  std::vector<Eigen::VectorXd> proposals;
  MetropolisHastings chain(
      options,
      [&proposals](const Eigen::VectorXd& theta, Rng&) {
        proposals.push_back(theta);
        return 0.0;
      },
      8);
  RunChain(chain);
  QCOMPARE(static_cast<int>(proposals.size()), options.iterations + 1);  // initial + proposals
  std::vector<double> d0, d1, p00, p11, p01;
  for (int i = 1; i <= options.iterations; ++i) {
    const Eigen::VectorXd increment = proposals[i] - chain.samples()[i - 1].theta;
    d0.push_back(increment[0]);
    d1.push_back(increment[1]);
    p00.push_back(increment[0] * increment[0]);
    p11.push_back(increment[1] * increment[1]);
    p01.push_back(increment[0] * increment[1]);
  }
  const struct {
    const std::vector<double>* values;
    double truth;
    const char* name;
  } checks[] = {{&d0, 0.0, "mean 0"},   {&d1, 0.0, "mean 1"}, {&p00, 0.04, "cov 00"},
                {&p11, 0.09, "cov 11"}, {&p01, -0.03, "cov 01"}};
  for (const auto& check : checks) {
    const testing::SampleMoments m = testing::Moments(*check.values);
    QVERIFY2(std::abs(m.mean - check.truth) < 4.0 * m.standard_error,
             qPrintable(QString::asprintf("%s: %.5f vs %.5f, 4 SE %.5f", check.name, m.mean,
                                          check.truth, 4.0 * m.standard_error)));
  }
}

void MetropolisHastingsTest::sameSeedSameChain() {
  const LinearGaussianProblem problem = ScalarProblem();
  auto run_exact = [&](std::uint64_t seed) {
    MetropolisHastings chain(ScalarOptions(300), ExactTarget(problem), seed);
    RunChain(chain);
    return chain.samples();
  };
  auto run_pmmh = [&](std::uint64_t seed) {
    FilterTarget target(problem, 20);
    MetropolisHastings chain(ScalarOptions(300), target.Target(), seed);
    RunChain(chain);
    return chain.samples();
  };
  auto identical = [](const std::vector<ChainSample>& a, const std::vector<ChainSample>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].theta != b[i].theta || a[i].log_j_hat != b[i].log_j_hat ||
          a[i].accepted != b[i].accepted || a[i].iteration != b[i].iteration) {
        return false;
      }
    }
    return true;
  };
  QVERIFY(identical(run_exact(5), run_exact(5)));
  QVERIFY(!identical(run_exact(5), run_exact(6)));
  QVERIFY(identical(run_pmmh(5), run_pmmh(5)));
  QVERIFY(!identical(run_pmmh(5), run_pmmh(6)));
}

void MetropolisHastingsTest::stepNumberingAndDone() {
  MetropolisHastings chain(ScalarOptions(25), ExactTarget(ScalarProblem()), 3);
  QVERIFY_THROWS_EXCEPTION(std::logic_error, chain.Step());  // before Initialize
  chain.Initialize();
  QCOMPARE(chain.iterations_done(), 0);
  QCOMPARE(static_cast<int>(chain.samples().size()), 1);
  QCOMPARE(chain.samples()[0].iteration, 0);
  QCOMPARE(chain.samples()[0].theta[0], 0.0);
  for (int i = 1; i <= 25; ++i) {
    QVERIFY(!chain.done());
    const ChainSample& sample = chain.Step();
    QCOMPARE(sample.iteration, i);
    QCOMPARE(chain.iterations_done(), i);
    QCOMPARE(chain.samples().back().iteration, i);
  }
  QVERIFY(chain.done());
  QVERIFY_THROWS_EXCEPTION(std::logic_error, chain.Step());  // after the last iteration
  // Initialize again restarts the run from iteration 0.
  chain.Initialize();
  QCOMPARE(chain.iterations_done(), 0);
  QCOMPARE(chain.accepted_count(), 0);
}

void MetropolisHastingsTest::storedEstimateNeverRecomputed() {
  // Alg. 6: the estimate of the current state is stored, never recomputed. So the target is
  // called once per iteration plus once at the start; a rejection keeps theta and log J_hat
  // bit for bit; an acceptance stores exactly the value returned for that proposal.
  FilterTarget filter(ScalarProblem(), 1);  // N = 1: the noisiest estimate, most telling
  std::vector<double> returned;
  LogTarget inner = filter.Target();
  const int iterations = 3000;
  MetropolisHastings chain(
      ScalarOptions(iterations),
      [&](const Eigen::VectorXd& theta, Rng& rng) {
        returned.push_back(inner(theta, rng));
        return returned.back();
      },
      17);
  RunChain(chain);
  const std::vector<ChainSample>& samples = chain.samples();
  QCOMPARE(static_cast<int>(returned.size()), iterations + 1);
  QCOMPARE(samples[0].log_j_hat, returned[0]);
  int accepted = 0;
  for (int i = 1; i <= iterations; ++i) {
    if (samples[i].accepted) {
      ++accepted;
      QCOMPARE(samples[i].log_j_hat, returned[i]);
    } else {
      QVERIFY(samples[i].theta == samples[i - 1].theta);
      QCOMPARE(samples[i].log_j_hat, samples[i - 1].log_j_hat);
      QCOMPARE(samples[i].log_prior, samples[i - 1].log_prior);
    }
    QCOMPARE(samples[i].log_prior, chain.LogPrior(samples[i].theta));
  }
  QCOMPARE(chain.accepted_count(), accepted);
  QVERIFY(accepted > 0 && accepted < iterations);
}

void MetropolisHastingsTest::summarizeUsesLastQuarter() {
  const int iterations = 400;
  MetropolisHastings chain(ScalarOptions(iterations), ExactTarget(ScalarProblem()), 23);
  RunChain(chain);
  const ChainSummary summary = chain.Summarize(1.5);
  QCOMPARE(summary.iterations, iterations);
  QCOMPARE(summary.seconds, 1.5);
  QCOMPARE(summary.acceptance_rate, static_cast<double>(chain.accepted_count()) / iterations);
  // The last quarter of the iterations: samples 301..400 of 0..400.
  QCOMPARE(summary.burn_in, iterations + 1 - iterations / 4);
  const std::vector<double> window = Coordinate(chain.samples(), 0, summary.burn_in);
  QCOMPARE(static_cast<int>(window.size()), iterations / 4);
  const testing::SampleMoments moments = testing::Moments(window);
  QVERIFY(std::abs(summary.posterior_mean[0] - moments.mean) < 1e-12);
  QVERIFY(std::abs(summary.posterior_sd[0] - moments.sd) < 1e-12);
  QVERIFY(std::abs(summary.ess[0] - EffectiveSampleSize(window)) < 1e-9);
}

void MetropolisHastingsTest::logPriorIsNormalisedGaussian() {
  MetropolisHastingsOptions options;
  options.iterations = 1;
  options.prior_mean = Eigen::Vector2d(0.5, -1.0);
  options.prior_cov.resize(2, 2);
  options.prior_cov << 2.0, 0.3, 0.3, 0.5;
  options.proposal_cov = Eigen::Matrix2d::Identity();
  options.initial_theta = Eigen::Vector2d(0.0, 0.0);
  const MetropolisHastings chain(options, [](const Eigen::VectorXd&, Rng&) { return 0.0; }, 1);
  const Eigen::Matrix2d cov = options.prior_cov;
  for (const Eigen::Vector2d& theta : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.0, 1.0),
                                      Eigen::Vector2d(0.5, -1.0)}) {
    const Eigen::Vector2d d = theta - Eigen::Vector2d(0.5, -1.0);
    const double expected = -std::log(2.0 * std::numbers::pi) - 0.5 * std::log(cov.determinant()) -
                            0.5 * d.dot(cov.inverse() * d);
    QVERIFY2(std::abs(chain.LogPrior(theta) - expected) < 1e-12,
             qPrintable(QString::asprintf("%.15g vs %.15g", chain.LogPrior(theta), expected)));
  }
}

void MetropolisHastingsTest::invalidOptionsNameTheField_data() {
  QTest::addColumn<int>("which");
  QTest::addColumn<QString>("field");
  QTest::newRow("iterations 0") << 0 << "iterations";
  QTest::newRow("iterations -3") << 1 << "iterations";
  QTest::newRow("proposal_cov not PD") << 2 << "proposal_cov";
  QTest::newRow("proposal_cov wrong size") << 3 << "proposal_cov";
  QTest::newRow("proposal_cov NaN") << 4 << "proposal_cov";
  QTest::newRow("proposal_cov not symmetric") << 5 << "proposal_cov";
  QTest::newRow("prior_cov not PD") << 6 << "prior_cov";
  QTest::newRow("prior_cov wrong size") << 7 << "prior_cov";
  QTest::newRow("prior_mean wrong size") << 8 << "prior_mean";
  QTest::newRow("initial_theta empty") << 9 << "initial_theta";
  QTest::newRow("initial_theta NaN") << 10 << "initial_theta";
  QTest::newRow("prior_mean NaN") << 11 << "prior_mean";
}

void MetropolisHastingsTest::invalidOptionsNameTheField() {
  QFETCH(int, which);
  QFETCH(QString, field);
  MetropolisHastingsOptions options;
  options.iterations = 10;
  options.proposal_cov = Eigen::Matrix2d::Identity();
  options.prior_mean = Eigen::Vector2d(0.0, 0.0);
  options.prior_cov = Eigen::Matrix2d::Identity();
  options.initial_theta = Eigen::Vector2d(0.0, 0.0);
  std::string error;
  QVERIFY(options.IsValid(&error));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  switch (which) {
    case 0: options.iterations = 0; break;
    case 1: options.iterations = -3; break;
    case 2: options.proposal_cov << 1.0, 2.0, 2.0, 1.0; break;  // eigenvalues 3 and -1
    case 3: options.proposal_cov = Eigen::Matrix3d::Identity(); break;
    case 4: options.proposal_cov(0, 0) = nan; break;
    case 5: options.proposal_cov(0, 1) = 0.5; break;
    case 6: options.prior_cov << 1.0, 0.0, 0.0, 0.0; break;  // singular: not PD
    case 7: options.prior_cov = Eigen::MatrixXd::Identity(2, 3); break;
    case 8: options.prior_mean = Eigen::Vector3d(0.0, 0.0, 0.0); break;
    case 9: options.initial_theta.resize(0); break;
    case 10: options.initial_theta[1] = nan; break;
    case 11: options.prior_mean[0] = nan; break;
  }
  QVERIFY(!options.IsValid(&error));
  QVERIFY2(QString::fromStdString(error).contains(field), error.c_str());
  QVERIFY(!options.IsValid(nullptr));  // a null error pointer is allowed
  QVERIFY_THROWS_EXCEPTION(
      std::invalid_argument,
      MetropolisHastings(options, [](const Eigen::VectorXd&, Rng&) { return 0.0; }, 1));
}

void MetropolisHastingsTest::nanTargetIsCountedAndRejected() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    // Every proposal's estimate is NaN: all are counted and rejected; the chain never moves.
    int calls = 0;
    auto target = [&](const Eigen::VectorXd&, Rng&) { return calls++ == 0 ? -1.0 : nan; };
    MetropolisHastings chain(ScalarOptions(500), target, 4);
    RunChain(chain);
    QCOMPARE(chain.nan_count(), 500);
    QCOMPARE(chain.accepted_count(), 0);
    for (const ChainSample& sample : chain.samples()) {
      QCOMPARE(sample.theta[0], 0.0);
      QCOMPARE(sample.log_j_hat, -1.0);
      if (sample.iteration > 0) QVERIFY(!sample.accepted);
    }
  }
  {
    // NaN above 0.5, a standard normal log density below: the chain never enters the NaN region
    // (a NaN accepted there would show as a sample > 0.5), every NaN is counted, and it still
    // moves elsewhere.
    int nans = 0;
    MetropolisHastings chain(ScalarOptions(5000),
                             [&](const Eigen::VectorXd& theta, Rng&) {
                               if (theta[0] > 0.5) {
                                 ++nans;
                                 return nan;
                               }
                               return -0.5 * theta[0] * theta[0];
                             },
                             5);
    RunChain(chain);
    QVERIFY(nans > 0);
    QCOMPARE(chain.nan_count(), nans);
    for (const ChainSample& sample : chain.samples()) QVERIFY(sample.theta[0] <= 0.5);
    QVERIFY(chain.accepted_count() > 0);
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::MetropolisHastingsTest)
#include "metropolis_hastings_test.moc"
