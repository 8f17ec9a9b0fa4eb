// HistogramPlot: counts after burn-in, exact bin contents on a uniform grid of samples, the
// mean line, and the bin spin box.

#include <cmath>
#include <numeric>
#include <vector>

#include <QAreaSeries>
#include <QLineSeries>
#include <QSpinBox>
#include <QtTest>

#include "plots/histogram_plot.h"
#include "plots/parameter_histogram_panel.h"

using bps::widgets::HistogramPlot;
using bps::widgets::ParameterHistogramPanel;

namespace {

double Sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

}  // namespace

class HistogramPlotTest : public QObject {
  Q_OBJECT

 private slots:
  void CountsOnlySamplesAfterBurnIn() {
    // Iterations 0..999 carry the values 0..999; burn-in 200 leaves 200..999.
    std::vector<double> values(1000);
    std::iota(values.begin(), values.end(), 0.0);
    HistogramPlot plot;
    plot.SetBinCount(10);
    plot.SetBurnIn(200);
    plot.SetData(values.data(), 1000, 0);
    QCOMPARE(plot.counted_samples(), 800);
    QCOMPARE(Sum(plot.bin_counts()), 800.0);
    // 800 evenly spread values in 10 equal bins over [200, 999]: each bin spans 79.9, so it
    // holds 80 of the integers (the maximum 999 goes to the last, closed bin).
    for (double count : plot.bin_counts()) QCOMPARE(count, 80.0);
    QCOMPARE(plot.bin_edges().front(), 200.0);
    QCOMPARE(plot.bin_edges().back(), 999.0);
    QCOMPARE(plot.mean(), 599.5);
    const QList<QPointF> mean_line = plot.mean_series()->points();
    QCOMPARE(mean_line.size(), 2);
    QCOMPARE(mean_line[0].x(), 599.5);
    QCOMPARE(mean_line[1].x(), 599.5);
    QCOMPARE(mean_line[1].y(), 80.0);  // up to the tallest bin
    // The outline steps over each bin at its count.
    const QList<QPointF> outline = plot.histogram_series()->upperSeries()->points();
    QCOMPARE(outline.size(), 20);
    QCOMPARE(outline[0], QPointF(200.0, 80.0));
    QCOMPARE(outline[19], QPointF(999.0, 80.0));
  }

  void BurnInCountsIterationsNotIndices() {
    // The data starts at iteration 500; burn-in 600 drops only its first 100 samples.
    std::vector<double> values(300, 1.0);
    HistogramPlot plot;
    plot.SetBurnIn(600);
    plot.SetData(values.data(), 300, 500);
    QCOMPARE(plot.counted_samples(), 200);
    QCOMPARE(Sum(plot.bin_counts()), 200.0);
    // A constant chain: all in one bin, the mean exactly the value.
    QCOMPARE(plot.mean(), 1.0);
    int filled = 0;
    for (double c : plot.bin_counts()) filled += c > 0.0 ? 1 : 0;
    QCOMPARE(filled, 1);
  }

  void SpinBoxChangesTheBins() {
    std::vector<double> values(999);
    for (int i = 0; i < 999; ++i) values[i] = std::sin(0.37 * i);
    values[5] = std::nan("");
    HistogramPlot plot;
    plot.SetData(values.data(), 999, 0);
    QCOMPARE(plot.bin_count(), HistogramPlot::kDefaultBins);
    plot.bin_spin_box()->setValue(17);
    QCOMPARE(plot.bin_count(), 17);
    QCOMPARE(plot.bin_counts().size(), std::size_t{17});
    QCOMPARE(plot.bin_edges().size(), std::size_t{18});
    QCOMPARE(Sum(plot.bin_counts()), 998.0);  // the NaN is not counted
    plot.SetBinCount(5);
    QCOMPARE(plot.bin_spin_box()->value(), 5);
    QCOMPARE(Sum(plot.bin_counts()), 998.0);
    plot.SetBinCount(100000);
    QCOMPARE(plot.bin_count(), HistogramPlot::kMaxBins);
  }

  void EmptyDataShowsNothing() {
    HistogramPlot plot;
    plot.SetData(nullptr, 0, 0);
    QCOMPARE(plot.counted_samples(), 0);
    QCOMPARE(Sum(plot.bin_counts()), 0.0);
    QVERIFY(std::isnan(plot.mean()));
    QCOMPARE(plot.mean_series()->count(), 0);
  }

  void PanelFillsEachParameter() {
    ParameterHistogramPanel panel;
    panel.SetParameters({"k_phi", "k_p"}, {"N/rad", "N/m"});
    panel.SetBurnIn(1);
    panel.SetBinCount(4);
    // Three iterations x two parameters; iteration 0 is burn-in.
    const std::vector<double> samples = {100.0, -100.0, 1.0, 10.0, 3.0, 30.0};
    panel.SetSamples(samples.data(), 3, 2, 0);
    QCOMPARE(panel.plot(0)->mean(), 2.0);
    QCOMPARE(panel.plot(1)->mean(), 20.0);
    QCOMPARE(panel.plot(1)->bin_count(), 4);
    QCOMPARE(Sum(panel.plot(1)->bin_counts()), 2.0);
  }
};

QTEST_MAIN(HistogramPlotTest)
#include "histogram_plot_test.moc"
