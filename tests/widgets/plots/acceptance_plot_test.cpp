// AcceptancePlot: the cumulative and the moving-window acceptance rates, exactly.

#include <memory>
#include <vector>

#include <QLineSeries>
#include <QtTest>

#include "plots/acceptance_plot.h"

using bps::widgets::AcceptancePlot;
using bps::widgets::CumulativeAcceptance;
using bps::widgets::WindowAcceptance;

class AcceptancePlotTest : public QObject {
  Q_OBJECT

 private slots:
  void RatesAreExact() {
    const bool accepted[] = {true, true, true, true, false, false, false, false};
    const std::vector<double> cumulative = CumulativeAcceptance(accepted, 8);
    QCOMPARE(cumulative[0], 1.0);
    QCOMPARE(cumulative[5], 4.0 / 6.0);
    QCOMPARE(cumulative[7], 0.5);
    const std::vector<double> window = WindowAcceptance(accepted, 8, 4);
    QCOMPARE(window[1], 1.0);  // a shorter window at the start: 2 of 2
    QCOMPARE(window[3], 1.0);
    QCOMPARE(window[5], 2.0 / 4.0);  // iterations 2..5
    QCOMPARE(window[7], 0.0);        // the last four were all rejected
  }

  void SeriesHoldTheRates() {
    AcceptancePlot plot;
    plot.SetWindow(2);
    const bool accepted[] = {true, false, false, true, true};
    plot.SetData(accepted, 5, 1);
    const QList<QPointF> cumulative = plot.cumulative_series()->points();
    QCOMPARE(cumulative.size(), 5);
    QCOMPARE(cumulative[0], QPointF(1.0, 1.0));
    QCOMPARE(cumulative[4], QPointF(5.0, 3.0 / 5.0));
    const QList<QPointF> window = plot.window_series()->points();
    QCOMPARE(window[2].y(), 0.0);
    QCOMPARE(window[4].y(), 1.0);
  }

  void LongRunsAreDecimatedAndEndAtTheRate() {
    AcceptancePlot plot;
    plot.resize(400, 300);
    const int count = 50000;
    std::unique_ptr<bool[]> accepted(new bool[count]);
    int total = 0;
    for (int i = 0; i < count; ++i) {
      accepted[i] = (i % 4 == 0);  // a quarter accepted
      total += accepted[i] ? 1 : 0;
    }
    plot.SetData(accepted.get(), count, 1);
    QVERIFY(plot.cumulative_series()->count() <= 2 * plot.width() + 2);
    QCOMPARE(plot.cumulative_series()->points().back().y(), double(total) / count);
    // The window of 100 always holds exactly 25 accepted proposals once full.
    QCOMPARE(plot.window_series()->points().back().y(), 0.25);
  }
};

QTEST_MAIN(AcceptancePlotTest)
#include "acceptance_plot_test.moc"
