// `bps run --rho RHO` end to end: the override reaches the run (experiment.json says it, the
// chain accepts more than the ordinary one with the same seed, summary.json's estimator noise
// carries the correlated figures and the report prints them), and bad values or a gradient
// preset are refused before any file is written. Runs the built executable; nothing is timed.
#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

using bps::testing::ReadJson;

class BpsCorrelatedCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void RhoOverrideRunsTheCorrelatedSampler() {
    // The default preset, 2000 iterations: ordinary and rho = 0.99 from the same seed.
    const auto ordinary = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "cartpole-quadratic-default", "--iterations", "2000", "--out",
         "ordinary", "--quiet"},
        120000);
    QVERIFY2(ordinary.exit_code == 0, qPrintable(ordinary.err));
    const auto correlated = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "cartpole-quadratic-default", "--iterations", "2000", "--rho", "0.99",
         "--out", "correlated", "--quiet"},
        120000);
    QVERIFY2(correlated.exit_code == 0, qPrintable(correlated.err));
    const QDir run(dir_.filePath("correlated"));
    const QJsonObject experiment = ReadJson(run.filePath("experiment.json"));
    QCOMPARE(experiment.value("algorithm").toObject().value("rho").toDouble(), 0.99);
    const QJsonObject summary = ReadJson(run.filePath("summary.json"));
    const double rate = summary.value("acceptance_rate").toDouble();
    const double ordinary_rate =
        ReadJson(QDir(dir_.filePath("ordinary")).filePath("summary.json"))
            .value("acceptance_rate")
            .toDouble();
    // Measured 0.63 against 0.45: shared noise rejects fewer proposals (each rate's SE is about
    // 0.02 over 2000 autocorrelated iterations).
    QVERIFY2(rate > ordinary_rate + 0.1,
             qPrintable(QString("%1 vs %2").arg(rate).arg(ordinary_rate)));
    const QJsonObject noise = summary.value("estimator_noise").toObject();
    const QJsonObject figures = noise.value("correlated").toObject();
    QCOMPARE(figures.value("run_rho").toDouble(), 0.99);
    QVERIFY(figures.value("log_ratio_variance").toArray().size() >= 3);
    QVERIFY2(correlated.out.contains("Var(log-ratio) of a correlated move at rho 0.9:"),
             qPrintable(correlated.out));
  }

  void BadRhoIsRefused_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("one") << QStringList{"--preset", "linear-gaussian-example", "--rho", "1"}
                         << "--rho: must be in [0, 1)";
    QTest::newRow("negative") << QStringList{"--preset", "linear-gaussian-example", "--rho", "-0.5"}
                              << "--rho";
    QTest::newRow("text") << QStringList{"--preset", "linear-gaussian-example", "--rho", "high"}
                          << "--rho: expected a number";
    QTest::newRow("nan") << QStringList{"--preset", "linear-gaussian-example", "--rho", "nan"}
                         << "--rho";
    QTest::newRow("gradient preset")
        << QStringList{"--preset", "cartpole-quadratic-gpomdp", "--rho", "0.9"}
        << "--rho: only for pmmh";
  }
  void BadRhoIsRefused() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    QStringList all = QStringList{"run"} + arguments + QStringList{"--out", "refused"};
    const auto result = bps::testing::RunCli(BPS_CLI_PATH, dir_.path(), all, 60000);
    const QString problem =
        bps::testing::CleanRefusalProblem(result, 2, "--rho", {"refused"}, dir_.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(result.err.contains(message), qPrintable(result.err));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(BpsCorrelatedCliTest)
#include "bps_correlated_cli_test.moc"
