// The per-chain plots of issue 12: a trace of two chains draws one series per chain in the
// chains' colours with a "chain 1", "chain 2" legend and no running mean; a histogram pools
// the chains (each cut at its own burn-in) or counts them per chain over the same bins; the
// autocorrelation plot draws one line per chain; the diagnostics table marks R-hat and bulk ESS
// by the thresholds, counts them in its summary line and writes them as CSV; the time
// response draws a posterior band per signal shown, under the "posterior band" box.

#include <cmath>
#include <limits>
#include <vector>

#include <QAreaSeries>
#include <QChart>
#include <QCheckBox>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QTableWidget>
#include <QValueAxis>
#include <QtTest>

#include "export/csv_table.h"
#include "plots/autocorrelation_plot.h"
#include "plots/chart_plot.h"
#include "plots/chain_colors.h"
#include "plots/diagnostics_table.h"
#include "plots/histogram_plot.h"
#include "plots/time_response_plot.h"
#include "plots/trace_plot.h"

using bps::widgets::ChainColor;

namespace {

bool LegendShows(QChart* chart, QAbstractSeries* series) {
  const QList<QLegendMarker*> markers = chart->legend()->markers(series);
  return !markers.isEmpty() && markers.front()->isVisible();
}

}  // namespace

class ChainPlotsTest : public QObject {
  Q_OBJECT

 private slots:
  void TraceDrawsOneSeriesPerChain() {
    bps::widgets::TracePlot plot;
    plot.resize(800, 400);
    // 50 draws each (fewer than the columns: every point is kept as it is).
    std::vector<std::vector<double>> chains(2);
    for (int i = 0; i < 50; ++i) {
      chains[0].push_back(i);
      chains[1].push_back(-i);
    }
    plot.SetChains(chains, 0);
    QCOMPARE(plot.chain_count(), 2);
    QCOMPARE(plot.chain_series(0)->count(), 50);
    QCOMPARE(plot.chain_series(1)->count(), 50);
    QCOMPARE(plot.chain_series(1)->points().back(), QPointF(49.0, -49.0));
    QCOMPARE(plot.chain_series(0)->name(), QStringLiteral("chain 1"));
    QCOMPARE(plot.chain_series(1)->name(), QStringLiteral("2"));  // short: four fit a small plot
    QCOMPARE(plot.chain_series(0)->pen().color(), ChainColor(0));
    QCOMPARE(plot.chain_series(1)->pen().color(), ChainColor(1));
    QVERIFY(ChainColor(0) != ChainColor(1));
    QVERIFY(!plot.running_mean_series()->isVisible());
    QVERIFY(!LegendShows(plot.chart(), plot.running_mean_series()));
    QVERIFY(plot.y_axis()->min() <= -49.0 && plot.y_axis()->max() >= 49.0);

    // Back to one chain: one series named "samples" and the running mean again.
    plot.SetData(chains[0].data(), 50, 0);
    QCOMPARE(plot.chain_count(), 1);
    QCOMPARE(plot.chain_series(1), nullptr);
    QCOMPARE(plot.trace_series()->name(), QStringLiteral("samples"));
    QVERIFY(plot.running_mean_series()->isVisible());
    QCOMPARE(plot.running_mean_series()->points().back().y(), 24.5);
  }

