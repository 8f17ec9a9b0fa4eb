#pragma once
/// The chapter 6 tuning session over the link in the workbench (issue 15, point 5): the same
/// sampler and the same RunController, RunBuffer and plots as a simulated run, with the
/// episodes on the device (link/host/device_episode_source.h) and a checkpoint after every
/// iteration (link/host/tuning_session.h), so that a session continues after a crash or a
/// restart with Resume.
///
/// Make() builds the run for RunController::StartRunner: the model (its episode source the
/// device) and a runner that steps the TuningSession, so that every Step() also writes the
/// checkpoint. The things the model refers to (the device link's adapter, the episode logs)
/// live here, in an object that must outlive every run started from it (MainWindow declares it
/// before its RunController).
///
/// When the device needs the operator (an e-stop is latched, a fault the source will not clear
/// on its own), operator_needed() says so and why; the main window then pauses the run. Until
/// it does, the runner waits 250 ms before each further step, so that a latched device does not
/// run through the session's iterations as a string of aborted episodes.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "link/host/device_link.h"
#include "link/host/episode_log.h"
#include "link/host/link_client.h"

namespace bps::workbench {

class HardwareTuning {
 public:
  /// `client` must outlive this object.
  explicit HardwareTuning(bps::link::LinkClient& client);
  ~HardwareTuning();

  struct Run {
    std::unique_ptr<const bps::ExperimentModel> model;
    std::unique_ptr<bps::ExperimentRunner> runner;
    bps::Experiment experiment;  ///< the session's (the checkpoint's when resumed)
    int iterations_done = 0;     ///< at the start (resumed: the checkpoint's)
  };
  /// A session of `experiment` checkpointed into `directory` (created if needed), or, with
  /// `resume`, the one whose checkpoint is there (its own experiment, not `experiment`). Throws
  /// ExperimentError (not the pantograph with task-space PD, an algorithm that cannot be
  /// checkpointed) or std::runtime_error (no checkpoint to resume, a checkpoint where a new
  /// session was asked for, an unreadable one), with a message naming what is wrong.
  Run Make(const bps::Experiment& experiment, const std::string& directory, bool resume);

  /// Thread-safe (the runner sets it on the worker thread).
  bool operator_needed() const;
  std::string operator_message() const;

  struct Status {
    mutable std::mutex mutex;
    bool operator_needed = false;
    std::string message;
  };

 private:
  std::unique_ptr<bps::link::DeviceLink> device_;
  std::vector<std::unique_ptr<bps::link::EpisodeLog>> logs_;  // one per session, kept
  std::shared_ptr<Status> status_ = std::make_shared<Status>();
};

}  // namespace bps::workbench
