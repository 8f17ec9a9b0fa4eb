#pragma once
// A scripted pantograph device behind DeviceLink, for DeviceEpisodeSource's tests: the state
// machine of the design (idle, ready, homed, running, faulted, e-stopped), and episodes that
// run the simulator with the device's own noise seed, delivered synchronously inside
// StartEpisode as telemetry frames of 10 samples (float32, as on the wire), with chosen frames
// lost, an e-stop or a link loss at a chosen tick, and resends that work or not.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <vector>

#include "link/host/device_link.h"
#include "link/host/telemetry_return.h"
#include "plants/pantograph/pantograph.h"
#include "rewards/interval_reward.h"
#include "rollout/episode.h"

namespace bps::testing {

class FakeDeviceLink final : public link::DeviceLink {
 public:
  /// `model`: the experiment's; the device simulates its plant and policy (its reward plays
  /// the host: the episode ends kStopped `stop_latency` ticks after the first tick the host
  /// sees as a failure, as the host's StopEpisode would end it).
  explicit FakeDeviceLink(const EpisodeModel& model) : model_(model), host_reward_(model.reward) {
    model_.reward = &physics_reward_;
    health_.link = link::LinkState::kConnected;
  }

  // The script.
  std::set<int> dropped_frames;  ///< 0-based telemetry frames of each episode that are lost
  bool resends_work = true;
  int estop_at_tick = 0;         ///< e-stop during the next episode at this tick (0 never)
  int link_lost_at_tick = 0;     ///< the link goes down at this tick of the next episode
  bool stop_on_plant_failure = true;  ///< the device's own box: ends the episode kFailed
  int stop_latency = 5;          ///< ticks from the host's failure tick to its StopEpisode
  int fault_on_home = 0;         ///< the next this many Homes fault the device (workspace)

  // What happened.
  int starts = 0, stops = 0, homes = 0, enables = 0, clears = 0, resend_requests = 0;
  std::vector<link::TelemetrySample> last_samples;  ///< every sample of the last episode
  std::uint64_t last_seed = 0;

  void SetState(link::DeviceState state, link::FaultCause fault = link::FaultCause::kNone) {
    health_.device_state = state;
    health_.fault = fault;
    if (state != link::DeviceState::kReady) health_.flags &= ~link::kFlagHomed;
  }
  void SetConnected(bool connected) {
    health_.link = connected ? link::LinkState::kConnected : link::LinkState::kLost;
  }

  link::LinkHealth health() const override { return health_; }

  link::CommandResult Enable() override {
    ++enables;
    if (health_.device_state != link::DeviceState::kIdle) return Refused();
    SetState(link::DeviceState::kReady);
    return Ok();
  }
  link::CommandResult ClearFault() override {
    ++clears;
    if (health_.device_state != link::DeviceState::kFaulted &&
        health_.device_state != link::DeviceState::kEStopped) {
      return Refused();
    }
    SetState(link::DeviceState::kIdle);
    return Ok();
  }
  link::CommandResult Home() override {
    ++homes;
    if (health_.device_state != link::DeviceState::kReady) return Refused();
    if (fault_on_home > 0) {
      --fault_on_home;
      SetState(link::DeviceState::kFaulted, link::FaultCause::kWorkspace);
      return Ok();
    }
    health_.flags |= link::kFlagHomed;
    return Ok();
  }
  link::CommandResult SetGains(const link::SetGains& gains) override {
    gains_ = gains;
    health_.flags |= link::kFlagGainsSet;
    return Ok();
  }
  link::CommandResult StopEpisode(std::uint32_t /*episode_id*/) override {
    ++stops;
    return Ok();
  }
  void ResendTelemetry(const link::ResendTelemetry& request) override {
    ++resend_requests;
    if (!resends_work || request.episode_id != episode_id_) return;
    link::Telemetry frame;
    frame.episode_id = request.episode_id;
    frame.first_tick = request.first_tick;
    frame.state = health_.device_state;
    for (std::uint32_t t = request.first_tick;
         t < request.first_tick + request.count && t <= last_samples.size(); ++t) {
      frame.samples[frame.count++] = last_samples[t - 1];
    }
    for (auto& [id, handler] : telemetry_) handler(frame);
  }
  int AddTelemetryHandler(std::function<void(const link::Telemetry&)> handler) override {
    telemetry_[next_id_] = std::move(handler);
    return next_id_++;
  }
  int AddEpisodeEndHandler(std::function<void(const link::EpisodeEnd&)> handler) override {
    ends_[next_id_] = std::move(handler);
    return next_id_++;
  }
  void RemoveHandler(int id) override {
    telemetry_.erase(id);
    ends_.erase(id);
  }

