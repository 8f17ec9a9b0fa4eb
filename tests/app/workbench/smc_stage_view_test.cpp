// The workbench's stage view of a tempered SMC run (issue 13, point 2): the stage table read
// from the records' value columns, the Stages tab's plots from synthetic rows of the runner's
// layout (experiment/run/smc_runner.h: M records per stage, iteration = stage * M + particle,
// the stage figures repeated on each record), the tab hidden for a PMMH run, the Histograms
// tab on the newest complete stage only; then a real smc_tempered run of the linear-Gaussian
// example through RunController (RunWorker) to its end, its view and its export.

#include <cmath>
#include <random>
#include <string>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QCheckBox>
#include <QLabel>
#include <QAreaSeries>
#include <QLineSeries>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/experiment_runner.h"
#include "plots/histogram_plot.h"
#include "plots/parameter_histogram_panel.h"
#include "plots/smc_stage_histogram_panel.h"
#include "plots/smc_stage_histogram_plot.h"
#include "plots/smc_stage_page.h"
#include "plots/smc_stage_rate_plot.h"
#include "plots/smc_stage_table.h"
#include "plots/smc_stage_temperature_plot.h"
#include "plots/time_response_plot.h"
#include "plots/trace_plot.h"
#include "plots/parameter_trace_panel.h"
#include "results_view.h"
#include "run_buffer.h"
#include "run_controller.h"
#include "run_export.h"

using bps::workbench::ResultsView;
using bps::workbench::RunController;
using bps::workbench::RunInfo;
using bps::workbench::RunRows;
namespace widgets = bps::widgets;

namespace {

constexpr int kPopulation = 50;

// The linear-Gaussian example (two gains, exact log J: fast) with its algorithm replaced by
// `algorithm`.
bps::Experiment Example(const QJsonObject& algorithm) {
  const std::string preset = *bps::PresetJson("linear-gaussian-example");
  QJsonObject document = QJsonDocument::fromJson(QByteArray::fromStdString(preset)).object();
  if (!algorithm.isEmpty()) document.insert(QStringLiteral("algorithm"), algorithm);
  return bps::ParseExperiment(QJsonDocument(document).toJson().toStdString());
}

bps::Experiment SmcExample() {
  return Example(QJsonObject{{QStringLiteral("type"), QStringLiteral("smc_tempered")},
                             {QStringLiteral("population"), kPopulation},
                             {QStringLiteral("moves"), 3},
                             {QStringLiteral("stages"), 40}});
}

// Synthetic rows of `stages` complete stages of kPopulation records (and `partial` records of
// one more): two gains whose spread shrinks tenfold per stage around (1, -2), beta = s / (S-1)
// squared, ESS 0.5, acceptance 0.3 - 0.02 s, log evidence -s.
RunRows SyntheticRows(int stages, int partial) {
  RunRows rows;
  rows.theta.resize(2);
  rows.values.resize(widgets::kSmcValueColumnCount);
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  const int last = stages - 1;
  for (int s = 0; s <= stages; ++s) {
    const int count = s < stages ? kPopulation : partial;
    const double sd = std::pow(0.1, s);
    const double beta = std::pow(static_cast<double>(s) / last, 2.0);
    for (int p = 0; p < count; ++p) {
      rows.iteration.push_back(s * kPopulation + p);
      rows.chain.push_back(0);
      rows.theta[0].push_back(1.0 + sd * normal(rng));
      rows.theta[1].push_back(-2.0 + sd * normal(rng));
      rows.objective.push_back(-1.0);
      rows.accepted.push_back(s > 0 ? 1 : 0);
      rows.running_acceptance.push_back(0.0);
      const double values[] = {double(s), double(p), 1.0 / kPopulation, -1.0, -2.0, beta,
                               s > 0 ? 0.5 : 1.0, s > 0 ? 0.3 - 0.02 * s : 0.0, -double(s)};
      for (int c = 0; c < widgets::kSmcValueColumnCount; ++c) rows.values[c].push_back(values[c]);
    }
  }
  return rows;
}

RunInfo SmcInfo() {
  RunInfo info;
  info.run = 1;
  info.parameter_names = {"k_1", "k_2"};
  info.objective_name = "log_J_hat";
  info.has_acceptance = true;
  info.first_iteration = 0;
  info.iterations_total = 40;
  return info;
}

int LineCount(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return -1;
  return static_cast<int>(file.readAll().count('\n'));
}

}  // namespace

class SmcStageViewTest : public QObject {
  Q_OBJECT

