// The learning-curve parts of a figure (core/figures/figure_curves.cpp), read back from the
// figure's CSV: the convergence bands are CurveStatistics of the runs' return curves, against
// rollouts (tests/app/figure_curves_cli_test.cpp: and what `bps compare` writes to curves.csv);
// the log-return variant is -R; the normalised curves lie in [0, 1] and reach both ends.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <QtTest>

#include "compare/compare_statistics.h"
#include "compare/comparison.h"
#include "core/figures/figure_test_support.h"
#include "figures/entry_labels.h"
#include "figures/figure_parts.h"
#include "figures/figure_catalog.h"
#include "figures/figure_run.h"

namespace bps {

using testing::CsvSeries;
using testing::ReadCsvSeries;
using testing::RunFigure;

namespace {

// Entry e's return curves' statistics over the figure run's records, as the test computes it.
std::vector<CurvePoint> ExpectedStatistics(const FigureRun& run, int e) {
  std::vector<std::vector<double>> curves;
  int first_iteration = 0, rollouts = 1;
  for (const FigureRunRecord& record : run.records()) {
    if (record.run.entry != e) continue;
    curves.push_back(ReturnCurve(record.run, run.plan().entries[e].experiment.kappa));
    first_iteration = record.run.curve_first_iteration;
    rollouts = record.run.rollouts_per_iteration;
  }
  std::vector<const std::vector<double>*> pointers;
  for (const std::vector<double>& curve : curves) pointers.push_back(&curve);
  return CurveStatistics(pointers, first_iteration, rollouts);
}

bool HasNote(const FigureData& figure, const std::string& text) {
  return std::any_of(figure.notes.begin(), figure.notes.end(), [&](const std::string& note) {
    return note.find(text) != std::string::npos;
  });
}

}  // namespace

class FigureCurvesTest : public QObject {
  Q_OBJECT

 private slots:
  void ADivergingCurveIsKeptOffTheAxis() {
    // Two curves within [-800, 0] and one that falls to -1.2e7 (REINFORCE in Fig. 5.12): the
    // axis keeps the two readable and the note says where the third went.
    FigurePanel panel;
    panel.y = internal::MakeAxis("return R", "", "");
    const auto curve = [](const std::string& name, std::vector<double> y) {
      FigureSeries series;
      series.name = name;
      series.y = std::move(y);
      series.x = std::vector<double>(series.y.size(), 0.0);
      return series;
    };
    panel.series = {curve("MCMC", {-800.0, -10.0, 0.0}), curve("eNAC", {-760.0, -700.0}),
                    curve("REINFORCE", {-750.0, -2e5, -1.2e7})};
    FigureData figure;
    internal::KeepOutlierOffAxis(panel, figure);
    QVERIFY(panel.y.has_view());
    QCOMPARE(panel.y.view_low, -800.0);
    QCOMPARE(panel.y.view_high, 0.0);
    QCOMPARE(figure.notes.size(), std::size_t{1});
    QCOMPARE(figure.notes[0],
             std::string("REINFORCE leaves the axis (its return R reaches -1.2e+07)"));
    QCOMPARE(panel.series[2].y.back(), -1.2e7);  // the data stay as they are

    // Spans within a factor of ten of the others' range: no view, no note.
    panel.series[2] = curve("REINFORCE", {-750.0, -5000.0});
    panel.y.view_low = panel.y.view_high = std::nan("");
    FigureData calm;
    internal::KeepOutlierOffAxis(panel, calm);
    QVERIFY(!panel.y.has_view());
    QVERIFY(calm.notes.empty());
  }

  void ConvergenceIsMeanAndSdOverRuns() {
    // Fig. 5.8 (PMMH, eNAC, GPOMDP, REINFORCE, interval reward), 3 runs: PMMH 100 iterations,
    // the gradient methods 1 batch of 100 episodes each.
    const auto run = RunFigure("5.8", 3, 0.002);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{1});
    const FigurePanel& panel = figure.panels[0];
    QCOMPARE(panel.x.quantity, std::string("rollouts"));
    QCOMPARE(panel.y.quantity, std::string("return R"));
    QVERIFY(!panel.y.log_scale);
    QCOMPARE(panel.series.size(), run->plan().entries.size());
    for (int e = 0; e < static_cast<int>(run->plan().entries.size()); ++e) {
      const std::string name = EntryLabels(run->plan())[e];
      const CsvSeries csv = ReadCsvSeries(figure, 0, name);
      const std::vector<CurvePoint> expected = ExpectedStatistics(*run, e);
      QVERIFY(!expected.empty());
      QCOMPARE(csv.style, std::string("band"));
      QCOMPARE(csv.x.size(), expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        // %.17g gives the same doubles back: exact equality.
        QCOMPARE(csv.x[i], static_cast<double>(expected[i].rollouts));
        QCOMPARE(csv.y[i], expected[i].mean);
        QCOMPARE(csv.low[i], expected[i].mean - expected[i].sd);
        QCOMPARE(csv.high[i], expected[i].mean + expected[i].sd);
      }
    }
    // The records are a Comparison's over the same plan, run again from scratch.
    Comparison again(run->plan());
    while (!again.done()) again.Step();
    QCOMPARE(again.finished_runs().size(), run->records().size());
    for (std::size_t i = 0; i < run->records().size(); ++i) {
      QVERIFY(again.finished_runs()[i].curve == run->records()[i].run.curve);
    }
  }

