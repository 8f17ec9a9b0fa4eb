// StripChart keeps exactly the last window of points and restarts on a clock that goes back;
// EStopButton shows its four states, is enabled except when disconnected, and signals on the
// press; EStopKeyFilter acts once per press of its key only.
#include <QLineEdit>
#include <QtTest>

#include "hardware/estop_button.h"
#include "hardware/estop_key_filter.h"
#include "hardware/strip_chart.h"
#include "hardware/xy_path_view.h"

using bps::widgets::EStopButton;
using bps::widgets::StripChart;

class StripChartTest : public QObject {
  Q_OBJECT

 private slots:
  void KeepsTheLastWindow() {
    StripChart chart;
    chart.SetSignals({"a", "b"}, {Qt::red, Qt::blue});
    chart.SetWindow(1.0);
    // t = i / 64 s (exact in binary), i = 0..299: the last second is i = 235..299, 65 points
    // (both ends kept).
    for (int i = 0; i < 300; ++i) chart.Append(i / 64.0, {double(i), -double(i)});
    QCOMPARE(chart.point_count(), 65);
    QCOMPARE(chart.latest(0), 299.0);
    QCOMPARE(chart.latest(1), -299.0);
    QVERIFY(std::isnan(chart.latest(2)));  // no such signal
    // A clock that goes back is a new episode: the old points go.
    chart.Append(0.0, {1.0, 2.0});
    QCOMPARE(chart.point_count(), 1);
    // A missing value is NaN, drawn as a gap (painting must not fail on it).
    chart.Append(0.5, {3.0});
    QVERIFY(std::isnan(chart.latest(1)));
    chart.resize(300, 120);
    QImage image(chart.size(), QImage::Format_ARGB32);
    chart.render(&image);
  }

  void PathViewCountsAndPaints() {
    bps::widgets::XyPathView view;
    view.SetReference({{0.0, 0.2}, {0.01, 0.21}, {0.0, 0.22}});
    view.SetWorkspace(QRectF(QPointF(-0.1, 0.1), QPointF(0.1, 0.3)));
    view.AppendActual({0.0, 0.2});
    view.AppendActual({0.005, 0.205});
    QCOMPARE(view.actual_count(), 2);
    view.resize(200, 200);
    QImage image(view.size(), QImage::Format_ARGB32);
    view.render(&image);
    view.ClearActual();
    QCOMPARE(view.actual_count(), 0);
  }

  void EStopButtonStates() {
    EStopButton button;
    QSignalSpy stops(&button, &EStopButton::emergencyStop);
    QCOMPARE(button.state(), EStopButton::State::kDisconnected);
    QVERIFY(!button.isEnabled());
    button.SetShortcutText(QKeySequence(Qt::Key_F1));
    button.SetState(EStopButton::State::kArmed);
    QVERIFY(button.isEnabled());
    QVERIFY(button.text().contains(QStringLiteral("[F1]")));
    QTest::mousePress(&button, Qt::LeftButton);
    QCOMPARE(stops.count(), 1);  // on the press
    QTest::mouseRelease(&button, Qt::LeftButton);
    QCOMPARE(stops.count(), 1);
    button.SetState(EStopButton::State::kRequested);
    QVERIFY(button.text().contains(QStringLiteral("waiting")));
    button.SetState(EStopButton::State::kLatched);
    QVERIFY(button.isEnabled());
    QVERIFY(button.text().contains(QStringLiteral("latched")));
  }

  void KeyFilterActsOncePerPressOfItsKey() {
    int actions = 0;
    bps::widgets::EStopKeyFilter filter([&actions] { ++actions; });
    QLineEdit edit;
    edit.show();
    edit.setFocus();
    QTest::keyClick(&edit, Qt::Key_F1);
    QCOMPARE(actions, 1);
    QCOMPARE(filter.presses(), 1);
    QTest::keyClick(&edit, Qt::Key_F3);
    QTest::keyClick(&edit, Qt::Key_X);
    QCOMPARE(actions, 1);
    QCOMPARE(edit.text(), QStringLiteral("x"));
    {
      // Another key when configured so.
      int other = 0;
      bps::widgets::EStopKeyFilter pause([&other] { ++other; }, QKeySequence(Qt::Key_Pause));
      QTest::keyClick(&edit, Qt::Key_Pause);
      QCOMPARE(other, 1);
    }
    QTest::keyClick(&edit, Qt::Key_F1);
    QCOMPARE(actions, 2);
  }
};

QTEST_MAIN(StripChartTest)
#include "strip_chart_test.moc"
