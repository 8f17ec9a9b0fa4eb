// ExperimentRunner: the uniform steppable run. It must be exactly the chain MakePmmhSampler
// builds and the learner MakePolicyGradient builds for the same seed (bit for bit: same
// generator, same calls), repeat itself on restart, and report the thesis' point estimate.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/gradient_run.h"
#include "experiment/run/pmmh_run.h"
#include "experiment/presets/presets.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {
namespace {

// The linear-Gaussian preset (100 particles, horizon 50) with a short chain: fast, and its
// proposal_cov 0.1 I accepts often enough that a wrong accept/reject would show in the thetas.
Experiment ShortPmmh(int iterations) {
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  PmmhOf(experiment).mh.iterations = iterations;
  ValidateExperiment(experiment);
  return experiment;
}

// The same plant learnt by a policy gradient with small batches.
Experiment ShortGradient(const std::string& type, int iterations) {
  Experiment experiment = ShortPmmh(10);
  SetSectionType(experiment, "algorithm", type);
  GradientOf(experiment).iterations = iterations;
  GradientOf(experiment).episodes = 8;
  GradientOf(experiment).step_rule = StepRule::kNormalised;
  GradientOf(experiment).eps = 0.01;
  GradientOf(experiment).initial_theta = Eigen::Vector2d(-1.0, -1.0);
  ValidateExperiment(experiment);
  return experiment;
}

std::vector<IterationRecord> RunAll(ExperimentRunner& runner) {
  runner.Initialize();
  while (!runner.done()) runner.Step();
  return runner.records();
}

// Exact equality of two record lists (same seed, same arithmetic: no tolerance).
void CompareRecords(const std::vector<IterationRecord>& a, const std::vector<IterationRecord>& b) {
  QCOMPARE(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    QCOMPARE(a[i].iteration, b[i].iteration);
    QVERIFY(a[i].theta == b[i].theta);
    QCOMPARE(a[i].objective, b[i].objective);
    QCOMPARE(a[i].accepted, b[i].accepted);
  }
}

}  // namespace

class ExperimentRunnerTest : public QObject {
  Q_OBJECT