  void HistogramPoolsOrSplitsTheChains() {
    bps::widgets::HistogramPlot plot;
    // Chain 1 starts at iteration 0 with values 0..9, chain 2 at 0 with 10..19; burn-in at
    // iteration 5 keeps the last five of each: 5..9 and 15..19.
    std::vector<std::vector<double>> chains(2);
    for (int i = 0; i < 10; ++i) {
      chains[0].push_back(i);
      chains[1].push_back(10 + i);
    }
    plot.SetChains(chains, {0, 0});
    plot.SetBurnIn(5);
    plot.SetBinCount(2);
    QCOMPARE(plot.chain_count(), 2);
    QCOMPARE(plot.counted_samples(), 10);
    QCOMPARE(plot.mean(), 12.0);  // (35 + 85) / 10
    // Bins over [5, 19]: [5, 12) and [12, 19].
    QCOMPARE(plot.bin_counts(), std::vector<double>({5.0, 5.0}));
    QCOMPARE(plot.chain_bin_counts(0), std::vector<double>({5.0, 0.0}));
    QCOMPARE(plot.chain_bin_counts(1), std::vector<double>({0.0, 5.0}));
    QVERIFY(plot.histogram_series()->isVisible());
    QCOMPARE(plot.chain_series(0), nullptr);  // pooled: no per-chain lines

    plot.SetPerChain(true);
    QVERIFY(!plot.histogram_series()->isVisible());
    QVERIFY(plot.chain_series(1) != nullptr);
    QCOMPARE(plot.chain_series(1)->pen().color(), ChainColor(1));
    // The step line of chain 2: 0 at the left edge, 0 over bin 1, 5 over bin 2, 0 at the right.
    const QList<QPointF> steps = plot.chain_series(1)->points();
    QCOMPARE(steps.size(), 6);
    QCOMPARE(steps[1].y(), 0.0);
    QCOMPARE(steps[3].y(), 5.0);
    QCOMPARE(steps[4].y(), 5.0);
    plot.SetPerChain(false);
    QCOMPARE(plot.chain_series(0), nullptr);
    QVERIFY(plot.histogram_series()->isVisible());
  }

  void AutocorrelationDrawsEachChain() {
    bps::widgets::AutocorrelationPlot plot;
    plot.SetData({{1.0, 0.5, 0.25}, {1.0, -0.1, std::numeric_limits<double>::quiet_NaN()}});
    QCOMPARE(plot.chain_count(), 2);
    QCOMPARE(plot.chain_series(0)->points(),
             QList<QPointF>({{0.0, 1.0}, {1.0, 0.5}, {2.0, 0.25}}));
    QCOMPARE(plot.chain_series(1)->count(), 2);  // the NaN is left out
    QCOMPARE(plot.chain_series(1)->pen().color(), ChainColor(1));
    QVERIFY(plot.chart()->legend()->isVisible());
    plot.SetData({{1.0, 0.3}});
    QCOMPARE(plot.chain_count(), 1);
    QVERIFY(!plot.chart()->legend()->isVisible());  // one chain needs no legend
  }

  void DiagnosticsTableMarksTheWarnings() {
    bps::widgets::DiagnosticsTable table;
    table.SetThresholds(1.01, 100.0);
    bps::ParameterDiagnostics good{1.002, 900.0, 700.0, 0.5, 0.01, 0.3};
    bps::ParameterDiagnostics bad_rhat{1.2, 450.0, 300.0, 0.1, 0.02, 0.2};
    bps::ParameterDiagnostics bad_both{1.05, 50.0, 40.0, -2.0, 0.3, 1.0};
    // Two chains: bulk ESS below 200 warns.
    table.SetDiagnostics({"a", "b", "c"}, {good, bad_rhat, bad_both}, 2, 1000);
    QCOMPARE(table.rhat_warnings(), 2);
    QCOMPARE(table.ess_warnings(), 1);
    QCOMPARE(table.table()->rowCount(), 3);
    QCOMPARE(table.table()->item(1, bps::widgets::DiagnosticsTable::kRhat)->text(),
             QStringLiteral("1.200"));
    const QColor plain = table.table()->item(0, 0)->background().color();
    const QBrush red = table.table()->item(1, bps::widgets::DiagnosticsTable::kRhat)->background();
    QVERIFY(red.style() != Qt::NoBrush && red.color() != plain);
    QCOMPARE(table.table()->item(0, bps::widgets::DiagnosticsTable::kRhat)->background().style(),
             Qt::NoBrush);
    QCOMPARE(table.table()->item(1, bps::widgets::DiagnosticsTable::kEssBulk)->background().style(),
             Qt::NoBrush);
    QVERIFY(table.table()->item(2, bps::widgets::DiagnosticsTable::kEssBulk)->background().style() !=
            Qt::NoBrush);
    QVERIFY(table.summary()->text().contains(QStringLiteral("2 parameters with R-hat > 1.01")));
    QVERIFY(table.summary()->text().contains(QStringLiteral("1 parameter with bulk ESS < 200")));

    bool ok = false;
    const std::vector<QStringList> csv = bps::widgets::ParseCsv(table.ToCsv().toUtf8(), &ok);
    QVERIFY(ok);
    QCOMPARE(csv.size(), std::size_t{4});
    QCOMPARE(csv[0], QStringList({"parameter", "rhat", "ess_bulk", "ess_tail", "mcse_mean", "mean",
                                  "sd", "rhat_warning", "ess_warning"}));
    QCOMPARE(csv[2][0], QStringLiteral("b"));
    QCOMPARE(csv[2][1].toDouble(), 1.2);
    QCOMPARE(csv[3][7], QStringLiteral("1"));
    QCOMPARE(csv[3][8], QStringLiteral("1"));
    QCOMPARE(csv[1][7], QStringLiteral("0"));

    // One chain of good figures: no warnings, said so.
    table.SetDiagnostics({"a"}, {good}, 1, 1000);
    QCOMPARE(table.rhat_warnings(), 0);
    QVERIFY(table.summary()->text().contains(QStringLiteral("no warnings")));
  }

