#pragma once
/// A tuning session: an experiment's learning run (ExperimentRunner, PMMH for chapter 6) over
/// its episode source, checkpointed into a directory after every iteration, so that a crash,
/// kill -9 or power loss at any moment loses at most the episode that was running, and Resume()
/// continues exactly where the session stopped: the resumed chain is the one an uninterrupted
/// session would have produced for the same episode results (same generator state, same stored
/// estimate, same proposal state).
///
/// The same object serves `bps hw tune` and the workbench (which drives it from its worker
/// thread, like any ExperimentRunner): Start() or Resume(), then Step() until done(); the
/// caller stops between steps. Nothing here knows that the source is a device.
///
/// The checkpoint, DIR/checkpoint.json, written atomically (atomic_file.h):
///   {"format": "bps-tuning-checkpoint", "version": 1,
///    "experiment": the experiment (ExperimentToJson), "iterations_done": K,
///    "runner": ExperimentRunner::SaveCheckpoint() (the chain, every record so far),
///    "episodes": the episode log (EpisodeLog::ToJson)}

#include <functional>
#include <memory>
#include <string>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "link/host/episode_log.h"

namespace bps::link {

inline constexpr char kCheckpointFile[] = "checkpoint.json";

class TuningSession {
 public:
  /// `model` (its episode source included) and `log` (the log that source appends to; may be
  /// null, then no episodes are logged) must outlive the session. `directory` must exist.
  /// Throws ExperimentError for an experiment whose algorithm cannot be checkpointed.
  TuningSession(const ExperimentModel& model, std::string directory, EpisodeLog* log);
  ~TuningSession();
  TuningSession(const TuningSession&) = delete;
  TuningSession& operator=(const TuningSession&) = delete;

  /// Whether `directory` holds a checkpoint.
  static bool HasCheckpoint(const std::string& directory);
  /// The experiment a checkpoint was made for (to build the model a resumed session needs).
  /// Throws std::runtime_error naming the file when there is none or it is unreadable.
  static Experiment CheckpointExperiment(const std::string& directory);

  /// A new session: the runner's Initialize() (PMMH: the initial state's episode, iteration
  /// 0), then the first checkpoint.
  void Start();
  /// Continues from the directory's checkpoint. Throws std::runtime_error when there is none,
  /// it is unreadable, or it was made for another experiment (the message says which).
  void Resume();
  /// One iteration, then the checkpoint. Requires Start() or Resume() and !done().
  const IterationRecord& Step();
  bool done() const;

  int iterations_done() const { return runner_->iterations_done(); }
  int iterations_total() const { return runner_->iterations_total(); }
  ExperimentRunner& runner() { return *runner_; }
  const ExperimentRunner& runner() const { return *runner_; }
  const std::string& directory() const { return directory_; }
  std::string checkpoint_path() const;

 private:
  void WriteCheckpoint();

  const ExperimentModel& model_;
  std::string directory_;
  EpisodeLog* log_;
  std::unique_ptr<ExperimentRunner> runner_;
  bool started_ = false;
};

}  // namespace bps::link
