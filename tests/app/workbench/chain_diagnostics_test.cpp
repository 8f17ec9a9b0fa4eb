// The workbench's view of several chains and of convergence (issue 12, point 4), on known rows:
// the run buffer keeps each record's chain; the split by chain, the burn-in per chain; the
// traces of a two-chain run draw one series per chain; the diagnostics (on the GUI thread and
// on the refresh's thread) are DiagnoseParameter's of the same post-burn-in draws, with a
// non-mixing parameter marked; the posterior band's quantiles for known trajectories and
// its draws' spacing; Export Everything writes diagnostics.csv, autocorrelation.csv and
// time_response_band.csv that parse, and the pages as images. Prints the time of the
// diagnostics of 50,000 x 30 (not asserted: a shared machine).

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "chain_rows.h"
#include "diagnostics_refresh.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "export/csv_table.h"
#include "plots/acceptance_plot.h"
#include "plots/diagnostics_table.h"
#include "plots/parameter_trace_panel.h"
#include "plots/time_response_plot.h"
#include "plots/trace_plot.h"
#include "posterior_band.h"
#include "results_view.h"
#include "run_buffer.h"
#include "run_diagnostics.h"
#include "run_export.h"
#include "samplers/diagnostics/convergence.h"
#include "test_run_simulation.h"

using namespace bps::workbench;

namespace {

bps::Experiment CartPole() {
  return bps::ParseExperiment(*bps::PresetJson("cartpole-quadratic-default"));
}

// draws[k][c][i]: AR(1) chains with coefficient 0.5 (seed 7), parameter k centred at k; the
// last parameter's chain 1 is offset by +5 so that its chains do not agree.
std::vector<std::vector<std::vector<double>>> Draws(int parameters, int chains, int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<std::vector<std::vector<double>>> draws(
      static_cast<std::size_t>(parameters),
      std::vector<std::vector<double>>(static_cast<std::size_t>(chains)));
  for (int k = 0; k < parameters; ++k) {
    for (int c = 0; c < chains; ++c) {
      double x = 0.0;
      const double offset = k + (k == parameters - 1 && c == 1 ? 5.0 : 0.0);
      for (int i = 0; i < n; ++i) {
        x = 0.5 * x + normal(rng);
        draws[k][c].push_back(offset + x);
      }
    }
  }
  return draws;
}

// The records of `draws` appended chain by chain in turn (chain 0's iteration i, chain 1's
// iteration i, ...): how K threads' records interleave.
void Fill(RunBuffer& buffer, const std::vector<std::vector<std::vector<double>>>& draws) {
  const int parameters = static_cast<int>(draws.size());
  const int chains = static_cast<int>(draws[0].size());
  const int n = static_cast<int>(draws[0][0].size());
  std::vector<std::string> names;
  for (int k = 0; k < parameters; ++k) names.push_back("p" + std::to_string(k));
  buffer.Reset(names, bps::RunObjective{"log_J_hat", "", true, "", "", ""}, true, 0, n - 1,
               n * chains);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < chains; ++c) {
      bps::IterationRecord record;
      record.iteration = i;
      record.chain = c;
      record.theta.resize(parameters);
      for (int k = 0; k < parameters; ++k) record.theta[k] = draws[k][c][i];
      record.objective = -1.0;
      record.accepted = i % 2 == 1;
      buffer.Append(record);
    }
  }
}

void CompareDiagnostics(const bps::ParameterDiagnostics& got,
                        const bps::ParameterDiagnostics& want) {
  // The same function of the same draws: equal to the last bit.
  QCOMPARE(got.rhat, want.rhat);
  QCOMPARE(got.ess_bulk, want.ess_bulk);
  QCOMPARE(got.ess_tail, want.ess_tail);
  QCOMPARE(got.mcse_mean, want.mcse_mean);
  QCOMPARE(got.mean, want.mean);
  QCOMPARE(got.sd, want.sd);
}

// Chain c's draws of parameter k from iteration `from` on, straight from the generated data.
bps::ChainDraws Tail(const std::vector<std::vector<std::vector<double>>>& draws, int k, int from) {
  bps::ChainDraws tail;
  for (const std::vector<double>& chain : draws[k]) tail.emplace_back(chain.begin() + from, chain.end());
  return tail;
}

bps::Trajectory Line(double slope, int steps) {
  bps::Trajectory t;
  t.state_dim = 1;
  t.action_dim = 1;
  t.dt = 0.02;
  for (int i = 0; i < steps; ++i) {
    t.states.push_back(slope * i);
    t.actions.push_back(-slope);
    t.rewards.push_back(1.0);
  }
  return t;
}

}  // namespace

class ChainDiagnosticsTest : public QObject {
  Q_OBJECT