 private slots:
  void TableReadsTheStagesInOrder() {
    const RunRows rows = SyntheticRows(4, 20);
    const widgets::SmcStageTable table = widgets::ReadSmcStages(rows.values);
    QCOMPARE(table.size(), 5);
    for (int s = 0; s < 5; ++s) {
      QCOMPARE(table.stage[s], s);
      QCOMPARE(table.first_row[s], s * kPopulation);
      QCOMPARE(table.rows[s], s < 4 ? kPopulation : 20);
      QCOMPARE(table.log_evidence[s], -double(s));
    }
    QCOMPARE(table.beta[3], 1.0);
    QCOMPARE(table.NewestComplete(kPopulation), 3);  // stage 4 has 20 of its 50 records
    // Fewer columns than the layout (another runner's rows): no table, no crash.
    QCOMPARE(widgets::ReadSmcStages(std::vector<std::vector<double>>(3)).size(), 0);
  }

  void BufferCarriesTheValueColumns() {
    bps::workbench::RunBuffer buffer;
    buffer.Reset({"k_1", "k_2"}, bps::RunObjective{}, true, 0, 2, 3 * kPopulation);
    bps::workbench::RunCursor cursor;
    RunRows read;
    for (int i = 0; i < 3 * kPopulation; ++i) {
      bps::IterationRecord record;
      record.iteration = i;
      record.theta = Eigen::Vector2d(i, -i);
      // The first record fixes the column count; a shorter later one is padded with NaN.
      record.values = i == 70 ? std::vector<double>{1.0}
                              : std::vector<double>(widgets::kSmcValueColumnCount, i + 0.5);
      buffer.Append(record);
      if (i % 40 == 0) read.Append(buffer.ReadNew(&cursor));  // the GUI's growing copy
    }
    read.Append(buffer.ReadNew(&cursor));
    const RunRows all = buffer.ReadAll();
    QCOMPARE(static_cast<int>(all.values.size()), int{widgets::kSmcValueColumnCount});
    // The copy grown read by read holds what the buffer holds (NaN where NaN: != itself).
    QCOMPARE(read.values.size(), all.values.size());
    for (std::size_t c = 0; c < all.values.size(); ++c) {
      QCOMPARE(read.values[c].size(), std::size_t{3 * kPopulation});
      for (std::size_t i = 0; i < all.values[c].size(); ++i) {
        const double a = read.values[c][i];
        const double b = all.values[c][i];
        QVERIFY(a == b || (std::isnan(a) && std::isnan(b)));
      }
    }
    QCOMPARE(all.values[widgets::kSmcBeta][149], 149.5);
    QCOMPARE(all.values[0][70], 1.0);
    QVERIFY(std::isnan(all.values[1][70]));
  }

  void PickSpreadsFirstToNewest() {
    const RunRows rows = SyntheticRows(10, 0);
    const widgets::SmcStageTable table = widgets::ReadSmcStages(rows.values);
    // Positions round(j * 9 / 4): 0, 2.25, 4.5, 6.75, 9.
    QCOMPARE(widgets::PickSmcStages(table, kPopulation, 5), (std::vector<int>{0, 2, 5, 7, 9}));
    QCOMPARE(widgets::PickSmcStages(table, kPopulation, 1), (std::vector<int>{9}));
    QCOMPARE(widgets::PickSmcStages(table, kPopulation, 20).size(), std::size_t{10});
    // An incomplete newest stage is not picked.
    const RunRows partial = SyntheticRows(3, 7);
    QCOMPARE(widgets::PickSmcStages(widgets::ReadSmcStages(partial.values), kPopulation, 5),
             (std::vector<int>{0, 1, 2}));
  }

  void RunnerNamesTheColumnsTheViewReads() {
    const bps::ExperimentModel model(SmcExample());
    const std::unique_ptr<bps::ExperimentRunner> runner = bps::ExperimentRunner::Make(model);
    const std::vector<std::string> columns = runner->value_columns();
    QCOMPARE(static_cast<int>(columns.size()), int{widgets::kSmcValueColumnCount});
    for (int c = 0; c < widgets::kSmcValueColumnCount; ++c) {
      QCOMPARE(QString::fromStdString(columns[c]),
               QString::fromUtf8(widgets::kSmcValueColumnNames[c].data(),
                                 static_cast<qsizetype>(widgets::kSmcValueColumnNames[c].size())));
    }
  }

