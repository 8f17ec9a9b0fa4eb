// A convergence figure (core/figures, thesis Fig. 5.8) shows what `bps compare` writes to
// curves.csv for the same plan: its x are the rollouts, its y the mean and its band the mean
// +- sd of curves.csv, number for number. Runs the built executable with QProcess.
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "core/figures/figure_test_support.h"
#include "figures/entry_labels.h"

namespace bps {

class FigureCurvesCliTest : public QObject {
  Q_OBJECT

 private slots:
  void ConvergenceEqualsBpsCompareCurves() {
    // With 1/50,000 of the iterations every preset of the group runs 1 iteration, which is
    // what `bps compare --iterations 1` runs: the same plan, so the same curves. The interval
    // presets have kappa = 1, so PMMH's log J_hat is its return R.
    const auto run = testing::RunFigure("5.8", 2, 0.00002);
    for (const CompareEntry& entry : run->plan().entries) {
      QCOMPARE(entry.iterations, 1);
      QCOMPARE(entry.experiment.kappa, 1.0);
    }
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QProcess bps;
    bps.start(QStringLiteral(BPS_CLI_PATH),
              {"compare", "thesis-5.2-interval", "--runs", "2", "--iterations", "1", "--quiet",
               "--out", dir.path()});
    // A generous bound for a run of a second or two on a busy shared machine.
    QVERIFY(bps.waitForFinished(300000));
    QCOMPARE(bps.exitCode(), 0);
    // curves.csv: preset,algorithm,quantity,iteration,rollouts,mean,sd,runs
    std::map<std::string, std::vector<std::vector<double>>> rows;
    std::ifstream curves((dir.path() + "/curves.csv").toStdString());
    std::string line;
    QVERIFY(std::getline(curves, line));
    while (std::getline(curves, line)) {
      const std::vector<std::string> f = testing::SplitCsvLine(line);
      QCOMPARE(f.size(), std::size_t{8});
      QCOMPARE(f[7], std::string("2"));
      rows[f[0]].push_back({testing::CsvNumber(f[4]), testing::CsvNumber(f[5]),
                            testing::CsvNumber(f[6])});
    }
    const FigureData figure = run->Build();
    // The group also holds this project's tempered SMC preset (issue 13), which the thesis
    // figure leaves out.
    QVERIFY(rows.erase("cartpole-interval-n1-smc") == 1);
    QCOMPARE(rows.size(), run->plan().entries.size());
    const std::vector<std::string> labels = EntryLabels(run->plan());  // the legend's names
    for (std::size_t e = 0; e < labels.size(); ++e) {
      const CompareEntry& entry = run->plan().entries[e];
      const testing::CsvSeries csv = testing::ReadCsvSeries(figure, 0, labels[e]);
      const std::vector<std::vector<double>>& expected = rows[entry.name];
      QVERIFY(!expected.empty());
      QCOMPARE(csv.x.size(), expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        // Both CSVs write %.17g: the same doubles.
        QCOMPARE(csv.x[i], expected[i][0]);
        QCOMPARE(csv.y[i], expected[i][1]);
        QCOMPARE(csv.low[i], expected[i][1] - expected[i][2]);
        QCOMPARE(csv.high[i], expected[i][1] + expected[i][2]);
      }
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureCurvesCliTest)
#include "figure_curves_cli_test.moc"