 private slots:
  void PmmhRunnerIsTheSamplersChain() {
    const int iterations = 200;
    const ExperimentModel model(ShortPmmh(iterations));
    for (const std::optional<std::uint64_t> seed : {std::optional<std::uint64_t>{},
                                                    std::optional<std::uint64_t>{99}}) {
      std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model, seed);
      std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(model, seed);
      QCOMPARE(runner->iterations_total(), iterations);
      QCOMPARE(runner->iterations_done(), 0);
      QVERIFY(!runner->done());
      runner->Initialize();
      sampler->Initialize();
      QCOMPARE(runner->records().size(), std::size_t{1});  // the initial state, iteration 0
      while (!sampler->done()) {
        QVERIFY(!runner->done());
        const IterationRecord& record = runner->Step();
        const ChainSample& sample = sampler->Step();
        QCOMPARE(record.iteration, sample.iteration);
        QVERIFY(record.theta == sample.theta);
        QCOMPARE(record.objective, sample.log_j_hat);
        QCOMPARE(record.accepted, sample.accepted);
      }
      QVERIFY(runner->done());
      QCOMPARE(runner->iterations_done(), iterations);
      const std::vector<IterationRecord>& records = runner->records();
      QCOMPARE(static_cast<int>(records.size()), iterations + 1);
      int accepted = 0;
      for (int i = 0; i <= iterations; ++i) {
        QCOMPARE(records[i].iteration, i);
        QVERIFY(records[i].theta == sampler->samples()[i].theta);
        accepted += records[i].accepted ? 1 : 0;
      }
      QVERIFY(!records.front().accepted);  // iteration 0 has no proposal
      QCOMPARE(accepted, sampler->accepted_count());
      // The chain must have moved and stuck at times, or the comparison above proves little.
      QVERIFY(accepted > 0 && accepted < iterations);
      QCOMPARE(runner->acceptance(), static_cast<double>(accepted) / iterations);
      QVERIFY_THROWS_EXCEPTION(std::logic_error, runner->Step());
    }
  }

  void PmmhDescribesItself() {
    const ExperimentModel model(ShortPmmh(20));
    std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    QCOMPARE(runner->objective_name(), std::string("log_J_hat"));
    QCOMPARE(runner->rollouts_per_iteration(), 100);
    QCOMPARE(runner->parameter_names(), model.policy().parameter_names());
    QCOMPARE(static_cast<int>(runner->parameter_names().size()), 2);
    // Before Initialize the answer is the chain's starting point; with no proposal yet the
    // acceptance is 0 rather than 0/0.
    QVERIFY(runner->PointEstimate() == PmmhOf(model.experiment()).mh.initial_theta);
    runner->Initialize();
    QCOMPARE(runner->acceptance(), 0.0);
    QVERIFY(runner->PointEstimate() == PmmhOf(model.experiment()).mh.initial_theta);
  }

  void PmmhPointEstimateIsTheLastQuarterMean() {
    // K = 203: the window is the last floor(203 / 4) = 50 of the 204 samples, rows 154..203.
    const int iterations = 203;
    const ExperimentModel model(ShortPmmh(iterations));
    std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    const std::vector<IterationRecord> records = RunAll(*runner);
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(2);
    for (int i = 154; i <= 203; ++i) mean += records[i].theta;
    mean /= 50.0;
    const Eigen::VectorXd estimate = runner->PointEstimate();
    // Summation order may differ from this loop's: 1e-12 relative covers rounding of 50 terms.
    QVERIFY((estimate - mean).norm() <= 1e-12 * mean.norm());
    // And it is what the CLI reports (MetropolisHastings::Summarize, the same window).
    std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(model);
    sampler->Initialize();
    while (!sampler->done()) sampler->Step();
    const Eigen::VectorXd summary_mean = sampler->Summarize(0.0).posterior_mean;
    QVERIFY((estimate - summary_mean).norm() <= 1e-12 * summary_mean.norm());
    // The window excludes the start: a chain that moved has a mean unlike the first quarter's.
    QVERIFY(!(estimate == records.front().theta));
  }

  void PmmhRestartRepeatsTheRun() {
    const ExperimentModel model(ShortPmmh(60));
    std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    const std::vector<IterationRecord> first = RunAll(*runner);
    const double first_acceptance = runner->acceptance();
    // A restart in the middle of a run, too: the partial run must leave no trace.
    runner->Initialize();
    for (int i = 0; i < 17; ++i) runner->Step();
    const std::vector<IterationRecord> second = RunAll(*runner);
    CompareRecords(first, second);
    QCOMPARE(runner->acceptance(), first_acceptance);
  }

  void GradientRunnerIsTheLearner() {
    for (const char* type : {"reinforce", "gpomdp", "enac"}) {
      const int iterations = 12;
      const ExperimentModel model(ShortGradient(type, iterations));
      std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model, 5);
      std::unique_ptr<PolicyGradient> learner = MakePolicyGradient(model, 5);
      QCOMPARE(runner->objective_name(), std::string("average_return"));
      QCOMPARE(runner->acceptance(), -1.0);
      QCOMPARE(runner->rollouts_per_iteration(), 8);
      QCOMPARE(runner->iterations_total(), iterations);
      QVERIFY(runner->PointEstimate() == Eigen::VectorXd(Eigen::Vector2d(-1.0, -1.0)));
      runner->Initialize();
      learner->Initialize();
      QVERIFY(runner->records().empty());  // no iteration 0 for a gradient method
      while (!learner->done()) {
        const IterationRecord& record = runner->Step();
        const GradientIterate& iterate = learner->Step();
        QCOMPARE(record.iteration, iterate.iteration);
        QVERIFY(record.theta == iterate.theta);
        QCOMPARE(record.objective, iterate.average_return);
        QVERIFY(!record.accepted);
        QVERIFY(runner->PointEstimate() == learner->theta());
      }
      QVERIFY(runner->done());
      QCOMPARE(runner->iterations_done(), iterations);
      const std::vector<IterationRecord>& records = runner->records();
      QCOMPARE(static_cast<int>(records.size()), iterations);
      for (int i = 0; i < iterations; ++i) QCOMPARE(records[i].iteration, i + 1);
      // The learner moved theta (a normalised step of sqrt(0.01) = 0.1 per iteration).
      QVERIFY((runner->PointEstimate() - records.front().theta).norm() > 0.1);
      QCOMPARE(runner->acceptance(), -1.0);
      QVERIFY_THROWS_EXCEPTION(std::logic_error, runner->Step());
    }
  }

  void GradientRestartRepeatsTheRun() {
    const ExperimentModel model(ShortGradient("gpomdp", 10));
    std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    const std::vector<IterationRecord> first = RunAll(*runner);
    const Eigen::VectorXd first_estimate = runner->PointEstimate();
    runner->Initialize();
    for (int i = 0; i < 4; ++i) runner->Step();
    const std::vector<IterationRecord> second = RunAll(*runner);
    CompareRecords(first, second);
    QVERIFY(runner->PointEstimate() == first_estimate);
  }

  void StepBeforeInitializeIsAnError() {
    const ExperimentModel pmmh(ShortPmmh(5));
    QVERIFY_THROWS_EXCEPTION(std::logic_error, ExperimentRunner::Make(pmmh)->Step());
    const ExperimentModel gradient(ShortGradient("enac", 5));
    QVERIFY_THROWS_EXCEPTION(std::logic_error, ExperimentRunner::Make(gradient)->Step());
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ExperimentRunnerTest)
#include "experiment_runner_test.moc"
