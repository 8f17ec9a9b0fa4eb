// A tuning session checkpointed after every iteration and resumed (link/host/tuning_session.h):
// the resumed chain is, bit for bit, the chain of a session that never stopped, for the same
// episode results (a scripted device that aborts chosen episodes; tests/core/rollout/
// fake_episode_source.h), also when the crash came in the middle of an iteration (the state on
// disk is the last complete iteration's); the episode log survives; a checkpoint of another
// experiment, a missing one and a corrupt one are refused with a message naming the file.

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>

#include "core/rollout/fake_episode_source.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "link/host/atomic_file.h"
#include "link/host/episode_log.h"
#include "link/host/tuning_session.h"

namespace bps {
namespace {

using link::EpisodeLog;
using link::TuningSession;

constexpr int kIterations = 40;

// Chapter 6 with 0.2 s episodes: fast, and the chain still moves (kappa 0.01).
Experiment ShortChapter6() {
  Experiment experiment = ParseExperiment(*PresetJson("pantograph-ch6-pmmh"));
  experiment.horizon = 200;
  experiment.seed = 3;
  experiment.algorithm.set_iterations(kIterations);
  return experiment;
}

// The scripted device with each episode logged at the session's iteration, as the device
// source logs them. With N = 1 episode k is iteration k's (0 the initial state), so a source
// for a session resumed after iteration K aborts the episodes {a - K - 1 : a in aborted}.
class LoggedScriptedSource final : public EpisodeSource {
 public:
  LoggedScriptedSource(const EpisodeModel& model, std::set<int> aborted, EpisodeLog* log)
      : inner_(model, std::move(aborted)), log_(log) {}
  double gamma() const override { return inner_.gamma(); }
  int horizon() const override { return inner_.horizon(); }
  const Policy& policy() const override { return inner_.policy(); }

 private:
  EpisodeOutcome DoRun(const double* theta, const EpisodeRequest& request, Rng& rng,
                       Trajectory* recording) override {
    const EpisodeOutcome outcome = inner_.Run(theta, request, rng, recording);
    link::EpisodeLogEntry entry;
    entry.iteration = log_->iteration();
    entry.episode_id = log_->NextEpisodeId();
    entry.theta.assign(theta, theta + 4);
    entry.status = outcome.status;
    entry.cause = outcome.aborted() ? "emergency_stop" : "none";
    entry.discounted_return = outcome.discounted_return;
    entry.failed_step = outcome.failed_at;
    log_->Append(entry);
    return outcome;
  }

  testing::ScriptedDeviceSource inner_;
  EpisodeLog* log_;
};

// A model whose source is the logged scripted device; aborted episodes shifted for a session
// that resumes after `resumed_after` iterations (-1: a new session).
std::unique_ptr<ExperimentModel> MakeModel(const Experiment& experiment, EpisodeLog* log,
                                           int resumed_after) {
  const std::set<int> aborted_iterations = {0, 4, 9, 10, 17, 31};
  std::set<int> aborted;
  for (int iteration : aborted_iterations) {
    if (iteration > resumed_after) aborted.insert(iteration - resumed_after - 1);
  }
  return std::make_unique<ExperimentModel>(experiment, [&](const ExperimentModel& model) {
    return std::make_unique<LoggedScriptedSource>(model.episode(), aborted, log);
  });
}

void CompareRecords(const ExperimentRunner& a, const ExperimentRunner& b) {
  QCOMPARE(a.records().size(), b.records().size());
  for (std::size_t i = 0; i < a.records().size(); ++i) {
    const IterationRecord& x = a.records()[i];
    const IterationRecord& y = b.records()[i];
    QCOMPARE(x.iteration, y.iteration);
    QVERIFY2(x.theta == y.theta, qPrintable(QString("theta differs at row %1").arg(i)));
    // Bit for bit: the resumed chain is the same chain; -inf == -inf holds too.
    QVERIFY2(x.objective == y.objective, qPrintable(QString("log J differs at row %1").arg(i)));
    QCOMPARE(x.accepted, y.accepted);
    QVERIFY(x.values == y.values);
  }
}

class TuningSessionTest : public QObject {
  Q_OBJECT

 private slots:
  void ResumedSessionEqualsUninterrupted() {
    const Experiment experiment = ShortChapter6();
    QTemporaryDir whole_dir, split_dir;
    EpisodeLog whole_log, split_log;
    const auto whole_model = MakeModel(experiment, &whole_log, -1);
    TuningSession whole(*whole_model, whole_dir.path().toStdString(), &whole_log);
    whole.Start();
    while (!whole.done()) whole.Step();

    {
      const auto model = MakeModel(experiment, &split_log, -1);
      TuningSession first(*model, split_dir.path().toStdString(), &split_log);
      first.Start();
      for (int k = 0; k < 12; ++k) first.Step();
    }  // the process ends here
    EpisodeLog resumed_log;
    const auto model = MakeModel(experiment, &resumed_log, 12);
    TuningSession second(*model, split_dir.path().toStdString(), &resumed_log);
    second.Resume();
    QCOMPARE(second.iterations_done(), 12);
    while (!second.done()) second.Step();
    CompareRecords(whole.runner(), second.runner());
    QCOMPARE(resumed_log.ToCsv(4), whole_log.ToCsv(4));
    // The checkpoints on disk agree too (chain, generator, log).
    QCOMPARE(link::ReadWholeFile(second.checkpoint_path()),
             link::ReadWholeFile(whole.checkpoint_path()));
  }

