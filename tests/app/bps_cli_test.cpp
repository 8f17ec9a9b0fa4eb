// End-to-end tests of the bps command line (issue 2, point 6): each test runs the built
// executable with QProcess and checks its files, its output and its exit status. Speed is never
// asserted here (`bps bench` is only run in its quick form to see it prints its figures).

#include <signal.h>

#include <cmath>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace {

using bps::testing::ReadJson;
using bps::testing::ReadLines;

// A small valid linear-Gaussian experiment (issue 2's example), cheap enough to run in tests.
QJsonObject BaseExperiment() {
  const char* text = R"({
    "name": "cli-test",
    "plant": {"type": "linear_gaussian", "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0], [0.05]],
              "W": [[1e-4, 0], [0, 4e-4]], "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
    "policy": {"type": "linear_gaussian", "sigma": 0.5},
    "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]]},
    "horizon": 50, "gamma": 0.99, "kappa": 1.0, "seed": 7,
    "algorithm": {"type": "pmmh", "iterations": 20, "particles": 10, "resampling": "multinomial",
                  "proposal_cov": [[0.1, 0], [0, 0.1]], "prior_mean": [0, 0],
                  "prior_cov": [[100, 0], [0, 100]], "initial_theta": [-1.0, -1.0]}})";
  return QJsonDocument::fromJson(text).object();
}

// root[section][key] = value.
QJsonObject With(QJsonObject root, const QString& section, const QString& key,
                 const QJsonValue& value) {
  QJsonObject inner = root[section].toObject();
  inner[key] = value;
  root[section] = inner;
  return root;
}

QJsonArray Matrix(std::initializer_list<std::initializer_list<double>> rows) {
  QJsonArray matrix;
  for (const auto& row : rows) {
    QJsonArray json_row;
    for (double value : row) json_row.append(value);
    matrix.append(json_row);
  }
  return matrix;
}

}  // namespace

class BpsCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void helpPrintsUsage();
  void presetsListsOneDefault();
  void presetsShowRoundTripsThroughRun();
  void presetsShowUnknownNameListsKnownNames();
  void runWritesSamplesSummaryAndExperiment();
  void runIsReproducibleFromSeed();
  void runInterruptedWritesNothing();
  void estimateWritesOneLinePerRepeat();
  void simulateWritesCartPoleResponseAndIae();
  void badInputFailsCleanly_data();
  void badInputFailsCleanly();
  void benchQuickPrintsItsFigures();

 private:
  using Result = bps::testing::CliResult;

  // Runs bps with `arguments` in the temporary directory; fails the test on a timeout or crash.
  Result Bps(const QStringList& arguments, int timeout_ms = 60000);
  QString Path(const QString& name) const { return dir_.filePath(name); }
  void WriteText(const QString& name, const QByteArray& text);
  void WriteJson(const QString& name, const QJsonObject& object);
  // Hidden ".NAME.tmp-PID" files left behind anywhere under the temporary directory.
  QStringList LeftoverTemporaryFiles() const;

  QTemporaryDir dir_;
};

BpsCliTest::Result BpsCliTest::Bps(const QStringList& arguments, int timeout_ms) {
  return bps::testing::RunCli(QStringLiteral(BPS_CLI_PATH), dir_.path(), arguments, timeout_ms);
}

void BpsCliTest::WriteText(const QString& name, const QByteArray& text) {
  QFile file(Path(name));
  QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(text);
}

void BpsCliTest::WriteJson(const QString& name, const QJsonObject& object) {
  WriteText(name, QJsonDocument(object).toJson(QJsonDocument::Compact));
}

QStringList BpsCliTest::LeftoverTemporaryFiles() const {
  return bps::testing::LeftoverTemporaryFiles(dir_.path());
}

void BpsCliTest::initTestCase() {
  QVERIFY(dir_.isValid());
  QVERIFY2(QFileInfo(QStringLiteral(BPS_CLI_PATH)).isExecutable(), BPS_CLI_PATH);
  const QJsonObject base = BaseExperiment();
  QVERIFY(!base.isEmpty());
  WriteJson("valid.json", base);
  WriteText("malformed.json", R"({"plant": {"type": "linear_gaussian", "A": [[1.0, )");
  WriteJson("unknown_key.json", With(base, "algorithm", "partciles", 10));
  WriteJson("unknown_type.json", With(base, "plant", "type", "double_pendulum"));
  WriteJson("wrong_size.json",
            With(base, "algorithm", "proposal_cov", Matrix({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}})));
  WriteJson("not_pd.json", With(base, "algorithm", "prior_cov", Matrix({{1, 2}, {2, 1}})));
  WriteJson("zero_particles.json", With(base, "algorithm", "particles", 0));
  // JSON has no NaN; an overflowing literal is the way a non-finite number gets into a file.
  QByteArray infinite = QJsonDocument(base).toJson(QJsonDocument::Compact);
  infinite.replace("\"sigma\":0.5", "\"sigma\":1e999");
  QVERIFY(infinite.contains("1e999"));
  WriteText("infinite_sigma.json", infinite);
}