  void TimeResponseDrawsTheBand() {
    bps::widgets::TimeResponsePlot plot;
    plot.resize(900, 500);
    bps::Trajectory trajectory;
    trajectory.state_dim = 1;
    trajectory.action_dim = 1;
    trajectory.dt = 0.1;
    for (int i = 0; i < 3; ++i) {
      trajectory.states.push_back(i);
      trajectory.actions.push_back(-i);
      trajectory.rewards.push_back(0.0);
    }
    plot.SetTrajectory(trajectory, {"x"}, {"u"});
    QVERIFY(!plot.band_box()->isEnabled());
    // 3 steps x 3 signals (x, u, reward): the band of x is [i - 1, i + 5].
    std::vector<double> median(9), low(9), high(9);
    for (int i = 0; i < 3; ++i) {
      for (int s = 0; s < 3; ++s) {
        median[i * 3 + s] = i;
        low[i * 3 + s] = i - 1;
        high[i * 3 + s] = i + 5;
      }
    }
    plot.SetBand(3, 3, 0.1, median, low, high, 50);
    QVERIFY(plot.has_band());
    QVERIFY(plot.band_box()->isEnabled());
    QVERIFY(plot.band_box()->text().contains(QStringLiteral("50")));
    // An exported figure has no tooltip: a line under the charts says what the band is.
    QVERIFY(!plot.band_note()->isHidden());
    QVERIFY(plot.band_note()->text().contains(QStringLiteral("90% band of 50")));
    QCOMPARE(plot.band_area(0)->upperSeries()->points().back(), QPointF(0.2, 7.0));
    QCOMPARE(plot.band_area(0)->lowerSeries()->points().front(), QPointF(0.0, -1.0));
    QCOMPARE(plot.band_median(0)->points().back(), QPointF(0.2, 2.0));
    QVERIFY(plot.band_area(0)->isVisible());
    QVERIFY(!plot.band_area(2)->isVisible());  // the reward is hidden, and its band with it
    // The band is drawn in its signal's chart and fits in its axis.
    const bps::widgets::ChartPlot* x_chart = plot.group_chart(plot.signal_group(0));
    QVERIFY(x_chart->chart()->series().contains(plot.band_area(0)));
    QVERIFY(x_chart->y_axis()->max() >= 7.0);
    QVERIFY(!LegendShows(x_chart->chart(), plot.band_area(0)));
    // A band longer than the point estimate's run (which failed at step 3) widens the time axis.
    std::vector<double> long_median(5 * 3, 0.0);
    plot.SetBand(5, 3, 0.1, long_median, long_median, long_median, 50);
    QVERIFY(x_chart->x_axis()->max() >= 0.4);
    plot.SetBand(3, 3, 0.1, median, low, high, 50);
    plot.SetBandShown(false);
    QVERIFY(!plot.band_area(0)->isVisible());
    QVERIFY(!plot.band_median(0)->isVisible());
    QVERIFY(plot.band_note()->isHidden());
    plot.SetBandShown(true);
    plot.SetSignalVisible(0, false);
    QVERIFY(!plot.band_area(0)->isVisible());
    // A band of another plant's signals is dropped.
    plot.SetBand(3, 5, 0.1, median, low, high, 50);
    QVERIFY(!plot.has_band());
    QCOMPARE(plot.band_area(0), nullptr);
  }
};

QTEST_MAIN(ChainPlotsTest)
#include "chain_plots_test.moc"
