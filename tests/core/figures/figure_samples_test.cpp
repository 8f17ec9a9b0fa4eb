// The parts drawn from run 1's samples (core/figures/figure_samples.cpp), read back from the
// figure's CSV: trace points are the runner's thetas at their true iterations (thinned by a
// fixed stride past kMaxTracePoints), laid out one column per preset; histogram counts are
// the last quarter's samples (the point estimate's) binned over the pooled range; the scatter
// is those samples themselves.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <QtTest>

#include "core/figures/figure_test_support.h"
#include "figures/entry_labels.h"
#include "experiment/run/experiment_runner.h"
#include "figures/display_unit.h"
#include "rollout/plant.h"
#include "rollout/policy.h"

namespace bps {

using testing::CsvSeries;
using testing::FirstRun;
using testing::ReadCsvSeries;
using testing::RunFigure;

namespace {

// The last quarter of run 1's samples of parameter k: PmmhRunner::PointEstimate's rows.
std::vector<double> LastQuarter(const FigureRunRecord& record, int k) {
  const int rows = static_cast<int>(record.iterations.size());
  const int first = rows - std::max(1, (rows - 1) / 4);
  return std::vector<double>(record.theta[k].begin() + first, record.theta[k].end());
}

}  // namespace

class FigureSamplesTest : public QObject {
  Q_OBJECT

 private slots:
  void TracesAreTheRunnersThetas() {
    // Fig. 5.6, the interval group: PMMH 200 iterations, the gradient methods 2 batches.
    const auto run = RunFigure("5.6", 1, 0.004);
    const FigureData figure = run->Build();
    const int presets = static_cast<int>(run->plan().entries.size());
    QCOMPARE(presets, 4);
    QCOMPARE(figure.columns, presets);
    QCOMPARE(static_cast<int>(figure.panels.size()), 4 * presets);  // 4 gains each
    for (int e = 0; e < presets; ++e) {
      const CompareEntry& entry = run->plan().entries[e];
      const std::string label = EntryLabels(run->plan())[e];  // the legend's and title's name
      // The same run by hand: its records (chain 0) are the trace's points.
      const Experiment experiment = RunExperimentOf(entry, 1);
      const ExperimentModel model(experiment);
      std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
      runner->Initialize();
      while (!runner->done()) runner->Step();
      const std::vector<IterationRecord>& records = runner->records();
      QCOMPARE(records.size(), std::size_t(entry.iterations + (e == 0 ? 1 : 0)));
      const std::vector<std::string> names = model.policy().parameter_names();
      const std::vector<std::string> units = model.policy().parameter_units(
          model.plant().state_units(), model.plant().action_units());
      for (int k = 0; k < 4; ++k) {
        const int index = k * presets + e;  // row k (parameter), column e (preset)
        const FigurePanel& panel = figure.panels[index];
        QCOMPARE(panel.title, k == 0 ? label : std::string());
        QCOMPARE(panel.x.quantity, std::string("iteration"));
        QCOMPARE(panel.y.quantity, names[k]);
        QCOMPARE(panel.y.unit, units[k]);
        QCOMPARE(panel.y.display_unit, DisplayUnitOf(units[k], "cart_pole").unit);
        const CsvSeries csv = ReadCsvSeries(figure, index, label);
        QCOMPARE(csv.style, std::string("line"));
        QCOMPARE(csv.x.size(), records.size());
        for (std::size_t i = 0; i < records.size(); ++i) {
          QCOMPARE(csv.x[i], static_cast<double>(records[i].iteration));
          QCOMPARE(csv.y[i], records[i].theta[k]);
        }
      }
    }
  }

  void LongTracesAreThinnedByAFixedStride() {
    // 10,001 recorded iterations 1, 4, 7, ... (not 0..K, so that x must be the true
    // iteration): stride ceil(10001 / 4000) = 3 keeps rows 0, 3, 6, ..., 3,334 points.
    const FigureRun planned(*FindFigure("5.30"), FigureOptions{});
    const int rows = 10001;
    const int dimension = ParameterDim(planned.plan().entries[0].experiment);
    FigureRunRecord record;
    record.run.entry = 0;
    record.run.run = 1;
    record.theta.assign(static_cast<std::size_t>(dimension), {});
    for (int i = 0; i < rows; ++i) {
      record.iterations.push_back(1 + 3 * i);
      for (int k = 0; k < dimension; ++k) record.theta[k].push_back(std::sin(0.01 * i + k));
    }
    const FigureData figure =
        BuildFigure(planned.spec(), planned.plan(), {record}, FigureOptions{});
    QCOMPARE(static_cast<int>(figure.panels.size()), dimension);
    QCOMPARE(figure.columns, 3);  // one preset's 30 gains flow in three columns
    for (int k = 0; k < dimension; ++k) {
      const FigureSeries& series = figure.panels[k].series.at(0);
      QCOMPARE(series.x.size(), std::size_t{3334});
      QVERIFY(static_cast<int>(series.x.size()) <= kMaxTracePoints);
      for (std::size_t j = 0; j < series.x.size(); ++j) {
        QCOMPARE(series.x[j], static_cast<double>(record.iterations[3 * j]));
        QCOMPARE(series.y[j], record.theta[k][3 * j]);
      }
    }
    // At most kMaxTracePoints rows are drawn whole.
    record.iterations.resize(kMaxTracePoints);
    for (std::vector<double>& values : record.theta) values.resize(kMaxTracePoints);
    const FigureData whole = BuildFigure(planned.spec(), planned.plan(), {record}, {});
    QCOMPARE(whole.panels[0].series[0].x.size(), std::size_t(kMaxTracePoints));
  }

