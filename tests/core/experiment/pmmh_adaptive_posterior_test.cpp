// The adapted chain still targets the right distribution: an experiment file with "adaptive":
// true on the linear-Gaussian plant (SPEC.md 3.4), run by the experiment's own runner
// (ExperimentRunner::Make), must give the exact posterior pi(theta) ~ mu(theta) J(theta) --
// known on a fine 2-D grid from the closed-form J -- in mean, variance and covariance, within
// Monte Carlo error. Twice: with the exact log J (an episode source whose "return" is
// log J(theta) / kappa, so the one-rollout estimate kappa R is exactly log J: the runner's
// code path unchanged, only the estimate exact) and with the particle filter's unbiased
// estimate over N simulated particles (pseudo-marginal: exact for any N, noisier).
#include <QTest>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_runner.h"
#include "rollout/episode_source.h"
#include "support/experiment_access.h"
#include "support/linear_gaussian_exact.h"
#include "support/statistics.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;

// Two states, one action, theta = K = (k_1, k_2): s_{t+1} = [[1, 0.2], [0, 0.9]] s_t +
// (0.25, 0.5) a_t + w_t, W = 0.01 I, s_1 ~ N((1, 1), 0.25 I), a_t = K s_t + 0.3 e_t, r =
// -(s' diag(1, 0.5) s + 0.1 a^2), n = 10, gamma = 1, kappa = 0.5; prior N(0, I). The exact
// posterior (printed by initTestCase): mean (-0.717, -0.763), sd (0.772, 0.680), correlation
// -0.256. The chain starts from Sigma_q = 0.01 I, 8 times too small in sd, so the pre-run
// alone would mix badly; 1000 pre-run iterations, then the default adaptation.
constexpr char kExperiment[] = R"({
  "name": "adaptive-posterior-check",
  "plant": {"type": "linear_gaussian",
            "A": [[1.0, 0.2], [0.0, 0.9]], "B": [[0.25], [0.5]],
            "W": [[0.01, 0.0], [0.0, 0.01]], "m0": [1.0, 1.0],
            "S0": [[0.25, 0.0], [0.0, 0.25]], "dt": 1.0},
  "policy": {"type": "linear_gaussian", "sigma": 0.3},
  "reward": {"type": "quadratic", "Q": [[1.0, 0.0], [0.0, 0.5]], "C": [[0.1]]},
  "horizon": 10, "gamma": 1.0, "kappa": 0.5, "seed": 7,
  "algorithm": {"type": "pmmh", "chains": 1, "iterations": 40000, "particles": 1,
                "proposal_cov": [[0.01, 0.0], [0.0, 0.01]],
                "prior_mean": [0.0, 0.0], "prior_cov": [[1.0, 0.0], [0.0, 1.0]],
                "initial_theta": [0.0, 0.0],
                "adaptive": true, "pre_run": 1000}
})";

// The same numbers as the closed forms' problem.
LinearGaussianProblem ProblemOf(const Experiment& experiment) {
  const LinearGaussianParameters& plant = testing::LinearGaussianOf(experiment);
  LinearGaussianProblem problem;
  problem.A = plant.A;
  problem.B = plant.B;
  problem.W = plant.W;
  problem.m0 = plant.m0;
  problem.S0 = plant.S0;
  problem.K = Eigen::MatrixXd::Zero(plant.B.cols(), plant.A.rows());
  problem.sigma = testing::SigmaOf(experiment);
  problem.Q = testing::RewardQ(experiment);
  problem.C = testing::RewardC(experiment);
  problem.horizon = experiment.horizon;
  problem.gamma = experiment.gamma;
  problem.kappa = experiment.kappa;
  return problem;
}

// An episode source whose return is log J(theta) / kappa exactly, so that the one-rollout
// estimate kappa R of the runner's filter is the exact log J (not simulated: the filter takes
// its N = 1 path).
class ExactLogJSource final : public EpisodeSource {
 public:
  ExactLogJSource(LinearGaussianProblem problem, const Policy& policy)
      : problem_(std::move(problem)), policy_(policy) {}
  double gamma() const override { return problem_.gamma; }
  int horizon() const override { return problem_.horizon; }
  const Policy& policy() const override { return policy_; }