void BpsCliTest::helpPrintsUsage() {
  const Result main_help = Bps({"--help"});
  QCOMPARE(main_help.exit_code, 0);
  QVERIFY(main_help.out.startsWith("Usage: bps COMMAND"));
  for (const QString command : {"presets", "run", "estimate", "simulate", "bench"}) {
    const Result help = Bps({command, "--help"});
    QCOMPARE(help.exit_code, 0);
    QVERIFY2(help.out.startsWith("Usage: bps " + command), qPrintable(help.out));
  }
  QCOMPARE(Bps({}).exit_code, 2);  // no command: usage on stderr
}

void BpsCliTest::presetsListsOneDefault() {
  const Result result = Bps({"presets"});
  QCOMPARE(result.exit_code, 0);
  const QStringList lines = result.out.split('\n', Qt::SkipEmptyParts);
  QVERIFY(lines.size() >= 2);
  int marked = 0;
  int mentioning = 0;
  for (const QString& line : lines) {
    const QStringList words = line.split(' ', Qt::SkipEmptyParts);
    if (words.size() >= 2 && words[1] == "default") ++marked;
    if (line.contains("default")) ++mentioning;
  }
  QCOMPARE(marked, 1);
  QCOMPARE(mentioning, 1);
  QVERIFY(result.out.contains("linear-gaussian-example"));
}

void BpsCliTest::presetsShowRoundTripsThroughRun() {
  const Result list = Bps({"presets"});
  QString default_name;
  for (const QString& line : list.out.split('\n', Qt::SkipEmptyParts)) {
    const QStringList words = line.split(' ', Qt::SkipEmptyParts);
    if (words.size() >= 2 && words[1] == "default") default_name = words[0];
  }
  QVERIFY(!default_name.isEmpty());
  const Result show = Bps({"presets", "--show", default_name});
  QCOMPARE(show.exit_code, 0);
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(show.out.toUtf8(), &error);
  QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
  QVERIFY(document.object().contains("algorithm"));
  WriteText("shown.json", show.out.toUtf8());
  const Result run = Bps({"run", "shown.json", "--iterations", "20", "--out", "shown-run"});
  QVERIFY2(run.exit_code == 0, qPrintable(run.err));
  QCOMPARE(ReadLines(Path("shown-run/samples.csv")).size(), 1 + 21);
}

void BpsCliTest::presetsShowUnknownNameListsKnownNames() {
  const Result result = Bps({"presets", "--show", "no-such-preset"});
  QCOMPARE(result.exit_code, 2);
  QVERIFY(result.err.startsWith("bps: error: --show: "));
  QVERIFY(result.err.contains("no-such-preset"));
  QVERIFY(result.err.contains("linear-gaussian-example"));
}

