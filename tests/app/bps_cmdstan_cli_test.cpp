// End to end: `bps run --format cmdstan` on a tiny preset run writes output_1.csv beside
// samples.csv, a CmdStan sampler file whose draws are samples.csv's iterations 1..K (lp__ =
// log_J_hat + log_prior, accept_stat__ = accepted, the parameters by name) with the comment
// header and timing block; without --format nothing new appears; an unknown format and a
// CmdStan request for a policy-gradient run are usage errors that name --format and write
// nothing. Runs the built executable with QProcess; nothing is timed.

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace {

using bps::testing::ReadLines;

// The lines of `lines` that are not comments.
QStringList DataLines(const QStringList& lines) {
  QStringList data;
  for (const QString& line : lines) {
    if (!line.startsWith('#') && !line.isEmpty()) data.push_back(line);
  }
  return data;
}

bool HasComment(const QStringList& lines, const QString& text) {
  for (const QString& line : lines) {
    if (line.startsWith('#') && line.simplified() == text) return true;
  }
  return false;
}

}  // namespace

class BpsCmdStanCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void RunWritesOneFilePerChain() {
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "linear-gaussian-example", "--iterations", "30", "--format",
         "cmdstan", "--quiet", "--out", "run"},
        120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY2(result.out.contains("output_1.csv"), qPrintable(result.out));
    const QDir run(dir_.filePath("run"));
    QVERIFY(run.exists("samples.csv") && run.exists("summary.json"));
    QVERIFY(!run.exists("output_2.csv"));  // one chain
    QVERIFY(bps::testing::LeftoverTemporaryFiles(run.path()).isEmpty());

    const QStringList lines = ReadLines(run.filePath("output_1.csv"));
    QVERIFY(lines.size() > 30);
    QVERIFY(lines.front().startsWith("# model = linear_gaussian_example"));
    for (const char* comment : {"# method = sample", "# num_samples = 30", "# num_warmup = 0",
                                "# save_warmup = 0", "# thin = 1", "# algorithm = pmmh",
                                "# id = 1", "# file = output_1.csv"}) {
      QVERIFY2(HasComment(lines, comment), comment);
    }
    QVERIFY(lines.back() == "#");
    QVERIFY(lines[lines.size() - 2].contains("seconds (Total)"));

    const QStringList data = DataLines(lines);
    QCOMPARE(data.size(), 1 + 30);
    const QStringList header = data.front().split(',');
    QCOMPARE(header, (QStringList{"lp__", "accept_stat__", "log_J_hat__", "k_s1", "k_s2"}));

    // samples.csv: iteration,theta_1,theta_2,log_J_hat,log_prior,accepted,chain; row 0 is
    // iteration 0, not a draw.
    const QStringList samples = ReadLines(run.filePath("samples.csv"));
    QCOMPARE(samples.size(), 1 + 31);
    const QStringList columns = samples.front().split(',');
    const qsizetype log_j = columns.indexOf("log_J_hat");
    const qsizetype log_prior = columns.indexOf("log_prior");
    const qsizetype accepted = columns.indexOf("accepted");
    const qsizetype theta_1 = columns.indexOf("theta_1");
    QVERIFY(log_j > 0 && log_prior > 0 && accepted > 0 && theta_1 > 0);
    for (int i = 1; i <= 30; ++i) {
      const QStringList draw = data[i].split(',');
      const QStringList row = samples[i + 1].split(',');
      QCOMPARE(row.front().toInt(), i);
      QCOMPARE(draw.size(), header.size());
      // Both files write doubles with 17 digits, so the sums agree exactly.
      QCOMPARE(draw[0].toDouble(), row[log_j].toDouble() + row[log_prior].toDouble());
      QCOMPARE(draw[1].toDouble(), row[accepted].toDouble());
      QCOMPARE(draw[2].toDouble(), row[log_j].toDouble());
      QCOMPARE(draw[3].toDouble(), row[theta_1].toDouble());
      QCOMPARE(draw[4].toDouble(), row[theta_1 + 1].toDouble());
    }
  }

  void CsvIsTheDefault() {
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "linear-gaussian-example", "--iterations", "5", "--quiet", "--out",
         "plain"},
        120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY(QDir(dir_.filePath("plain")).exists("samples.csv"));
    QVERIFY(!QDir(dir_.filePath("plain")).exists("output_1.csv"));
  }

  void UnknownFormatIsAUsageError() {
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "linear-gaussian-example", "--format", "json", "--out", "refused"},
        60000);
    const QString problem =
        bps::testing::CleanRefusalProblem(result, 2, "--format", {"refused"}, dir_.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(result.err.contains("csv") && result.err.contains("cmdstan"), qPrintable(result.err));
  }

  void CmdStanNeedsAnMcmcRun() {
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "--preset", "cartpole-interval-reinforce", "--format", "cmdstan", "--out",
         "gradient"},
        60000);
    const QString problem =
        bps::testing::CleanRefusalProblem(result, 2, "--format", {"gradient"}, dir_.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(result.err.contains("pmmh"), qPrintable(result.err));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(BpsCmdStanCliTest)
#include "bps_cmdstan_cli_test.moc"