 private:
  EpisodeOutcome DoRun(const double* theta, const EpisodeRequest&, Rng&,
                       Trajectory*) override {
    const Eigen::VectorXd k = Eigen::Map<const Eigen::VectorXd>(theta, 2);
    return EpisodeOutcome::FromReturn(testing::ExactLogJ(problem_.WithTheta(k)) / problem_.kappa,
                                      0);
  }

  LinearGaussianProblem problem_;
  const Policy& policy_;
};

struct GridMoments {
  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
};

// The posterior's mean and covariance by the trapezoid rule on [-8, 8]^2 with step h. The log
// density is smooth and decays to nothing inside the box (checked: below e^-30 of the peak on
// its edges), where the trapezoid rule converges faster than any power of h; the test checks
// it by comparing h = 0.05 with h = 0.1.
GridMoments Grid(const LinearGaussianProblem& problem, double h) {
  const double lower = -8.0, upper = 8.0;
  const int n = static_cast<int>(std::lround((upper - lower) / h));
  std::vector<double> log_density((n + 1) * (n + 1));
  double largest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Eigen::Vector2d k(lower + i * h, lower + j * h);
      const double value = -0.5 * k.squaredNorm() + testing::ExactLogJ(problem.WithTheta(k));
      log_density[i * (n + 1) + j] = value;
      largest = std::max(largest, value);
    }
  }
  double edge = -std::numeric_limits<double>::infinity();
  double mass = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const bool on_i_edge = i == 0 || i == n, on_j_edge = j == 0 || j == n;
      const double value = log_density[i * (n + 1) + j];
      if (on_i_edge || on_j_edge) edge = std::max(edge, value);
      const double weight = (on_i_edge ? 0.5 : 1.0) * (on_j_edge ? 0.5 : 1.0) *
                            std::exp(value - largest);
      const Eigen::Vector2d k(lower + i * h, lower + j * h);
      mass += weight;
      first += weight * k;
      second += weight * k * k.transpose();
    }
  }
  if (edge - largest > -30.0) throw std::runtime_error("grid too narrow for the posterior");
  GridMoments moments;
  moments.mean = first / mass;
  moments.cov = second / mass - moments.mean * moments.mean.transpose();
  return moments;
}

// Chain draws [burn_in, end) of coordinate k.
std::vector<double> Coordinate(const std::vector<IterationRecord>& records, int k, int burn_in) {
  std::vector<double> values;
  for (std::size_t i = burn_in; i < records.size(); ++i) values.push_back(records[i].theta[k]);
  return values;
}

// A chain moment against the grid's: |sample mean of `values` - exact| < 4 batch-means
// standard errors of that mean (the draws are correlated).
void CheckMoment(const std::vector<double>& values, double exact, const char* what,
                 const char* label) {
  const double mean = testing::Moments(values).mean;
  const double se = testing::BatchMeansStandardError(values);
  qInfo("%s, %s: chain %.4f, exact %.4f, SE %.4f", label, what, mean, exact, se);
  QVERIFY2(std::abs(mean - exact) < 4.0 * se,
           qPrintable(QString::asprintf("%s, %s: chain %.4f vs exact %.4f, 4 SE = %.4f", label,
                                        what, mean, exact, 4.0 * se)));
}