  /// Runs the episode at once: the simulator under the sent gains with noise from the seed.
  link::CommandResult StartEpisode(const link::StartEpisode& start) override {
    if (health_.device_state != link::DeviceState::kReady ||
        (health_.flags & link::kFlagHomed) == 0) {
      return Refused();
    }
    ++starts;
    episode_id_ = start.episode_id;
    last_seed = start.noise_seed;
    health_.flags &= ~link::kFlagHomed;
    const double theta[4] = {gains_.kp_x, gains_.kp_y, gains_.kd_x, gains_.kd_y};
    Rng rng(start.noise_seed);
    SimulateOptions options;
    options.noise_free = gains_.noise_sd == 0.0;
    EpisodeModel model = model_;
    model.horizon = static_cast<int>(start.ticks);
    const Trajectory trajectory = SimulateEpisode(model, theta, rng, options);
    last_samples.clear();
    link::EpisodeEnd end;
    end.episode_id = start.episode_id;
    end.result = link::EpisodeResult::kCompleted;
    int ticks = trajectory.steps();
    if (trajectory.failed_at != 0 && stop_on_plant_failure) {
      ticks = trajectory.failed_at;  // the device stopped itself (its box)
    }
    int host_failure = 0;
    for (int t = 1; t <= ticks; ++t) {
      if (host_failure != 0 && t > host_failure + stop_latency) {
        end.result = link::EpisodeResult::kStopped;
        end.cause = link::FaultCause::kHostStop;
        ticks = t - 1;
        break;
      }
      if (estop_at_tick != 0 && t == estop_at_tick) {
        end.result = link::EpisodeResult::kAborted;
        end.cause = link::FaultCause::kEmergencyStop;
        SetState(link::DeviceState::kEStopped, link::FaultCause::kEmergencyStop);
        ticks = t - 1;
        break;
      }
      if (link_lost_at_tick != 0 && t == link_lost_at_tick) {
        SetConnected(false);
        SetState(link::DeviceState::kFaulted, link::FaultCause::kWatchdog);
        ticks = t - 1;
        break;
      }
      const double* s = &trajectory.states[(t - 1) * trajectory.state_dim];
      const double* a = &trajectory.actions[(t - 1) * trajectory.action_dim];
      link::TelemetrySample sample;
      sample.q1 = static_cast<float>(s[PantographPlant::kQ1]);
      sample.q2 = static_cast<float>(s[PantographPlant::kQ2]);
      sample.q1_dot = static_cast<float>(s[PantographPlant::kQ1Dot]);
      sample.q2_dot = static_cast<float>(s[PantographPlant::kQ2Dot]);
      sample.a_x = static_cast<float>(a[0]);
      sample.a_y = static_cast<float>(a[1]);
      last_samples.push_back(sample);
      if (host_failure == 0 &&
          link::IsFailureTick(plant(), *host_reward_, t, link::ToTick(sample))) {
        host_failure = t;
      }
    }
    if (trajectory.failed_at != 0 && stop_on_plant_failure && end.cause == link::FaultCause::kNone &&
        health_.link == link::LinkState::kConnected && ticks == trajectory.failed_at) {
      end.result = link::EpisodeResult::kFailed;
      end.cause = link::FaultCause::kWorkspace;
      SetState(link::DeviceState::kFaulted, link::FaultCause::kWorkspace);
    }
    estop_at_tick = 0;
    link_lost_at_tick = 0;
    // Frames of 10 samples; the dropped ones never arrive.
    const int count = static_cast<int>(last_samples.size());
    for (int frame = 0; frame * 10 < count; ++frame) {
      if (dropped_frames.count(frame) > 0 || health_.link != link::LinkState::kConnected) continue;
      link::Telemetry telemetry;
      telemetry.episode_id = start.episode_id;
      telemetry.first_tick = static_cast<std::uint32_t>(frame * 10 + 1);
      telemetry.state = link::DeviceState::kRunning;
      for (int k = frame * 10; k < std::min(count, frame * 10 + 10); ++k) {
        telemetry.samples[telemetry.count++] = last_samples[k];
      }
      for (auto& [id, handler] : telemetry_) handler(telemetry);
    }
    if (health_.link == link::LinkState::kConnected) {
      end.ticks_run = static_cast<std::uint32_t>(count);
      for (auto& [id, handler] : ends_) handler(end);
    }
    return Ok();
  }

 private:
  const PantographPlant& plant() const { return dynamic_cast<const PantographPlant&>(*model_.plant); }
  link::CommandResult Ok() const {
    link::CommandResult result;
    result.acknowledged = true;
    result.state = health_.device_state;
    return result;
  }
  link::CommandResult Refused() const {
    link::CommandResult result = Ok();
    result.result = link::AckResult::kWrongState;
    result.error = "wrong state";
    return result;
  }

  EpisodeModel model_;
  const Reward* host_reward_;
  // No region and no termination: the simulated physics runs to the horizon or the plant's
  // own failure (then frozen), whatever the host's reward says.
  IntervalReward physics_reward_{StateBox{}, -1.0};
  link::LinkHealth health_;
  link::SetGains gains_;
  std::uint32_t episode_id_ = 0;
  std::map<int, std::function<void(const link::Telemetry&)>> telemetry_;
  std::map<int, std::function<void(const link::EpisodeEnd&)>> ends_;
  int next_id_ = 1;
};

}  // namespace bps::testing