 private slots:
  void BufferAndSplitKeepTheChains() {
    RunBuffer buffer;
    const auto draws = Draws(2, 2, 10);
    Fill(buffer, draws);
    const RunRows rows = buffer.ReadAll();
    QCOMPARE(rows.chain, std::vector<int>({0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1,
                                           0, 1}));
    QCOMPARE(ChainCount(rows), 2);
    const ChainColumns chains = SplitChains(rows);
    QCOMPARE(chains.chains, 2);
    QCOMPARE(chains.rows, std::vector<int>({10, 10}));
    QCOMPARE(chains.first_iteration, std::vector<int>({0, 0}));
    QCOMPARE(chains.theta[1][1], draws[1][1]);
    // 50 % of each chain's 10 rows, not of the 20 rows of both.
    QCOMPARE(BurnInIteration(chains, 50), 5);
    QCOMPARE(BurnInIteration(rows, 50), 5);
    QCOMPARE(PostBurnInDraws(chains, 0, 5), Tail(draws, 0, 5));
    // A negative chain is refused with a message, not stored.
    bps::IterationRecord bad;
    bad.chain = -1;
    bad.theta.resize(2);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, buffer.Append(bad));
    // Hand-made rows without a chain column are one chain.
    RunRows plain;
    plain.iteration = {0, 1, 2};
    plain.theta = {{1.0, 2.0, 3.0}};
    QCOMPARE(ChainCount(plain), 1);
    QCOMPARE(SplitChains(plain).theta[0][0], std::vector<double>({1.0, 2.0, 3.0}));
  }

  void TracesDrawEachChain() {
    ResultsView view;
    view.resize(1200, 800);
    view.show();
    const bps::Experiment experiment = CartPole();
    RunBuffer buffer;
    const auto draws = Draws(4, 2, 100);
    Fill(buffer, draws);
    view.BeginRun(experiment, buffer.info());
    const RunRows rows = buffer.ReadAll();
    view.RefreshRows(rows);
    QVERIFY(view.ShowPage(QStringLiteral("traces")));
    QCOMPARE(view.chain_count(), 2);
    QVERIFY(view.per_chain_box()->isVisibleTo(&view));
    bps::widgets::TracePlot* plot = view.traces()->plot(2);
    QCOMPARE(plot->chain_count(), 2);
    // 100 draws per chain: fewer than the plot's columns, drawn as they are.
    QCOMPARE(plot->chain_series(1)->count(), 100);
    QCOMPARE(plot->chain_series(1)->points()[37], QPointF(37.0, draws[2][1][37]));
    QCOMPARE(plot->chain_series(0)->points()[99], QPointF(99.0, draws[2][0][99]));
    // The burn-in: 75 % of each chain's 100 iterations.
    QCOMPARE(plot->burn_in(), 75);
    // The acceptance page: chain 1's proposals 1..99 on the iteration axis, not 199 rows.
    QVERIFY(view.ShowPage(QStringLiteral("acceptance")));
    const QList<QPointF> rate = view.acceptance()->cumulative_series()->points();
    QVERIFY(!rate.isEmpty());
    QCOMPARE(rate.back().x(), 99.0);
    QCOMPARE(rate.back().y(), 50.0 / 99.0);  // odd iterations accepted: 50 of 99
  }

  void DiagnosticsAreDiagnoseParametersOfThePostBurnInDraws() {
    ResultsView view;
    const bps::Experiment experiment = CartPole();
    RunBuffer buffer;
    const auto draws = Draws(4, 2, 2000);
    Fill(buffer, draws);
    view.BeginRun(experiment, buffer.info());
    const RunRows rows = buffer.ReadAll();
    view.SetBurnInPercent(50);
    view.RefreshRows(rows);
    view.RefreshDiagnosticsNow();
    const RunDiagnostics& shown = view.diagnostics();
    QCOMPARE(shown.chains, 2);
    QCOMPARE(shown.draws_per_chain, 1000);
    QCOMPARE(shown.burn_in, 1000);
    for (int k = 0; k < 4; ++k) {
      CompareDiagnostics(shown.parameters[k], bps::DiagnoseParameter(Tail(draws, k, 1000)));
      QCOMPARE(shown.autocorrelation[k][1], bps::Autocorrelation(Tail(draws, k, 1000)[1], 100));
    }
    // The offset chain: R-hat far above 1.01, marked; the mixing ones not.
    QVERIFY(shown.parameters[3].rhat > 1.5);
    QVERIFY(shown.parameters[0].rhat < kRhatWarning);
    bps::widgets::DiagnosticsTable* table = view.diagnostics_table();
    QCOMPARE(table->rhat_warnings(), 1);
    QVERIFY(table->table()->item(3, bps::widgets::DiagnosticsTable::kRhat)->background().style() !=
            Qt::NoBrush);
    QCOMPARE(table->table()->item(0, bps::widgets::DiagnosticsTable::kRhat)->text(),
             QString::number(shown.parameters[0].rhat, 'f', 3));
    QVERIFY(table->summary()->text().contains(QStringLiteral("1 parameter with R-hat > 1.01")));

    // The live path: the same figures from the refresh's thread.
    DiagnosticsRefresh refresh;
    refresh.SetInterval(0);
    QSignalSpy ready(&refresh, &DiagnosticsRefresh::Ready);
    refresh.Request(rows, 50);
    QVERIFY(refresh.busy());
    refresh.WaitForIdle();
    QCOMPARE(ready.count(), 1);
    const auto threaded = ready.front().front().value<RunDiagnostics>();
    for (int k = 0; k < 4; ++k) CompareDiagnostics(threaded.parameters[k], shown.parameters[k]);
    // Throttled: two requests within the interval start one computation, then the newer one.
    refresh.SetInterval(60000);
    refresh.Request(rows, 50);
    refresh.Request(rows, 60);
    QVERIFY(refresh.busy());
    refresh.WaitForIdle();
    QCOMPARE(ready.count(), 2);
    QCOMPARE(ready.back().front().value<RunDiagnostics>().burn_in, 1200);
  }

  void MeasuresFiftyThousandTimesThirty() {
    // Printed, not asserted (a shared machine): what the refresh's thread spends each second.
    for (int chains : {1, 4}) {
      const auto draws = Draws(30, chains, 50000 / chains);
      RunBuffer buffer;
      Fill(buffer, draws);
      const RunRows rows = buffer.ReadAll();
      const auto start = std::chrono::steady_clock::now();
      const ChainColumns split = SplitChains(rows);
      const RunDiagnostics diagnostics = ComputeRunDiagnostics(split, BurnInIteration(split, 75));
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      qInfo("diagnostics of 50,000 rows x 30 parameters, %d chain(s), 75%% burn-in: %.1f ms "
            "(split %.1f ms)",
            chains, seconds * 1e3, (seconds - diagnostics.seconds) * 1e3);
      QCOMPARE(static_cast<int>(diagnostics.parameters.size()), 30);
    }
  }

  void BandQuantilesOfKnownTrajectories() {
    QCOMPARE(Quantile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
    QCOMPARE(Quantile({4.0, 1.0, 3.0, 2.0}, 0.05), 1.15);  // 1 + 0.15 (1 - 0): type 7
    QVERIFY(std::isnan(Quantile({}, 0.5)));
    // Five lines of slopes 0..4; the last one stops after 2 steps (a failure).
    std::vector<bps::Trajectory> runs;
    for (int slope = 0; slope < 4; ++slope) runs.push_back(Line(slope, 3));
    runs.push_back(Line(4.0, 2));
    const TrajectoryBand band = BandOfTrajectories(runs);
    QCOMPARE(band.steps, 3);
    QCOMPARE(band.signal_count, 3);
    QCOMPARE(band.draws, 5);
    // Step 1 (all five run): states 0..4 -> median 2, q05 0.2, q95 3.8.
    QCOMPARE(band.median[1 * 3 + 0], 2.0);
    QCOMPARE(band.low[1 * 3 + 0], 0.2);
    QCOMPARE(band.high[1 * 3 + 0], 3.8);
    QCOMPARE(band.median[1 * 3 + 1], -2.0);  // actions -slope
    QCOMPARE(band.median[1 * 3 + 2], 1.0);   // rewards
    // Step 2: four runs, states 0, 2, 4, 6 -> median 3, q95 = 4 + 0.85 * 2.
    QCOMPARE(band.median[2 * 3 + 0], 3.0);
    QCOMPARE(band.high[2 * 3 + 0], 4.0 + 0.85 * 2.0);
    // Mixed dimensions are refused.
    runs.back().state_dim = 2;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, BandOfTrajectories(runs));
  }

  void BandDrawsAreSpreadOverThePostBurnInRows() {
    RunRows rows;
    rows.theta.resize(1);
    for (int i = 0; i < 100; ++i) {
      rows.iteration.push_back(i);
      rows.chain.push_back(0);
      rows.theta[0].push_back(i);
    }
    // Burn-in 50 %: rows 50..99; five draws at floor((j + 1/2) 50 / 5) = 5, 15, ... of them.
    const std::vector<Eigen::VectorXd> draws = PosteriorDraws(rows, 50, 5);
    QCOMPARE(static_cast<int>(draws.size()), 5);
    for (int j = 0; j < 5; ++j) QCOMPARE(draws[j][0], 55.0 + 10.0 * j);
    QCOMPARE(static_cast<int>(PosteriorDraws(rows, 95, 50).size()), 5);  // all five left
  }

  void BandOfOneThetaIsItsTestRun() {
    const bps::ExperimentModel model(CartPole());
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(model.policy().parameter_dim());
    theta[0] = 1.0;
    const bps::Trajectory test = SimulateTestRun(model, theta);
    const TrajectoryBand band = ComputePosteriorBand(model, {theta, theta, theta});
    QCOMPARE(band.steps, test.steps());
    const int last = test.steps() - 1;
    QCOMPARE(band.median[last * band.signal_count], test.states[last * test.state_dim]);
    QCOMPARE(band.low[last * band.signal_count], test.states[last * test.state_dim]);
    QCOMPARE(band.high[last * band.signal_count + test.state_dim],
             test.actions[last * test.action_dim]);
  }

  void ExportWritesTheDiagnosticsAndTheBand() {
    ResultsView view;
    view.resize(1200, 800);
    view.show();
    const bps::Experiment experiment = CartPole();
    const bps::ExperimentModel model(experiment);
    RunBuffer buffer;
    // Gains near zero: the band's test runs are quick and finite.
    auto draws = Draws(4, 2, 400);
    for (auto& parameter : draws) {
      for (auto& chain : parameter) {
        for (double& value : chain) value *= 0.01;
      }
    }
    Fill(buffer, draws);
    TestRun test_run;
    test_run.theta = Eigen::VectorXd::Constant(4, 0.01);
    test_run.iteration = 399;
    test_run.trajectory = SimulateTestRun(model, test_run.theta);
    buffer.SetTestRun(test_run);
    view.BeginRun(experiment, buffer.info());
    const RunRows rows = buffer.ReadAll();
    view.RefreshRows(rows);
    view.RefreshAllPages();
    view.ShowTestRun(*buffer.latest_test_run());
    view.RefreshBandNow();
    QCOMPARE(view.band().draws, kBandDraws);
    QVERIFY(view.time_response()->has_band());

    QTemporaryDir dir;
    QString error;
    QVERIFY2(ExportRun(view, experiment, buffer, dir.path(), &error), qPrintable(error));
    const auto read = [&](const QString& name) {
      QFile file(QDir(dir.path()).filePath(name));
      if (!file.open(QIODevice::ReadOnly)) return std::vector<QStringList>{};
      bool ok = false;
      std::vector<QStringList> table = bps::widgets::ParseCsv(file.readAll(), &ok);
      return ok ? table : std::vector<QStringList>{};
    };
    const std::vector<QStringList> diagnostics = read(QStringLiteral("diagnostics.csv"));
    QCOMPARE(diagnostics.size(), std::size_t{5});  // the header and four parameters
    QCOMPARE(diagnostics[0][1], QStringLiteral("rhat"));
    QCOMPARE(diagnostics[4][0], QStringLiteral("p3"));
    QCOMPARE(diagnostics[4][1].toDouble(), view.diagnostics().parameters[3].rhat);
    QCOMPARE(diagnostics[4][7], QStringLiteral("1"));  // the offset chain's R-hat warns
    const std::vector<QStringList> acf = read(QStringLiteral("autocorrelation.csv"));
    // 100 post-burn-in draws per chain: lags 0..25; lag, then 4 parameters x 2 chains.
    QCOMPARE(acf.size(), std::size_t{1 + 26});
    QCOMPARE(acf[0].size(), 1 + 8);
    QCOMPARE(acf[0][2], QStringLiteral("p0_chain2"));
    QCOMPARE(acf[1][1].toDouble(), 1.0);
    const std::vector<QStringList> band = read(QStringLiteral("time_response_band.csv"));
    QCOMPARE(static_cast<int>(band.size()), 1 + view.band().steps);
    QCOMPARE(band[0].size(), 1 + 3 * view.band().signal_count);
    QVERIFY(band[0][1].endsWith(QStringLiteral("_median")));
    QCOMPARE(band[1][1].toDouble(), view.band().median[0]);
    // samples.csv: a chain column last, as bps run writes it.
    const std::vector<QStringList> samples = read(QStringLiteral("samples.csv"));
    QCOMPARE(samples.size(), std::size_t{1 + 800});
    QCOMPARE(samples[0].back(), QStringLiteral("chain"));
    QCOMPARE(samples[2].back(), QStringLiteral("1"));  // iteration 0 of chain 2
    QCOMPARE(samples[2][0], QStringLiteral("0"));
    for (const char* name : {"diagnostics.png", "diagnostics.svg", "diagnostics.pdf",
                             "autocorrelation.png", "time_response.png"}) {
      QVERIFY2(QFile::exists(QDir(dir.path()).filePath(QString::fromLatin1(name))), name);
    }
  }
};

QTEST_MAIN(ChainDiagnosticsTest)
#include "chain_diagnostics_test.moc"
