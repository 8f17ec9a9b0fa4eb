// `bps hw tune` end to end against bps-pantograph-emulator (a child process) over real UDP on
// loopback and a real pseudo-terminal, with fault injection (2% drops, 0.5% corruption, one
// disconnect of 0.5 s after 2 s): the session completes; episodes.csv has one episode per
// iteration; every aborted episode is an iteration of samples.csv marked not accepted whose
// state equals the previous one (an aborted episode is never a sample); every episode that
// counts has all its telemetry (no recorded sample lost). Then kill -9 of `bps hw tune` in the
// middle of a session and --resume: the run completes, and its chain starts with the killed
// run's checkpointed chain bit for bit. Also `bps hw status` and `bps hw estop-test`, whose
// figures are printed (not asserted: timing on a shared machine).

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <csignal>

#include "app/emulator/emulator_process.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace {

using bps::test::EmulatorProcess;
using bps::testing::CliResult;
using bps::testing::ReadLines;

constexpr int kHorizon = 500;  // 0.5 s episodes

CliResult Bps(const QString& directory, const QStringList& arguments, int timeout_ms = 300000) {
  return bps::testing::RunCli(QStringLiteral(BPS_CLI_PATH), directory, arguments, timeout_ms);
}

// The chapter 6 experiment with short episodes, written to DIR/short-ch6.json. Its proposal
// is 100 times narrower than the preset's (sd 3 N/m and 0.3 N s/m about the initial 100, 1):
// these tests are about the link, and the preset's wide steps reach gains so unstable that the
// emulated robot coasts out of the device's workspace box after the host's stop, where it stays
// faulted (no operator to move it back): the session then rightly stops for the operator.
QString WriteExperiment(const QString& directory, int iterations) {
  bps::Experiment experiment = bps::ParseExperiment(*bps::PresetJson("pantograph-ch6-pmmh"));
  experiment.horizon = kHorizon;
  experiment.algorithm.set_iterations(iterations);
  experiment.algorithm.As<bps::PmmhSpec>().mh.proposal_cov *= 0.01;
  const QString path = QDir(directory).filePath("short-ch6.json");
  QFile file(path);
  if (file.open(QIODevice::WriteOnly)) {
    file.write(QByteArray::fromStdString(bps::ExperimentToJson(experiment)));
  }
  return path;
}

QStringList FaultOptions() {
  return {"--drop", "0.02", "--corrupt", "0.005", "--disconnect-after", "2",
          "--disconnect-for", "0.5"};
}

// The link address of a started emulator.
QString LinkOf(const EmulatorProcess& emulator, bool pty) {
  return pty ? "serial:" + emulator.address() : "udp://" + emulator.address();
}

QJsonObject ReadJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

// The checks of a completed session's files; "" when they hold.
QString SessionProblem(const QString& out, int iterations) {
  const QStringList samples = ReadLines(QDir(out).filePath("samples.csv"));
  const QStringList episodes = ReadLines(QDir(out).filePath("episodes.csv"));
  if (samples.size() != iterations + 2) {
    return QString("samples.csv has %1 lines, expected %2").arg(samples.size()).arg(iterations + 2);
  }
  if (episodes.size() != iterations + 2) {
    return QString("episodes.csv has %1 lines, expected %2 (N = 1: one episode per iteration)")
        .arg(episodes.size()).arg(iterations + 2);
  }
  const QStringList sample_header = samples[0].split(',');
  const QStringList episode_header = episodes[0].split(',');
  const int accepted = sample_header.indexOf("accepted");
  const int outcome = episode_header.indexOf("outcome");
  const int received = episode_header.indexOf("samples");
  const int failed_step = episode_header.indexOf("failed_step");
  if (accepted < 0 || outcome < 0 || received < 0 || failed_step < 0) return "missing columns";
  for (int k = 0; k <= iterations; ++k) {
    const QStringList row = samples[k + 1].split(',');
    const QStringList episode = episodes[k + 1].split(',');
    if (episode[0].toInt() != k) return QString("episode row %1 is iteration %2").arg(k).arg(episode[0]);
    if (episode[outcome] == "aborted") {
      if (k == 0) continue;  // an aborted initial state has log J -inf (the sampler's rule)
      const QStringList previous = samples[k].split(',');
      for (int c = 1; c <= 4 + 2; ++c) {  // theta_1..4, log_J_hat, log_prior
        if (row[c] != previous[c]) {
          return QString("iteration %1 was aborted but its %2 changed").arg(k).arg(sample_header[c]);
        }
      }
      if (row[accepted] != "0") return QString("aborted iteration %1 is accepted").arg(k);
    } else {
      // No recorded sample lost: a counted episode has every tick up to its end.
      const int expected = episode[outcome] == "failed" ? episode[failed_step].toInt() : kHorizon;
      if (episode[received].toInt() < expected) {
        return QString("iteration %1 counted with %2 of %3 samples")
            .arg(k).arg(episode[received]).arg(expected);
      }
    }
  }
  return "";
}

}  // namespace

class HwTuneTest : public QObject {
  Q_OBJECT