  void StagesTabDrawsSyntheticRows() {
    ResultsView view;
    view.resize(1200, 800);
    view.show();
    view.BeginRun(SmcExample(), SmcInfo());
    QCOMPARE(view.smc_population(), kPopulation);
    QVERIFY(!view.burn_in_box()->isEnabled());
    const RunRows rows = SyntheticRows(4, 20);
    view.RefreshRows(rows);
    QVERIFY(view.ShowPage(QStringLiteral("stages")));
    QVERIFY(!view.ShowPage(QStringLiteral("acceptance")));  // the stages show it per stage
    QVERIFY(view.ShowPage(QStringLiteral("stages")));
    const widgets::SmcStagePage* page = view.stages();
    QCOMPARE(page->table().size(), 5);
    // Temperature: one point per stage seen, at (stage, beta); on the default log axis
    // stage 0's beta = 0 is left out, on the linear one it is drawn.
    QVERIFY(page->temperature()->log_scale());
    QList<QPointF> beta = page->temperature()->beta_series()->points();
    QCOMPARE(beta.size(), 4);
    QCOMPARE(beta[1], QPointF(2.0, 4.0 / 9.0));
    QCOMPARE(beta[2], QPointF(3.0, 1.0));
    page->temperature()->log_box()->setChecked(false);
    QVERIFY(!page->temperature()->log_scale());
    beta = page->temperature()->beta_series()->points();
    QCOMPARE(beta.size(), 5);
    QCOMPARE(beta[0], QPointF(0.0, 0.0));
    QCOMPARE(beta[3], QPointF(3.0, 1.0));
    page->temperature()->SetLogScale(true);
    QVERIFY(page->temperature()->log_box()->isChecked());
    // ESS and acceptance from stage 1 on; the adaptive schedule's target (default 0.5).
    const QList<QPointF> acceptance = page->rates()->acceptance_series()->points();
    QCOMPARE(acceptance.size(), 4);
    QCOMPARE(acceptance.front(), QPointF(1.0, 0.28));
    QCOMPARE(page->rates()->ess_series()->points().size(), 4);
    QCOMPARE(page->rates()->target_series()->points().front().y(), 0.5);
    // The histograms overlay the complete stages 0..3 (all four fit), each of M samples,
    // named by stage and beta, darker for later stages.
    const widgets::SmcStageHistogramPlot* histogram = page->histograms()->plot(0);
    QCOMPARE(histogram->shown_stages(), (std::vector<int>{0, 1, 2, 3}));
    for (int i = 0; i < 4; ++i) QCOMPARE(histogram->stage_samples(i), kPopulation);
    QCOMPARE(histogram->stage_series(3)->name(), QStringLiteral("stage 3, β 1"));
    QVERIFY(histogram->stage_series(0)->pen().color().value() >
            histogram->stage_series(3)->pen().color().value());
    QVERIFY(histogram->stage_series(4) == nullptr);
    // One legend for the page's histograms, a swatch and the stage's name each.
    QCOMPARE(page->legend()->text().count(QStringLiteral("&#9632;")), 4);
    QVERIFY(page->legend()->text().contains(QStringLiteral("stage&nbsp;3,&nbsp;β&nbsp;1")));
    // Density: each stage's step outline encloses area 1 (kBins bars of width w).
    for (int i = 0; i < 4; ++i) {
      const QList<QPointF> points = histogram->stage_series(i)->points();
      double area = 0.0;
      const int bins = widgets::SmcStageHistogramPlot::BinCount(kPopulation);
      QCOMPARE(points.size(), 2 * bins + 2);  // from zero, two points a bar, back to zero
      for (int b = 0; b < bins; ++b) {
        area += (points[2 * b + 2].x() - points[2 * b + 1].x()) * points[2 * b + 1].y();
      }
      QVERIFY2(std::abs(area - 1.0) < 1e-9, "a density's area is 1 up to rounding");
    }
    // The posterior stage is narrower than the prior's by its construction (sd 0.001 vs 1).
    const auto range = [&](int i) {
      const QList<QPointF> points = histogram->stage_series(i)->points();
      return points.back().x() - points.front().x();
    };
    QVERIFY(range(3) < 0.01 * range(0));

    // The Histograms tab: the newest complete stage (3) only, M samples, no burn-in share.
    QVERIFY(view.ShowPage(QStringLiteral("histograms")));
    QCOMPARE(view.smc_histogram_first_row(), 3 * kPopulation);
    QCOMPARE(view.histograms()->plot(0)->counted_samples(), kPopulation);
    QCOMPARE(view.histograms()->plot(0)->histogram_series()->name(),
             QStringLiteral("population of stage 3 (β 1)"));
    // The traces show every row, the stages before the newest shaded, the x axis says what
    // a record index is.
    QVERIFY(view.ShowPage(QStringLiteral("traces")));
    QCOMPARE(view.traces()->plot(0)->burn_in(), 3 * kPopulation);
    QCOMPARE(view.traces()->plot(0)->x_axis()->titleText(),
             QStringLiteral("record, 50 a stage"));
    // The page is exported with the others.
    bool exported = false;
    for (const auto& plot : view.plots()) exported = exported || plot.stem == "stages";
    QVERIFY(exported);

    // The rest of stage 4 arrives: it becomes the newest complete stage everywhere.
    const RunRows more = SyntheticRows(5, 0);
    view.RefreshRows(more);
    QVERIFY(view.ShowPage(QStringLiteral("stages")));
    QCOMPARE(page->histograms()->plot(1)->shown_stages(), (std::vector<int>{0, 1, 2, 3, 4}));
    QVERIFY(view.ShowPage(QStringLiteral("histograms")));
    QCOMPARE(view.smc_histogram_first_row(), 4 * kPopulation);
    QCOMPARE(view.histograms()->plot(1)->counted_samples(), kPopulation);
  }

