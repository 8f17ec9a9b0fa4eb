// AdaptationPlot: for a known list of records the acceptance series is the moving-window rate
// exactly (window max(100, n / 50)), the scale series the scales (log axis around them), the
// pre-run and target lines sit where they are set; a run without a scale column hides the
// scale; a 50,000-record run is decimated.

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <QLineSeries>
#include <QLogValueAxis>
#include <QValueAxis>
#include <QtTest>

#include "plots/adaptation_plot.h"

using bps::widgets::AdaptationPlot;
using bps::widgets::AdaptationWindow;

class AdaptationPlotTest : public QObject {
  Q_OBJECT

 private slots:
  void WindowGrowsWithTheRun() {
    QCOMPARE(AdaptationWindow(0), 100);
    QCOMPARE(AdaptationWindow(5000), 100);
    QCOMPARE(AdaptationWindow(10000), 200);
    QCOMPARE(AdaptationWindow(50000), 1000);
  }

  void SeriesHoldTheRatesAndScales() {
    // 120 proposals from iteration 1: accepted every third one for the first 60, then never;
    // the scale halves every 10 iterations from 0.5 after a 30-iteration pre-run at 1.
    const int count = 120;
    std::unique_ptr<bool[]> accepted(new bool[count]);
    std::vector<double> scale(count);
    for (int i = 0; i < count; ++i) {
      accepted[i] = i < 60 && i % 3 == 0;
      scale[i] = i < 30 ? 1.0 : 0.5 * std::pow(0.5, (i - 30) / 10);
    }
    AdaptationPlot plot;
    plot.SetPreRunEnd(30);
    plot.SetTargetAcceptance(0.234);
    plot.SetData(accepted.get(), scale.data(), count, 1);
    QCOMPARE(plot.window(), 100);
    // 120 points fit the minimum 64 columns' 128: the series holds every one.
    const QList<QPointF> rate = plot.acceptance_series()->points();
    QCOMPARE(rate.size(), count);
    QCOMPARE(rate[0], QPointF(1.0, 1.0));         // 1 of 1
    QCOMPARE(rate[1].y(), 1.0 / 2.0);             // 1 of 2
    QCOMPARE(rate[59].y(), 20.0 / 60.0);          // 20 of the first 60
    QCOMPARE(rate[99].y(), 20.0 / 100.0);         // the full window
    // Iterations 20..119 (indices 19..118): accepted indices 21, 24, ..., 57: 13 of 100.
    QCOMPARE(rate[118], QPointF(119.0, 13.0 / 100.0));
    const QList<QPointF> s = plot.scale_series()->points();
    QCOMPARE(s.size(), count);
    QCOMPARE(s[0], QPointF(1.0, 1.0));
    QCOMPARE(s[30].y(), 0.5);
    QCOMPARE(s[119], QPointF(120.0, 0.5 * std::pow(0.5, 8)));
    QVERIFY(plot.scale_series()->isVisible());
    QVERIFY(plot.scale_axis()->isVisible());
    // Whole decades around [0.5 / 256, 1]: 1e-3 .. 1 (widened by 0.1 % so both are labelled).
    QCOMPARE(plot.scale_axis()->min(), 1e-3 * 0.999);
    QCOMPARE(plot.scale_axis()->max(), 1.0 * 1.001);
    // The pre-run ends at iteration 30: a vertical line across the acceptance axis.
    QVERIFY(plot.pre_run_series()->isVisible());
    QCOMPARE(plot.pre_run_series()->points(), QList<QPointF>({{30.0, 0.0}, {30.0, 1.0}}));
    const QList<QPointF> target = plot.target_series()->points();
    QCOMPARE(target.size(), 2);
    QCOMPARE(target[0].y(), 0.234);
    QVERIFY(target[0].x() <= 1.0 && target[1].x() >= 120.0);
  }

  void PlainPmmhShowsNoScale() {
    const bool accepted[] = {true, false, false, true};
    AdaptationPlot plot;
    plot.SetPreRunEnd(0);
    plot.SetData(accepted, nullptr, 4, 1);
    QVERIFY(!plot.scale_series()->isVisible());
    QVERIFY(!plot.scale_axis()->isVisible());
    QCOMPARE(plot.scale_series()->count(), 0);
    QVERIFY(!plot.pre_run_series()->isVisible());
    QVERIFY(!plot.target_series()->isVisible());
    QCOMPARE(plot.acceptance_series()->points()[3].y(), 0.5);
  }

  void PreRunLineWaitsForTheRunToPassIt() {
    const bool accepted[] = {true, false, true};
    const double scale[] = {1.0, 1.0, 1.0};
    AdaptationPlot plot;
    plot.SetPreRunEnd(5000);
    plot.SetData(accepted, scale, 3, 1);
    QVERIFY(!plot.pre_run_series()->isVisible());
    // A constant scale still gets a decade of axis.
    QCOMPARE(plot.scale_axis()->min(), 1.0 * 0.999);
    QCOMPARE(plot.scale_axis()->max(), 10.0 * 1.001);
  }

  void BadScalesAreGaps() {
    const bool accepted[] = {true, true, true, true};
    const double scale[] = {0.2, std::numeric_limits<double>::quiet_NaN(), -1.0, 0.4};
    AdaptationPlot plot;
    plot.SetData(accepted, scale, 4, 1);
    QCOMPARE(plot.scale_series()->points(), QList<QPointF>({{1.0, 0.2}, {4.0, 0.4}}));
  }

  void LongRunsAreDecimated() {
    AdaptationPlot plot;
    plot.resize(500, 300);
    const int count = 50000;
    std::unique_ptr<bool[]> accepted(new bool[count]);
    std::vector<double> scale(count);
    for (int i = 0; i < count; ++i) {
      accepted[i] = i % 4 == 0;
      scale[i] = 0.1 + 1e-5 * i;
    }
    plot.SetData(accepted.get(), scale.data(), count, 1);
    QCOMPARE(plot.window(), 1000);
    // At most two points per pixel column and the two ends (series_decimation.h).
    const int bound = 2 * std::max(plot.DecimationColumns(), 64) + 2;
    QVERIFY(plot.acceptance_series()->count() <= bound);
    QVERIFY(plot.scale_series()->count() <= bound);
    // The windowed rate of a one-in-four pattern is a quarter, to the window's rounding.
    QCOMPARE(plot.acceptance_series()->points().back().y(), 0.25);
    QCOMPARE(plot.scale_series()->points().back().x(), double(count));
  }
};

QTEST_MAIN(AdaptationPlotTest)
#include "adaptation_plot_test.moc"
