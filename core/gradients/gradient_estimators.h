#pragma once
/// Estimates of the gradient of E[R] (R = sum_t gamma^(t-1) r_t, not scaled by the horizon or
/// the number of episodes' steps) from a batch of episodes: thesis Alg. 1-3, SPEC.md 6 items 1-3.
///
/// - REINFORCE (Alg. 1): g_k = 1/N sum_e G_ek (R_e - b_k), G_e = sum_t grad log h_t, with the
///   per-component optimal baseline b_k = sum_e G_ek^2 R_e / sum_e G_ek^2 (eq. 3.15).
/// - GPOMDP (Alg. 2): g_k = 1/N sum_e sum_j C_ejk (gamma^(j-1) r_ej - b_jk), C_ej = sum_{t<=j}
///   grad log h_t, with per-step, per-component baselines b_jk = sum_e C_ejk^2 gamma^(j-1) r_ej
///   / sum_e C_ejk^2. Episodes of different lengths: for j beyond an episode's last step T_e
///   (a terminating failure) the episode earns r_ej = 0 and keeps its final score C_eT_e (the
///   absorbing state), so it adds nothing to the reward sums but its C_eT^2 and C_eT enter the
///   baseline's denominator and term. This keeps the baseline term unbiased (E[C_min(j,T)] = 0
///   by optional stopping, whereas E[C_j 1{T >= j}] != 0 when failing depends on the actions):
///   dropping ended episodes from step j's sums biases the estimate whatever N (measured: -37
///   against -23.8 from the unbiased no-baseline estimators in gradient_statistics_test's
///   failing problem).
/// - eNAC (Alg. 3): psi_e = [G_e; 1]; [w; v] is the least-squares solution of psi_e^T [w; v]
///   = R_e (rank-revealing: complete orthogonal decomposition); the natural gradient is w.
/// The baseline is estimated from the same batch, so with it REINFORCE and GPOMDP have a bias of
/// order 1/N (measured about 40% at N = 10 on the linear-Gaussian test problem); with
/// Baseline::kNone they are unbiased. A component whose score is zero in every episode has
/// baseline 0 (0/0 guarded). Non-finite scores or returns give a non-finite estimate (never an
/// exception): PolicyGradient then skips the update.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gradients/episode_batch.h"

namespace bps {

enum class GradientMethod { kReinforce, kGpomdp, kEnac };
enum class Baseline { kOptimal, kNone };

/// "reinforce", "gpomdp", "enac".
std::string GradientMethodName(GradientMethod method);
std::optional<GradientMethod> ParseGradientMethod(const std::string& name);
/// "optimal", "none".
std::string BaselineName(Baseline baseline);
std::optional<Baseline> ParseBaseline(const std::string& name);

/// The gradient estimate of `method` from `episodes` (at least 1; eNAC with fewer than d + 1
/// episodes gives the minimum-norm solution). `d` = parameter dimension. eNAC ignores the
/// baseline (v plays its role). Throws std::invalid_argument for no episodes, d < 1, or an
/// episode with no steps or whose rows are not d wide.
Eigen::VectorXd EstimateGradient(GradientMethod method, Baseline baseline,
                                 const std::vector<GradientEpisode>& episodes, int d);

}  // namespace bps
