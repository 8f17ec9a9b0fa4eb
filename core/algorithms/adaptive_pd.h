#pragma once
/// Gradient-based adaptive PD (thesis 5.3.1, Alg. 9; SPEC.md 6 item 8): the task-space PD gains
/// theta = (kp_x, kp_y, kd_x, kd_y) adapt at every time step of a run by the MIT rule, gradient
/// descent on J_t = 1/2 e_t^T e_t with the plant's sensitivity de/du taken as -I:
///
///   theta_{t+1} = max(theta_t + eta sum_i e_i,t d(u_i,t)/d(theta), gain_floor)
///   i.e. kp_x += eta e_x^2,  kp_y += eta e_y^2,  kd_x += eta e_x e_x_dot,  kd_y += eta e_y e_y_dot
///
/// where e = reference - actual position error. One iteration (Step()) is one run of the
/// episode (from the plant's initial state, e.g. the pantograph's home) during which the gains
/// adapt; the gains at its end start the next run. Actions are the policy's mean (adaptive PD
/// is a deterministic controller; no exploration noise).
///
/// Units of the update: the errors are measured in error_unit = 1e-4 m (0.1 mm) and e_dot in
/// 0.1 mm/s, whatever the plant's SI state says, and eta multiplies one time step's term (no
/// dt), as Alg. 9 writes it. Why that unit: the update moves kp by eta sum_t (e_t / unit)^2 per
/// run, about eta n (e / unit)^2; the pantograph's tracking errors are tenths of a mm over
/// n = 5000 steps. In metres that is 1e-3 * 5000 * 1e-8 = 5e-8 per run, nothing at all; in mm
/// 0.4 per run (kp 100 -> 117 in 50 runs, far from settling); in micrometres 2000 in the first
/// run (the gains leap twentyfold and keep climbing). In 0.1 mm the thesis' eta = 0.001 moves kp
/// by tens per run at first and less as the error shrinks (the increment falls as 1/kp^2): on
/// the pantograph-5p3-adaptive-pd preset, from (100, 100, 20, 20), the gains reach (394, 369,
/// 37, 34) in 38 runs, where the error rule (delta = 1 um) ends it: the magnitudes of the
/// thesis' table 5.4. error_unit is an option, so other
/// plants can choose their own scale. The records (cost, mean error) are in mm whatever it is.
///
/// Why the floor: with the sensitivity taken as identity the rule is blind to damping; a run
/// that starts with a large error which decays gives sum_t e e_dot = (e_n^2 - e_1^2) / (2 dt)
/// < 0 and drives kd down, through zero if nothing stops it, where the loop is unstable.
/// Projecting the gains onto theta >= gain_floor (the usual parameter projection of adaptive
/// control) keeps the loop a PD loop.
///
/// Stopping (Alg. 9, applied between runs): after run k >= 2, stop when |J_k - J_(k-1)| <
/// epsilon or |ebar_k - ebar_(k-1)| < delta, or when k = max_iterations, or when a run fails
/// (the plant or the reward's region ends it). J_k = 1/2 sum_t |e_t|^2 dt (mm^2 s) and ebar_k
/// = (1/n) sum_t |e_t| (mm), |e| the Euclidean norm of the position error (e_x, e_y), over the
/// run's steps.
///
/// Nothing here knows which plant runs: it needs a TaskSpacePdPolicy (for the error indices and
/// du/dtheta) and any plant whose state holds those errors.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "policies/task_space_pd_policy.h"
#include "rollout/episode.h"
#include "rollout/random.h"

namespace bps {

struct AdaptivePdOptions {
  double eta = 0.001;          ///< step of the MIT rule per time step, finite and > 0 (Alg. 9)
  double error_unit = 1e-4;    ///< m per error unit in the update (1e-4: 0.1 mm; header), > 0
  double epsilon = 1e-4;       ///< stop when |J change| < epsilon (mm^2 s), >= 0
  double delta = 1e-3;         ///< stop when |mean |e| change| < delta (mm), >= 0
  int max_iterations = 200;    ///< runs at most, >= 1
  double gain_floor = 0.0;     ///< projection: every gain stays >= this, finite
  Eigen::VectorXd initial_theta;  ///< (kp_x, kp_y, kd_x, kd_y), 4 finite values >= gain_floor

  /// False, with `error` naming the field and the allowed range ("eta: must be a finite number
  /// > 0, got 0"), when an option is invalid.
  bool IsValid(std::string* error) const;
};

/// Why a run stopped.
enum class AdaptivePdStop {
  kRunning,          ///< not done
  kCostSettled,      ///< |J change| < epsilon
  kErrorSettled,     ///< |mean |e| change| < delta
  kMaxIterations,    ///< max_iterations runs done
  kFailed,           ///< the last run failed (left the domain or the reward's region)
};
/// "running", "cost settled", "error settled", "max iterations", "failed".
std::string AdaptivePdStopName(AdaptivePdStop stop);

/// One run's record.
struct AdaptivePdIterate {
  int iteration = 0;              ///< 1-based run number
  Eigen::VectorXd theta_start;    ///< gains at the run's first step
  Eigen::VectorXd theta;          ///< gains at its end (they start the next run)
  double cost = 0.0;              ///< J = 1/2 sum_t |e_t|^2 dt, mm^2 s
  double mean_abs_error = 0.0;    ///< (1/n) sum_t |e_t|, mm
  double discounted_return = 0.0; ///< R of the run under the model's reward (failure included)
  int failed_at = 0;              ///< 1-based step of a failure, 0 if none
};

class AdaptivePd {
 public:
  /// Throws std::invalid_argument (IsValid's message) for invalid options, a model whose policy
  /// is not a TaskSpacePdPolicy, or an initial_theta of the wrong size. The model's objects
  /// must outlive this; `seed` seeds the plant's initial state and process noise.
  AdaptivePd(const EpisodeModel& model, AdaptivePdOptions options, std::uint64_t seed);

  /// Starts (or restarts, repeating the same numbers) the run: theta = initial_theta, empty
  /// history, the generator reseeded.
  void Initialize();
  /// One run of the episode with the gains adapting; returns its record. Requires
  /// Initialize() and !done().
  const AdaptivePdIterate& Step();
  bool done() const { return stop_ != AdaptivePdStop::kRunning; }
  AdaptivePdStop stop_reason() const { return stop_; }

  int iterations_done() const { return static_cast<int>(history_.size()); }
  const std::vector<AdaptivePdIterate>& history() const { return history_; }
  /// The current gains (the end of the last run; the start of a failed run's, when it failed).
  const Eigen::VectorXd& theta() const { return theta_; }
  const AdaptivePdOptions& options() const { return options_; }

 private:
  void UpdateStop();

  EpisodeModel model_;
  const TaskSpacePdPolicy* policy_;
  AdaptivePdOptions options_;
  std::uint64_t seed_;
  Rng rng_;
  Eigen::VectorXd theta_;
  std::vector<AdaptivePdIterate> history_;
  AdaptivePdStop stop_ = AdaptivePdStop::kRunning;
  bool initialized_ = false;
};

}  // namespace bps