  void PmmhRunHasNoStagesTab() {
    ResultsView view;
    RunInfo info = SmcInfo();
    view.BeginRun(Example(QJsonObject{}), info);
    QCOMPARE(view.smc_population(), 0);
    QVERIFY(!view.ShowPage(QStringLiteral("stages")));
    QVERIFY(view.burn_in_box()->isEnabled());
    for (const auto& plot : view.plots()) QVERIFY(plot.stem != "stages");
    // An SMC run, then a PMMH run in the same view: the tab goes again.
    view.BeginRun(SmcExample(), info);
    QVERIFY(view.ShowPage(QStringLiteral("stages")));
    view.BeginRun(Example(QJsonObject{}), info);
    QVERIFY(!view.ShowPage(QStringLiteral("stages")));
  }

  void RealRunEndToEnd() {
    const bps::Experiment experiment = SmcExample();
    RunController controller;
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.Start(experiment));
    // A generous bound for a shared machine: a few stages of 50 exact-target particles take
    // well under a second.
    QVERIFY(finished.wait(120000) || finished.count() > 0);
    const RunRows rows = controller.buffer().ReadAll();
    const RunInfo info = controller.buffer().info();
    QVERIFY(rows.size() > 0);
    QCOMPARE(rows.size() % kPopulation, 0);

    ResultsView view;
    view.resize(1200, 800);
    view.show();
    view.BeginRun(experiment, info);
    view.RefreshRows(rows);
    view.SetLive(false);
    QVERIFY(view.ShowPage(QStringLiteral("stages")));
    const widgets::SmcStageTable& table = view.stages()->table();
    const int stages = rows.size() / kPopulation;
    QVERIFY2(stages >= 3, "the example takes several stages from the prior");
    QCOMPARE(table.size(), stages);
    for (int s = 0; s < stages; ++s) {
      QCOMPARE(table.stage[s], s);
      QCOMPARE(table.rows[s], kPopulation);
      if (s > 0) QVERIFY(table.beta[s] > table.beta[s - 1]);
    }
    QCOMPARE(table.beta.front(), 0.0);
    QCOMPARE(table.beta.back(), 1.0);  // exactly: the schedule ends at final_beta
    // Log axis: every stage but stage 0 (beta = 0).
    QCOMPARE(view.stages()->temperature()->beta_series()->points().size(), stages - 1);
    const std::vector<int>& shown = view.stages()->histograms()->plot(0)->shown_stages();
    QCOMPARE(shown.front(), 0);
    QCOMPARE(shown.back(), stages - 1);
    QVERIFY(view.ShowPage(QStringLiteral("histograms")));
    QCOMPARE(view.histograms()->plot(0)->counted_samples(), kPopulation);
    QCOMPARE(view.histograms()->plot(1)->counted_samples(), kPopulation);

    // The diagnostics are of the newest population too: M draws, one chain.
    view.RefreshDiagnosticsNow();
    QCOMPARE(view.diagnostics().rows, kPopulation);

    // The posterior band's draws come from the newest population (M = kBandDraws here, so
    // this checks that a band is drawn, not which rows it took).
    view.time_response()->SetBandShown(true);
    view.RefreshBandNow();
    QCOMPARE(view.band().draws, kPopulation);

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    view.RefreshAllPages();
    QString error;
    QVERIFY2(bps::workbench::ExportRun(view, experiment, controller.buffer(), dir.path(), &error),
             qPrintable(error));
    const QDir out(dir.path());
    for (const char* name : {"stages.png", "stages.svg", "stages.pdf", "histograms.png"}) {
      QVERIFY2(QFileInfo(out.filePath(QString::fromLatin1(name))).size() > 0, name);
    }
    QCOMPARE(LineCount(out.filePath(QStringLiteral("stages.csv"))), stages + 1);
    QCOMPARE(LineCount(out.filePath(QStringLiteral("samples.csv"))), kPopulation + 1);
    QCOMPARE(LineCount(out.filePath(QStringLiteral("populations.csv"))), rows.size() + 1);
    QFile csv(out.filePath(QStringLiteral("stages.csv")));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().split('\n');
    // RFC 4180: CRLF line ends.
    QCOMPARE(lines[0], QByteArray("stage,beta,ess,acceptance,log_evidence,records\r"));
    QVERIFY(lines[static_cast<qsizetype>(stages)].startsWith(
        QByteArray::number(stages - 1) + ",1,"));
  }
};

QTEST_MAIN(SmcStageViewTest)
#include "smc_stage_view_test.moc"
