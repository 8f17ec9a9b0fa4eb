// ResultsView on the ballbot's 30-gain run: the picker is offered and starts on the first four
// gains, its choice shows and hides the same traces and histograms (and only the shown traces
// are drawn); the Adaptation tab draws the "scale" column when the run has one and is hidden
// when not; the time response starts on the tilts and torques; the animation
// has the ballbot's drawing. A 4-gain cart-pole run offers no picker.

#include <cmath>
#include <vector>

#include <QChart>
#include <QLineSeries>
#include <QTabWidget>
#include <QValueAxis>
#include <QtTest>

#include "animation/animation_view.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "plots/adaptation_plot.h"
#include "plots/histogram_plot.h"
#include "plots/parameter_histogram_panel.h"
#include "plots/parameter_picker.h"
#include "plots/parameter_trace_panel.h"
#include "plots/time_response_plot.h"
#include "plots/trace_plot.h"
#include "results_view.h"
#include "test_run_simulation.h"

using bps::workbench::ResultsView;
using bps::workbench::RunInfo;
using bps::workbench::RunRows;
using bps::workbench::TestRun;

namespace {

bps::Experiment Ballbot() { return bps::ParseExperiment(*bps::PresetJson("ballbot-5p4-pmmh")); }

RunInfo InfoOf(const bps::Experiment& experiment, bool has_scale) {
  const bps::ExperimentModel model(experiment);
  RunInfo info;
  info.run = 1;
  info.parameter_names = model.policy().parameter_names();
  info.has_acceptance = true;
  info.has_scale = has_scale;
  info.first_iteration = 0;
  info.iterations_total = 200;
  return info;
}

// 201 rows (PMMH's iteration 0 and 200 proposals) of `dimension` parameters: theta_k = k + i,
// every other proposal accepted, the scale 2.38^2 / 30 halving at iteration 100.
RunRows Rows(int dimension, bool with_scale) {
  RunRows rows;
  rows.restarted = true;
  rows.theta.resize(dimension);
  for (int i = 0; i <= 200; ++i) {
    rows.iteration.push_back(i);
    for (int k = 0; k < dimension; ++k) rows.theta[k].push_back(k + i);
    rows.objective.push_back(-1.0);
    rows.accepted.push_back(i > 0 && i % 2 == 0 ? 1 : 0);
    rows.running_acceptance.push_back(0.5);
    if (with_scale) rows.scale.push_back(i <= 100 ? 2.38 * 2.38 / 30 : 2.38 * 2.38 / 60);
  }
  return rows;
}

std::vector<int> ShownTraces(const ResultsView& view) {
  std::vector<int> shown;
  for (int k = 0; k < view.traces()->plot_count(); ++k) {
    if (view.traces()->plot_shown(k) != view.histograms()->plot_shown(k)) return {-1};
    if (view.traces()->plot_shown(k)) shown.push_back(k);
  }
  return shown;
}

}  // namespace

class ResultsViewTest : public QObject {
  Q_OBJECT

 private slots:
  void PickerChoosesTheTracesOfThirtyGains() {
    ResultsView view;
    view.resize(1200, 800);
    view.show();
    const bps::Experiment experiment = Ballbot();
    view.BeginRun(experiment, InfoOf(experiment, false));
    QCOMPARE(view.traces()->plot_count(), 30);
    QVERIFY(view.parameter_picker()->isVisibleTo(&view));
    QCOMPARE(ShownTraces(view), std::vector<int>({0, 1, 2, 3}));
    QCOMPARE(view.traces()->plot(0)->chart()->title(), QStringLiteral("k1_phi_x"));

    const RunRows rows = Rows(30, false);
    view.RefreshRows(rows);
    QVERIFY(view.ShowPage(QStringLiteral("traces")));
    // Drawn (decimated to the plot's width: some points, ending at the last row).
    QVERIFY(view.traces()->plot(3)->trace_series()->count() > 0);
    QCOMPARE(view.traces()->plot(3)->trace_series()->points().back().y(), 3.0 + 200.0);
    QCOMPARE(view.traces()->plot(4)->trace_series()->count(), 0);  // hidden: not drawn
    // The next four: shown, and drawn at once from the rows already read.
    view.parameter_picker()->ShowNextBlock();
    QCOMPARE(ShownTraces(view), std::vector<int>({4, 5, 6, 7}));
    QVERIFY(view.traces()->plot(4)->trace_series()->count() > 0);
    QCOMPARE(view.traces()->plot(4)->trace_series()->points().back().y(), 4.0 + 200.0);
    QVERIFY(view.traces()->plot(0)->isHidden());
    // The histograms follow the same choice.
    QVERIFY(view.ShowPage(QStringLiteral("histograms")));
    QVERIFY(!view.histograms()->plot(5)->isHidden());
    QVERIFY(view.histograms()->plot(0)->isHidden());
  }

