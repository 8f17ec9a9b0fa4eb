// `bps run` of an "smc_tempered" experiment file end to end (issue 13): a small run writes
// samples.csv (the final population, with its weight column), stages.csv, populations.csv,
// summary.json and experiment.json, lists them on its "wrote" line and leaves no temporary
// file; --particles and --iterations reach the run; --format cmdstan adds output_1.csv with
// the weight__ column; a file with a bad algorithm key is refused with the key's JSON path,
// exit status 1 and nothing written. Runs the built executable; nothing is timed.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "support/cli_files.h"
#include "support/cli_runner.h"

using bps::testing::ReadJson;
using bps::testing::ReadLines;

namespace {

// The two-gain linear-Gaussian problem of the samplers' tests (TwoGainExperiment) with a
// small population; `algorithm` is merged into the section.
QByteArray SmcFile(const QJsonObject& algorithm) {
  QJsonObject section = QJsonDocument::fromJson(R"({"type": "smc_tempered", "population": 40,
      "moves": 2, "prior_mean": [0, 0], "prior_cov": [[1, 0], [0, 1]]})").object();
  for (auto it = algorithm.begin(); it != algorithm.end(); ++it) section[it.key()] = it.value();
  QJsonObject file = QJsonDocument::fromJson(R"({"name": "smc-cli", "seed": 5,
      "plant": {"type": "linear_gaussian", "A": [[1.0, 0.2], [0.0, 0.9]], "B": [[0.25], [0.5]],
                "W": [[0.01, 0.0], [0.0, 0.01]], "m0": [1.0, 1.0],
                "S0": [[0.25, 0.0], [0.0, 0.25]], "dt": 1.0},
      "policy": {"type": "linear_gaussian", "sigma": 0.3},
      "reward": {"type": "quadratic", "Q": [[1.0, 0.0], [0.0, 0.5]], "C": [[0.1]]},
      "horizon": 10, "gamma": 1.0, "kappa": 0.5})").object();
  file["algorithm"] = section;
  return QJsonDocument(file).toJson();
}

}  // namespace

class BpsSmcCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void RunWritesTheSmcFiles() {
    Write("smc.json", SmcFile({}));
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(), {"run", "smc.json", "--particles", "2", "--out", "run"},
        120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY2(result.out.contains(
                 "wrote run/{samples.csv,stages.csv,populations.csv,summary.json,"
                 "experiment.json}"),
             qPrintable(result.out));
    QVERIFY2(result.out.contains("posterior of the final population (40 weighted particles"),
             qPrintable(result.out));
    const QDir run(dir_.filePath("run"));
    QVERIFY(bps::testing::LeftoverTemporaryFiles(run.path()).isEmpty());

    const QJsonObject summary = ReadJson(run.filePath("summary.json"));
    QVERIFY(summary.value("complete").toBool());
    QVERIFY(summary.value("final_beta_reached").toBool());
    QCOMPARE(summary.value("particles").toInt(), 2);  // --particles reached the run
    QCOMPARE(summary.value("population").toInt(), 40);
    QVERIFY(std::isfinite(summary.value("log_evidence").toDouble()));
    const int stages = summary.value("stages").toInt();
    QVERIFY(stages >= 1);
    QCOMPARE(summary.value("stage_table").toArray().size(), stages + 1);

    const QStringList samples = ReadLines(run.filePath("samples.csv"));
    QCOMPARE(samples.size(), 41);  // header + M
    QCOMPARE(samples.front(), QString("iteration,theta_1,theta_2,stage,particle,weight,"
                                      "log_J_hat,log_prior,beta,ess,acceptance,log_evidence,"
                                      "chain"));
    // Every row is the final stage's, with weight 1/M.
    for (int i = 1; i < samples.size(); ++i) {
      const QStringList fields = samples[i].split(',');
      QCOMPARE(fields[3].toInt(), stages);
      QCOMPARE(fields[5].toDouble(), 1.0 / 40);
      QCOMPARE(fields[8].toDouble(), 1.0);
    }
    const QStringList stage_rows = ReadLines(run.filePath("stages.csv"));
    QCOMPARE(stage_rows.size(), stages + 2);
    QVERIFY(stage_rows.front().startsWith("stage,beta,ess,capped,moves,accepted"));
    QCOMPARE(ReadLines(run.filePath("populations.csv")).size(), 40 * (stages + 1) + 1);

