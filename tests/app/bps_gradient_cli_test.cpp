// End-to-end tests of the policy-gradient side of the bps command line (issue 3, point 3):
// `bps gradient`, `bps run` of a gradient experiment, `bps compare` and the gradient figure of
// `bps bench`. Each test runs the built executable with QProcess and checks its files, its
// output and its exit status. Speed is never asserted (`bps bench` runs only in its quick form).
// The comparison runs the thesis' 5.2 quadratic group with --iterations 5 and 2 runs: the
// equal-load iteration counts no longer hold, but every code path (PMMH and gradient runs,
// curves, test runs, table) is exercised in about a second.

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

// The comparison group of the thesis' 5.2 quadratic-reward experiment (resources/presets).
constexpr char kGroup[] = "thesis-5.2-quadratic";

// A small linear-Gaussian experiment (as in bps_cli_test.cpp), cheap enough for many episodes.
QJsonObject LinearGaussianExperiment(const QString& algorithm) {
  const char* text = R"({
    "name": "gradient-cli-test",
    "plant": {"type": "linear_gaussian", "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0], [0.05]],
              "W": [[1e-4, 0], [0, 4e-4]], "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
    "policy": {"type": "linear_gaussian", "sigma": 0.5},
    "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]]},
    "horizon": 50, "gamma": 0.99, "kappa": 1.0, "seed": 7})";
  QJsonObject root = QJsonDocument::fromJson(text).object();
  if (algorithm == "pmmh") {
    root["algorithm"] = QJsonDocument::fromJson(R"({"type": "pmmh", "iterations": 20,
        "particles": 10, "proposal_cov": [[0.1, 0], [0, 0.1]],
        "initial_theta": [-1.0, -1.0]})").object();
  } else {
    QJsonObject spec = QJsonDocument::fromJson(R"({"iterations": 10, "episodes": 20,
        "eps": 0.01, "initial_theta": [-1.0, -1.0]})").object();
    spec["type"] = algorithm;
    root["algorithm"] = spec;
  }
  return root;
}

// Every field of a CSV data line parses as a finite number.
bool AllFinite(const QString& line) {
  for (const QString& field : line.split(',')) {
    bool ok = false;
    const double value = field.toDouble(&ok);
    if (!ok || !std::isfinite(value)) return false;
  }
  return true;
}

}  // namespace

class BpsGradientCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void helpPrintsUsage();
  void gradientWritesOneLinePerRepeat_data();
  void gradientWritesOneLinePerRepeat();
  void gradientIsReproducibleFromSeed();
  void badInputFailsCleanly_data();
  void badInputFailsCleanly();
  void runGradientExperimentWritesLearningCurve();
  void runGradientPresetWithIterationsOverride();
  void runGradientInterruptedWritesNothing();
  void compareWritesCurvesTableAndRuns();
  void simulateStartsFromGivenInitialState();
  void benchQuickPrintsGradientFigure();

 private:
  using Result = bps::testing::CliResult;

  Result Bps(const QStringList& arguments, int timeout_ms = 60000);
  QString Path(const QString& name) const { return dir_.filePath(name); }
  void WriteJson(const QString& name, const QJsonObject& object);
  QStringList LeftoverTemporaryFiles() const;

  QTemporaryDir dir_;
  QStringList group_presets_;     // of kGroup, from `bps compare --list`
  QStringList group_algorithms_;  // their algorithm types, same order
};

BpsGradientCliTest::Result BpsGradientCliTest::Bps(const QStringList& arguments, int timeout_ms) {
  return bps::testing::RunCli(QStringLiteral(BPS_CLI_PATH), dir_.path(), arguments, timeout_ms);
}