  void AdaptationTabDrawsTheScaleColumn() {
    ResultsView view;
    view.resize(1200, 800);
    view.show();
    const bps::Experiment experiment = Ballbot();
    view.BeginRun(experiment, InfoOf(experiment, true));
    const RunRows rows = Rows(30, true);
    view.RefreshRows(rows);
    QVERIFY(view.ShowPage(QStringLiteral("adaptation")));
    // Proposals 1..200 (row 0 is the initial state).
    const QList<QPointF> scale = view.adaptation()->scale_series()->points();
    QCOMPARE(scale.size(), 200);
    QCOMPARE(scale.front(), QPointF(1.0, 2.38 * 2.38 / 30));
    QCOMPARE(scale.back(), QPointF(200.0, 2.38 * 2.38 / 60));
    QVERIFY(view.adaptation()->scale_series()->isVisible());
    // Every other proposal accepted: the window's rate at the end is a half.
    QCOMPARE(view.adaptation()->acceptance_series()->points().back().y(), 0.5);

    // Plain PMMH: no scale, no Adaptation tab (its acceptance is the Acceptance tab's).
    view.BeginRun(experiment, InfoOf(experiment, false));
    const RunRows plain = Rows(30, false);
    view.RefreshRows(plain);
    QVERIFY(!view.ShowPage(QStringLiteral("adaptation")));
    QVERIFY(view.ShowPage(QStringLiteral("acceptance")));
  }

  void TimeResponseStartsOnTheTiltsAndTorques() {
    ResultsView view;
    const bps::Experiment experiment = Ballbot();
    view.BeginRun(experiment, InfoOf(experiment, false));
    QVERIFY(view.animation()->has_drawing());
    const bps::ExperimentModel model(experiment);
    TestRun test_run;
    test_run.trajectory.state_dim = 10;
    test_run.trajectory.action_dim = 3;
    test_run.trajectory.dt = 0.01;
    for (int i = 0; i < 5; ++i) {
      for (int k = 0; k < 10; ++k) test_run.trajectory.states.push_back(0.01 * i);
      test_run.trajectory.actions.insert(test_run.trajectory.actions.end(), {0.1, 0.2, 0.3});
      test_run.trajectory.rewards.push_back(-1.0);
    }
    test_run.theta = Eigen::VectorXd::Zero(30);
    test_run.iteration = 10;
    view.ShowTestRun(test_run);
    const bps::widgets::TimeResponsePlot* plot = view.time_response();
    // 10 states, 3 torques, the plant's 3 outputs (x_ball, y_ball, tilt) and the reward.
    QCOMPARE(plot->signal_count(), 17);
    const QStringList names = plot->signal_names();
    for (int s = 0; s < plot->signal_count(); ++s) {
      const bool expected = names[s] == "phi_x" || names[s] == "phi_y" || names[s].startsWith("tau_");
      QCOMPARE(plot->signal_visible(s), expected);
    }
  }