 private:
  void TuneWithFaults(bool pty) {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const int iterations = 15;
    const QString experiment = WriteExperiment(dir.path(), iterations);
    EmulatorProcess emulator;
    QString error;
    QStringList arguments = pty ? QStringList{"--pty"} : QStringList{"--udp", "127.0.0.1:0"};
    arguments << "--experiment" << experiment << FaultOptions();
    QVERIFY2(emulator.Start(arguments, &error), qPrintable(error));
    const QString out = dir.filePath("session");
    const CliResult result =
        Bps(dir.path(), {"hw", "tune", experiment, "--link", LinkOf(emulator, pty), "--out", out});
    QVERIFY2(result.exit_code == 0, qPrintable(result.err + result.out));
    const QString problem = SessionProblem(out, iterations);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY(QFile::exists(QDir(out).filePath("summary.json")));
    QVERIFY(QFile::exists(QDir(out).filePath("experiment.json")));
    qInfo("%s", qPrintable(result.out));
  }

 private slots:
  void TuneOverUdpWithFaults() { TuneWithFaults(false); }
  void TuneOverPtyWithFaults() { TuneWithFaults(true); }

  void KilledSessionResumes() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const int iterations = 12;
    const QString experiment = WriteExperiment(dir.path(), iterations);
    EmulatorProcess emulator;
    QString error;
    QVERIFY2(emulator.Start({"--udp", "127.0.0.1:0", "--experiment", experiment}, &error),
             qPrintable(error));
    const QString link = LinkOf(emulator, false);
    const QString out = dir.filePath("session");
    const QString checkpoint = QDir(out).filePath("checkpoint.json");
    QProcess tune;
    tune.setWorkingDirectory(dir.path());
    tune.start(BPS_CLI_PATH, {"hw", "tune", experiment, "--link", link, "--out", out, "--quiet"});
    QVERIFY(tune.waitForStarted());
    // Wait (up to 2 minutes: a safety bound, not a timing claim) for a few iterations.
    int done = 0;
    for (int wait = 0; wait < 1200 && done < 4; ++wait) {
      QThread::msleep(100);
      done = ReadJson(checkpoint).value("iterations_done").toInt();
    }
    QVERIFY2(done >= 4, "the session did not reach iteration 4");
    ::kill(static_cast<pid_t>(tune.processId()), SIGKILL);
    QVERIFY(tune.waitForFinished(10000));
    const QJsonObject killed = ReadJson(checkpoint);
    const QJsonArray killed_chain = killed.value("runner").toObject().value("samples").toArray();
    QVERIFY(killed_chain.size() >= 5);
    QVERIFY(!QFile::exists(QDir(out).filePath("summary.json")));

    const CliResult resumed = Bps(dir.path(), {"hw", "tune", "--resume", out, "--link", link});
    QVERIFY2(resumed.exit_code == 0, qPrintable(resumed.err + resumed.out));
    const QString problem = SessionProblem(out, iterations);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    const QJsonArray chain = ReadJson(checkpoint).value("runner").toObject().value("samples").toArray();
    QCOMPARE(chain.size(), iterations + 1);
    for (int i = 0; i < killed_chain.size(); ++i) {
      // The JSON texts of the doubles are their shortest round-trip forms: equal text, equal bits.
      QCOMPARE(QJsonDocument(chain[i].toObject()).toJson(),
               QJsonDocument(killed_chain[i].toObject()).toJson());
    }
  }

  void StatusAndEstopTest() {
    for (const bool pty : {false, true}) {
      EmulatorProcess emulator;
      QString error;
      QVERIFY2(emulator.Start(pty ? QStringList{"--pty"} : QStringList{"--udp", "127.0.0.1:0"},
                              &error),
               qPrintable(error));
      QTemporaryDir dir;
      const CliResult status = Bps(dir.path(), {"hw", "status", "--link", LinkOf(emulator, pty)});
      QVERIFY2(status.exit_code == 0, qPrintable(status.err));
      QVERIFY2(status.out.contains("state") && status.out.contains("watchdog"),
               qPrintable(status.out));
      const CliResult estop = Bps(dir.path(), {"hw", "estop-test", "--link", LinkOf(emulator, pty),
                                               "--trials", "200", "--quiet"});
      QVERIFY2(estop.exit_code == 0, qPrintable(estop.err));
      QVERIFY2(estop.out.contains("p50") && estop.out.contains("p99"), qPrintable(estop.out));
      qInfo("%s", qPrintable(estop.out.trimmed()));
    }
  }

  void BadCommandLinesAreRefused() {
    QTemporaryDir dir;
    const CliResult no_link = Bps(dir.path(), {"hw", "status"});
    QCOMPARE(no_link.exit_code, 2);
    QVERIFY2(no_link.err.contains("--link"), qPrintable(no_link.err));
    const CliResult bad_link = Bps(dir.path(), {"hw", "status", "--link", "udp://x:99999"});
    QCOMPARE(bad_link.exit_code, 2);
    QVERIFY2(bad_link.err.contains("--link"), qPrintable(bad_link.err));
    const CliResult no_checkpoint =
        Bps(dir.path(), {"hw", "tune", "--resume", dir.path(), "--link", "udp://127.0.0.1:9"});
    QCOMPARE(no_checkpoint.exit_code, 2);
    QVERIFY2(no_checkpoint.err.contains("checkpoint"), qPrintable(no_checkpoint.err));
    const CliResult unknown = Bps(dir.path(), {"hw", "fly"});
    QCOMPARE(unknown.exit_code, 2);
  }
};

QTEST_GUILESS_MAIN(HwTuneTest)
#include "hw_tune_test.moc"