void BpsGradientCliTest::WriteJson(const QString& name, const QJsonObject& object) {
  QFile file(Path(name));
  QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

QStringList BpsGradientCliTest::LeftoverTemporaryFiles() const {
  return bps::testing::LeftoverTemporaryFiles(dir_.path());
}

void BpsGradientCliTest::initTestCase() {
  QVERIFY(dir_.isValid());
  QVERIFY2(QFileInfo(QStringLiteral(BPS_CLI_PATH)).isExecutable(), BPS_CLI_PATH);
  WriteJson("lg_pmmh.json", LinearGaussianExperiment("pmmh"));
  WriteJson("lg_enac.json", LinearGaussianExperiment("enac"));
  WriteJson("lg_gpomdp.json", LinearGaussianExperiment("gpomdp"));

  // `bps compare --list`: a group name on its own line, then "  PRESET  ALGORITHM" lines.
  const Result list = Bps({"compare", "--list"});
  QVERIFY2(list.exit_code == 0, qPrintable(list.err));
  bool in_group = false;
  for (const QString& line : list.out.split('\n', Qt::SkipEmptyParts)) {
    if (!line.startsWith(' ')) {
      in_group = line.trimmed() == kGroup;
      continue;
    }
    const QStringList words = line.split(' ', Qt::SkipEmptyParts);
    if (in_group && words.size() == 2) {
      group_presets_ << words[0];
      group_algorithms_ << words[1];
    }
  }
  QVERIFY2(group_presets_.size() >= 2, qPrintable(list.out));
  QVERIFY2(group_algorithms_.contains("pmmh") && group_algorithms_.contains("enac"),
           qPrintable(list.out));
}

void BpsGradientCliTest::helpPrintsUsage() {
  for (const QString command : {"gradient", "compare", "run", "bench"}) {
    const Result help = Bps({command, "--help"});
    QCOMPARE(help.exit_code, 0);
    QVERIFY2(help.out.startsWith("Usage: bps " + command), qPrintable(help.out));
  }
  const Result main_help = Bps({"--help"});
  QVERIFY(main_help.out.contains("gradient"));
  QVERIFY(main_help.out.contains("compare"));
}

void BpsGradientCliTest::gradientWritesOneLinePerRepeat_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<int>("dimension");
  QTest::addColumn<int>("repeats");
  QTest::newRow("linear-Gaussian gpomdp")
      << QStringList{"lg_pmmh.json", "--method", "gpomdp", "--theta", "-1,-0.5", "--episodes",
                     "50", "--repeats", "6"}
      << 2 << 6;
  QTest::newRow("linear-Gaussian reinforce, no baseline")
      << QStringList{"lg_pmmh.json", "--method", "reinforce", "--baseline", "none", "--theta",
                     "-1,-0.5", "--episodes", "50", "--repeats", "4"}
      << 2 << 4;
  // --method defaults to the experiment's gradient algorithm.
  QTest::newRow("linear-Gaussian, the experiment's enac")
      << QStringList{"lg_enac.json", "--theta", "-1,-0.5", "--episodes", "20", "--repeats", "3"}
      << 2 << 3;
  QTest::newRow("cart-pole enac at the LQR gain")
      << QStringList{"--preset", "cartpole-quadratic-n1", "--method", "enac", "--theta",
                     "73.8,15.8,10.9,12.7", "--episodes", "10", "--repeats", "3"}
      << 4 << 3;
}