  void TimeResponseStartsOnThePantographsErrorsAndTorques() {
    // The task's signals (thesis Fig. 6.5), the errors in millimetres, the torques computed
    // from the trajectory; t is no signal.
    ResultsView view;
    const bps::Experiment experiment = bps::ParseExperiment(*bps::PresetJson("pantograph-5p3-pmmh"));
    view.BeginRun(experiment, InfoOf(experiment, false));
    const bps::ExperimentModel model(experiment);
    TestRun test_run;
    test_run.theta = Eigen::Vector4d(158.7, 179.7, 54.09, 49.71);
    test_run.iteration = 300;
    test_run.trajectory = bps::workbench::SimulateTestRun(model, test_run.theta);
    view.ShowTestRun(test_run);
    const bps::widgets::TimeResponsePlot* plot = view.time_response();
    QStringList shown;
    for (int s = 0; s < plot->signal_count(); ++s) {
      if (plot->signal_visible(s)) shown.append(plot->signal_names()[s]);
    }
    QCOMPARE(shown, QStringList({"e_x", "e_y", "tau1", "tau2"}));
    QVERIFY(!plot->signal_names().contains(QStringLiteral("t")));
    QCOMPARE(plot->signal_series(0)->name(), QStringLiteral("e_x [mm]"));
    QCOMPARE(plot->signal_series(0)->points().back().y(), 1000.0 * test_run.trajectory.states[
        static_cast<std::size_t>(test_run.trajectory.steps() - 1) * 9]);
    // Its gains' units: computed torque commands an acceleration.
    QCOMPARE(view.traces()->plot(0)->y_axis()->titleText(), QStringLiteral("kp_x [1/s^2]"));
    QCOMPARE(view.traces()->plot(2)->y_axis()->titleText(), QStringLiteral("kd_x [1/s]"));
  }

  void TracesAndHistogramsNameTheGainsUnits() {
    // The cart-pole's linear policy: a force per state.
    ResultsView view;
    const bps::Experiment experiment = bps::DefaultExperiment();
    view.BeginRun(experiment, InfoOf(experiment, false));
    const QStringList expected = {"k_phi [N/rad]", "k_phi_dot [N s/rad]", "k_p [N/m]",
                                  "k_p_dot [N s/m]"};
    QCOMPARE(view.traces()->plot_count(), 4);
    for (int k = 0; k < 4; ++k) {
      QCOMPARE(view.traces()->plot(k)->y_axis()->titleText(), expected[k]);
      QCOMPARE(view.histograms()->plot(k)->x_axis()->titleText(), expected[k]);
    }
    // The default signals of the cart-pole: its reported phi, p and a, phi in degrees.
    TestRun test_run;
    test_run.theta = Eigen::Vector4d(25.2, 12.94, -3.11, 5.892);
    test_run.iteration = 300;
    test_run.trajectory =
        bps::workbench::SimulateTestRun(bps::ExperimentModel(experiment), test_run.theta);
    view.ShowTestRun(test_run);
    const bps::widgets::TimeResponsePlot* plot = view.time_response();
    QCOMPARE(plot->signal_names().mid(0, 4), QStringList({"phi", "phi_dot", "p", "p_dot"}));
    QCOMPARE(plot->signal_series(0)->name(), QStringLiteral("phi [deg]"));
    for (int s = 0; s < plot->signal_count(); ++s) {
      const QString name = plot->signal_names()[s];
      QCOMPARE(plot->signal_visible(s), name == "phi" || name == "p" || name == "a");
    }
  }

  void FewGainsNeedNoPicker() {
    ResultsView view;
    view.show();
    const bps::Experiment experiment = bps::DefaultExperiment();
    view.BeginRun(experiment, InfoOf(experiment, false));
    QCOMPARE(view.traces()->plot_count(), 4);
    QVERIFY(!view.parameter_picker()->isVisibleTo(&view));
    QCOMPARE(ShownTraces(view), std::vector<int>({0, 1, 2, 3}));
  }
};

QTEST_MAIN(ResultsViewTest)
#include "results_view_test.moc"
