// An adaptive PMMH run end to end in the GUI's classes: the RunController finds the runner's
// "scale" column, the buffer carries it (constant over the pre-run, moving after it), and the
// ResultsView's Adaptation tab draws it with the pre-run's end and the target read from the
// experiment; the same experiment without "adaptive" has no scale and no Adaptation tab.

#include <cmath>
#include <string>

#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QSignalSpy>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "plots/adaptation_plot.h"
#include "results_view.h"
#include "run_controller.h"

using bps::workbench::ResultsView;
using bps::workbench::RunController;
using bps::workbench::RunInfo;
using bps::workbench::RunRows;

namespace {

constexpr int kIterations = 150;
constexpr int kPreRun = 40;

// The linear-Gaussian example (exact log-target, fast) with `iterations`; adaptive with a
// 40-iteration pre-run when asked.
bps::Experiment Example(bool adaptive) {
  QJsonObject document =
      QJsonDocument::fromJson(QByteArray::fromStdString(*bps::PresetJson("linear-gaussian-example")))
          .object();
  QJsonObject algorithm = document.value(QStringLiteral("algorithm")).toObject();
  algorithm.insert(QStringLiteral("iterations"), kIterations);
  if (adaptive) {
    algorithm.insert(QStringLiteral("adaptive"), true);
    algorithm.insert(QStringLiteral("pre_run"), kPreRun);
  }
  document.insert(QStringLiteral("algorithm"), algorithm);
  return bps::ParseExperiment(QJsonDocument(document).toJson().toStdString());
}

// Runs `experiment` to its end; the rows and the run's description.
bool Run(const bps::Experiment& experiment, RunRows* rows, RunInfo* info) {
  RunController controller;
  QSignalSpy finished(&controller, &RunController::finished);
  if (!controller.Start(experiment)) return false;
  // A generous bound for a shared machine: 150 exact-target iterations take milliseconds.
  if (!finished.wait(60000) && finished.count() == 0) return false;
  *rows = controller.buffer().ReadAll();
  *info = controller.buffer().info();
  return true;
}

}  // namespace

class AdaptiveRunViewTest : public QObject {
  Q_OBJECT

 private slots:
  void AdaptiveRunShowsItsScale() {
    const bps::Experiment experiment = Example(true);
    RunRows rows;
    RunInfo info;
    QVERIFY(Run(experiment, &rows, &info));
    QVERIFY(info.has_scale);
    QCOMPARE(rows.size(), kIterations + 1);  // iteration 0 and the proposals
    QCOMPARE(static_cast<int>(rows.scale.size()), rows.size());
    // The pre-run does not adapt: one scale throughout; after it the scale moves.
    for (int i = 1; i <= kPreRun; ++i) QCOMPARE(rows.scale[i], rows.scale[1]);
    bool moved = false;
    for (int i = kPreRun + 1; i < rows.size(); ++i) {
      QVERIFY(std::isfinite(rows.scale[i]) && rows.scale[i] > 0.0);
      moved = moved || rows.scale[i] != rows.scale[1];
    }
    QVERIFY(moved);

    ResultsView view;
    view.resize(1200, 800);
    view.show();
    view.BeginRun(experiment, info);
    view.RefreshRows(rows);
    QVERIFY(view.ShowPage(QStringLiteral("adaptation")));
    const bps::widgets::AdaptationPlot* plot = view.adaptation();
    QVERIFY(plot->scale_series()->isVisible());
    QCOMPARE(plot->scale_series()->points().back(),
             QPointF(kIterations, rows.scale.back()));
    QCOMPARE(plot->pre_run_series()->points().front().x(), double(kPreRun));
    QCOMPARE(plot->target_series()->points().front().y(), 0.234);  // the default target
  }

  void PlainRunHasNoScale() {
    const bps::Experiment experiment = Example(false);
    RunRows rows;
    RunInfo info;
    QVERIFY(Run(experiment, &rows, &info));
    QVERIFY(!info.has_scale);
    QVERIFY(rows.scale.empty());
    ResultsView view;
    view.BeginRun(experiment, info);
    view.RefreshRows(rows);
    QVERIFY(!view.ShowPage(QStringLiteral("adaptation")));
  }
};

QTEST_MAIN(AdaptiveRunViewTest)
#include "adaptive_run_view_test.moc"
