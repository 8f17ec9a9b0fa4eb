// TimeResponsePlot: each signal's series holds the trajectory's column against t = i * dt, with
// its unit in the name; ticking signals shows them and the y axes (states left, actions right)
// fit the visible ones; a plant's default signals are the ones ticked at first.

#include <vector>

#include <QChart>
#include <QLineSeries>
#include <QPen>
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
    // The reward starts hidden, the rest shown: the states' axis holds phi and p, the
    // action's own right axis reaches a = 200 (and the states are not flattened by it).
    QVERIFY(!plot.signal_visible(3));
    QVERIFY(plot.signal_visible(0));
    QVERIFY(plot.action_axis()->isVisible());
    QVERIFY(plot.action_axis()->max() >= 200.0);
    QVERIFY(plot.y_axis()->max() < 10.0 && plot.y_axis()->min() <= -4.0);
    QCOMPARE(plot.action_axis()->titleText(), QStringLiteral("action [N]"));
    // Only phi: the axis fits [0, 0.4] (5 % padding), far below a's values.
    plot.SetSignalVisible(1, false);
    plot.SetSignalVisible(2, false);
    QCOMPARE(plot.signal_list()->item(2)->checkState(), Qt::Unchecked);
    QVERIFY(plot.y_axis()->max() < 1.0);
    QVERIFY(plot.y_axis()->min() <= 0.0 && plot.y_axis()->max() >= 0.4);
    QVERIFY(!plot.action_axis()->isVisible());  // no action shown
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
    // 30 gains: the first four and the count, not a title wider than the window.
    std::vector<double> gains(30, 7.0);
    gains[3] = 2.5;
    gains[4] = 9.75;
    plot.SetSource(5, gains);
    QVERIFY(plot.chart()->title().contains(QStringLiteral("7, 7, 7, 2.5, … 30 values in all")));
    QVERIFY(!plot.chart()->title().contains(QStringLiteral("9.75")));
  }

  void DefaultSignalsPickTheTiltsOfTenStates() {
    // A ballbot-like run: 10 states, 3 torques; the plant reports phi_x, phi_y and the torques.
    bps::Trajectory trajectory;
    trajectory.state_dim = 10;
    trajectory.action_dim = 3;
    trajectory.dt = 0.01;
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 10; ++k) trajectory.states.push_back(0.01 * (k + 1) * i);
      trajectory.actions.insert(trajectory.actions.end(), {1.0 * i, -2.0 * i, 0.5});
      trajectory.rewards.push_back(-1.0);
    }
    const QStringList states = {"phi_x", "phi_x_dot", "phi_y", "phi_y_dot", "phi_z",
                                "phi_z_dot", "theta_x", "theta_x_dot", "theta_y", "theta_y_dot"};
    const QStringList actions = {"tau_1", "tau_2", "tau_3"};
    QStringList units(10, QStringLiteral("rad"));
    units << "N m" << "N m" << "N m";
    TimeResponsePlot plot;
    plot.SetDefaultSignals({"phi_x", "phi_y", "tau_1", "tau_2", "tau_3", "not_a_signal"});
    plot.SetTrajectory(trajectory, states, actions, units);
    QCOMPARE(plot.signal_count(), 14);
    for (int s = 0; s < plot.signal_count(); ++s) {
      const bool expected = s == 0 || s == 2 || (s >= 10 && s <= 12);
      QCOMPARE(plot.signal_visible(s), expected);
      QCOMPARE(plot.signal_list()->item(s)->checkState(),
               expected ? Qt::Checked : Qt::Unchecked);
    }
    QCOMPARE(plot.action_axis()->titleText(), QStringLiteral("action [N m]"));
    // The left axis fits phi_x and phi_y only (up to 0.03 * 3 = 0.09), not theta_y_dot's 0.3;
    // with the torques on the right, both axes are symmetric about zero (one zero line).
    QVERIFY(plot.y_axis()->max() >= 0.09 && plot.y_axis()->max() < 0.2);
    QCOMPARE(plot.y_axis()->min(), -plot.y_axis()->max());
    QVERIFY(plot.action_axis()->max() >= 6.0);  // tau_2 = -2 i reaches -6
    QCOMPARE(plot.action_axis()->min(), -plot.action_axis()->max());
    // Each shown signal has its own colour, the torques dashed.
    QVERIFY(plot.signal_series(0)->pen().color() != plot.signal_series(2)->pen().color());
    QVERIFY(plot.signal_series(0)->pen().color() != plot.signal_series(10)->pen().color());
    QCOMPARE(plot.signal_series(10)->pen().style(), Qt::DashLine);
    // Defaults naming none of the signals: every state and action, as without defaults.
    TimeResponsePlot other;
    other.SetDefaultSignals({"e_x"});
    other.SetTrajectory(trajectory, states, actions, units);
    QVERIFY(other.signal_visible(5) && other.signal_visible(12) && !other.signal_visible(13));
  }

  void MissingNamesAreNumbered() {
    TimeResponsePlot plot;
    plot.SetTrajectory(MakeTrajectory(), {}, {});
    QCOMPARE(plot.signal_names(), QStringList({"s1", "s2", "a1", "reward"}));
  }
};

QTEST_MAIN(TimeResponsePlotTest)
#include "time_response_plot_test.moc"
