// The parts drawn from run 1's test run (core/figures/figure_test_runs.cpp), read back from the
// figure's CSV: each signal's series is ScoreTestRun's trajectory (a state, an action, or a
// plant output such as the pantograph's tau1) against t = step * dt, stored in SI and shown in
// the display unit (the pantograph's e_x in mm, the cart-pole's phi in deg, its p in m); the
// paths are the planar path of the test run against its reference.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <QtTest>

#include "core/figures/figure_test_support.h"
#include "figures/entry_labels.h"
#include "metrics/planar_path.h"
#include "metrics/test_run.h"
#include "rollout/plant.h"

namespace bps {

using testing::CsvSeries;
using testing::FirstRun;
using testing::ReadCsvSeries;
using testing::RunFigure;

namespace {

// The test run scored again by hand: run 1's experiment and point estimate, from the first
// entry's test-run state (as Comparison scores every entry of a group).
TestRunScore ScoreAgain(const FigureRun& run, int entry) {
  const ExperimentModel first(run.plan().entries.front().experiment);
  const ExperimentModel model(RunExperimentOf(run.plan().entries[entry], 1));
  return ScoreTestRun(model, FirstRun(run, entry).run.point_estimate, TestRunInitialState(first));
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto found = std::find(names.begin(), names.end(), name);
  return found == names.end() ? -1 : static_cast<int>(found - names.begin());
}

}  // namespace

class FigureTestRunsTest : public QObject {
  Q_OBJECT

 private slots:
  void CartPoleSignalsAreTheTestRun() {
    // Fig. 5.9: the interval group's reported signals phi, p and a.
    const auto run = RunFigure("5.9", 1, 0.002);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{3});
    QCOMPARE(figure.columns, 3);
    const std::vector<std::string> expected_signals = {"phi", "p", "a"};
    for (int p = 0; p < 3; ++p) {
      QCOMPARE(figure.panels[p].y.quantity, expected_signals[p]);
      QCOMPARE(figure.panels[p].x.quantity, std::string("time"));
      QCOMPARE(figure.panels[p].x.unit, std::string("s"));
    }
    // Display units: phi in degrees, p in metres (on the cart-pole), a as stored.
    QCOMPARE(figure.panels[0].y.unit, std::string("rad"));
    QCOMPARE(figure.panels[0].y.display_unit, std::string("deg"));
    QCOMPARE(figure.panels[0].y.display_scale, 180.0 / std::numbers::pi);
    QCOMPARE(figure.panels[1].y.unit, std::string("m"));
    QCOMPARE(figure.panels[1].y.display_unit, std::string("m"));
    QCOMPARE(figure.panels[1].y.display_scale, 1.0);
    QCOMPARE(figure.panels[0].y.Label(), std::string("phi [deg]"));
    for (int e = 0; e < static_cast<int>(run->plan().entries.size()); ++e) {
      const TestRunScore score = ScoreAgain(*run, e);
      const Trajectory& trajectory = FirstRun(*run, e).run.score.trajectory;
      QVERIFY(trajectory.states == score.trajectory.states);
      QVERIFY(trajectory.actions == score.trajectory.actions);
      const ExperimentModel model(run->plan().entries[e].experiment);
      const int phi = IndexOf(model.plant().state_names(), "phi");
      const int p = IndexOf(model.plant().state_names(), "p");
      QVERIFY(phi >= 0 && p >= 0);
      const std::string name = EntryLabels(run->plan())[e];
      const CsvSeries csv_phi = ReadCsvSeries(figure, 0, name);
      const CsvSeries csv_p = ReadCsvSeries(figure, 1, name);
      const CsvSeries csv_a = ReadCsvSeries(figure, 2, name);
      const int steps = score.trajectory.steps();
      QVERIFY(steps > 0);
      QCOMPARE(static_cast<int>(csv_phi.y.size()), steps);
      QCOMPARE(static_cast<int>(csv_a.y.size()), steps);
      for (int t = 0; t < steps; ++t) {
        QCOMPARE(csv_phi.x[t], t * score.trajectory.dt);
        QCOMPARE(csv_phi.y[t], score.trajectory.states[t * score.trajectory.state_dim + phi]);
        QCOMPARE(csv_p.y[t], score.trajectory.states[t * score.trajectory.state_dim + p]);
        QCOMPARE(csv_a.y[t], score.trajectory.actions[t]);
      }
    }
  }

