#include "hw_test_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "atomic_output_file.h"
#include "link/host/atomic_file.h"
#include "link/host/episode_log.h"
#include "rollout/random.h"
#include "time_response_csv.h"

namespace bps::cli {

namespace {

constexpr double kMetresPerMillimetre = 1e-3;

// Keeps the first `steps` steps of `trajectory`.
void Truncate(Trajectory& trajectory, int steps) {
  trajectory.states.resize(static_cast<std::size_t>(steps) * trajectory.state_dim);
  trajectory.actions.resize(static_cast<std::size_t>(steps) * trajectory.action_dim);
  trajectory.rewards.resize(static_cast<std::size_t>(steps));
}

// m, or null when not finite (JSON has no NaN).
nlohmann::json Metres(double millimetres) {
  if (!std::isfinite(millimetres)) return nullptr;
  return millimetres * kMetresPerMillimetre;
}

}  // namespace

DeviceTestRun RunDeviceTestRun(const ExperimentModel& model, link::DeviceEpisodeSource& source,
                               const Eigen::VectorXd& theta) {
  DeviceTestRun run;
  run.theta = theta;
  // Noise-free: the device adds no exploration noise, so the seed drawn from here is unused;
  // fixed anyway so that the run does not depend on the session's generator.
  Rng rng(model.experiment().seed);
  EpisodeRequest request;
  request.noise_free = true;
  const EpisodeOutcome outcome = source.Run(theta.data(), request, rng, &run.trajectory);
  run.status = outcome.status;
  run.cause = source.last_entry().cause;
  run.failed_step = outcome.aborted() ? 0 : outcome.failed_at;
  if (outcome.aborted()) {
    run.trajectory = Trajectory{};
  } else if (outcome.failed_at > 0 && outcome.failed_at < run.trajectory.steps()) {
    Truncate(run.trajectory, outcome.failed_at);  // the frozen steps are no measurements
  }
  const std::optional<PlanarTracking> tracking = model.plant().task().tracking;
  if (outcome.aborted() || !tracking) {
    PlanarTracking none;  // indices -1: NaN figures
    run.tracking = ComputeTracking(run.trajectory, none);
  } else {
    run.tracking = ComputeTracking(run.trajectory, *tracking);
  }
  return run;
}

std::string DescribeDeviceTestRun(const DeviceTestRun& run) {
  char text[256];
  if (run.aborted()) {
    std::snprintf(text, sizeof text, "test run on the device: aborted (%s): no RMSE",
                  run.cause.c_str());
  } else if (run.status == EpisodeStatus::kFailed) {
    std::snprintf(text, sizeof text,
                  "test run on the device: RMSE %.3g mm over %d ticks, failed at tick %d (%s)",
                  run.tracking.rmse_mm, run.ticks(), run.failed_step, run.cause.c_str());
  } else {
    std::snprintf(text, sizeof text, "test run on the device: RMSE %.3g mm over %d ticks, %s",
                  run.tracking.rmse_mm, run.ticks(), link::EpisodeStatusName(run.status));
  }
  return text;
}

std::string DeviceTestRunJson(const DeviceTestRun& run) {
  nlohmann::json json;
  json["outcome"] = link::EpisodeStatusName(run.status);
  json["cause"] = run.cause;
  json["ticks"] = run.ticks();
  json["failed_step"] = run.failed_step;
  json["rmse_m"] = Metres(run.tracking.rmse_mm);
  json["rmse_x_m"] = Metres(run.tracking.rmse_x_mm);
  json["rmse_y_m"] = Metres(run.tracking.rmse_y_mm);
  json["theta"] = std::vector<double>(run.theta.data(), run.theta.data() + run.theta.size());
  return json.dump();
}

void WriteDeviceTestRun(const std::string& directory, const ExperimentModel& model,
                        const DeviceTestRun& run) {
  const std::filesystem::path dir(directory);
  if (!run.aborted()) {
    AtomicOutputFile csv((dir / "test_run.csv").string());
    WriteTimeResponseCsv(csv.file(), run.trajectory, model.plant());
    csv.Commit();
  }
  const std::string summary_path = (dir / "summary.json").string();
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(link::ReadWholeFile(summary_path));
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(summary_path + ": not JSON (" + error.what() + ")");
  }
  if (!summary.is_object()) throw std::runtime_error(summary_path + ": not a JSON object");
  summary["device_test_run"] = nlohmann::json::parse(DeviceTestRunJson(run));
  // The same form as run/run_writer.cpp's RunSummaryJson (sorted keys, indent 2).
  link::WriteFileAtomically(summary_path, summary.dump(2) + "\n");
}

}  // namespace bps::cli
