// The adapted chain still targets the right distribution: an experiment file with "adaptive":
// true on the linear-Gaussian plant (SPEC.md 3.4), run by the experiment's own runner
// (ExperimentRunner::Make), must give the exact posterior pi(theta) ~ mu(theta) J(theta) --
// known on a fine 2-D grid from the closed-form J -- in mean, variance and covariance, within
// Monte Carlo error. Twice: with the exact log J (an episode source whose "return" is
// log J(theta) / kappa, so the one-rollout estimate kappa R is exactly log J: the runner's
// code path unchanged, only the estimate exact) and with the particle filter's unbiased
// estimate over N simulated particles (pseudo-marginal: exact for any N, noisier).
#include <QStringList>
#include <QTest>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_runner.h"
#include "support/experiment_access.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_experiment.h"
#include "support/posterior_check.h"
#include "support/statistics.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;

// The samplers' two-gain problem (support/linear_gaussian_experiment.h; prior N(0, I), exact
// posterior mean (-0.717, -0.763), sd (0.772, 0.680), correlation -0.256, printed by
// initTestCase). The chain starts from Sigma_q = 0.01 I, 8 times too small in sd, so the pre-run
// alone would mix badly; 1000 pre-run iterations, then the default adaptation.
Experiment AdaptiveExperiment() {
  return testing::TwoGainExperiment("adaptive-posterior-check", 7, R"({
      "chains": 1, "iterations": 40000, "particles": 1,
      "proposal_cov": [[0.01, 0.0], [0.0, 0.01]], "adaptive": true, "pre_run": 1000})");
}

}  // namespace

class PmmhAdaptivePosteriorTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    const Experiment experiment = AdaptiveExperiment();
    problem_ = testing::ProblemOf(experiment);
    // The prior N(0, I) +- 8 sds: the box the grid's edge check accepts.
    const testing::GridBox box = testing::PriorBox(Eigen::Vector2d::Zero(),
                                                   Eigen::Matrix2d::Identity(), 8.0);
    grid_ = testing::ExactGridPosterior(problem_, Eigen::Vector2d::Zero(),
                                        Eigen::Matrix2d::Identity(), box, 0.05);
    const testing::GridPosterior coarse = testing::ExactGridPosterior(
        problem_, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), box, 0.1);
    qInfo("exact posterior: mean (%.5f, %.5f), sd (%.5f, %.5f), correlation %.4f", grid_.mean[0],
          grid_.mean[1], std::sqrt(grid_.cov(0, 0)), std::sqrt(grid_.cov(1, 1)),
          grid_.cov(0, 1) / std::sqrt(grid_.cov(0, 0) * grid_.cov(1, 1)));
    // Halving the step changes nothing the chains could see (their SEs are above 1e-3).
    QVERIFY((coarse.mean - grid_.mean).cwiseAbs().maxCoeff() < 1e-5);
    QVERIFY((coarse.cov - grid_.cov).cwiseAbs().maxCoeff() < 1e-5);
  }

  void ExactLogJChainMatchesThePosterior() {
    const Experiment experiment = AdaptiveExperiment();
    const ExperimentModel model(experiment, testing::MakeExactLogJSource);
    const std::unique_ptr<PmmhRunner> runner = testing::RunPmmhToEnd(model);
    const AdaptationSnapshot adaptation = *runner->adaptation();
    qInfo("exact: acceptance after the pre-run %.3f, scale %.3f",
          adaptation.acceptance_after_pre_run, adaptation.scale);
    // The pre-run's 1000 and as many again for the adaptation to settle are dropped.
    const QStringList problems =
        testing::ProblemsAgainstGrid(runner->records(), grid_, 2000, "exact log J");
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
    // The adaptation did something: from Sigma_q = 0.01 I to the posterior's scale.
    QVERIFY(adaptation.proposal_covariance(0, 0) > 10.0 * 0.01);
  }

  void ParticleFilterChainMatchesThePosterior() {
    Experiment experiment = AdaptiveExperiment();
    testing::PmmhOf(experiment).filter.particles = 20;
    testing::PmmhOf(experiment).mh.iterations = 60000;
    ValidateExperiment(experiment);
    const ExperimentModel model(experiment);
    const std::unique_ptr<PmmhRunner> runner = testing::RunPmmhToEnd(model);
    const AdaptationSnapshot adaptation = *runner->adaptation();
    qInfo("N = 20: acceptance after the pre-run %.3f, scale %.3f",
          adaptation.acceptance_after_pre_run, adaptation.scale);
    const QStringList problems =
        testing::ProblemsAgainstGrid(runner->records(), grid_, 2000, "N = 20 particles");
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

 private:
  LinearGaussianProblem problem_;
  testing::GridPosterior grid_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhAdaptivePosteriorTest)
#include "pmmh_adaptive_posterior_test.moc"
