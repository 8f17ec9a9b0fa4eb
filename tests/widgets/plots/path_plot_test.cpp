// PathPlot: paths are shown in millimetres and a millimetre is as long on the x axis as on the
// y axis, whatever the widget's shape.

#include <cmath>
#include <vector>

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>
#include <QtTest>

#include "plots/path_plot.h"

using bps::widgets::PathPlot;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The SPEC.md 3.2 reference: a 20 mm circle around (0, 225.14 mm), in metres.
std::vector<double> Circle(int points, double radius_m) {
  std::vector<double> xy;
  for (int i = 0; i < points; ++i) {
    const double angle = 2.0 * kPi * i / points;
    xy.push_back(radius_m * std::cos(angle));
    xy.push_back(0.22514 + radius_m * std::sin(angle));
  }
  return xy;
}

void CheckEqualAspect(const PathPlot& plot) {
  const QRectF area = plot.chart()->plotArea();
  QVERIFY(area.width() > 10.0 && area.height() > 10.0);
  const double x_per_pixel = (plot.x_axis()->max() - plot.x_axis()->min()) / area.width();
  const double y_per_pixel = (plot.y_axis()->max() - plot.y_axis()->min()) / area.height();
  // Equal up to the plot area's rounding to whole pixels (under 1 % at these sizes).
  QVERIFY2(std::abs(x_per_pixel / y_per_pixel - 1.0) < 1e-2,
           qPrintable(QStringLiteral("%1 vs %2 mm/px").arg(x_per_pixel).arg(y_per_pixel)));
}

}  // namespace

class PathPlotTest : public QObject {
  Q_OBJECT

 private slots:
  void PathsAreInMillimetres() {
    PathPlot plot;
    const std::vector<double> reference = Circle(500, 0.020);
    const std::vector<double> actual = Circle(400, 0.021);
    plot.SetPaths(reference.data(), 500, actual.data(), 400);
    QCOMPARE(plot.reference_series()->count(), 500);
    QCOMPARE(plot.actual_series()->count(), 400);
    const QPointF first = plot.reference_series()->points().front();
    QCOMPARE(first.x(), 20.0);
    QCOMPARE(first.y(), 225.14);
    // The whole circle is inside the axes.
    QVERIFY(plot.x_axis()->min() <= -21.0 && plot.x_axis()->max() >= 21.0);
    QVERIFY(plot.y_axis()->min() <= 204.14 && plot.y_axis()->max() >= 246.14);
  }

  void AspectRatioIsEqualInWideAndTallWidgets() {
    PathPlot plot;
    const std::vector<double> reference = Circle(200, 0.020);
    plot.SetPaths(reference.data(), 200, nullptr, 0);
    plot.resize(900, 400);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QTRY_VERIFY(plot.chart()->plotArea().width() > 500.0);
    CheckEqualAspect(plot);
    plot.resize(350, 700);
    QTRY_VERIFY(plot.chart()->plotArea().height() > 400.0);
    QTest::qWait(50);  // let the resize's layout settle
    CheckEqualAspect(plot);
  }

  void LongPathsAreThinnedKeepingTheEnd() {
    PathPlot plot;
    const int count = 3 * PathPlot::kMaxPoints + 1;
    std::vector<double> xy(2 * static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
      xy[2 * i] = 1e-3 * i;
      xy[2 * i + 1] = 0.0;
    }
    plot.SetPaths(nullptr, 0, xy.data(), count);
    QVERIFY(plot.actual_series()->count() <= PathPlot::kMaxPoints + 1);
    QCOMPARE(plot.actual_series()->points().back().x(), double(count - 1));
  }
};

QTEST_MAIN(PathPlotTest)
#include "path_plot_test.moc"
