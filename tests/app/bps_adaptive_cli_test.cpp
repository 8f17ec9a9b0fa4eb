// End to end: `bps run` of an experiment file with "adaptive": true (adaptive MCMC, thesis
// Alg. 8) writes samples.csv with a scale column, summary.json with the adaptation object and
// experiment.json with the adaptive keys resolved, and prints the adaptation line; a file with
// an adaptive key but no "adaptive": true is refused, naming the key. Runs the built
// executable with QProcess; nothing is timed.

#include <cmath>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace {

using bps::testing::ReadJson;
using bps::testing::ReadLines;

// A small linear-Gaussian experiment (d = 2) with a short adaptive chain.
QJsonObject AdaptiveExperiment() {
  const char* text = R"({
    "name": "adaptive-cli-test",
    "plant": {"type": "linear_gaussian", "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0], [0.05]],
              "W": [[1e-4, 0], [0, 4e-4]], "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
    "policy": {"type": "linear_gaussian", "sigma": 0.5},
    "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]]},
    "horizon": 30, "gamma": 0.99, "kappa": 1.0, "seed": 7,
    "algorithm": {"type": "pmmh", "chains": 1, "iterations": 200, "particles": 5,
                  "proposal_cov": [[0.01, 0], [0, 0.01]], "initial_theta": [-1.0, -1.0],
                  "adaptive": true, "pre_run": 50}})";
  return QJsonDocument::fromJson(text).object();
}

bool WriteJson(const QString& path, const QJsonObject& object) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return false;
  return file.write(QJsonDocument(object).toJson()) > 0;
}

}  // namespace

class BpsAdaptiveCliTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void RunWritesTheAdaptation() {
    QVERIFY(WriteJson(dir_.filePath("adaptive.json"), AdaptiveExperiment()));
    const auto result = bps::testing::RunCli(BPS_CLI_PATH, dir_.path(),
                                             {"run", "adaptive.json", "--out", "run"}, 120000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    // The report's adaptation line.
    QVERIFY2(result.out.contains("adaptive MCMC: final scale"), qPrintable(result.out));
    QVERIFY2(result.out.contains("50-iteration pre-run"), qPrintable(result.out));

    const QDir run(dir_.filePath("run"));
    const QStringList lines = ReadLines(run.filePath("samples.csv"));
    QCOMPARE(lines.size(), 1 + 201);
    const QStringList header = lines.front().split(',');
    const qsizetype scale_column = header.indexOf("scale");
    QVERIFY2(scale_column > 0, qPrintable(lines.front()));
    QVERIFY(header.contains("log_J_hat") && header.contains("accepted"));
    // The pre-run's rows (0..50) keep the starting scale 2.38^2 / 2; the adaptation moves it.
    const double start = 2.38 * 2.38 / 2;
    for (int row = 1; row <= 51; ++row) {
      QCOMPARE(lines[row].split(',').value(scale_column).toDouble(), start);
    }
    const double last = lines.back().split(',').value(scale_column).toDouble();
    QVERIFY(std::isfinite(last) && last > 0.0 && last != start);

    const QJsonObject summary = ReadJson(run.filePath("summary.json"));
    QVERIFY(summary.contains("adaptation"));
    const QJsonObject adaptation = summary.value("adaptation").toObject();
    for (const char* key : {"pre_run", "target_acceptance", "step_exponent", "jitter",
                            "freeze_after", "final_scale", "final_mean", "final_covariance",
                            "acceptance_pre_run", "acceptance_after_pre_run"}) {
      QVERIFY2(adaptation.contains(key), key);
    }
    QCOMPARE(adaptation.value("pre_run").toInt(), 50);
    QCOMPARE(adaptation.value("target_acceptance").toDouble(), 0.234);
    const QJsonArray covariance = adaptation.value("final_covariance").toArray();
    QCOMPARE(covariance.size(), 2);
    QCOMPARE(covariance[0].toArray().size(), 2);
    QCOMPARE(covariance[0].toArray()[1].toDouble(), covariance[1].toArray()[0].toDouble());
    QVERIFY(covariance[0].toArray()[0].toDouble() > 0.0);
    // final_scale is the scale the last proposal used next: the last row's scale moved on
    // by one more Robbins-Monro step, so the two are close but the summary's is its own.
    QVERIFY(std::abs(adaptation.value("final_scale").toDouble() / last - 1.0) < 0.5);
    const double after = adaptation.value("acceptance_after_pre_run").toDouble();
    QVERIFY(after >= 0.0 && after <= 1.0);

    // experiment.json: the adaptive keys, initial_scale resolved; it runs again as written.
    const QJsonObject written = ReadJson(run.filePath("experiment.json"));
    const QJsonObject algorithm = written.value("algorithm").toObject();
    QCOMPARE(algorithm.value("adaptive").toBool(), true);
    QCOMPARE(algorithm.value("initial_scale").toDouble(), start);
    QCOMPARE(algorithm.value("step_exponent").toDouble(), 0.6);
    const auto again = bps::testing::RunCli(
        BPS_CLI_PATH, dir_.path(), {"run", "run/experiment.json", "--out", "again", "--quiet"},
        120000);
    QVERIFY2(again.exit_code == 0, qPrintable(again.err));
    QCOMPARE(ReadLines(dir_.filePath("again/samples.csv")), lines);
  }

  void AdaptiveKeyWithoutTheFlagIsRefused() {
    QJsonObject experiment = AdaptiveExperiment();
    QJsonObject algorithm = experiment.value("algorithm").toObject();
    algorithm.remove("adaptive");
    experiment.insert("algorithm", algorithm);
    QVERIFY(WriteJson(dir_.filePath("no_flag.json"), experiment));
    const auto result = bps::testing::RunCli(BPS_CLI_PATH, dir_.path(),
                                             {"run", "no_flag.json", "--out", "refused"}, 60000);
    const QString problem = bps::testing::CleanRefusalProblem(
        result, 1, "algorithm.pre_run", {"refused"}, dir_.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(result.err.contains("\"adaptive\": true"), qPrintable(result.err));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(BpsAdaptiveCliTest)
#include "bps_adaptive_cli_test.moc"
