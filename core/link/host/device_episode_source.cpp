#include "link/host/device_episode_source.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "plants/pantograph/pantograph.h"
#include "policies/task_space_pd_policy.h"
#include "rollout/reward.h"

namespace bps::link {

namespace {

using Clock = std::chrono::steady_clock;

// After the last tick (or the failure tick) arrived, how long to wait for the EpisodeEnd
// before asking the device's state instead: ten device heartbeats' worth of frames.
constexpr int kEndGraceMs = 500;

const PantographPlant& AsPantograph(const ExperimentModel& model) {
  const auto* plant = dynamic_cast<const PantographPlant*>(&model.plant());
  if (plant == nullptr) {
    throw ExperimentError("plant.type", "the hardware link drives the pantograph, not '" +
                                            model.experiment().plant.type() + "'");
  }
  if (dynamic_cast<const TaskSpacePdPolicy*>(&model.policy()) == nullptr) {
    throw ExperimentError("policy.type", "the device runs the task-space PD law (task_space_pd), "
                                         "not '" + model.experiment().policy.type() + "'");
  }
  return *plant;
}

// The log's word for a device fault: the protocol's name, except that a host stop seen here
// (one the session did not send for a failure) is the operator's.
std::string CauseWord(FaultCause cause) {
  return cause == FaultCause::kHostStop ? "operator_stop" : FaultCauseName(cause);
}

AbortReason ReasonOf(FaultCause cause) {
  switch (cause) {
    case FaultCause::kEmergencyStop: return AbortReason::kEmergencyStop;
    case FaultCause::kWatchdog: return AbortReason::kLinkLost;
    case FaultCause::kHostStop:
    case FaultCause::kDisabled: return AbortReason::kOperatorStop;
    default: return AbortReason::kDeviceError;
  }
}

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool Connected(const LinkHealth& health) { return health.link == LinkState::kConnected; }

}  // namespace

bool DeviceEpisodeSource::Options::IsValid(std::string* error) const {
  const std::pair<const char*, int> fields[] = {
      {"connect_timeout_ms", connect_timeout_ms}, {"command_timeout_ms", command_timeout_ms},
      {"home_timeout_ms", home_timeout_ms},       {"end_margin_ms", end_margin_ms},
      {"resend_timeout_ms", resend_timeout_ms},   {"resend_rounds", resend_rounds},
      {"max_fault_clears", max_fault_clears},     {"settle_timeout_ms", settle_timeout_ms}};
  for (const auto& [name, value] : fields) {
    if (value < 0) {
      if (error != nullptr) *error = std::string(name) + ": must be >= 0, got " +
                                     std::to_string(value);
      return false;
    }
  }
  if (!(rest_speed > 0.0)) {
    if (error != nullptr) *error = "rest_speed: must be > 0 rad/s";
    return false;
  }
  return true;
}

DeviceEpisodeSource::DeviceEpisodeSource(const ExperimentModel& model, DeviceLink& link,
                                         EpisodeLog* log, Options options)
    : model_(model), plant_(AsPantograph(model)), link_(link), log_(log), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("DeviceEpisodeSource: " + error);
  telemetry_handler_ = link_.AddTelemetryHandler([this](const Telemetry& telemetry) {
    std::lock_guard lock(mutex_);
    if (telemetry.count > 0) {
      const TelemetrySample& last = telemetry.samples[std::min<int>(telemetry.count,
                                                                    kMaxSamplesPerTelemetry) - 1];
      latest_speed_ = std::max(std::abs(last.q1_dot), std::abs(last.q2_dot));
      latest_time_ = Clock::now();
    }
    if (telemetry.episode_id == 0 || telemetry.episode_id != episode_id_) return;
    for (int i = 0; i < telemetry.count && i < kMaxSamplesPerTelemetry; ++i) {
      const std::int64_t tick = static_cast<std::int64_t>(telemetry.first_tick) + i;
      if (tick < 1 || tick > static_cast<std::int64_t>(ticks_.size())) continue;
      if (have_[tick - 1]) continue;  // a duplicate (a resend of one that did arrive)
      ticks_[tick - 1] = telemetry.samples[i];
      have_[tick - 1] = 1;
      ++received_;
      if (resending_) ++resent_;
    }
    changed_.notify_all();
  });
  end_handler_ = link_.AddEpisodeEndHandler([this](const EpisodeEnd& end) {
    std::lock_guard lock(mutex_);
    if (end.episode_id == 0 || end.episode_id != episode_id_) return;
    end_ = end;
    ended_ = true;
    changed_.notify_all();
  });
}

