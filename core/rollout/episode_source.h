#pragma once
/// Where episodes come from: the simulator (SimulatedEpisodeSource) or, later, a real device
/// over a serial or UDP link. The PMMH estimate (filters/particle_filter.h), the gradient
/// learners (gradients/) and the test run all take an EpisodeSource, so a robot can stand in
/// for the simulator without those layers changing.
///
/// A device episode can end three ways: it ran to the horizon (completed), the plant or the
/// reward region failed at some step (failed, with that step; still a valid return, the failure
/// reward included, SPEC.md 2), or it was aborted (the link was lost, the e-stop was pressed,
/// the operator stopped it). An aborted episode carries no estimate: its return must not be
/// used, and the PMMH sampler then neither accepts nor rejects (samplers/metropolis_hastings.h).
///
/// Conventions as in rollout/episode.h: t = 1..n, R = sum_t gamma^(t-1) r_t.

#include "rollout/episode.h"
#include "rollout/random.h"

namespace bps {

class Policy;

enum class EpisodeStatus {
  kCompleted,  ///< ran all `horizon` steps without failure
  kFailed,     ///< failed at step failed_at (>= 1); the return includes the failure reward
  kAborted,    ///< stopped from outside; no return, no estimate
};

/// Why an episode was aborted (kNone unless status == kAborted).
enum class AbortReason { kNone, kLinkLost, kEmergencyStop, kOperatorStop, kDeviceError };

/// The result of one episode from any source.
struct EpisodeOutcome {
  EpisodeStatus status = EpisodeStatus::kCompleted;
  double discounted_return = 0.0;  ///< R; meaningless (0) when aborted
  int failed_at = 0;               ///< 1-based step of the first failure, 0 if none
  AbortReason abort_reason = AbortReason::kNone;

  bool aborted() const { return status == EpisodeStatus::kAborted; }
  /// A completed or failed outcome from a simulated return.
  static EpisodeOutcome FromReturn(double discounted_return, int failed_at);
  static EpisodeOutcome Aborted(AbortReason reason);
};

/// How an episode is to be run. The defaults are the learning episode: s_1 drawn from eta (or,
/// on a device, wherever the robot starts) and exploration noise on.
struct EpisodeRequest {
  bool noise_free = false;                ///< act with the policy mean (the thesis' test runs)
  const double* initial_state = nullptr;  ///< if set, s_1 (state_dim entries; a device moves there)
};

/// A source of episodes of one plant, policy and reward. Run() is not const: a device keeps
/// link state. One source object serves one thread at a time.
class EpisodeSource {
 public:
  virtual ~EpisodeSource() = default;

  /// Runs one episode under `theta` (policy parameters, parameter_dim() entries). If
  /// `recording` is not null it receives the episode's time series (Trajectory's conventions;
  /// an aborted episode leaves what was recorded up to the abort). Simulators draw all their
  /// randomness from `rng`; a device draws its exploration noise from it where the host adds
  /// the noise, and may ignore it otherwise.
  EpisodeOutcome Run(const double* theta, const EpisodeRequest& request, Rng& rng,
                     Trajectory* recording) {
    return DoRun(theta, request, rng, recording);
  }
  /// A learning episode (default request).
  EpisodeOutcome Run(const double* theta, Rng& rng, Trajectory* recording = nullptr) {
    return DoRun(theta, EpisodeRequest{}, rng, recording);
  }

  /// The discount gamma in (0, 1] the source's returns use.
  virtual double gamma() const = 0;
  /// Steps per episode, n >= 1.
  virtual int horizon() const = 0;
  /// The policy whose parameters theta are (the gradient learners need its grad log h).
  virtual const Policy& policy() const = 0;

  /// The simulated model behind this source, or null for a device. Lets the particle filter
  /// keep its batched structure-of-arrays loop for N > 1 and the gradient learners their fused
  /// bookkeeping loop, with no per-episode virtual call: only a simulator can run N particles
  /// in lockstep, so a non-simulated source supports only N = 1 (thesis Alg. 10/11).
  virtual const EpisodeModel* simulated_model() const { return nullptr; }

 private:
  virtual EpisodeOutcome DoRun(const double* theta, const EpisodeRequest& request, Rng& rng,
                               Trajectory* recording) = 0;
};

}  // namespace bps
