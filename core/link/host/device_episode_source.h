#pragma once
/// Episodes on the pantograph over the link (SPEC.md 8; thesis chapter 6, Alg. 10/11): an
/// EpisodeSource whose Run() makes the device ready, homes it, sends the gains, starts the
/// episode, collects its telemetry (asking again for lost samples after the EpisodeEnd) and
/// computes the return on the host from the telemetry with the experiment's own Reward
/// (telemetry_return.h), exactly as the simulator would for that trajectory.
///
/// Outcomes (rollout/episode_source.h):
///  - completed: all `horizon` ticks arrived (resends included), no failure;
///  - failed: the reward's region or the plant's IsFailure at tick t in the telemetry; the
///    host sends StopEpisode at once, and the return includes the failure reward as in
///    simulation. A valid estimate.
///  - aborted, no estimate: link lost (kLinkLost), e-stop (kEmergencyStop), a device fault
///    such as its workspace box or its watchdog, or telemetry still missing after the resends
///    (kDeviceError), an operator's StopEpisode (kOperatorStop). Nothing is guessed.
///
/// Readiness before each episode: connected (waits up to connect_timeout for the client to
/// reconnect), then by the device's state: idle -> Enable; faulted by its watchdog (the link was
/// lost) -> ClearFault, Enable; faulted by its own limits (workspace, singularity, sensor: a bad
/// gain's run, torques already zero) -> cleared likewise up to Options::max_fault_clears times in
/// a row; an e-stop, or a fault past that limit -> not cleared: the episode is aborted and
/// operator_needed() says why (the session stops for the operator); running (a stale episode)
/// -> StopEpisode; then Home and wait for the homed flag.
///
/// Every episode is logged (episode_log.h) at the log's current iteration. The exploration
/// noise is drawn on the device from a seed this source draws from `rng` (one draw per started
/// episode), so a resumed session draws the same seeds. One thread at a time; the link's
/// handlers only copy into this object's buffers under its mutex.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "link/host/device_link.h"
#include "link/host/episode_log.h"
#include "link/host/telemetry_return.h"
#include "rollout/episode_source.h"

namespace bps {

class PantographPlant;
class TaskSpacePdPolicy;

namespace link {

class DeviceEpisodeSource final : public EpisodeSource {
 public:
  struct Options {
    int connect_timeout_ms = 10000;  ///< wait for a lost link to come back before aborting
    int command_timeout_ms = 3000;   ///< a device state change we wait for (enable, clear)
    int home_timeout_ms = 15000;     ///< homing to cw
    int end_margin_ms = 2000;        ///< beyond the episode's duration, for its EpisodeEnd
    int resend_timeout_ms = 300;     ///< per round of ResendTelemetry
    int resend_rounds = 3;
    /// Clear the device's own limit faults (workspace, singularity, sensor) before the next
    /// episode, at most max_fault_clears times in a row without a homed, ready device between
    /// them; then, or with false, they wait for the operator. An e-stop is never cleared.
    bool clear_device_faults = true;
    int max_fault_clears = 3;
    /// Before homing, wait (at most settle_timeout_ms) for telemetry showing both joints
    /// slower than rest_speed (rad/s).
    int settle_timeout_ms = 2000;
    double rest_speed = 0.05;
    bool IsValid(std::string* error) const;
  };

  /// The experiment's plant must be the pantograph and its policy the task-space PD (their
  /// gains are what the device runs); throws ExperimentError naming the field otherwise.
  /// `model`, `link` and `log` (may be null) must outlive the source. Build it with
  /// ExperimentModel's factory constructor so that the model's episodes run here.
  DeviceEpisodeSource(const ExperimentModel& model, DeviceLink& link, EpisodeLog* log,
                      Options options);
  DeviceEpisodeSource(const ExperimentModel& model, DeviceLink& link, EpisodeLog* log)
      : DeviceEpisodeSource(model, link, log, Options{}) {}
  ~DeviceEpisodeSource() override;

  double gamma() const override;
  int horizon() const override;
  const Policy& policy() const override;

  /// True after an episode met a state the source will not clear on its own (e-stop latched,
  /// a fault other than the watchdog's): the session should stop for the operator. Cleared by
  /// the next episode that finds the device usable (the operator cleared and re-enabled it).
  bool operator_needed() const;
  /// Why, in words ("the device is e-stopped: clear the fault and enable it, then resume").
  std::string operator_message() const;
  /// The latest episode's log entry.
  EpisodeLogEntry last_entry() const;

 private:
  EpisodeOutcome DoRun(const double* theta, const EpisodeRequest& request, Rng& rng,
                       Trajectory* recording) override;
  // Returns "" when the device is ready and homed, else the abort cause; sets *reason.
  std::string MakeReady(AbortReason* reason);
  void WaitForRest();
  bool WaitFor(const std::function<bool(const LinkHealth&)>& condition, int timeout_ms);
  EpisodeOutcome Finish(EpisodeLogEntry& entry, EpisodeOutcome outcome,
                        std::chrono::steady_clock::time_point start);

  const ExperimentModel& model_;
  const PantographPlant& plant_;
  DeviceLink& link_;
  EpisodeLog* log_;
  Options options_;
  std::uint32_t next_episode_id_ = 1;
  int cleared_in_a_row_ = 0;  // limit faults cleared since the device was last ready
  bool operator_needed_ = false;
  std::string operator_message_;
  EpisodeLogEntry last_entry_;

  // Filled by the link's handlers.
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::uint32_t episode_id_ = 0;        // the episode being collected, 0 none
  std::vector<TelemetrySample> ticks_;  // [tick - 1]
  std::vector<char> have_;
  int received_ = 0;
  int resent_ = 0;
  bool resending_ = false;
  bool ended_ = false;
  EpisodeEnd end_;
  double latest_speed_ = 0.0;  // max |q_dot| of the latest sample, rad/s
  std::chrono::steady_clock::time_point latest_time_;
  int telemetry_handler_ = -1;
  int end_handler_ = -1;
};

}  // namespace link
}  // namespace bps
