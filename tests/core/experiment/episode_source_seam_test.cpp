// The episode seam at the experiment level (issue: "an episode source that both simulated
// episodes and, later, a device over a link implement"): an ExperimentModel given a device-like
// source runs PMMH through it with N = 1 and the chain stays put across an aborted run; the
// test run of an aborted episode is marked, not scored; and without a source the model's own
// simulated source gives the chain the experiment gives.
#include <memory>
#include <set>

#include <QtTest>

#include "core/rollout/fake_episode_source.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_runner.h"
#include "metrics/test_run.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {
namespace {

// Thesis 5.2's N = 1 cart-pole with a short horizon: one episode per PMMH iteration.
Experiment ShortHardwareStyle(int iterations) {
  Experiment experiment = ParseExperiment(*PresetJson("cartpole-quadratic-default"));
  PmmhOf(experiment).mh.iterations = iterations;
  experiment.horizon = 50;
  ValidateExperiment(experiment);
  return experiment;
}

}  // namespace

class EpisodeSourceSeamTest : public QObject {
  Q_OBJECT

 private slots:
  void AnAbortedEstimateLeavesTheChainWhereItWas() {
    const Experiment experiment = ShortHardwareStyle(12);
    const ExperimentModel simulated(experiment);
    // Call 0 estimates the initial state; calls 4 and 5 are iterations 4 and 5's proposals.
    auto device = std::make_unique<ScriptedDeviceSource>(simulated.episode(), std::set<int>{4, 5});
    ScriptedDeviceSource* source = device.get();
    const ExperimentModel model(experiment, std::move(device));
    PmmhRunner runner(model, std::nullopt);
    runner.Initialize();
    while (!runner.done()) runner.Step();
    QCOMPARE(source->calls(), 13);  // the initial state and 12 proposals, one episode each
    const std::vector<ChainSample>& samples = runner.sampler().samples();
    QCOMPARE(runner.sampler().aborted_count(), 2);
    for (const int i : {4, 5}) {
      QVERIFY(samples[i].aborted);
      QVERIFY(!samples[i].accepted);
      // Bit for bit the state and stored estimate of the iteration before.
      QVERIFY(samples[i].theta == samples[i - 1].theta);
      QVERIFY(samples[i].log_j_hat == samples[i - 1].log_j_hat);
    }
    for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
      if (i != 4 && i != 5) QVERIFY(!samples[i].aborted);
    }
    // The summary counts the aborts a user must know about.
    QVERIFY(runner.SummaryFields(0.0).find("\"aborted\":2") != std::string::npos);
  }

  void TheModelsOwnSourceGivesTheExperimentsChain() {
    // The simulated source behind ExperimentModel is the path every preset's pinned outputs
    // take (tests/app/pinned_outputs_test.cpp); here: two models, one chain.
    const Experiment experiment = ShortHardwareStyle(30);
    const ExperimentModel first(experiment);
    const ExperimentModel second(experiment);
    const auto a = ExperimentRunner::Make(first);
    const auto b = ExperimentRunner::Make(second);
    a->Initialize();
    b->Initialize();
    while (!a->done()) {
      QVERIFY(a->Step().theta == b->Step().theta);
    }
  }

  void AnAbortedTestRunIsMarkedNotScored() {
    const Experiment experiment = ShortHardwareStyle(1);
    const ExperimentModel simulated(experiment);
    const ExperimentModel model(
        experiment, std::make_unique<ScriptedDeviceSource>(simulated.episode(), std::set<int>{0}));
    const Eigen::Vector4d theta(73.8, 15.8, 10.9, 12.7);
    const TestRunScore aborted = ScoreTestRun(model, theta);
    QVERIFY(aborted.aborted);
    QVERIFY(!aborted.balanced);
    QCOMPARE(aborted.trajectory.steps(), 0);
    // The next run goes through and scores as the simulator's own test run does.
    const TestRunScore scored = ScoreTestRun(model, theta);
    const TestRunScore reference = ScoreTestRun(simulated, theta);
    QVERIFY(!scored.aborted);
    QCOMPARE(scored.balanced, reference.balanced);
    QCOMPARE(scored.figures.back().iae, reference.figures.back().iae);
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EpisodeSourceSeamTest)
#include "episode_source_seam_test.moc"
