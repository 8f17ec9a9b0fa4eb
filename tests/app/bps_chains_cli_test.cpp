// `bps run --chains K` end to end: the override reaches the run (K chains in samples.csv, in
// iteration-then-chain order, with the chain column; summary.json's per-chain figures; the
// report says K chains), and bad values or a gradient preset are refused before any file is
// written. Runs the built executable with QProcess; nothing is timed.
#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

using bps::testing::ReadJson;
using bps::testing::ReadLines;

class BpsChainsCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void ChainsOverrideRunsThatManyChains() {
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "linear-gaussian-example", "--chains", "3", "--iterations", "20",
         "--particles", "5", "--out", "run"},
        120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY2(result.out.contains("3 chains on"), qPrintable(result.out));
    const QDir run(dir_.filePath("run"));
    const QStringList lines = ReadLines(run.filePath("samples.csv"));
    QCOMPARE(lines.size(), 1 + 3 * 21);
    const QStringList header = lines.front().split(',');
    const qsizetype chain = header.indexOf("chain");
    const qsizetype iteration = header.indexOf("iteration");
    QVERIFY2(chain >= 0 && iteration >= 0, qPrintable(lines.front()));
    for (int row = 1; row < lines.size(); ++row) {
      const QStringList cells = lines[row].split(',');
      QCOMPARE(cells.value(chain).toInt(), (row - 1) % 3);
      QCOMPARE(cells.value(iteration).toInt(), (row - 1) / 3);
    }
    const QJsonObject summary = ReadJson(run.filePath("summary.json"));
    QCOMPARE(summary.value("chains").toInt(), 3);
    QCOMPARE(summary.value("per_chain").toArray().size(), 3);
    QCOMPARE(summary.value("pooled_point_estimate").toArray().size(), 2);
    const QJsonObject experiment = ReadJson(run.filePath("experiment.json"));
    QCOMPARE(experiment.value("algorithm").toObject().value("chains").toInt(), 3);
  }

  void BadChainsAreRefused_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("zero") << QStringList{"--preset", "linear-gaussian-example", "--chains", "0"}
                          << "--chains";
    QTest::newRow("fraction") << QStringList{"--preset", "linear-gaussian-example", "--chains",
                                             "1.5"}
                              << "--chains";
    QTest::newRow("gradient preset") << QStringList{"--preset", "cartpole-quadratic-gpomdp",
                                                    "--chains", "2"}
                                     << "--chains";
  }
  void BadChainsAreRefused() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    QStringList all = QStringList{"run"} + arguments + QStringList{"--out", "refused"};
    const auto result = bps::testing::RunCli(BPS_CLI_PATH, dir_.path(), all, 60000);
    QVERIFY(result.exit_code != 0);
    QVERIFY2(result.err.contains(message), qPrintable(result.err));
    QVERIFY(!QDir(dir_.filePath("refused")).exists());
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(BpsChainsCliTest)
#include "bps_chains_cli_test.moc"
