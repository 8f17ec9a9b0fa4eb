// The test run scored from the plants' self-description (PlantTask, Plant::TestRunInitialState)
// reproduces, for every preset, the rules metrics/test_run.cpp kept about plants before: the
// cart-pole starts at phi = 10 deg and is balanced when |phi| <= 12 deg over the whole horizon
// and reports phi, p, a; the pantograph starts at home and reports e_x, e_y; other plants draw
// s_1 once from eta with seed 1 and report every state and action.

#include <QTest>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "metrics/test_run.h"
#include "rollout/random.h"

namespace bps {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The rules as test_run.cpp wrote them before the plants described themselves.
std::vector<double> OldInitialState(const ExperimentModel& model) {
  std::vector<double> s(model.plant().state_dim(), 0.0);
  if (model.experiment().plant.type() == "cart_pole") {
    s[0] = 10.0 * kDegree;
  } else {
    Rng rng(1);
    model.plant().SampleInitialState(s.data(), rng);
  }
  return s;
}

std::vector<std::string> OldReportedSignals(const ExperimentModel& model) {
  const std::string& type = model.experiment().plant.type();
  if (type == "cart_pole") return {"phi", "p", "a"};
  if (type == "pantograph") return {"e_x", "e_y"};
  // Added with the ballbot (thesis 5.4 reports its tilts and motor torques).
  if (type == "ballbot") return {"phi_x", "phi_y", "tau_1", "tau_2", "tau_3"};
  std::vector<std::string> names = model.plant().state_names();
  for (const std::string& name : model.plant().action_names()) names.push_back(name);
  return names;
}

bool OldBalanced(const ExperimentModel& model, const Trajectory& trajectory) {
  bool balanced =
      trajectory.failed_at == 0 && trajectory.steps() == model.experiment().horizon;
  if (model.experiment().plant.type() == "cart_pole") {
    balanced = balanced && MaxAbsState(trajectory, 0) <= 12.0 * kDegree;
  }
  return balanced;
}

}  // namespace

class TestRunTest : public QObject {
  Q_OBJECT

 private slots:
  void startAndSignalsOfEveryPreset();
  void successOfCartPoleTestRuns();
  void successNeedsTheWholeHorizon();
};

void TestRunTest::startAndSignalsOfEveryPreset() {
  int presets = 0;
  for (const PresetInfo& preset : ListPresets()) {
    const ExperimentModel model(ParseExperiment(*PresetJson(preset.name)));
    QCOMPARE(TestRunInitialState(model), OldInitialState(model));
    QCOMPARE(ReportedSignals(model), OldReportedSignals(model));
    ++presets;
  }
  QVERIFY(presets > 0);
}

void TestRunTest::successOfCartPoleTestRuns() {
  const ExperimentModel model(ParseExperiment(*PresetJson("cartpole-quadratic-n1")));
  QCOMPARE(model.experiment().plant.type(), std::string("cart_pole"));
  // A balancing gain (the CLI tests' 73.8,15.8,10.9,12.7), a weak one that lets the pole
  // lean past 12 deg, zero (the pole falls), and a few in between.
  int balanced = 0, not_balanced = 0;
  for (const std::vector<double>& gains :
       {std::vector<double>{73.8, 15.8, 10.9, 12.7}, std::vector<double>{20.0, 3.0, 0.5, 1.0},
        std::vector<double>{0.0, 0.0, 0.0, 0.0}, std::vector<double>{40.0, 8.0, 4.0, 6.0},
        std::vector<double>{30.0, 5.0, 2.0, 3.0}}) {
    const Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(gains.data(), 4);
    const TestRunScore score = ScoreTestRun(model, theta);
    QCOMPARE(score.balanced, OldBalanced(model, score.trajectory));
    (score.balanced ? balanced : not_balanced) += 1;
  }
  QVERIFY(balanced > 0);  // both outcomes were exercised
  QVERIFY(not_balanced > 0);
}

void TestRunTest::successNeedsTheWholeHorizon() {
  const ExperimentModel model(ParseExperiment(*PresetJson("cartpole-quadratic-n1")));
  const PlantTask task = model.plant().task();
  Trajectory trajectory;
  trajectory.state_dim = 4;
  trajectory.action_dim = 1;
  trajectory.dt = 0.01;
  const int horizon = model.experiment().horizon;
  for (int i = 0; i < horizon; ++i) {
    // |phi| exactly at the 12 deg bound is still balanced.
    trajectory.states.insert(trajectory.states.end(), {12.0 * kDegree, 0.0, 0.0, 0.0});
    trajectory.actions.push_back(0.0);
    trajectory.rewards.push_back(0.0);
  }
  QVERIFY(TestRunSucceeded(task, trajectory, horizon));
  QVERIFY(!TestRunSucceeded(task, trajectory, horizon + 1));  // stopped short
  trajectory.failed_at = horizon;
  QVERIFY(!TestRunSucceeded(task, trajectory, horizon));
  trajectory.failed_at = 0;
  trajectory.states[4 * (horizon / 2)] = std::nextafter(12.0 * kDegree, 1.0);
  QVERIFY(!TestRunSucceeded(task, trajectory, horizon));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::TestRunTest)
#include "test_run_test.moc"