// Means, variances and the covariance of the draws after the burn-in. Centred at the exact
// mean, the variance and covariance are plain means of (x - m)^2 and (x1 - m1)(x2 - m2), so
// their Monte Carlo error is the batch-means SE of those series.
void CheckAgainstGrid(const PmmhRunner& runner, const GridMoments& exact, int burn_in,
                      const char* label) {
  const std::vector<IterationRecord>& records = runner.records();
  const std::vector<double> x1 = Coordinate(records, 0, burn_in);
  const std::vector<double> x2 = Coordinate(records, 1, burn_in);
  std::vector<double> v1(x1.size()), v2(x1.size()), c12(x1.size());
  for (std::size_t i = 0; i < x1.size(); ++i) {
    const double d1 = x1[i] - exact.mean[0], d2 = x2[i] - exact.mean[1];
    v1[i] = d1 * d1;
    v2[i] = d2 * d2;
    c12[i] = d1 * d2;
  }
  CheckMoment(x1, exact.mean[0], "mean k_1", label);
  CheckMoment(x2, exact.mean[1], "mean k_2", label);
  CheckMoment(v1, exact.cov(0, 0), "var k_1", label);
  CheckMoment(v2, exact.cov(1, 1), "var k_2", label);
  CheckMoment(c12, exact.cov(0, 1), "cov k_1 k_2", label);
}

std::unique_ptr<PmmhRunner> RunToEnd(const ExperimentModel& model) {
  std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
  auto* pmmh = dynamic_cast<PmmhRunner*>(runner.get());
  if (pmmh == nullptr) throw std::logic_error("not a PMMH runner");
  runner.release();
  std::unique_ptr<PmmhRunner> owned(pmmh);
  owned->Initialize();
  while (!owned->done()) owned->Step();
  return owned;
}

}  // namespace

class PmmhAdaptivePosteriorTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    const Experiment experiment = ParseExperiment(kExperiment);
    problem_ = ProblemOf(experiment);
    grid_ = Grid(problem_, 0.05);
    const GridMoments coarse = Grid(problem_, 0.1);
    qInfo("exact posterior: mean (%.5f, %.5f), sd (%.5f, %.5f), correlation %.4f", grid_.mean[0],
          grid_.mean[1], std::sqrt(grid_.cov(0, 0)), std::sqrt(grid_.cov(1, 1)),
          grid_.cov(0, 1) / std::sqrt(grid_.cov(0, 0) * grid_.cov(1, 1)));
    // Halving the step changes nothing the chains could see (their SEs are above 1e-3).
    QVERIFY((coarse.mean - grid_.mean).cwiseAbs().maxCoeff() < 1e-5);
    QVERIFY((coarse.cov - grid_.cov).cwiseAbs().maxCoeff() < 1e-5);
  }

  void ExactLogJChainMatchesThePosterior() {
    const Experiment experiment = ParseExperiment(kExperiment);
    const ExperimentModel model(experiment, [this](const ExperimentModel& m) {
      return std::make_unique<ExactLogJSource>(problem_, m.policy());
    });
    const std::unique_ptr<PmmhRunner> runner = RunToEnd(model);
    const AdaptationSnapshot adaptation = *runner->adaptation();
    qInfo("exact: acceptance after the pre-run %.3f, scale %.3f",
          adaptation.acceptance_after_pre_run, adaptation.scale);
    // The pre-run's 1000 and as many again for the adaptation to settle are dropped.
    CheckAgainstGrid(*runner, grid_, 2000, "exact log J");
    // The adaptation did something: from Sigma_q = 0.01 I to the posterior's scale.
    QVERIFY(adaptation.proposal_covariance(0, 0) > 10.0 * 0.01);
  }

  void ParticleFilterChainMatchesThePosterior() {
    Experiment experiment = ParseExperiment(kExperiment);
    testing::PmmhOf(experiment).filter.particles = 20;
    testing::PmmhOf(experiment).mh.iterations = 60000;
    ValidateExperiment(experiment);
    const ExperimentModel model(experiment);
    const std::unique_ptr<PmmhRunner> runner = RunToEnd(model);
    const AdaptationSnapshot adaptation = *runner->adaptation();
    qInfo("N = 20: acceptance after the pre-run %.3f, scale %.3f",
          adaptation.acceptance_after_pre_run, adaptation.scale);
    CheckAgainstGrid(*runner, grid_, 2000, "N = 20 particles");
  }

 private:
  LinearGaussianProblem problem_;
  GridMoments grid_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhAdaptivePosteriorTest)
#include "pmmh_adaptive_posterior_test.moc"
