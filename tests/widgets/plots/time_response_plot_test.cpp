// TimeResponsePlot: each signal's series holds the trajectory's column against t = i * dt, with
// its unit in the name; ticking signals shows them and the y axis fits the visible ones.

#include <vector>

#include <QChart>
#include <QLineSeries>
#include <QListWidget>
#include <QValueAxis>
#include <QtTest>

#include "plots/time_response_plot.h"

using bps::widgets::TimeResponsePlot;

namespace {

// Five steps of a cart-pole-like run: phi = 0.1 i, p = -i, a = 50 i, reward -1 per step.
bps::Trajectory MakeTrajectory() {
  bps::Trajectory trajectory;
  trajectory.state_dim = 2;
  trajectory.action_dim = 1;
  trajectory.dt = 0.02;
  for (int i = 0; i < 5; ++i) {
    trajectory.states.push_back(0.1 * i);
    trajectory.states.push_back(-1.0 * i);
    trajectory.actions.push_back(50.0 * i);
    trajectory.rewards.push_back(-1.0);
  }
  return trajectory;
}

}  // namespace

class TimeResponsePlotTest : public QObject {
  Q_OBJECT

 private slots:
  void SeriesHoldTheColumns() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {"phi", "p"}, {"a"});
    QCOMPARE(plot.signal_count(), 4);
    QCOMPARE(plot.signal_names(), QStringList({"phi", "p", "a", "reward"}));
    QCOMPARE(plot.signal_series(0)->name(), QStringLiteral("phi [rad]"));
    QCOMPARE(plot.signal_series(2)->name(), QStringLiteral("a [N]"));
    const QList<QPointF> phi = plot.signal_series(0)->points();
    QCOMPARE(phi.size(), 5);
    QCOMPARE(phi[3].x(), 3 * 0.02);
    QCOMPARE(phi[3].y(), 0.1 * 3);
    QCOMPARE(plot.signal_series(1)->points()[4].y(), -4.0);
    QCOMPARE(plot.signal_series(2)->points()[2].y(), 100.0);
    QCOMPARE(plot.signal_series(3)->points()[0].y(), -1.0);
    QVERIFY(plot.x_axis()->min() == 0.0 && plot.x_axis()->max() >= 4 * 0.02);
    QCOMPARE(plot.signal_list()->count(), 4);
  }

  void ChoosingSignalsRefitsTheAxis() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {"phi", "p"}, {"a"});
    // The reward starts hidden, the rest shown: the axis reaches a = 200.
    QVERIFY(!plot.signal_visible(3));
    QVERIFY(plot.signal_visible(0));
    QVERIFY(plot.y_axis()->max() >= 200.0);
    // Only phi: the axis fits [0, 0.4] (5 % padding), far below a's values.
    plot.SetSignalVisible(1, false);
    plot.SetSignalVisible(2, false);
    QCOMPARE(plot.signal_list()->item(2)->checkState(), Qt::Unchecked);
    QVERIFY(plot.y_axis()->max() < 1.0);
    QVERIFY(plot.y_axis()->min() <= 0.0 && plot.y_axis()->max() >= 0.4);
    // Ticking in the list is the same as the setter.
    plot.signal_list()->item(3)->setCheckState(Qt::Checked);
    QVERIFY(plot.signal_visible(3));
    QVERIFY(plot.y_axis()->min() <= -1.0);
    // A new run with the same signals keeps the choice.
    plot.SetTrajectory(MakeTrajectory(), {"phi", "p"}, {"a"});
    QVERIFY(!plot.signal_visible(2));
    QVERIFY(plot.signal_visible(3));
  }

  void TitleNamesThePolicy() {
    TimeResponsePlot plot;
    plot.SetSource(1200, {1.5, -0.25});
    QVERIFY(plot.chart()->title().contains(QStringLiteral("1200")));
    QVERIFY(plot.chart()->title().contains(QStringLiteral("1.5, -0.25")));
  }

  void MissingNamesAreNumbered() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {}, {});
    QCOMPARE(plot.signal_names(), QStringList({"s1", "s2", "a1", "reward"}));
  }
};

QTEST_MAIN(TimeResponsePlotTest)
#include "time_response_plot_test.moc"