    const QJsonObject algorithm =
        ReadJson(run.filePath("experiment.json")).value("algorithm").toObject();
    QCOMPARE(algorithm.value("type").toString(), QString("smc_tempered"));
    QCOMPARE(algorithm.value("particles").toInt(), 2);
  }

  void IterationsCapTheStages() {
    Write("capped.json", SmcFile({{"target_ess", 0.95}}));
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(), {"run", "capped.json", "--iterations", "1", "--out", "capped"},
        120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY2(result.out.contains("stopped at the stage limit (stages = 1)"),
             qPrintable(result.out));
    const QJsonObject summary = ReadJson(QDir(dir_.filePath("capped")).filePath("summary.json"));
    QVERIFY(!summary.value("final_beta_reached").toBool());
    QCOMPARE(summary.value("stages").toInt(), 1);
  }

  void CmdStanFormatWritesTheWeights() {
    Write("cmdstan.json", SmcFile({}));
    const auto result = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(),
        {"run", "cmdstan.json", "--format", "cmdstan", "--quiet", "--out", "cmdstan"}, 120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY2(result.out.contains("{samples.csv,output_1.csv,stages.csv,populations.csv,"),
             qPrintable(result.out));
    const QDir run(dir_.filePath("cmdstan"));
    QVERIFY(!run.exists("output_2.csv"));
    QStringList data;
    bool has_algorithm = false;
    for (const QString& line : ReadLines(run.filePath("output_1.csv"))) {
      if (line.simplified() == "# algorithm = smc_tempered") has_algorithm = true;
      if (!line.startsWith('#') && !line.isEmpty()) data.push_back(line);
    }
    QVERIFY(has_algorithm);
    QCOMPARE(data.front(), QString("lp__,accept_stat__,log_J_hat__,weight__,k_s1,k_s2"));
    QCOMPARE(data.size(), 41);  // the final population's 40 draws
    // The draws are samples.csv's rows: the same gains.
    const QStringList samples = ReadLines(run.filePath("samples.csv"));
    const QStringList draw = data[1].split(','), row = samples[1].split(',');
    QCOMPARE(draw[4].toDouble(), row[1].toDouble());
    QCOMPARE(draw[5].toDouble(), row[2].toDouble());
    QCOMPARE(draw[3].toDouble(), 1.0 / 40);
  }

  void BadFileIsRefused_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("field");
    QTest::newRow("population 1") << "population" << "1" << "algorithm.population";
    QTest::newRow("target_ess 1.5") << "target_ess" << "1.5" << "algorithm.target_ess";
    QTest::newRow("schedule short") << "schedule" << "[0.2, 0.5]" << "algorithm.schedule";
    QTest::newRow("schedule decreasing") << "schedule" << "[0.6, 0.3, 1]"
                                         << "algorithm.schedule[1]";
    QTest::newRow("rho 1") << "rho" << "1" << "algorithm.rho";
    QTest::newRow("moves text") << "moves" << "\"five\"" << "algorithm.moves";
    QTest::newRow("unknown key") << "chains" << "2" << "chains";
  }

  void BadFileIsRefused() {
    QFETCH(QString, key);
    QFETCH(QString, value);
    QFETCH(QString, field);
    const QJsonValue parsed =
        QJsonDocument::fromJson(("{\"v\": " + value + "}").toUtf8()).object().value("v");
    const QString tag = QString::fromUtf8(QTest::currentDataTag()).replace(' ', '_');
    Write(tag + ".json", SmcFile({{key, parsed}}));
    const auto result = bps::testing::RunCli(BPS_CLI_PATH, dir_.path(),
                                             {"run", tag + ".json", "--out", "bad-" + tag}, 60000);
    const QString problem = bps::testing::CleanRefusalProblem(result, 1, field,
                                                              {"bad-" + tag}, dir_.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

 private:
  void Write(const QString& name, const QByteArray& text) {
    QFile file(dir_.filePath(name));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(text);
  }

  QTemporaryDir dir_;
};

QTEST_MAIN(BpsSmcCliTest)
#include "bps_smc_cli_test.moc"
