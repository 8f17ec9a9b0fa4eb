// TracePlot and ParameterTracePanel: what the series hold after SetData, and the live-data
// budget (50,000 samples reach the chart as at most about two points per pixel column).

#include <cmath>
#include <random>
#include <vector>

#include <QAreaSeries>
#include <QLineSeries>
#include <QValueAxis>
#include <QtTest>

#include "plots/parameter_trace_panel.h"
#include "plots/trace_plot.h"

using bps::widgets::ParameterTracePanel;
using bps::widgets::TracePlot;

namespace {

double MinY(const QList<QPointF>& points) {
  double m = points.front().y();
  for (const QPointF& p : points) m = std::min(m, p.y());
  return m;
}
double MaxY(const QList<QPointF>& points) {
  double m = points.front().y();
  for (const QPointF& p : points) m = std::max(m, p.y());
  return m;
}

}  // namespace

class TracePlotTest : public QObject {
  Q_OBJECT

 private slots:
  void FiftyThousandSamplesAreDecimatedKeepingTheExtremes() {
    TracePlot plot;
    plot.resize(600, 300);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 0.3);
    const int count = 50000;
    std::vector<double> values(count);
    for (int i = 0; i < count; ++i) values[i] = 2.0 * std::exp(-i / 5000.0) + noise(rng);
    values[31234] = 9.0;  // a spike and a dip that must stay visible
    values[777] = -7.0;
    plot.SetData(values.data(), count, 1);

    const QList<QPointF> trace = plot.trace_series()->points();
    // Two points per pixel column of the plot area (narrower than the widget) plus both ends.
    QVERIFY2(trace.size() <= 2 * plot.width() + 2, qPrintable(QString::number(trace.size())));
    QVERIFY(trace.size() >= 100);  // and not thinned into a few dots
    QCOMPARE(MinY(trace), -7.0);
    QCOMPARE(MaxY(trace), 9.0);
    QCOMPARE(trace.front().x(), 1.0);  // the first iteration given
    QCOMPARE(trace.back().x(), double(count));
    QVERIFY(plot.running_mean_series()->count() <= 2 * plot.width() + 2);
    // The y axis fits the full data, not only what was drawn.
    QVERIFY(plot.y_axis()->min() <= -7.0 && plot.y_axis()->max() >= 9.0);
  }

  void RunningMeanEndsAtTheMean() {
    TracePlot plot;
    const std::vector<double> values = {1.0, 2.0, 6.0, std::nan(""), 3.0};
    plot.SetData(values.data(), 5, 0);
    // Small input: every finite sample is drawn as given.
    QCOMPARE(plot.trace_series()->count(), 4);
    const QList<QPointF> mean = plot.running_mean_series()->points();
    QCOMPARE(mean.size(), 5);  // NaN repeats the previous mean
    QCOMPARE(mean[0].y(), 1.0);
    QCOMPARE(mean[2].y(), 3.0);  // (1 + 2 + 6) / 3
    QCOMPARE(mean[3].y(), 3.0);
    QCOMPARE(mean.back().y(), 12.0 / 4.0);  // mean of the finite samples
  }

  void RunningMeanOfALongRunEndsAtItsMean() {
    TracePlot plot;
    plot.resize(400, 300);
    std::vector<double> values(20000);
    double sum = 0.0;
    for (int i = 0; i < 20000; ++i) {
      values[i] = std::sin(0.01 * i) + 1e-4 * i;
      sum += values[i];
    }
    plot.SetData(values.data(), 20000, 0);
    const QList<QPointF> mean = plot.running_mean_series()->points();
    // Summed in the same order, so the same double up to the last rounding.
    QVERIFY(std::abs(mean.back().y() - sum / 20000) <= 1e-12 * std::abs(sum / 20000));
    QCOMPARE(mean.back().x(), 19999.0);
  }

  void BurnInIsShadedOverItsIterations() {
    TracePlot plot;
    std::vector<double> values(5000, 0.5);
    values[10] = 2.0;
    plot.SetBurnIn(1000);
    plot.SetData(values.data(), 5000, 0);
    const QList<QPointF> upper = plot.burn_in_series()->upperSeries()->points();
    const QList<QPointF> lower = plot.burn_in_series()->lowerSeries()->points();
    QCOMPARE(upper.size(), 2);
    QCOMPARE(upper[0].x(), 0.0);
    QCOMPARE(upper[1].x(), 1000.0);
    // It spans the whole visible height.
    QCOMPARE(upper[0].y(), plot.y_axis()->max());
    QCOMPARE(lower[0].y(), plot.y_axis()->min());
    // Data that starts after the burn-in has no shading.
    plot.SetData(values.data(), 5000, 2000);
    QCOMPARE(plot.burn_in_series()->upperSeries()->count(), 0);
    // A burn-in beyond the data shades all of it.
    plot.SetBurnIn(100000);
    QCOMPARE(plot.burn_in_series()->upperSeries()->points().back().x(), 6999.0);
    plot.SetBurnIn(0);
    QCOMPARE(plot.burn_in_series()->upperSeries()->count(), 0);
  }

  void PanelGivesEachPlotItsColumn() {
    ParameterTracePanel panel;
    panel.SetParameters({"k_phi", "k_phi_dot", "k_p"}, {"N/rad", "N s/rad", "N/m"});
    panel.SetColumns(2);
    panel.SetBurnIn(2);
    QCOMPARE(panel.plot_count(), 3);
    // 4 iterations x 3 parameters, row-major: value = 10 * iteration + parameter.
    std::vector<double> samples;
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 3; ++k) samples.push_back(10.0 * i + k);
    }
    panel.SetSamples(samples.data(), 4, 3, 0);
    for (int k = 0; k < 3; ++k) {
      const QList<QPointF> points = panel.plot(k)->trace_series()->points();
      QCOMPARE(points.size(), 4);
      for (int i = 0; i < 4; ++i) QCOMPARE(points[i].y(), 10.0 * i + k);
      QCOMPARE(panel.plot(k)->burn_in(), 2);
    }
    QCOMPARE(panel.plot(1)->y_axis()->titleText(), QStringLiteral("k_phi_dot [N s/rad]"));
    // New parameters replace the plots and keep the burn-in.
    panel.SetParameters({"a", "b"});
    QCOMPARE(panel.plot_count(), 2);
    QCOMPARE(panel.plot(0)->burn_in(), 2);
  }
};

QTEST_MAIN(TracePlotTest)
#include "trace_plot_test.moc"
