// ReturnCurvePlot: single-run and compare modes; the band is mean +- one sample sd, exactly.

#include <cmath>
#include <vector>

#include <QAreaSeries>
#include <QLineSeries>
#include <QValueAxis>
#include <QtTest>

#include "plots/return_curve_plot.h"

using bps::widgets::ComputeCurveBand;
using bps::widgets::CurveRuns;
using bps::widgets::ReturnCurvePlot;

class ReturnCurvePlotTest : public QObject {
  Q_OBJECT

 private slots:
  void BandIsMeanAndSampleSd() {
    // Runs {1,2,3} and {3,4,5} (truncated from a longer run): mean {2,3,4}; sd with n - 1 = 1
    // is sqrt(((1-2)^2 + (3-2)^2) / 1) = sqrt(2).
    const auto band = ComputeCurveBand({{1.0, 2.0, 3.0}, {3.0, 4.0, 5.0, 99.0}});
    QCOMPARE(band.mean.size(), std::size_t{3});
    QCOMPARE(band.mean[0], 2.0);
    QCOMPARE(band.mean[2], 4.0);
    QCOMPARE(band.sd[1], std::sqrt(2.0));
    // One run: no spread. A NaN is left out of its iteration.
    const auto single = ComputeCurveBand({{5.0, 6.0}});
    QCOMPARE(single.sd[0], 0.0);
    const auto with_nan = ComputeCurveBand({{1.0}, {std::nan("")}, {3.0}});
    QCOMPARE(with_nan.mean[0], 2.0);
    QVERIFY(ComputeCurveBand({}).mean.empty());
  }

  void SingleRunHoldsItsValues() {
    ReturnCurvePlot plot;
    plot.SetAxisTitles("iteration", "log J_hat");
    const std::vector<double> values = {-50.0, -40.0, -42.0, -10.0};
    plot.SetSingleRun(values.data(), 4, 1);
    const QList<QPointF> points = plot.single_run_series()->points();
    QCOMPARE(points.size(), 4);
    QCOMPARE(points[0], QPointF(1.0, -50.0));
    QCOMPARE(points[3], QPointF(4.0, -10.0));
    QCOMPARE(plot.curve_count(), 0);
    QCOMPARE(plot.y_axis()->titleText(), QStringLiteral("log J_hat"));
  }

  void CompareModeDrawsMeanAndBandPerCurve() {
    ReturnCurvePlot plot;
    std::vector<CurveRuns> curves(2);
    curves[0].name = "PMMH";
    curves[0].runs = {{1.0, 2.0, 3.0}, {3.0, 4.0, 5.0}};
    curves[1].name = "REINFORCE";
    curves[1].runs = {{10.0, 10.0}};
    curves[1].first_iteration = 5;
    plot.SetComparison(curves);
    QCOMPARE(plot.curve_count(), 2);
    QVERIFY(!plot.single_run_series()->isVisible());
    const QList<QPointF> mean = plot.mean_series(0)->points();
    QCOMPARE(mean.size(), 3);
    QCOMPARE(mean[1], QPointF(1.0, 3.0));
    const QList<QPointF> upper = plot.band_series(0)->upperSeries()->points();
    const QList<QPointF> lower = plot.band_series(0)->lowerSeries()->points();
    QCOMPARE(upper[1].y(), 3.0 + std::sqrt(2.0));
    QCOMPARE(lower[1].y(), 3.0 - std::sqrt(2.0));
    QCOMPARE(plot.mean_series(1)->name(), QStringLiteral("REINFORCE"));
    QCOMPARE(plot.mean_series(1)->points().front().x(), 5.0);
    // The y axis holds both bands.
    QVERIFY(plot.y_axis()->min() <= 2.0 - std::sqrt(2.0));  // lowest mean - sd
    QVERIFY(plot.y_axis()->max() >= 10.0);
    // Compare again with one curve: the old series are gone; single-run mode clears compare mode.
    curves.pop_back();
    plot.SetComparison(curves);
    QCOMPARE(plot.curve_count(), 1);
    const std::vector<double> run = {1.0, 2.0};
    plot.SetSingleRun(run.data(), 2, 0);
    QCOMPARE(plot.curve_count(), 0);
    QCOMPARE(plot.single_run_series()->count(), 2);
  }

  void LongCurvesAreDecimated() {
    ReturnCurvePlot plot;
    plot.resize(500, 300);
    std::vector<double> values(50000);
    for (int i = 0; i < 50000; ++i) values[i] = -100.0 * std::exp(-i / 1e4) + std::sin(i);
    plot.SetSingleRun(values.data(), 50000, 0);
    QVERIFY(plot.single_run_series()->count() <= 2 * plot.width() + 2);
  }
};

QTEST_MAIN(ReturnCurvePlotTest)
#include "return_curve_plot_test.moc"
