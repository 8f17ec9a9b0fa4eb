#pragma once
/// The test run that ends `bps hw tune` (thesis chapter 6: "RMSE 4.88 mm" for one noise-free
/// 5 s run with the learned gains): one noise-free episode on the device with the session's
/// point estimate (ExperimentRunner::PointEstimate(), what `bps run` reports), through the
/// session's own DeviceEpisodeSource, recorded from its telemetry, and its tracking RMSE
/// sqrt(mean_t (e_x,t^2 + e_y,t^2)) (metrics/tracking.h).
///
/// Its files in the session's directory: test_run.csv (the time response, as
/// `bps simulate --out` writes it: time_response_csv.h; one row per measured tick) and a
/// "device_test_run" object added to summary.json:
///   {"outcome": "completed"|"failed"|"aborted", "cause": the episode log's word,
///    "ticks": measured ticks the RMSE is over, "failed_step": 1-based or 0,
///    "rmse_m": m, null when aborted, "rmse_x_m", "rmse_y_m": likewise, "theta": [...]}
/// An aborted test run writes no test_run.csv and no RMSE.

#include <string>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "link/host/device_episode_source.h"
#include "metrics/tracking.h"
#include "rollout/episode.h"

namespace bps::cli {

struct DeviceTestRun {
  EpisodeStatus status = EpisodeStatus::kAborted;
  std::string cause;       ///< the episode log's cause ("none", "failure", "link_lost", ...)
  int failed_step = 0;     ///< 1-based, 0 if none
  Eigen::VectorXd theta;   ///< the gains it ran with
  /// The measured ticks (a failed run's frozen steps after the failure are cut off); empty
  /// when aborted.
  Trajectory trajectory;
  TrackingMetrics tracking;  ///< over `trajectory`; NaN when aborted

  int ticks() const { return trajectory.steps(); }
  bool aborted() const { return status == EpisodeStatus::kAborted; }
};

/// Runs the test episode on `source` (the model's own, so its log records it) with `theta`.
/// `model` is the session's. Never throws for an episode that went wrong: that is the outcome.
DeviceTestRun RunDeviceTestRun(const ExperimentModel& model, link::DeviceEpisodeSource& source,
                               const Eigen::VectorXd& theta);

/// "test run on the device: RMSE 1.23 mm over 5000 ticks, completed" (or failed at tick K, or
/// "aborted (CAUSE): no RMSE").
std::string DescribeDeviceTestRun(const DeviceTestRun& run);

/// The summary.json object described above, as JSON text.
std::string DeviceTestRunJson(const DeviceTestRun& run);

/// Adds `run` as "device_test_run" to DIR/summary.json (rewritten atomically, the rest as it
/// was) and, unless aborted, writes DIR/test_run.csv. Throws std::runtime_error naming the
/// file on an I/O failure or an unreadable summary.json.
void WriteDeviceTestRun(const std::string& directory, const ExperimentModel& model,
                        const DeviceTestRun& run);

}  // namespace bps::cli
