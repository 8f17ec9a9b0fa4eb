// The Compare window's worker and `bps compare` are two views of one comparison
// (core/compare): for the same group, runs, iterations and seeds, every run's seed, test-run
// figures and point estimate agree exactly between the worker's results and the CLI's
// test_runs.csv. Also: Stop ends a comparison between iterations.
#include <cstdio>
#include <string>
#include <vector>

#include <QMap>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "compare_worker.h"
#include "experiment/presets/presets.h"
#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace bps::workbench {

namespace {

constexpr int kTimeoutMs = 300000;  // generous: shared CI machines

std::vector<bps::Experiment> GroupExperiments(const std::string& group) {
  std::vector<bps::Experiment> experiments;
  for (const std::string& name : bps::PresetsInGroup(group)) {
    experiments.push_back(bps::ParseExperiment(*bps::PresetJson(name)));
  }
  return experiments;
}

// As the CLI's CsvWriter writes a double, and its point_estimate column.
QString Double(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return QString::fromLatin1(buffer);
}

QString Theta(const Eigen::VectorXd& theta) {
  QStringList parts;
  for (int k = 0; k < theta.size(); ++k) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", theta[k]);
    parts << QString::fromLatin1(buffer);
  }
  return parts.join(QLatin1Char(';'));
}

}  // namespace

class CompareWorkerTest : public QObject {
  Q_OBJECT

 private slots:
  void WorkerAndCliAgreeRunByRun() {
    const int runs = 2;
    const int iterations = 3;
    CompareWorker worker;
    std::vector<CompareRunResult> results;
    connect(&worker, &CompareWorker::runFinished, this,
            [&results](const CompareRunResult& result) { results.push_back(result); });
    QSignalSpy finished(&worker, &CompareWorker::finished);
    QVERIFY(worker.Start(GroupExperiments("thesis-5.2-interval"), runs, iterations));
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(finished.first().at(0).toBool(), false);
    // The thesis' four methods and the tempered SMC sampler (issue 13).
    QCOMPARE(static_cast<int>(results.size()), 5 * runs);

    QTemporaryDir directory;
    QVERIFY(directory.isValid());
    const bps::testing::CliResult cli = bps::testing::RunCli(
        BPS_CLI_PATH, directory.path(),
        {"compare", "thesis-5.2-interval", "--runs", QString::number(runs), "--iterations",
         QString::number(iterations), "--quiet", "--out", "cmp"},
        kTimeoutMs);
    QVERIFY2(cli.exit_code == 0, qPrintable(cli.err));
    const QStringList lines =
        bps::testing::ReadLines(QDir(directory.path()).filePath("cmp/test_runs.csv"));
    QCOMPARE(lines.size(), 1 + 5 * runs);
    const QStringList header = lines.front().split(',');
    const int seed = header.indexOf("seed");
    const int sum_total = header.indexOf("sum_total");
    const int iae_total = header.indexOf("iae_total");
    const int balanced = header.indexOf("balanced");
    const int theta = header.indexOf("point_estimate");
    QVERIFY(seed > 0 && sum_total > 0 && iae_total > 0 && balanced > 0 && theta > 0);
    QMap<QString, QStringList> cli_rows;  // "preset/run" -> fields
    for (int i = 1; i < lines.size(); ++i) {
      const QStringList fields = lines[i].split(',');
      cli_rows.insert(fields[0] + "/" + fields[2], fields);
    }
    for (const CompareRunResult& result : results) {
      const QString name = QString::fromStdString(worker.plan().entries[result.run.entry].name);
      const QString key = name + "/" + QString::number(result.run.run);
      QVERIFY2(cli_rows.contains(key), qPrintable(key));
      const QStringList& fields = cli_rows[key];
      QCOMPARE(fields[seed], QString::number(result.run.seed));
      QCOMPARE(fields[sum_total], Double(result.run.score.figures.back().step_sum));
      QCOMPARE(fields[iae_total], Double(result.run.score.figures.back().iae));
      QCOMPARE(fields[balanced], QString::number(result.run.score.balanced ? 1 : 0));
      QCOMPARE(fields[theta], Theta(result.run.point_estimate));
    }
  }

  void StopEndsBetweenIterations() {
    CompareWorker worker;
    QSignalSpy finished(&worker, &CompareWorker::finished);
    QVERIFY(worker.Start(GroupExperiments("thesis-5.2-interval"), 5, 0));  // minutes of work
    QVERIFY(worker.running());
    worker.Stop();
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(finished.first().at(0).toBool(), true);
    QVERIFY(!worker.running());
  }

  void RefusesAnInvalidStart() {
    CompareWorker worker;
    QSignalSpy failed(&worker, &CompareWorker::failed);
    QVERIFY(!worker.Start({}, 1, 0));
    QVERIFY(!worker.Start(GroupExperiments("thesis-5.3"), 0, 0));
    QCOMPARE(failed.size(), 2);
  }
};

}  // namespace bps::workbench

QTEST_GUILESS_MAIN(bps::workbench::CompareWorkerTest)
#include "compare_worker_test.moc"