void BpsCliTest::runWritesSamplesSummaryAndExperiment() {
  const Result result = Bps({"run", "--preset", "linear-gaussian-example", "--iterations", "200",
                             "--out", "lg-run"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  QVERIFY(result.out.contains("acceptance"));

  const QStringList lines = ReadLines(Path("lg-run/samples.csv"));
  QCOMPARE(lines.size(), 1 + 201);
  QCOMPARE(lines[0], QString("iteration,theta_1,theta_2,log_J_hat,log_prior,accepted,chain"));
  for (int i = 1; i < lines.size(); ++i) {
    const QStringList fields = lines[i].split(',');
    QCOMPARE(fields.size(), 7);
    QCOMPARE(fields[0].toInt(), i - 1);
    QVERIFY(fields[5] == "0" || fields[5] == "1");
    QCOMPARE(fields[6], QString("0"));  // one chain
    bool ok = false;
    fields[3].toDouble(&ok);
    QVERIFY(ok);
  }

  const QJsonObject summary = ReadJson(Path("lg-run/summary.json"));
  for (const char* key : {"acceptance_rate", "seconds", "iterations", "burn_in", "experiment",
                          "seed", "nan_count"}) {
    QVERIFY2(summary.contains(key), key);
  }
  for (const char* key : {"posterior_mean", "posterior_sd", "ess", "parameter_names"}) {
    QVERIFY2(summary[key].isArray(), key);
    QCOMPARE(summary[key].toArray().size(), 2);
  }
  QCOMPARE(summary["iterations"].toInt(), 200);
  const double acceptance = summary["acceptance_rate"].toDouble(-1.0);
  QVERIFY(acceptance >= 0.0 && acceptance <= 1.0);

  const QJsonObject experiment = ReadJson(Path("lg-run/experiment.json"));
  QCOMPARE(experiment["algorithm"].toObject()["iterations"].toInt(), 200);
  QVERIFY(LeftoverTemporaryFiles().isEmpty());
}

void BpsCliTest::runIsReproducibleFromSeed() {
  for (const QString out : {"seed-a", "seed-b"}) {
    const Result result = Bps({"run", "valid.json", "--seed", "42", "--out", out, "--quiet"});
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  }
  QCOMPARE(ReadLines(Path("seed-a/samples.csv")), ReadLines(Path("seed-b/samples.csv")));
}

void BpsCliTest::runInterruptedWritesNothing() {
  QProcess process;
  process.setWorkingDirectory(dir_.path());
  process.start(QStringLiteral(BPS_CLI_PATH),
                {"run", "--preset", "linear-gaussian-example", "--iterations", "1000000",
                 "--out", "interrupted"});
  QVERIFY(process.waitForStarted(10000));
  // The temporary files exist just before the run loop starts; wait for them, then a little
  // more so that the SIGINT handler is surely installed.
  QDir out(Path("interrupted"));
  for (int i = 0; i < 200 && out.entryList({"*.tmp-*"}, QDir::Files | QDir::Hidden).isEmpty();
       ++i) {
    QThread::msleep(25);
  }
  QVERIFY(!out.entryList({"*.tmp-*"}, QDir::Files | QDir::Hidden).isEmpty());
  QThread::msleep(200);
  QCOMPARE(::kill(static_cast<pid_t>(process.processId()), SIGINT), 0);
  QVERIFY(process.waitForFinished(30000));
  QCOMPARE(process.exitStatus(), QProcess::NormalExit);
  QCOMPARE(process.exitCode(), 130);
  QVERIFY(QString::fromUtf8(process.readAllStandardError()).contains("interrupted"));
  QVERIFY(!QFileInfo::exists(Path("interrupted")));  // created by bps, removed again
  QVERIFY(LeftoverTemporaryFiles().isEmpty());
}

void BpsCliTest::estimateWritesOneLinePerRepeat() {
  const Result result =
      Bps({"estimate", "--preset", "linear-gaussian-example", "--theta", "-1,-1", "--particles",
           "20", "--repeats", "5", "--out", "estimates.csv", "--quiet"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  const QStringList lines = ReadLines(Path("estimates.csv"));
  QCOMPARE(lines.size(), 5 + 1);
  QCOMPARE(lines[0], QString("log_J_hat"));
  for (int i = 1; i < lines.size(); ++i) {
    bool ok = false;
    const double value = lines[i].toDouble(&ok);
    QVERIFY(ok && std::isfinite(value));
  }
}

void BpsCliTest::simulateWritesCartPoleResponseAndIae() {
  const Result result =
      Bps({"simulate", "--preset", "cartpole-quadratic-default", "--theta", "73.8,15.8,10.9,12.7",
           "--noise-free", "--out", "response.csv"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  const QStringList lines = ReadLines(Path("response.csv"));
  QCOMPARE(lines[0], QString("t,phi,phi_dot,p,p_dot,a,r"));
  QCOMPARE(lines.size(), 1 + 1000);  // the LQR gain balances: no failure, the whole horizon
  QCOMPARE(lines[1].split(',')[0].toDouble(), 0.0);
  QVERIFY(qAbs(lines[2].split(',')[0].toDouble() - 0.01) < 1e-12);
  QVERIFY(result.out.contains("IAE"));
  QVERIFY(result.out.contains("phi+p+a"));
  QVERIFY(result.out.contains("failed_at: 0"));
  QVERIFY(result.out.contains("discounted return"));
}

void BpsCliTest::badInputFailsCleanly_data() {
  QTest::addColumn<QStringList>("arguments");  // "@OUT" is replaced by a fresh output path
  QTest::addColumn<QString>("field");          // must appear in the message (case-insensitive)
  QTest::addColumn<int>("exit_code");
  const QString out = "@OUT";
  const QStringList theta_ok = {"--theta", "-1,-1"};
  QTest::newRow("missing file") << QStringList{"run", "missing.json", "--out", out}
                                << "missing.json" << 1;
  QTest::newRow("malformed JSON") << QStringList{"run", "malformed.json", "--out", out} << "JSON"
                                  << 1;
  QTest::newRow("unknown key") << QStringList{"run", "unknown_key.json", "--out", out}
                               << "partciles" << 1;
  QTest::newRow("unknown type") << QStringList{"run", "unknown_type.json", "--out", out}
                                << "plant.type" << 1;
  QTest::newRow("wrong matrix size") << QStringList{"run", "wrong_size.json", "--out", out}
                                     << "algorithm.proposal_cov" << 1;
  QTest::newRow("non-PD covariance") << QStringList{"run", "not_pd.json", "--out", out}
                                     << "algorithm.prior_cov" << 1;
  QTest::newRow("particles < 1 in file") << QStringList{"run", "zero_particles.json", "--out", out}
                                         << "algorithm.particles" << 1;
  QTest::newRow("non-finite number in file")
      << QStringList{"run", "infinite_sigma.json", "--out", out} << "sigma" << 1;
  QTest::newRow("--particles 0") << (QStringList{"estimate", "valid.json", "--particles", "0",
                                                 "--out", out + ".csv"} + theta_ok)
                                 << "--particles" << 2;
  QTest::newRow("--repeats 0") << (QStringList{"estimate", "valid.json", "--repeats", "0",
                                               "--out", out + ".csv"} + theta_ok)
                               << "--repeats" << 2;
  QTest::newRow("NaN in --theta") << QStringList{"estimate", "valid.json", "--theta", "nan,1",
                                                 "--out", out + ".csv"}
                                  << "--theta" << 2;
  QTest::newRow("garbage --theta") << QStringList{"simulate", "valid.json", "--theta", "1,abc",
                                                  "--out", out + ".csv"}
                                   << "--theta" << 2;
  QTest::newRow("wrong --theta length") << QStringList{"simulate", "valid.json", "--theta",
                                                       "1,2,3", "--out", out + ".csv"}
                                        << "--theta" << 2;
  QTest::newRow("missing --theta") << QStringList{"simulate", "valid.json", "--out", out + ".csv"}
                                   << "--theta" << 2;
  QTest::newRow("unknown option") << QStringList{"run", "valid.json", "--frobnicate", "--out", out}
                                  << "--frobnicate" << 2;
  QTest::newRow("missing --out") << QStringList{"run", "valid.json"} << "--out" << 2;
  QTest::newRow("--iterations 0") << QStringList{"run", "valid.json", "--iterations", "0",
                                                 "--out", out}
                                  << "--iterations" << 2;
  QTest::newRow("--iterations 2.5") << QStringList{"run", "valid.json", "--iterations", "2.5",
                                                   "--out", out}
                                    << "--iterations" << 2;
  QTest::newRow("unknown preset") << QStringList{"run", "--preset", "no-such-preset", "--out", out}
                                  << "no-such-preset" << 2;
  QTest::newRow("file and preset") << QStringList{"run", "valid.json", "--preset",
                                                  "linear-gaussian-example", "--out", out}
                                   << "--preset" << 2;
  QTest::newRow("unknown command") << QStringList{"frobnicate"} << "frobnicate" << 2;
}

void BpsCliTest::badInputFailsCleanly() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, field);
  QFETCH(int, exit_code);
  const QString tag = QString::fromUtf8(QTest::currentDataTag())
                          .replace(QRegularExpression("[^A-Za-z0-9]+"), "_");
  const QStringList outputs = bps::testing::ReplaceOutputPlaceholders(&arguments, "bad-" + tag);
  const Result result = Bps(arguments);
  const QString problem =
      bps::testing::CleanRefusalProblem(result, exit_code, field, outputs, dir_.path());
  QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void BpsCliTest::benchQuickPrintsItsFigures() {
  const Result result = Bps({"bench", "--quick"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  for (const char* label : {"(a) rollout N = 1", "ratio rollout/scalar",
                            "(b) particle filter N = 100", "particle filter N = 1000",
                            "ns/particle-step", "ratio filter/scalar", "target >= 2.5x",
                            "1165 ns at N = 100, 215 ns at N = 1000",
                            "(c) PMMH thesis 5.2", "extrapolated to 50000 iterations",
                            "(j) bps run --preset cartpole-quadratic-n1, 2000 iterations",
                            "ratio run/scalar", "target <= 1.15",
                            "summary of 50000 samples x 4 parameters"}) {
    QVERIFY2(result.out.contains(label), label);
  }
  // Every target line ends in a verdict, and each figure printed is a number (not nan or inf:
  // a zero-time division would show as inf).
  for (const QString& line : result.out.split('\n')) {
    if (line.contains("target")) {
      QVERIFY2(line.endsWith("PASS") || line.endsWith("MISS"), qPrintable(line));
    }
    QVERIFY2(!line.contains(QRegularExpression("\\b(nan|-?inf)\\b")), qPrintable(line));
  }
}

QTEST_GUILESS_MAIN(BpsCliTest)
#include "bps_cli_test.moc"