  void HistogramsCountTheLastQuarter() {
    // Fig. 5.16: N = 1, 10 and 100 particles, 200 iterations each, overlaid on shared bins.
    const auto run = RunFigure("5.16", 1, 0.004);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{4});
    QCOMPARE(figure.columns, 2);
    const int presets = static_cast<int>(run->plan().entries.size());
    QCOMPARE(presets, 3);
    const std::vector<std::string> names =
        ExperimentModel(run->plan().entries[0].experiment).policy().parameter_names();
    for (int k = 0; k < 4; ++k) {
      const FigurePanel& panel = figure.panels[k];
      QCOMPARE(panel.y.quantity, std::string("count"));
      QCOMPARE(panel.x.quantity, names[k]);
      // The pooled range of the three presets' last quarters.
      double low = INFINITY, high = -INFINITY;
      for (int e = 0; e < presets; ++e) {
        for (double value : LastQuarter(FirstRun(*run, e), k)) {
          low = std::min(low, value);
          high = std::max(high, value);
        }
      }
      QVERIFY(high > low);  // 200 iterations move every chain
      const double width = (high - low) / kHistogramBins;
      for (int e = 0; e < presets; ++e) {
        const FigureRunRecord& record = FirstRun(*run, e);
        const std::vector<double> samples = LastQuarter(record, k);
        QCOMPARE(samples.size(), std::size_t{50});  // rows 151..200 of 0..200
        // The point estimate is these samples' mean (one chain); summed in the same order.
        double sum = 0.0;
        for (double value : samples) sum += value;
        QCOMPARE(sum / static_cast<double>(samples.size()), record.run.point_estimate[k]);
        const FigureSeries& series = testing::SeriesNamed(panel, EntryLabels(run->plan())[e]);
        QCOMPARE(series.style, SeriesStyle::kBars);
        QCOMPARE(series.bar_width, width);
        const CsvSeries csv = ReadCsvSeries(figure, k, series.name);
        QCOMPARE(csv.x.size(), std::size_t(kHistogramBins));
        std::vector<double> counts(kHistogramBins, 0.0);
        for (double value : samples) {
          counts[std::min(kHistogramBins - 1, static_cast<int>((value - low) / width))] += 1.0;
        }
        double total = 0.0;
        for (int b = 0; b < kHistogramBins; ++b) {
          QCOMPARE(csv.x[b], low + (b + 0.5) * width);
          QCOMPARE(csv.y[b], counts[b]);
          total += csv.y[b];
        }
        QCOMPARE(total, static_cast<double>(samples.size()));
      }
    }
  }

  void HistogramsLeaveOutGradientMethods() {
    FigureSpec spec = *FindFigure("5.7");
    // The thesis' four runs of the interval group (its MCMC and three gradient methods).
    spec.presets = {"cartpole-interval-n1", "cartpole-interval-enac", "cartpole-interval-gpomdp",
                    "cartpole-interval-reinforce"};
    spec.group.clear();
    FigureOptions options;
    options.iteration_fraction = 0.002;
    FigureRun run(spec, options);
    while (!run.done()) run.Step();
    const FigureData figure = run.Build();
    for (const FigurePanel& panel : figure.panels) {
      QCOMPARE(panel.series.size(), std::size_t{1});
      QCOMPARE(panel.series[0].name, std::string("MCMC"));
    }
    QVERIFY(std::find(figure.notes.begin(), figure.notes.end(),
                      "MCMC samples only: cartpole-interval-enac, cartpole-interval-gpomdp and "
                      "cartpole-interval-reinforce are left out") != figure.notes.end());
  }

  void ScatterIsTheLastQuartersSamples() {
    // Fig. 5.33: the ballbot's adaptive MCMC, (theta_3, theta_4), 100 iterations.
    const auto run = RunFigure("5.33", 1, 0.002);
    const FigureData figure = run->Build();
    QCOMPARE(figure.panels.size(), std::size_t{1});
    const FigurePanel& panel = figure.panels[0];
    const ExperimentModel model(run->plan().entries[0].experiment);
    QCOMPARE(panel.x.quantity, model.policy().parameter_names()[2]);
    QCOMPARE(panel.y.quantity, model.policy().parameter_names()[3]);
    const FigureRunRecord& record = FirstRun(*run, 0);
    const std::vector<double> x = LastQuarter(record, 2);
    const std::vector<double> y = LastQuarter(record, 3);
    QCOMPARE(x.size(), std::size_t{25});  // rows 76..100 of 0..100
    const CsvSeries csv = ReadCsvSeries(figure, 0, EntryLabels(run->plan())[0]);
    QCOMPARE(csv.style, std::string("scatter"));
    QVERIFY(csv.x == x);
    QVERIFY(csv.y == y);
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureSamplesTest)
#include "figure_samples_test.moc"
