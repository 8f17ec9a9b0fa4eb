// `mpirun -np R bps run FILE` end to end (issue 13, point 4): a tempered SMC run spread over R
// ranks writes samples.csv, stages.csv and populations.csv byte for byte equal to a single
// process's for the same seed (the linear-Gaussian plant with ordinary and correlated moves,
// R = 2 and R = 3 with blocks of unequal size, and a short cart-pole run); a run that fails,
// on every rank (a bad file) or on rank 0 alone (an --out that is a file), reports one message
// and exits non-zero without hanging; a PMMH run under mpirun runs on rank 0 alone and says so.
// Runs the built executable under the mpirun that CMake found; registered only when MPI is
// found (tests/CMakeLists.txt). Nothing is timed: the timeouts only stop a hang.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

using bps::testing::CliResult;
using bps::testing::ReadJson;
using bps::testing::ReadLines;

namespace {

// Generous: each run here takes well under a second on an idle machine; a hang is what the
// limit catches (RunCli kills the process and returns exit code -1).
constexpr int kTimeoutMs = 180000;

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

}  // namespace

class BpsMpiTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void DistributedRunEqualsOneProcess_data() {
    QTest::addColumn<QString>("preset");
    QTest::addColumn<int>("ranks");
    QTest::addColumn<QJsonObject>("algorithm");
    const QJsonObject linear{{"type", "smc_tempered"}, {"population", 40}, {"particles", 5},
                             {"moves", 2}, {"stages", 30}};
    QJsonObject correlated = linear;
    correlated["rho"] = 0.9;
    // 20 particles over 3 ranks: blocks of 7, 7 and 6.
    QJsonObject uneven = linear;
    uneven["population"] = 20;
    // Stopped at 3 stages (before final_beta at kappa = 0.05): enough to exercise the moves.
    const QJsonObject cart_pole{{"type", "smc_tempered"}, {"population", 16}, {"particles", 1},
                                {"moves", 1}, {"stages", 3}};
    QTest::newRow("linear-gaussian, 2 ranks") << "linear-gaussian-example" << 2 << linear;
    QTest::newRow("linear-gaussian rho 0.9, 2 ranks")
        << "linear-gaussian-example" << 2 << correlated;
    QTest::newRow("linear-gaussian, 3 ranks, uneven blocks")
        << "linear-gaussian-example" << 3 << uneven;
    QTest::newRow("cart-pole, 2 ranks") << "cartpole-quadratic-default" << 2 << cart_pole;
  }
  void DistributedRunEqualsOneProcess() {
    QFETCH(QString, preset);
    QFETCH(int, ranks);
    QFETCH(QJsonObject, algorithm);
    const QString name = QString::fromLatin1(QTest::currentDataTag()).replace(' ', '_')
                             .replace(',', '_');
    const QString file = WriteExperiment(preset, algorithm, name + ".json");
    QVERIFY(!file.isEmpty());
    const CliResult one = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(), {"run", file, "--quiet", "--out", name + "_one"}, kTimeoutMs);
    QVERIFY2(one.exit_code == 0, qPrintable(one.err));
    const CliResult many = Mpirun(ranks, {"run", file, "--quiet", "--out", name + "_mpi"});
    QVERIFY2(many.exit_code == 0, qPrintable(many.err));
    // Only rank 0 prints: the report once.
    QCOMPARE(many.out.count("wrote "), 1);
    // The report's stage lines alike (the rest holds wall times).
    const auto stage_lines = [](const QString& text) {
      return text.split('\n').filter(QRegularExpression("^stage \\d+:"));
    };
    QVERIFY(!stage_lines(one.out).isEmpty());
    QCOMPARE(stage_lines(many.out), stage_lines(one.out));
    for (const char* table : {"samples.csv", "stages.csv", "populations.csv"}) {
      const QByteArray expected = ReadAll(dir_.filePath(name + "_one/" + table));
      QVERIFY2(!expected.isEmpty(), table);
      QVERIFY2(ReadAll(dir_.filePath(name + "_mpi/" + table)) == expected, table);
    }
    // More than the initial stage, so the moves ran (and were spread).
    QVERIFY(ReadLines(dir_.filePath(name + "_one/stages.csv")).size() >= 3);
    const QJsonObject summary_one = ReadJson(dir_.filePath(name + "_one/summary.json"));
    const QJsonObject summary_mpi = ReadJson(dir_.filePath(name + "_mpi/summary.json"));
    QVERIFY(summary_one.contains("log_evidence"));
    QCOMPARE(summary_mpi.value("log_evidence"), summary_one.value("log_evidence"));
  }

  void BadFileFailsOnEveryRankWithOneMessage() {
    const QString file = dir_.filePath("bad.json");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write("{\"name\": 3}");
    out.close();
    const CliResult result = Mpirun(2, {"run", file, "--out", "bad_out"});
    QVERIFY2(result.exit_code > 0, qPrintable(result.err));  // -1 would be a hang or crash
    QCOMPARE(result.err.count("bps: error: "), 1);
    QVERIFY2(result.err.contains("bps: error: name"), qPrintable(result.err));
    QVERIFY(!QDir(dir_.filePath("bad_out")).exists());
  }

  void RankZeroAloneFailingStopsEveryRank() {
    // Only rank 0 creates the output directory, so only rank 0 fails here: the ranks agree
    // before the run starts instead of rank 1 waiting in the first stage's gather.
    const QString file = WriteExperiment(
        "linear-gaussian-example",
        {{"type", "smc_tempered"}, {"population", 8}, {"particles", 2}, {"stages", 5}},
        "rank0.json");
    QFile blocker(dir_.filePath("a_file"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const CliResult result = Mpirun(2, {"run", file, "--out", "a_file"});
    QCOMPARE(result.exit_code, 2);  // a usage error (--out), on every rank
    QCOMPARE(result.err.count("bps: error: "), 1);
    QVERIFY2(result.err.contains("bps: error: --out"), qPrintable(result.err));
  }

  void PmmhUnderMpirunRunsOnRankZero() {
    const QStringList arguments{"run", "--preset", "linear-gaussian-example", "--iterations",
                                "30", "--particles", "5", "--quiet", "--out"};
    const CliResult one =
        bps::testing::RunCli(BPS_CLI_PATH, dir_.path(), arguments + QStringList{"pmmh_one"},
                             kTimeoutMs);
    QVERIFY2(one.exit_code == 0, qPrintable(one.err));
    const CliResult many = Mpirun(2, arguments + QStringList{"pmmh_mpi"});
    QVERIFY2(many.exit_code == 0, qPrintable(many.err));
    QVERIFY2(many.err.contains("only smc_tempered runs are distributed"), qPrintable(many.err));
    QCOMPARE(many.out.count("wrote "), 1);
    QCOMPARE(ReadAll(dir_.filePath("pmmh_mpi/samples.csv")),
             ReadAll(dir_.filePath("pmmh_one/samples.csv")));
  }

 private:
  CliResult Mpirun(int ranks, const QStringList& arguments) {
    return bps::testing::RunCli(BPS_MPIRUN_PATH, dir_.path(),
                                QStringList{"-np", QString::number(ranks), "--oversubscribe",
                                            "--allow-run-as-root", BPS_CLI_PATH} +
                                    arguments,
                                kTimeoutMs);
  }

  // The preset `preset` with its algorithm replaced by `algorithm`, written to `name` in the
  // test directory; its path, or "" on failure.
  QString WriteExperiment(const QString& preset, const QJsonObject& algorithm,
                          const QString& name) {
    const CliResult shown =
        bps::testing::RunCli(BPS_CLI_PATH, dir_.path(), {"presets", "--show", preset}, 60000);
    if (shown.exit_code != 0) return {};
    QJsonObject experiment = QJsonDocument::fromJson(shown.out.toUtf8()).object();
    experiment["algorithm"] = algorithm;
    const QString path = dir_.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return {};
    file.write(QJsonDocument(experiment).toJson());
    return path;
  }

  QTemporaryDir dir_;
};

QTEST_MAIN(BpsMpiTest)
#include "bps_mpi_test.moc"