  void OneRunHasNoBand() {
    const auto run = RunFigure("5.8", 1, 0.002);
    const FigureData figure = run->Build();
    for (const FigureSeries& series : figure.panels[0].series) {
      QVERIFY(series.low == series.y);
      QVERIFY(series.high == series.y);
    }
    QVERIFY(HasNote(figure, "1 run, not 5"));
  }

  void LogReturnIsMinusR() {
    // Fig. 5.34: the ballbot's adaptive MCMC, kappa = 0.01, 100 iterations, 2 runs.
    const auto run = RunFigure("5.34", 2, 0.002);
    const FigureData figure = run->Build();
    const FigurePanel& panel = figure.panels.at(0);
    QCOMPARE(panel.y.quantity, std::string("-R"));
    QVERIFY(panel.y.log_scale);
    const std::string name = EntryLabels(run->plan())[0];
    const CsvSeries csv = ReadCsvSeries(figure, 0, name);
    const std::vector<CurvePoint> expected = ExpectedStatistics(*run, 0);
    QCOMPARE(csv.y.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      QCOMPARE(csv.y[i], -expected[i].mean);
      QCOMPARE(csv.low[i], -expected[i].mean - expected[i].sd);
      QCOMPARE(csv.high[i], -expected[i].mean + expected[i].sd);
      QVERIFY(csv.low[i] <= csv.high[i]);
    }
    // ReturnCurve divides log J_hat by kappa: the curve is R, not log J_hat.
    const FigureRunRecord& first = run->records().front();
    QCOMPARE(first.run.curve_quantity, std::string("log_J_hat"));
    QCOMPARE(ReturnCurve(first.run, 0.01)[0], first.run.curve[0] / 0.01);
  }

  void AdaptivePdHasNoReturnCurve() {
    // Figs. 5.20-5.21: the pantograph group, whose adaptive PD learns no return.
    const auto run = RunFigure("5.20-5.21", 1, 0.001);
    const FigureData figure = run->Build();
    std::vector<std::string> drawn;
    for (const FigureSeries& series : figure.panels.at(0).series) drawn.push_back(series.name);
    QVERIFY(drawn == std::vector<std::string>({"MCMC", "eNAC"}));
    QVERIFY(HasNote(figure, "pantograph-5p3-adaptive-pd has no return curve"));
    QVERIFY(HasNote(figure, FindFigure("5.20")->note));
  }

  void NormalisedReturnSpansZeroToOne() {
    // Fig. 5.2: eNAC and GPOMDP with the absolute and the interval reward, 20 iterations.
    const auto run = RunFigure("5.2", 2, 0.1);
    const FigureData figure = run->Build();
    const FigurePanel& panel = figure.panels.at(0);
    QCOMPARE(panel.x.quantity, std::string("iteration"));
    QCOMPARE(panel.y.quantity, std::string("normalised return"));
    QCOMPARE(panel.series.size(), std::size_t{4});
    for (int e = 0; e < 4; ++e) {
      const CsvSeries csv = ReadCsvSeries(figure, 0, EntryLabels(run->plan())[e]);
      const std::vector<CurvePoint> expected = ExpectedStatistics(*run, e);
      QCOMPARE(csv.y.size(), expected.size());
      QCOMPARE(csv.y.size(), std::size_t{20});
      double low = expected[0].mean, high = expected[0].mean;
      for (const CurvePoint& point : expected) {
        low = std::min(low, point.mean);
        high = std::max(high, point.mean);
      }
      QVERIFY(high > low);  // the curves move within 20 batches
      for (std::size_t i = 0; i < expected.size(); ++i) {
        QCOMPARE(csv.x[i], static_cast<double>(expected[i].iteration));
        QCOMPARE(csv.y[i], (expected[i].mean - low) / (high - low));
        QVERIFY(csv.y[i] >= 0.0 && csv.y[i] <= 1.0);
      }
      QCOMPARE(*std::min_element(csv.y.begin(), csv.y.end()), 0.0);
      QCOMPARE(*std::max_element(csv.y.begin(), csv.y.end()), 1.0);
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureCurvesTest)
#include "figure_curves_test.moc"
