#include "gradients/gradient_estimators.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/QR>

namespace bps {

std::string GradientMethodName(GradientMethod method) {
  switch (method) {
    case GradientMethod::kReinforce:
      return "reinforce";
    case GradientMethod::kGpomdp:
      return "gpomdp";
    case GradientMethod::kEnac:
      return "enac";
  }
  return "unknown";
}

std::optional<GradientMethod> ParseGradientMethod(const std::string& name) {
  if (name == "reinforce") return GradientMethod::kReinforce;
  if (name == "gpomdp") return GradientMethod::kGpomdp;
  if (name == "enac") return GradientMethod::kEnac;
  return std::nullopt;
}

std::string BaselineName(Baseline baseline) {
  switch (baseline) {
    case Baseline::kOptimal:
      return "optimal";
    case Baseline::kNone:
      return "none";
  }
  return "unknown";
}

std::optional<Baseline> ParseBaseline(const std::string& name) {
  if (name == "optimal") return Baseline::kOptimal;
  if (name == "none") return Baseline::kNone;
  return std::nullopt;
}

namespace {

// sum G^2 R / sum G^2, with 0 for 0/0 (a component whose score is zero in every episode: its
// baseline multiplies only zeros, so any value gives the same estimate).
double OptimalBaseline(double weighted_sum, double weight) {
  return weight > 0.0 ? weighted_sum / weight : 0.0;
}

Eigen::VectorXd Reinforce(Baseline baseline, const std::vector<GradientEpisode>& episodes, int d) {
  // Alg. 1: g_k = 1/N sum_e G_ek (R_e - b_k) = 1/N (sum_e G_ek R_e - b_k sum_e G_ek).
  Eigen::VectorXd score_return = Eigen::VectorXd::Zero(d);   // sum G R
  Eigen::VectorXd score = Eigen::VectorXd::Zero(d);          // sum G
  Eigen::VectorXd square_return = Eigen::VectorXd::Zero(d);  // sum G^2 R
  Eigen::VectorXd square = Eigen::VectorXd::Zero(d);         // sum G^2
  for (const GradientEpisode& episode : episodes) {
    const double* total = episode.total_grad_log(d);
    const double r = episode.discounted_return;
    for (int k = 0; k < d; ++k) {
      const double g = total[k];
      score_return[k] += g * r;
      score[k] += g;
      square_return[k] += g * g * r;
      square[k] += g * g;
    }
  }
  Eigen::VectorXd gradient = score_return;
  if (baseline == Baseline::kOptimal) {
    for (int k = 0; k < d; ++k) {
      gradient[k] -= OptimalBaseline(square_return[k], square[k]) * score[k];
    }
  }
  return gradient / static_cast<double>(episodes.size());
}

Eigen::VectorXd Gpomdp(Baseline baseline, const std::vector<GradientEpisode>& episodes, int d) {
  // Alg. 2: g_k = 1/N sum_j [sum_e C_ejk r_ej - b_jk sum_e C_ejk], r_ej = gamma^(j-1) r_j.
  //
  // Episodes of different lengths: an episode that ended at T_e < j (a terminating failure)
  // earns r_ej = 0 there and keeps its score frozen at C_eT (the stopped sum, the absorbing
  // state of the rollout). It adds nothing to the reward sums, but its C_eT^2 counts in the
  // baseline's denominator and b_jk C_eT in the baseline term. Leaving it out instead would
  // bias the estimate whatever N: E[C_j 1{T >= j}] != 0 when failing depends on the actions,
  // while E[C_min(j,T)] = 0 (optional stopping), which is what keeps b_jk's term unbiased.
  int longest = 0;
  for (const GradientEpisode& episode : episodes) longest = std::max(longest, episode.steps());
  const bool use_baseline = baseline == Baseline::kOptimal;
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(d);
  Eigen::VectorXd score_reward(d), score(d), square_reward(d), square(d);
  for (int j = 0; j < longest; ++j) {
    score_reward.setZero();
    score.setZero();
    square_reward.setZero();
    square.setZero();
    for (const GradientEpisode& episode : episodes) {
      const int steps = episode.steps();
      const bool present = j < steps;
      const double* c = episode.cumulative_grad_log.data() +
                        static_cast<std::size_t>(present ? j : steps - 1) * d;
      const double r = present ? episode.discounted_rewards[j] : 0.0;
      for (int k = 0; k < d; ++k) {
        score_reward[k] += c[k] * r;
        score[k] += c[k];
        square_reward[k] += c[k] * c[k] * r;
        square[k] += c[k] * c[k];
      }
    }
    gradient += score_reward;
    if (use_baseline) {
      for (int k = 0; k < d; ++k) {
        gradient[k] -= OptimalBaseline(square_reward[k], square[k]) * score[k];
      }
    }
  }
  return gradient / static_cast<double>(episodes.size());
}

Eigen::VectorXd Enac(const std::vector<GradientEpisode>& episodes, int d) {
  // Alg. 3: rows psi_e^T = [G_e^T, 1], least squares psi [w; v] = R. The complete orthogonal
  // decomposition is rank revealing, so fewer than d + 1 episodes (or collinear scores) give
  // the minimum-norm solution rather than garbage.
  const Eigen::Index n = static_cast<Eigen::Index>(episodes.size());
  Eigen::MatrixXd psi(n, d + 1);
  Eigen::VectorXd returns(n);
  for (Eigen::Index e = 0; e < n; ++e) {
    const GradientEpisode& episode = episodes[static_cast<std::size_t>(e)];
    const double* total = episode.total_grad_log(d);
    for (int k = 0; k < d; ++k) psi(e, k) = total[k];
    psi(e, d) = 1.0;
    returns[e] = episode.discounted_return;
  }
  if (!psi.allFinite() || !returns.allFinite()) {
    // A diverging rollout: report it as a non-finite gradient rather than let the
    // decomposition run on NaN (the learner skips such an update).
    return Eigen::VectorXd::Constant(d, std::numeric_limits<double>::quiet_NaN());
  }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(psi);
  const Eigen::VectorXd solution = decomposition.solve(returns);
  return solution.head(d);
}

}  // namespace

Eigen::VectorXd EstimateGradient(GradientMethod method, Baseline baseline,
                                 const std::vector<GradientEpisode>& episodes, int d) {
  if (episodes.empty()) throw std::invalid_argument("EstimateGradient: needs at least 1 episode");
  if (d < 1) throw std::invalid_argument("EstimateGradient: d must be >= 1, got " +
                                         std::to_string(d));
  for (const GradientEpisode& episode : episodes) {
    if (episode.steps() < 1 ||
        episode.cumulative_grad_log.size() != episode.discounted_rewards.size() *
                                                  static_cast<std::size_t>(d)) {
      throw std::invalid_argument(
          "EstimateGradient: an episode has no steps or its gradient rows do not have d = " +
          std::to_string(d) + " entries");
    }
  }
  switch (method) {
    case GradientMethod::kReinforce:
      return Reinforce(baseline, episodes, d);
    case GradientMethod::kGpomdp:
      return Gpomdp(baseline, episodes, d);
    case GradientMethod::kEnac:
      return Enac(episodes, d);
  }
  throw std::invalid_argument("EstimateGradient: unknown method");
}

}  // namespace bps