  void PantographTorquesAreItsOutputs() {
    // Fig. 6.5: the chapter 6 pantograph's motor torques, outputs of the plant (not states).
    const auto run = RunFigure("6.5", 1, 0.01);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{2});
    const ExperimentModel model(run->plan().entries[0].experiment);
    const Plant& plant = model.plant();
    std::vector<std::string> outputs;
    for (const SignalInfo& signal : plant.OutputSignals()) outputs.push_back(signal.name);
    const int tau1 = IndexOf(outputs, "tau1");
    const int tau2 = IndexOf(outputs, "tau2");
    QVERIFY(tau1 >= 0 && tau2 >= 0);
    QCOMPARE(figure.panels[0].y.quantity, std::string("tau1"));
    QCOMPARE(figure.panels[0].y.unit, std::string("N m"));
    QCOMPARE(figure.panels[0].y.display_scale, 1.0);
    const TestRunScore score = ScoreAgain(*run, 0);
    const Trajectory& trajectory = score.trajectory;
    const std::string name = EntryLabels(run->plan())[0];
    const CsvSeries csv1 = ReadCsvSeries(figure, 0, name);
    const CsvSeries csv2 = ReadCsvSeries(figure, 1, name);
    QCOMPARE(static_cast<int>(csv1.y.size()), trajectory.steps());
    std::vector<double> out(outputs.size());
    double largest = 0.0;
    for (int t = 0; t < trajectory.steps(); ++t) {
      plant.Outputs(&trajectory.states[t * trajectory.state_dim],
                    &trajectory.actions[t * trajectory.action_dim], out.data());
      QCOMPARE(csv1.x[t], t * trajectory.dt);
      QCOMPARE(csv1.y[t], out[tau1]);
      QCOMPARE(csv2.y[t], out[tau2]);
      largest = std::max(largest, std::abs(out[tau1]));
    }
    QVERIFY(largest > 0.0);  // the motors work: the series is not a row of zeros
  }

  void PantographErrorsInMillimetres() {
    // Figs. 5.26-5.27: e_x and e_y of PMMH, eNAC and adaptive PD overlaid.
    const auto run = RunFigure("5.26-5.27", 1, 0.002);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{2});
    QCOMPARE(figure.columns, 2);
    for (int p = 0; p < 2; ++p) {
      const FigurePanel& panel = figure.panels[p];
      QCOMPARE(panel.y.quantity, std::string(p == 0 ? "e_x" : "e_y"));
      QCOMPARE(panel.y.unit, std::string("m"));
      QCOMPARE(panel.y.display_unit, std::string("mm"));
      QCOMPARE(panel.y.display_scale, 1000.0);
      QCOMPARE(panel.series.size(), std::size_t{3});
    }
    for (int e = 0; e < 3; ++e) {
      const Trajectory& trajectory = ScoreAgain(*run, e).trajectory;
      const ExperimentModel model(run->plan().entries[e].experiment);
      const int e_x = IndexOf(model.plant().state_names(), "e_x");
      const CsvSeries csv = ReadCsvSeries(figure, 0, EntryLabels(run->plan())[e]);
      QCOMPARE(static_cast<int>(csv.y.size()), trajectory.steps());
      QCOMPARE(csv.y_unit, std::string("m"));  // the CSV stays in SI
      for (int t = 0; t < trajectory.steps(); ++t) {
        QCOMPARE(csv.y[t], trajectory.states[t * trajectory.state_dim + e_x]);
      }
    }
  }

  void PathsAgainstTheirReference() {
    // Fig. 5.28: the three 5.3 algorithms' end-effector paths and the circle.
    const auto run = RunFigure("5.28", 1, 0.002);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{1});
    const FigurePanel& panel = figure.panels[0];
    QVERIFY(panel.equal_aspect);
    QCOMPARE(panel.x.display_unit, std::string("mm"));
    QCOMPARE(panel.y.display_scale, 1000.0);
    QCOMPARE(panel.series.size(), std::size_t{4});
    QCOMPARE(panel.series[0].name, std::string("reference"));
    QCOMPARE(panel.series[0].style, SeriesStyle::kDashed);
    std::size_t longest = 0;
    for (int e = 0; e < 3; ++e) {
      const ExperimentModel model(run->plan().entries[e].experiment);
      const PlanarPath path = ComputePlanarPath(model, ScoreAgain(*run, e).trajectory);
      const CsvSeries csv = ReadCsvSeries(figure, 0, EntryLabels(run->plan())[e]);
      QCOMPARE(csv.style, std::string("line"));
      QCOMPARE(csv.x.size() * 2, path.actual_xy.size());
      for (std::size_t i = 0; i < csv.x.size(); ++i) {
        QCOMPARE(csv.x[i], path.actual_xy[2 * i]);
        QCOMPARE(csv.y[i], path.actual_xy[2 * i + 1]);
      }
      if (path.reference_xy.size() > longest) {
        longest = path.reference_xy.size();
        const CsvSeries reference = ReadCsvSeries(figure, 0, "reference");
        QCOMPARE(reference.x.size() * 2, path.reference_xy.size());
        for (std::size_t i = 0; i < reference.x.size(); ++i) {
          QCOMPARE(reference.x[i], path.reference_xy[2 * i]);
          QCOMPARE(reference.y[i], path.reference_xy[2 * i + 1]);
        }
      }
    }
  }

  void UnknownSignalIsANote() {
    FigureSpec spec = *FindFigure("5.9");
    spec.signal_names = {"phi", "no_such_signal"};
    FigureOptions options;
    options.iteration_fraction = 0.002;
    FigureRun run(spec, options);
    while (!run.done()) run.Step();
    const FigureData figure = run.Build();
    QCOMPARE(figure.panels.size(), std::size_t{1});
    QVERIFY(std::find(figure.notes.begin(), figure.notes.end(),
                      "the plant has no signal no_such_signal") != figure.notes.end());
  }

  void NoPathOffAPlanarPlant() {
    FigureSpec spec = *FindFigure("5.28");
    spec.group.clear();
    spec.presets = {"cartpole-interval-enac"};
    FigureOptions options;
    options.iteration_fraction = 0.002;
    FigureRun run(spec, options);
    while (!run.done()) run.Step();
    const FigureData figure = run.Build();
    QVERIFY(figure.panels.empty());
    QVERIFY(std::find(figure.notes.begin(), figure.notes.end(),
                      "no planar path: the plant tracks none") != figure.notes.end());
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureTestRunsTest)
#include "figure_test_runs_test.moc"
