#pragma once
/// The plant interface: a discrete-time, possibly stochastic system s_{t+1} = f(s_t, a_t).
///
/// A plant is immutable once built: every method is `const`, run state lives with the caller
/// (STYLE.md, "Stateless models"). States and actions are passed as plain arrays of doubles in
/// SI units, so that the rollout and the particle filter never know which plant they run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rollout/random.h"

namespace bps {

/// A named signal and its SI unit ("rad", "m/s", "N", "N m", "m/s^2"; "" for a pure number or a
/// signal whose unit the plant cannot state, e.g. the linear-Gaussian plant's s1).
struct SignalInfo {
  std::string name;
  std::string unit;
};

/// |s[state]| <= bound, in the state's unit.
struct StateBound {
  int state = 0;
  double bound = 0.0;
};

/// A planar tracking task (the pantograph's): where its error and its path are.
struct PlanarTracking {
  /// State indices of the tracking error e = reference - actual (m), in x and in y.
  int error_x = -1;
  int error_y = -1;
  /// Indices into Plant::OutputSignals() of the end effector's path (x, y) and of its
  /// reference (x_ref, y_ref), m.
  int x = -1;
  int y = -1;
  int x_ref = -1;
  int y_ref = -1;
};

/// What the plant's task is, as its test run and the reports score it (thesis 5.2, 5.3;
/// SPEC.md 5). metrics/test_run.h, `bps simulate` and the workbench ask for this; they keep no
/// table about plants.
struct PlantTask {
  /// The signals (state or action names) whose IAE a test run reports, their sum last (the
  /// thesis' tables). Empty: every state, then every action.
  std::vector<std::string> reported_signals;
  /// The signals a time response shows at first (state, action or OutputSignals() names;
  /// issue 14: what a person looks at, e.g. the pantograph's errors and motor torques of thesis
  /// Fig. 6.5); empty: reported_signals.
  std::vector<std::string> time_response_signals;
  /// A test run succeeds ("balanced") when it runs the whole horizon without a failure and
  /// every step's state keeps these bounds (a NaN breaks them).
  std::vector<StateBound> success_bounds;
  /// The thesis' region of the task, for counting episodes that stay in it over the whole
  /// horizon (`bps simulate --episodes`); empty: no such count. `region_text` says it in words.
  std::vector<StateBound> region_bounds;
  std::string region_text;
  /// Signals whose IAEs `bps simulate` also prints summed as one figure (table 5.3's phi+p+a);
  /// empty: none.
  std::vector<std::string> combined_signals;
  /// Set when the task is tracking a planar path.
  std::optional<PlanarTracking> tracking;
};

/// True when every one of `steps` states (row-major, state_dim each) keeps every bound.
bool KeepsBounds(const std::vector<StateBound>& bounds, const double* states, int steps,
                 int state_dim);

class Plant {
 public:
  virtual ~Plant() = default;

  virtual int state_dim() const = 0;
  virtual int action_dim() const = 0;
  /// Sampling time (s); the action is held constant over a step (zero-order hold).
  virtual double dt() const = 0;
  /// One short name per state component, e.g. "phi", "phi_dot"; used as CSV column names.
  virtual std::vector<std::string> state_names() const = 0;
  /// One short name per action component; "a" or "a1", "a2", ... unless the plant says better.
  virtual std::vector<std::string> action_names() const;
  /// The SI unit of each state component, in state order ("rad", "m/s", ...); "" where the
  /// plant cannot say (the default, for every component).
  virtual std::vector<std::string> state_units() const;
  /// The SI unit of each action component ("N", "N m", "m/s^2"); the default is "" for each.
  virtual std::vector<std::string> action_units() const;
  /// state_names() with state_units(), and the same for the actions.
  std::vector<SignalInfo> StateSignals() const;
  std::vector<SignalInfo> ActionSignals() const;

  /// The task (PlantTask). The default reports every state and action, succeeds on running
  /// the whole horizon without a failure and tracks nothing.
  virtual PlantTask task() const;
  /// s_1 of the test run, deterministic, so that test runs of different runs compare. The
  /// default draws s_1 once from eta with a generator seeded with kTestRunStateSeed (a
  /// deterministic plant such as the pantograph starts at home).
  virtual void TestRunInitialState(double* s) const;
  static constexpr std::uint64_t kTestRunStateSeed = 1;

  /// Extra per-step signals the plant computes from a state and the action taken in it (e.g.
  /// the pantograph's joint torques and end-effector path), for time-response files and views.
  /// None by default.
  virtual std::vector<SignalInfo> OutputSignals() const;
  /// Fills out[0 .. OutputSignals().size()) for state `s` and action `a`.
  virtual void Outputs(const double* s, const double* a, double* out) const;

  /// s_next = the state one step `dt` after `s` under action `a`. `s_next` must not alias `s`.
  /// Stochastic plants draw their process noise from `rng`. Returns !IsFailure(s_next), so a
  /// rollout tests the domain while the new state is still in registers, without another call.
  virtual bool Step(const double* s, const double* a, double* s_next, Rng& rng) const = 0;

  /// Step for `count` particles stored structure-of-arrays: component k of particle i sits at
  /// [k * count + i] (states) or [j * count + i] (actions). The default gathers each particle
  /// and calls Step; plants override it with a loop that vectorises across particles.
  virtual void StepBatch(const double* s, const double* a, int count, double* s_next,
                         Rng& rng) const;

  /// Draws s_1 from the initial-state distribution eta.
  virtual void SampleInitialState(double* s, Rng& rng) const = 0;

  /// The plant's randomness as given standard normals, for the correlated pseudo-marginal
  /// sampler (issue 12), which moves the estimator's random numbers u by small steps and needs
  /// every random quantity to be a fixed, continuous function of u. How many normals an initial
  /// state takes; -1 (the default) when the plant cannot take them (the sampler then refuses).
  virtual int initial_state_normals() const;
  /// s_1 as a function of initial_state_normals() standard normals z: distributed as eta when
  /// z ~ N(0, I), continuous in z (a uniform box maps z through the normal CDF). The default
  /// fills s with NaN (callers check initial_state_normals() first).
  virtual void InitialStateFromNormals(const double* z, double* s) const;
  /// How many standard normals one step's process noise takes per particle; 0 (the default)
  /// for a deterministic plant.
  virtual int process_noise_normals() const;
  /// StepBatch with the process noise given: normal k of particle i at z[k * count + i],
  /// k < process_noise_normals(). The default serves deterministic plants (it calls StepBatch
  /// with a generator they never read) and fills s_next with NaN for a stochastic plant that
  /// did not override it.
  virtual void StepBatchWithNoise(const double* s, const double* a, int count, const double* z,
                                  double* s_next) const;

  /// True when `s` is outside the plant's domain: a non-finite component (the default) or a
  /// plant-specific limit. A failure ends the episode with the reward's failure reward.
  virtual bool IsFailure(const double* s) const;

  /// IsFailure for `count` particles stored structure-of-arrays: failed[i] = 1 or 0. The
  /// default gathers each particle; plants override it with a loop that vectorises.
  virtual void IsFailureBatch(const double* s, int count, char* failed) const;
};

}  // namespace bps