  void AbortedEpisodesAreLoggedAndKeepTheState() {
    const Experiment experiment = ShortChapter6();
    QTemporaryDir dir;
    EpisodeLog log;
    const auto model = MakeModel(experiment, &log, -1);
    TuningSession session(*model, dir.path().toStdString(), &log);
    session.Start();
    while (!session.done()) session.Step();
    const std::vector<link::EpisodeLogEntry> entries = log.entries();
    const std::vector<IterationRecord>& records = session.runner().records();
    QCOMPARE(entries.size(), records.size());  // N = 1: one episode per iteration
    int aborted = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      QCOMPARE(entries[i].iteration, static_cast<int>(i));
      if (entries[i].status != EpisodeStatus::kAborted || i == 0) continue;
      ++aborted;
      // No sample from an aborted episode: the state and its estimate are the previous ones.
      QVERIFY(records[i].theta == records[i - 1].theta);
      QVERIFY(records[i].objective == records[i - 1].objective);
      QVERIFY(!records[i].accepted);
    }
    QCOMPARE(aborted, 5);  // iterations 4, 9, 10, 17, 31
    QCOMPARE(log.NextEpisodeId(), static_cast<std::uint32_t>(kIterations + 2));
  }

  void CrashMidIterationResumesFromTheLastCheckpoint() {
    const Experiment experiment = ShortChapter6();
    QTemporaryDir whole_dir, crash_dir;
    EpisodeLog whole_log, crash_log;
    const auto whole_model = MakeModel(experiment, &whole_log, -1);
    TuningSession whole(*whole_model, whole_dir.path().toStdString(), &whole_log);
    whole.Start();
    while (!whole.done()) whole.Step();

    const std::string checkpoint =
        (std::filesystem::path(crash_dir.path().toStdString()) / link::kCheckpointFile).string();
    std::string saved;
    {
      const auto model = MakeModel(experiment, &crash_log, -1);
      TuningSession crashed(*model, crash_dir.path().toStdString(), &crash_log);
      crashed.Start();
      for (int k = 0; k < 20; ++k) crashed.Step();
      saved = link::ReadWholeFile(checkpoint);
      crashed.Step();  // iteration 21 ran its episode, then the process died before...
    }
    link::WriteFileAtomically(checkpoint, saved);  // ...its checkpoint replaced the old one
    EpisodeLog resumed_log;
    const auto model = MakeModel(experiment, &resumed_log, 20);
    TuningSession resumed(*model, crash_dir.path().toStdString(), &resumed_log);
    resumed.Resume();
    while (!resumed.done()) resumed.Step();
    CompareRecords(whole.runner(), resumed.runner());
  }

  void ResumeRefusesWhatDoesNotFit() {
    const Experiment experiment = ShortChapter6();
    QTemporaryDir dir;
    const std::string directory = dir.path().toStdString();
    EpisodeLog log;
    const auto model = MakeModel(experiment, &log, -1);
    {
      TuningSession session(*model, directory, &log);
      QVERIFY(!TuningSession::HasCheckpoint(directory));
      QVERIFY_THROWS_EXCEPTION(std::runtime_error, session.Resume());  // none yet
      session.Start();
      session.Step();
    }
    QVERIFY(TuningSession::HasCheckpoint(directory));
    QCOMPARE(TuningSession::CheckpointExperiment(directory).horizon, 200);

    Experiment other = experiment;
    other.kappa = 0.02;
    EpisodeLog other_log;
    const auto other_model = MakeModel(other, &other_log, 1);
    TuningSession mismatched(*other_model, directory, &other_log);
    try {
      mismatched.Resume();
      QFAIL("resumed another experiment's checkpoint");
    } catch (const std::runtime_error& error) {
      QVERIFY2(std::string(error.what()).find("another experiment") != std::string::npos,
               error.what());
    }

    // More iterations than the checkpoint's experiment had is allowed (a longer session).
    Experiment longer = experiment;
    longer.algorithm.set_iterations(kIterations + 10);
    EpisodeLog longer_log;
    const auto longer_model = MakeModel(longer, &longer_log, 1);
    TuningSession extended(*longer_model, directory, &longer_log);
    extended.Resume();
    QCOMPARE(extended.iterations_total(), kIterations + 10);

    const std::string path = extended.checkpoint_path();
    std::string text = link::ReadWholeFile(path);
    text.resize(text.size() / 2);  // a torn file (what the atomic write prevents)
    link::WriteFileAtomically(path, text);
    EpisodeLog torn_log;
    const auto torn_model = MakeModel(experiment, &torn_log, 1);
    TuningSession torn(*torn_model, directory, &torn_log);
    try {
      torn.Resume();
      QFAIL("resumed a torn checkpoint");
    } catch (const std::runtime_error& error) {
      QVERIFY2(std::string(error.what()).find(path) != std::string::npos, error.what());
    }
  }
};

}  // namespace
}  // namespace bps

QTEST_APPLESS_MAIN(bps::TuningSessionTest)
#include "tuning_session_test.moc"
