// Min/max decimation (STYLE.md, "Live data"): what reaches a series must draw the same pixels as
// the full data, so the extremes of every column survive, in time order, and NaN never does.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <QtTest>

#include "plots/series_decimation.h"

using bps::widgets::DecimateMinMax;
using bps::widgets::FiniteMinMax;

class SeriesDecimationTest : public QObject {
  Q_OBJECT

 private slots:
  void SmallInputIsUnchanged() {
    const std::vector<double> y = {3.0, -1.0, 2.5, 7.0, 0.0};
    const std::vector<QPointF> out = DecimateMinMax(y.data(), 5, 10.0, 3);  // 5 <= 2 * 3
    QCOMPARE(out.size(), std::size_t{5});
    for (int i = 0; i < 5; ++i) {
      QCOMPARE(out[i].x(), 10.0 + i);
      QCOMPARE(out[i].y(), y[i]);
    }
  }

  void EmptyInputGivesNothing() { QVERIFY(DecimateMinMax(nullptr, 0, 0.0, 100).empty()); }

  void KeepsEveryColumnsExtremesInOrder() {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise;
    const int count = 10000;
    const int columns = 100;
    std::vector<double> y(count);
    for (int i = 0; i < count; ++i) y[i] = std::sin(i * 1e-3) + noise(rng);
    const std::vector<QPointF> out = DecimateMinMax(y.data(), count, 0.0, columns);
    QVERIFY(out.size() <= std::size_t{2 * columns + 2});
    QVERIFY(out.size() >= std::size_t{columns});  // every column has data here
    // Strictly increasing x: the order of the samples is kept and nothing is duplicated.
    for (std::size_t k = 1; k < out.size(); ++k) QVERIFY(out[k].x() > out[k - 1].x());
    // Each column's min and max (column c holds x in [c * 100, (c + 1) * 100)) are in the output
    // at their own iteration, exactly.
    for (int c = 0; c < columns; ++c) {
      const auto begin = y.begin() + c * (count / columns);
      const auto end = begin + count / columns;
      const int min_at = static_cast<int>(std::min_element(begin, end) - y.begin());
      const int max_at = static_cast<int>(std::max_element(begin, end) - y.begin());
      for (int at : {min_at, max_at}) {
        const bool found = std::any_of(out.begin(), out.end(), [&](const QPointF& p) {
          return p.x() == at && p.y() == y[at];
        });
        QVERIFY2(found, qPrintable(QStringLiteral("column %1 lost iteration %2").arg(c).arg(at)));
      }
    }
    // The ends stay, so the line spans the whole run.
    QCOMPARE(out.front().x(), 0.0);
    QCOMPARE(out.back().x(), double(count - 1));
    QCOMPARE(out.back().y(), y.back());
  }

  void SkipsNonFiniteValues() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> y(5000, 1.0);
    for (int i = 0; i < 5000; i += 7) y[i] = nan;
    y[100] = inf;
    y[4999] = nan;
    y[2500] = -3.0;
    const std::vector<QPointF> out = DecimateMinMax(y.data(), 5000, 0.0, 50);
    for (const QPointF& p : out) QVERIFY(std::isfinite(p.y()));
    QVERIFY(std::any_of(out.begin(), out.end(), [](const QPointF& p) { return p.y() == -3.0; }));
    QCOMPARE(out.back().x(), 4997.0);  // the last finite sample (4998 = 7 * 714 and 4999 are NaN)
    // Small input: the finite points only.
    const std::vector<double> small = {1.0, nan, 2.0, inf};
    QCOMPARE(DecimateMinMax(small.data(), 4, 0.0, 10).size(), std::size_t{2});
    // All NaN: nothing to draw, and no crash.
    const std::vector<double> none(1000, nan);
    QVERIFY(DecimateMinMax(none.data(), 1000, 0.0, 10).empty());
  }

  void UsesGivenXValues() {
    // Uneven x (time stamps): bins are equal in x, not in index.
    std::vector<double> x(3000);
    std::vector<double> y(3000);
    for (int i = 0; i < 3000; ++i) {
      x[i] = i < 2000 ? i * 1e-3 : 2.0 + (i - 2000) * 1e-2;  // denser first part
      y[i] = (i == 2500) ? 100.0 : std::cos(x[i]);
    }
    const std::vector<QPointF> out = DecimateMinMax(x.data(), y.data(), 3000, 20);
    QVERIFY(out.size() <= std::size_t{42});
    QVERIFY(std::any_of(out.begin(), out.end(),
                        [&](const QPointF& p) { return p.x() == x[2500] && p.y() == 100.0; }));
    for (std::size_t k = 1; k < out.size(); ++k) QVERIFY(out[k].x() > out[k - 1].x());
  }

  void FiniteMinMaxIgnoresNaN() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> y = {nan, 4.0, -2.0, nan, 9.5};
    double low = 0.0;
    double high = 0.0;
    QVERIFY(FiniteMinMax(y.data(), 5, &low, &high));
    QCOMPARE(low, -2.0);
    QCOMPARE(high, 9.5);
    const std::vector<double> none = {nan, nan};
    low = 123.0;
    QVERIFY(!FiniteMinMax(none.data(), 2, &low, &high));
    QCOMPARE(low, 123.0);  // untouched
  }
};

QTEST_GUILESS_MAIN(SeriesDecimationTest)
#include "series_decimation_test.moc"