void BpsGradientCliTest::gradientWritesOneLinePerRepeat() {
  QFETCH(QStringList, arguments);
  QFETCH(int, dimension);
  QFETCH(int, repeats);
  const QString out = QString("gradient-%1.csv")
                          .arg(QString::fromUtf8(QTest::currentDataTag())
                                   .replace(QRegularExpression("[^A-Za-z0-9]+"), "_"));
  const Result result = Bps(QStringList{"gradient"} + arguments + QStringList{"--out", out,
                                                                             "--quiet"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  const QStringList lines = ReadLines(Path(out));
  QCOMPARE(lines.size(), 1 + repeats);
  QStringList header;
  for (int k = 1; k <= dimension; ++k) header << QString("g_%1").arg(k);
  QCOMPARE(lines[0], header.join(','));
  for (int i = 1; i < lines.size(); ++i) {
    QCOMPARE(lines[i].split(',').size(), dimension);
    QVERIFY2(AllFinite(lines[i]), qPrintable(lines[i]));
  }
  QVERIFY(result.out.contains("std. error"));
}

void BpsGradientCliTest::gradientIsReproducibleFromSeed() {
  for (const QString out : {"seed-a.csv", "seed-b.csv"}) {
    const Result result = Bps({"gradient", "lg_pmmh.json", "--method", "gpomdp", "--theta",
                               "-1,-0.5", "--episodes", "20", "--repeats", "3", "--seed", "42",
                               "--out", out, "--quiet"});
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  }
  QCOMPARE(ReadLines(Path("seed-a.csv")), ReadLines(Path("seed-b.csv")));
  const Result other = Bps({"gradient", "lg_pmmh.json", "--method", "gpomdp", "--theta",
                            "-1,-0.5", "--episodes", "20", "--repeats", "3", "--seed", "43",
                            "--out", "seed-c.csv", "--quiet"});
  QVERIFY2(other.exit_code == 0, qPrintable(other.err));
  QVERIFY(ReadLines(Path("seed-a.csv")) != ReadLines(Path("seed-c.csv")));
}

void BpsGradientCliTest::badInputFailsCleanly_data() {
  QTest::addColumn<QStringList>("arguments");  // "@OUT" is replaced by a fresh output path
  QTest::addColumn<QString>("field");          // must appear in the message (case-insensitive)
  QTest::addColumn<int>("exit_code");
  const QStringList gradient = {"gradient", "lg_pmmh.json", "--out", "@OUT.csv"};
  const QStringList theta = {"--theta", "-1,-1"};
  QTest::newRow("unknown --method")
      << (gradient + theta + QStringList{"--method", "sarsa"}) << "--method" << 2;
  QTest::newRow("missing --method on a PMMH experiment") << (gradient + theta) << "--method" << 2;
  QTest::newRow("--episodes 0")
      << (gradient + theta + QStringList{"--method", "gpomdp", "--episodes", "0"})
      << "--episodes" << 2;
  QTest::newRow("--repeats 0")
      << (gradient + theta + QStringList{"--method", "gpomdp", "--repeats", "0"})
      << "--repeats" << 2;
  QTest::newRow("wrong --theta length")
      << (gradient + QStringList{"--method", "enac", "--theta", "1,2,3"}) << "--theta" << 2;
  QTest::newRow("missing --theta") << (gradient + QStringList{"--method", "enac"}) << "--theta"
                                   << 2;
  QTest::newRow("unknown --baseline")
      << (gradient + theta + QStringList{"--method", "reinforce", "--baseline", "average"})
      << "--baseline" << 2;
  QTest::newRow("missing --out")
      << QStringList{"gradient", "lg_pmmh.json", "--method", "enac", "--theta", "-1,-1"}
      << "--out" << 2;
  QTest::newRow("run: --particles on a gradient experiment")
      << QStringList{"run", "lg_enac.json", "--particles", "10", "--out", "@OUT"}
      << "--particles" << 2;
  QTest::newRow("run: --episodes on a PMMH experiment")
      << QStringList{"run", "lg_pmmh.json", "--episodes", "10", "--out", "@OUT"} << "--episodes"
      << 2;
  QTest::newRow("compare: unknown group")
      << QStringList{"compare", "no-such-group", "--out", "@OUT"} << "no-such-group" << 2;
  QTest::newRow("compare: missing group") << QStringList{"compare", "--out", "@OUT"} << "GROUP"
                                          << 2;
  QTest::newRow("compare: --runs 0")
      << QStringList{"compare", kGroup, "--runs", "0", "--out", "@OUT"} << "--runs" << 2;
  QTest::newRow("compare: missing --out") << QStringList{"compare", kGroup} << "--out" << 2;
  QTest::newRow("simulate: wrong --initial-state length")
      << QStringList{"simulate", "lg_pmmh.json", "--theta", "-1,-1", "--initial-state", "0.1",
                     "--out", "@OUT.csv"}
      << "--initial-state" << 2;
}

void BpsGradientCliTest::badInputFailsCleanly() {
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

void BpsGradientCliTest::runGradientExperimentWritesLearningCurve() {
  const Result result = Bps({"run", "lg_gpomdp.json", "--out", "lg-gpomdp-run"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  QVERIFY(result.err.contains("average return"));  // the progress line
  QVERIFY(result.out.contains("learning.csv"));
  // One row per iteration 1..K: the experiment asks for 10.
  const QStringList lines = ReadLines(Path("lg-gpomdp-run/learning.csv"));
  QCOMPARE(lines.size(), 1 + 10);
  QCOMPARE(lines[0], QString("iteration,theta_1,theta_2,average_return,step_size,chain"));
  for (int i = 1; i < lines.size(); ++i) {
    QCOMPARE(lines[i].split(',')[0].toInt(), i);
    QVERIFY2(AllFinite(lines[i]), qPrintable(lines[i]));
  }
  // Iteration 1 runs at the initial theta.
  QCOMPARE(lines[1].split(',')[1].toDouble(), -1.0);
  const QJsonObject summary = ReadJson(Path("lg-gpomdp-run/summary.json"));
  QCOMPARE(summary["method"].toString(), QString("gpomdp"));
  QCOMPARE(summary["iterations"].toInt(), 10);
  QVERIFY(summary["complete"].toBool());
  QVERIFY(QFileInfo::exists(Path("lg-gpomdp-run/experiment.json")));
  QVERIFY(!QFileInfo::exists(Path("lg-gpomdp-run/samples.csv")));
}

void BpsGradientCliTest::runGradientPresetWithIterationsOverride() {
  const int index = group_algorithms_.indexOf("enac");
  QVERIFY(index >= 0);
  const QString preset = group_presets_[index];
  const Result result = Bps({"run", "--preset", preset, "--iterations", "3", "--seed", "5",
                             "--out", "enac-run", "--quiet"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  QVERIFY(result.err.isEmpty());  // --quiet

  // Header plus iterations 1, 2, 3 (no iteration 0: the first row is the initial theta's batch).
  const QStringList lines = ReadLines(Path("enac-run/learning.csv"));
  QCOMPARE(lines.size(), 1 + 3);
  QCOMPARE(lines[0], QString("iteration,theta_1,theta_2,theta_3,theta_4,average_return,"
                             "step_size,chain"));
  for (int i = 1; i <= 3; ++i) {
    QCOMPARE(lines[i].split(',')[0].toInt(), i);
    QCOMPARE(lines[i].split(',').size(), 8);
  }

  const QJsonObject summary = ReadJson(Path("enac-run/summary.json"));
  QVERIFY(summary["complete"].toBool());
  QCOMPARE(summary["iterations"].toInt(), 3);
  QCOMPARE(summary["method"].toString(), QString("enac"));
  QCOMPARE(summary["seed"].toInt(), 5);
  for (const char* key : {"final_average_return", "seconds", "skipped_updates"}) {
    QVERIFY2(summary[key].isDouble(), key);
  }
  for (const char* key : {"final_theta", "parameter_names"}) {
    QVERIFY2(summary[key].isArray(), key);
    QCOMPARE(summary[key].toArray().size(), 4);
  }
  // The last row's average return is the summary's final one.
  QCOMPARE(lines[3].split(',')[5].toDouble(), summary["final_average_return"].toDouble());

  const QJsonObject experiment = ReadJson(Path("enac-run/experiment.json"));
  QCOMPARE(experiment["algorithm"].toObject()["type"].toString(), QString("enac"));
  QCOMPARE(experiment["algorithm"].toObject()["iterations"].toInt(), 3);
  QCOMPARE(experiment["seed"].toInt(), 5);
  QVERIFY(LeftoverTemporaryFiles().isEmpty());
}

void BpsGradientCliTest::runGradientInterruptedWritesNothing() {
  QProcess process;
  process.setWorkingDirectory(dir_.path());
  process.start(QStringLiteral(BPS_CLI_PATH),
                {"run", "lg_enac.json", "--iterations", "1000000", "--out", "interrupted"});
  QVERIFY(process.waitForStarted(10000));
  QDir out(Path("interrupted"));
  for (int i = 0; i < 200 && out.entryList({"*.tmp-*"}, QDir::Files | QDir::Hidden).isEmpty();
       ++i) {
    QThread::msleep(25);
  }
  QVERIFY(!out.entryList({"*.tmp-*"}, QDir::Files | QDir::Hidden).isEmpty());
  QThread::msleep(200);  // the SIGINT handler is installed just after the files are opened
  QCOMPARE(::kill(static_cast<pid_t>(process.processId()), SIGINT), 0);
  QVERIFY(process.waitForFinished(30000));
  QCOMPARE(process.exitStatus(), QProcess::NormalExit);
  QCOMPARE(process.exitCode(), 130);
  QVERIFY(QString::fromUtf8(process.readAllStandardError()).contains("interrupted"));
  QVERIFY(!QFileInfo::exists(Path("interrupted")));
  QVERIFY(LeftoverTemporaryFiles().isEmpty());
}

void BpsGradientCliTest::compareWritesCurvesTableAndRuns() {
  const int runs = 2;
  const int iterations = 5;
  const Result result = Bps({"compare", kGroup, "--runs", QString::number(runs), "--iterations",
                             QString::number(iterations), "--out", "cmp"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  const int presets = group_presets_.size();

  // Each run's own files, as `bps run` writes them.
  for (int p = 0; p < presets; ++p) {
    for (int k = 1; k <= runs; ++k) {
      const QString run = QString("cmp/%1/run_%2/").arg(group_presets_[p]).arg(k);
      QVERIFY2(ReadJson(Path(run + "summary.json"))["complete"].toBool(), qPrintable(run));
      // Draws from a posterior (PMMH, tempered SMC) or an optimiser's path.
      const bool mcmc = group_algorithms_[p] == "pmmh" || group_algorithms_[p] == "smc_tempered";
      const QString curve = mcmc ? "samples.csv" : "learning.csv";
      QVERIFY2(QFileInfo::exists(Path(run + curve)), qPrintable(run + curve));
      QCOMPARE(ReadJson(Path(run + "experiment.json"))["seed"].toInteger(),
               ReadJson(Path(QString("cmp/%1/run_1/experiment.json").arg(group_presets_[p])))
                       ["seed"].toInteger() + (k - 1));
    }
  }

  // curves.csv: long format, PMMH iterations 0..N, tempered SMC stages 0..N (the quadratic
  // reward takes 8 or more stages to reach beta = 1, so N = 5 stops at the cap), gradient 1..N.
  const QStringList curves = ReadLines(Path("cmp/curves.csv"));
  QCOMPARE(curves[0], QString("preset,algorithm,quantity,iteration,rollouts,mean,sd,runs"));
  int expected_rows = 0;
  for (const QString& algorithm : group_algorithms_) {
    const bool from_zero = algorithm == "pmmh" || algorithm == "smc_tempered";
    expected_rows += from_zero ? iterations + 1 : iterations;
  }
  QCOMPARE(curves.size(), 1 + expected_rows);
  for (int i = 1; i < curves.size(); ++i) {
    const QStringList fields = curves[i].split(',');
    QCOMPARE(fields.size(), 8);
    QVERIFY(group_presets_.contains(fields[0]));
    const bool mcmc = fields[1] == "pmmh" || fields[1] == "smc_tempered";
    QCOMPARE(fields[2], QString(mcmc ? "log_J_hat" : "average_return"));
    QCOMPARE(fields[7].toInt(), runs);
    bool ok = false;
    fields[5].toDouble(&ok);
    QVERIFY2(ok, qPrintable(curves[i]));
  }

  // comparison.csv: one row per preset; test_runs.csv: one per run.
  const QStringList comparison = ReadLines(Path("cmp/comparison.csv"));
  QCOMPARE(comparison.size(), 1 + presets);
  for (const char* column : {"iae_phi_mean", "iae_total_sd", "sum_total_mean", "balanced",
                             "thesis_table_5_3"}) {
    QVERIFY2(comparison[0].split(',').contains(column), column);
  }
  QCOMPARE(ReadLines(Path("cmp/test_runs.csv")).size(), 1 + presets * runs);

  // The printed table: both sums, every algorithm, the thesis' values beside them.
  for (const char* text : {"without dt", "IAE = sum_t |x_t| dt", "phi+p+a", "balanced",
                           "thesis 5.3", "378.2"}) {
    QVERIFY2(result.out.contains(text), text);
  }
  for (const QString& preset : group_presets_) QVERIFY(result.out.contains(preset));
  // Progress names the preset and the run.
  QVERIFY2(result.err.contains(QString("run %1/%2").arg(runs).arg(runs)), qPrintable(result.err));
  QVERIFY(LeftoverTemporaryFiles().isEmpty());
}

// The test run of `bps compare` can be reproduced by hand: simulate from its initial state.
void BpsGradientCliTest::simulateStartsFromGivenInitialState() {
  const Result result =
      Bps({"simulate", "--preset", "cartpole-quadratic-n1", "--theta", "73.8,15.8,10.9,12.7",
           "--noise-free", "--initial-state", "0.17453292519943295,0,0,0", "--out",
           "from-10deg.csv"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  const QStringList lines = ReadLines(Path("from-10deg.csv"));
  QCOMPARE(lines.size(), 1 + 1000);
  const QStringList first = lines[1].split(',');
  QCOMPARE(first[1].toDouble(), 0.17453292519943295);  // phi, exactly as given
  QCOMPARE(first[3].toDouble(), 0.0);                  // p
}

void BpsGradientCliTest::benchQuickPrintsGradientFigure() {
  const Result result = Bps({"bench", "--quick"});
  QVERIFY2(result.exit_code == 0, qPrintable(result.err));
  for (const char* label : {"(a) rollout N = 1", "(c) PMMH thesis 5.2",
                            "(d) gradient batch, 100 episodes", "x RunEpisode",
                            "ratio gradient/plain", "target >= 0.85"}) {
    QVERIFY2(result.out.contains(label), label);
  }
  QVERIFY(QRegularExpression("ratio gradient/plain: +[0-9.]+ +target >= 0\\.85 +(PASS|MISS)")
              .match(result.out)
              .hasMatch());
}

QTEST_GUILESS_MAIN(BpsGradientCliTest)
#include "bps_gradient_cli_test.moc"
