#pragma once
/// The return of a device episode from its telemetry, computed on the host with the
/// experiment's Reward exactly as the simulator computes it (rollout/episode.cpp, RunEpisode):
/// at tick t = 1..n the state s_t is PantographPlant::MakeState of the measured joint angles and
/// rates at time (t - 1) dt, the action a_t is the device's (noise included), r_t = r(s_t, a_t),
/// R = sum_t gamma^(t-1) r_t. A tick whose state is a failure (the plant's IsFailure: the
/// workspace box, a singularity, a non-finite reading; or the reward's region), or whose reward
/// is below the failure reward, is the failure step: it earns the failure reward, and unless
/// the reward ends on failure every remaining step up to the horizon does too (the frozen
/// failure state, SPEC.md 2). Ticks after the failure step are ignored (the device ran on until
/// the host's StopEpisode reached it).
///
/// Pure: no link, no clock, no randomness; the tests feed it a simulated trajectory.

#include <vector>

#include "link/protocol/messages.h"
#include "rollout/episode.h"

namespace bps {

class PantographPlant;
class Reward;

namespace link {

/// One tick's measurement and action, in double precision (TelemetrySample widened).
struct EpisodeTick {
  double q1 = 0.0, q2 = 0.0;          ///< rad
  double q1_dot = 0.0, q2_dot = 0.0;  ///< rad/s
  double a_x = 0.0, a_y = 0.0;        ///< the policy's action, the law's unit (N or m/s^2)
};
EpisodeTick ToTick(const TelemetrySample& sample);

/// How far the ticks went.
struct TelemetryReturn {
  EpisodeReturn episode;   ///< R and the 1-based failure step (0 if none)
  /// True when R is a whole episode's return: a failure was found within the ticks, or
  /// there were `horizon` ticks. False: ticks are missing and no failure was seen, so R is a
  /// partial sum and must not be used.
  bool complete = false;
  /// The first tick whose state or reward is a failure, 0 if none: where the host stops the
  /// episode.
  int first_failure() const { return episode.failed_at; }
};

/// R from ticks 1..ticks.size() (at most `horizon` are read). If `recording` is not null it
/// receives the time series as SimulateEpisode records it (states, actions, rewards; the
/// failure step with a zero action; the frozen steps up to the horizon when the reward does
/// not end on failure).
TelemetryReturn ReturnFromTelemetry(const PantographPlant& plant, const Reward& reward,
                                    double gamma, int horizon,
                                    const std::vector<EpisodeTick>& ticks,
                                    Trajectory* recording = nullptr);

/// Whether tick `t` (1-based) of `tick` is a failure step for the host: what the episode source
/// checks as telemetry arrives, to send StopEpisode at once.
bool IsFailureTick(const PantographPlant& plant, const Reward& reward, int t,
                   const EpisodeTick& tick);

}  // namespace link
}  // namespace bps