DeviceEpisodeSource::~DeviceEpisodeSource() {
  link_.RemoveHandler(telemetry_handler_);
  link_.RemoveHandler(end_handler_);
}

double DeviceEpisodeSource::gamma() const { return model_.experiment().gamma; }
int DeviceEpisodeSource::horizon() const { return model_.experiment().horizon; }
const Policy& DeviceEpisodeSource::policy() const { return model_.policy(); }

bool DeviceEpisodeSource::operator_needed() const { return operator_needed_; }
std::string DeviceEpisodeSource::operator_message() const { return operator_message_; }
EpisodeLogEntry DeviceEpisodeSource::last_entry() const { return last_entry_; }

bool DeviceEpisodeSource::WaitFor(const std::function<bool(const LinkHealth&)>& condition,
                                  int timeout_ms) {
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    if (condition(link_.health())) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string DeviceEpisodeSource::MakeReady(AbortReason* reason) {
  *reason = AbortReason::kLinkLost;
  if (!WaitFor(Connected, options_.connect_timeout_ms)) return "link_lost";
  // Each command moves the state machine one step (faulted -> idle -> ready -> homed), and a
  // cleared fault may come back while homing: room for every allowed clear's three steps.
  const int rounds = 4 * (options_.max_fault_clears + 2);
  for (int round = 0; round < rounds; ++round) {
    const LinkHealth health = link_.health();
    if (!Connected(health)) {
      if (!WaitFor(Connected, options_.connect_timeout_ms)) return "link_lost";
      continue;
    }
    switch (health.device_state) {
      case DeviceState::kEStopped:
        operator_needed_ = true;
        operator_message_ =
            "the device is e-stopped (latched): release it, clear the fault and enable it, "
            "then resume the session";
        *reason = AbortReason::kEmergencyStop;
        return "emergency_stop";
      case DeviceState::kFaulted:
        if (health.fault == FaultCause::kNone) {
          // The state came with telemetry or an Ack; the cause comes with the next heartbeat.
          WaitFor([](const LinkHealth& h) { return h.fault != FaultCause::kNone ||
                                                   h.device_state != DeviceState::kFaulted; },
                  200);
          continue;
        }
        if (health.fault != FaultCause::kWatchdog &&
            (!options_.clear_device_faults || cleared_in_a_row_ >= options_.max_fault_clears)) {
          operator_needed_ = true;
          operator_message_ = "the device is faulted (" + CauseWord(health.fault) +
                              "): check the robot, clear the fault, then resume the session";
          *reason = AbortReason::kDeviceError;
          return CauseWord(health.fault);
        }
        // The watchdog fault of a lost link is ours to clear; so, within limits, are the
        // device's own limits tripped by a learning run's bad gains (its torques are zero).
        if (health.fault != FaultCause::kWatchdog) ++cleared_in_a_row_;
        if (!link_.ClearFault().ok()) continue;
        WaitFor([](const LinkHealth& h) { return h.device_state == DeviceState::kIdle; },
                options_.command_timeout_ms);
        continue;
      case DeviceState::kIdle:
        if (!link_.Enable().ok()) continue;
        WaitFor([](const LinkHealth& h) { return h.device_state == DeviceState::kReady; },
                options_.command_timeout_ms);
        continue;
      case DeviceState::kRunning:
        link_.StopEpisode(next_episode_id_ - 1);  // ours, from before a crash or loss
        WaitFor([](const LinkHealth& h) { return h.device_state != DeviceState::kRunning; },
                options_.command_timeout_ms);
        continue;
      case DeviceState::kHoming:
        WaitFor([](const LinkHealth& h) { return h.device_state != DeviceState::kHoming; },
                options_.home_timeout_ms);
        continue;
      case DeviceState::kReady:
        break;
    }
    if ((health.flags & kFlagHomed) != 0) {
      cleared_in_a_row_ = 0;
      operator_needed_ = false;
      operator_message_.clear();
      return "";
    }
    // Home from rest: after a failed run the robot may still be moving fast, and homing
    // from there can carry it out of the device's box. Holding (ready) brakes it.
    WaitForRest();
    if (!link_.Home().ok()) continue;
    WaitFor(
        [](const LinkHealth& h) {
          return !Connected(h) || (h.device_state != DeviceState::kHoming &&
                                   (h.device_state != DeviceState::kReady ||
                                    (h.flags & kFlagHomed) != 0));
        },
        options_.home_timeout_ms);
  }
  const LinkHealth health = link_.health();
  if (!Connected(health)) return "link_lost";
  *reason = AbortReason::kDeviceError;
  return "not_ready";
}

void DeviceEpisodeSource::WaitForRest() {
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(options_.settle_timeout_ms);
  const Clock::time_point asked = Clock::now();
  while (Clock::now() < deadline) {
    {
      std::lock_guard lock(mutex_);
      // A sample newer than the question, below the rest speed.
      if (latest_time_ > asked && latest_speed_ < options_.rest_speed) return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

EpisodeOutcome DeviceEpisodeSource::Finish(EpisodeLogEntry& entry, EpisodeOutcome outcome,
                                           Clock::time_point start) {
  {
    std::lock_guard lock(mutex_);
    episode_id_ = 0;  // late frames of this episode are ignored from here on
    entry.samples = received_;
    entry.resent_samples = resent_;
  }
  entry.status = outcome.status;
  entry.discounted_return = outcome.aborted() ? 0.0 : outcome.discounted_return;
  entry.failed_step = outcome.failed_at;
  entry.duration = std::chrono::duration<double>(Clock::now() - start).count();
  last_entry_ = entry;
  if (log_ != nullptr) log_->Append(entry);
  return outcome;
}

EpisodeOutcome DeviceEpisodeSource::DoRun(const double* theta, const EpisodeRequest& request,
                                          Rng& rng, Trajectory* recording) {
  const Clock::time_point start = Clock::now();
  const int n = horizon();
  if (log_ != nullptr) next_episode_id_ = std::max(next_episode_id_, log_->NextEpisodeId());
  EpisodeLogEntry entry;
  entry.iteration = log_ != nullptr ? log_->iteration() : 0;
  entry.theta.assign(theta, theta + 4);
  entry.start_time = WallSeconds();
  if (recording != nullptr) *recording = Trajectory{};
  {
    std::lock_guard lock(mutex_);
    received_ = 0;
    resent_ = 0;
  }
  const auto abort = [&](AbortReason reason, const std::string& cause) {
    entry.cause = cause;
    return Finish(entry, EpisodeOutcome::Aborted(reason), start);
  };

  AbortReason reason = AbortReason::kNone;
  const std::string not_ready = MakeReady(&reason);
  if (!not_ready.empty()) return abort(reason, not_ready);

  const PantographParameters& p = plant_.parameters();
  SetGains gains;
  gains.law = p.control_law == PantographControlLaw::kPlainPd ? ControlLaw::kPlainPd
                                                              : ControlLaw::kComputedTorque;
  gains.kp_x = theta[TaskSpacePdPolicy::kKpX];
  gains.kp_y = theta[TaskSpacePdPolicy::kKpY];
  gains.kd_x = theta[TaskSpacePdPolicy::kKdX];
  gains.kd_y = theta[TaskSpacePdPolicy::kKdY];
  gains.noise_sd = request.noise_free ? 0.0 : model_.policy().noise_sd();
  const CommandResult gains_result = link_.SetGains(gains);
  if (!gains_result.ok()) {
    return abort(gains_result.acknowledged ? AbortReason::kDeviceError : AbortReason::kLinkLost,
                 gains_result.acknowledged ? "gains_refused" : "link_lost");
  }

  StartEpisode episode;
  episode.episode_id = next_episode_id_++;
  entry.episode_id = episode.episode_id;
  episode.ticks = static_cast<std::uint32_t>(n);
  episode.noise_seed = rng();  // one draw per started episode
  episode.reference = {p.reference_center_x, p.reference_center_y, p.reference_radius,
                       p.reference_period,   p.reference_ramp_time, p.reference_phase};
  {
    std::lock_guard lock(mutex_);
    episode_id_ = episode.episode_id;
    ticks_.assign(static_cast<std::size_t>(n), TelemetrySample{});
    have_.assign(static_cast<std::size_t>(n), 0);
    received_ = 0;
    resent_ = 0;
    resending_ = false;
    ended_ = false;
    end_ = EpisodeEnd{};
  }
  const CommandResult started = link_.StartEpisode(episode);
  if (!started.ok()) {
    return abort(started.acknowledged ? AbortReason::kDeviceError : AbortReason::kLinkLost,
                 started.acknowledged ? "start_refused" : "link_lost");
  }

  // Collect until the EpisodeEnd, watching the contiguous prefix for the failure step.
  const Reward& reward = model_.reward();
  int checked = 0;  // ticks 1..checked are present and not failures
  int failure = 0;  // the first failure tick seen, 0 none
  bool stop_sent = false;
  Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(n * plant_.dt() * 1000.0) +
                                               options_.end_margin_ms);
  bool ended = false;
  bool end_due = false;
  bool end_lost = false;  // no EpisodeEnd arrived; the device's state says the episode is over
  EpisodeEnd end;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, std::chrono::milliseconds(5));
      while (failure == 0 && checked < n && have_[checked]) {
        if (IsFailureTick(plant_, reward, checked + 1, ToTick(ticks_[checked]))) {
          failure = checked + 1;
        } else {
          ++checked;
        }
      }
      ended = ended_;
      end = end_;
    }
    if (failure != 0 && !stop_sent && !ended) {
      stop_sent = true;
      link_.StopEpisode(episode.episode_id);  // hold position; the return is known
    }
    if (ended) break;
    const LinkHealth health = link_.health();
    if (!Connected(health)) return abort(AbortReason::kLinkLost, "link_lost");
    if (health.device_state == DeviceState::kEStopped) {
      operator_needed_ = true;
      operator_message_ = "the device was e-stopped during the episode: release it, clear the "
                          "fault and enable it, then resume the session";
      return abort(AbortReason::kEmergencyStop, "emergency_stop");
    }
    // Every tick there, or the failure found: the EpisodeEnd is due within a few frames.
    if ((checked == n || failure != 0) && !end_due) {
      end_due = true;
      deadline = std::min(deadline, Clock::now() + std::chrono::milliseconds(kEndGraceMs));
    }
    if (Clock::now() >= deadline) {
      // The EpisodeEnd itself may be the frame the line lost (it is sent once). The device's
      // state tells whether the episode is over: back in ready (not running, not faulted or
      // e-stopped) it ended normally, completed or stopped by us; the telemetry, resent if
      // need be, then decides, and nothing is guessed: a missing tick still aborts.
      const LinkHealth now = link_.health();
      if (!Connected(now) || now.device_state != DeviceState::kReady) {
        return abort(AbortReason::kDeviceError, "no_episode_end");
      }
      end.episode_id = episode.episode_id;
      end.result = failure != 0 ? EpisodeResult::kStopped : EpisodeResult::kCompleted;
      end.cause = failure != 0 ? FaultCause::kHostStop : FaultCause::kNone;
      end_lost = true;
      break;
    }
  }

  // The device's word on how it ended. A failure the host found first is a valid result
  // whatever stopped the device after it (our StopEpisode, usually).
  const bool host_failure_first = failure != 0 && (end.result == EpisodeResult::kStopped ||
                                                   end.result == EpisodeResult::kCompleted);
  // A device limit fault (workspace box, singularity) that came after the reward's failure
  // region or the plant's failure does not cut the estimate short: the return was decided at
  // that earlier tick, as in simulation (the state is frozen or the episode over), so the
  // episode is a valid failed one. Which came first is decided below from the telemetry of
  // ticks 1..ticks_run, resent if need be; if no such failure is there, it is aborted.
  const bool limit_fault =
      !host_failure_first && end.result == EpisodeResult::kFailed &&
      (end.cause == FaultCause::kWorkspace || end.cause == FaultCause::kSingularity);
  if (!host_failure_first && end.result != EpisodeResult::kCompleted && !limit_fault) {
    if (end.cause == FaultCause::kEmergencyStop) {
      operator_needed_ = true;
      operator_message_ = "the device was e-stopped during the episode: release it, clear the "
                          "fault and enable it, then resume the session";
    }  // a device limit fault is MakeReady's to clear (or not) before the next episode
    return abort(ReasonOf(end.cause), CauseWord(end.cause));
  }

  // Ask again for what is missing among the ticks the return needs.
  int needed = failure != 0 ? failure : n;
  if (limit_fault) needed = std::clamp(static_cast<int>(end.ticks_run), 0, n);
  for (int round = 0; round <= options_.resend_rounds; ++round) {
    std::vector<std::pair<int, int>> missing;  // (first tick, count)
    {
      std::lock_guard lock(mutex_);
      for (int t = 1; t <= needed; ++t) {
        if (have_[t - 1]) continue;
        if (!missing.empty() && missing.back().first + missing.back().second == t &&
            missing.back().second < kMaxSamplesPerTelemetry) {
          ++missing.back().second;
        } else {
          missing.emplace_back(t, 1);
        }
      }
      if (!missing.empty()) resending_ = true;
    }
    if (missing.empty() || round == options_.resend_rounds) break;
    for (const auto& [first, count] : missing) {
      link_.ResendTelemetry({episode.episode_id, static_cast<std::uint32_t>(first),
                             static_cast<std::uint16_t>(count)});
    }
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, std::chrono::milliseconds(options_.resend_timeout_ms), [&] {
      return std::all_of(have_.begin(), have_.begin() + needed, [](char c) { return c != 0; });
    });
  }

  if (limit_fault) {
    std::lock_guard lock(mutex_);
    while (failure == 0 && checked < needed && have_[checked]) {
      if (IsFailureTick(plant_, reward, checked + 1, ToTick(ticks_[checked]))) {
        failure = checked + 1;
      } else {
        ++checked;
      }
    }
  }
  if (limit_fault) {
    if (failure == 0) return abort(ReasonOf(end.cause), CauseWord(end.cause));
    needed = failure;
  }

  std::vector<EpisodeTick> ticks;
  {
    std::lock_guard lock(mutex_);
    for (int t = 1; t <= needed; ++t) {
      if (!have_[t - 1]) break;
      ticks.push_back(ToTick(ticks_[t - 1]));
    }
  }
  const TelemetryReturn result =
      ReturnFromTelemetry(plant_, reward, gamma(), n, ticks, recording);
  if (!result.complete) {
    if (recording != nullptr) *recording = Trajectory{};
    return abort(AbortReason::kDeviceError, "missing_telemetry");
  }
  entry.cause = result.episode.failed_at != 0 ? "failure" : "none";
  if (limit_fault) entry.cause += std::string("+then_") + CauseWord(end.cause);
  if (end_lost) entry.cause += "+episode_end_lost";
  return Finish(entry,
                EpisodeOutcome::FromReturn(result.episode.discounted_return,
                                           result.episode.failed_at),
                start);
}

}  // namespace bps::link
