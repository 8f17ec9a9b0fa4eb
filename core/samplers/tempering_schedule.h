#pragma once
/// The adaptive temperature of a tempered SMC sampler (samplers/tempered_smc.h): from beta to
/// the next beta' the particles are reweighted by the incremental weights
/// w_i = J_hat_i^(beta' - beta), and beta' is chosen so that the conditional ESS of that
/// reweighting (Zhou, Johansen and Aston 2016, "Toward automatic model comparison", eq. 3.16)
///
///   CESS(delta) / M = (sum_i W_i w_i)^2 / sum_i W_i w_i^2,   delta = beta' - beta,
///
/// equals a target fraction. W are the normalised weights before the reweighting; with W = 1/M
/// (a population just resampled) this is the ordinary ESS of w as a fraction of M. Everything is
/// in the log domain; a particle with log J_hat = -inf has w = 0 for every delta > 0.

#include <vector>

namespace bps {

/// CESS(delta) / M as above, for `log_weights` = log W (normalised or not; -inf allowed) and
/// the particles' `log_j_hat` (-inf allowed, NaN not). delta >= 0; at delta = 0 it is 1 (w = 1
/// for every particle, including those with log J_hat = -inf); as delta -> 0+ it tends to the
/// W-mass of the particles with finite log J_hat. Returns 0 when every weight W_i w_i is 0.
double ConditionalEssFraction(const std::vector<double>& log_weights,
                              const std::vector<double>& log_j_hat, double delta);

struct NextTemperature {
  double beta = 0.0;           ///< the next temperature, in (beta, final_beta]
  double ess_fraction = 0.0;   ///< CESS / M at that temperature
  bool capped = false;         ///< beta == final_beta because the target was not reached there
  /// The fraction aimed at: the target, or target * (CESS as delta -> 0+) when even an
  /// infinitesimal step loses more than that (particles with log J_hat = -inf drop out at any
  /// delta > 0), so that the bisection has a root and the sampler does not stall.
  double aimed_fraction = 0.0;
};

/// The next temperature after `beta` (>= 0, < final_beta) by bisection on delta in
/// (0, final_beta - beta]: final_beta itself if its CESS fraction is at least the aimed one
/// (the last stage is then exactly final_beta), otherwise the delta whose CESS fraction is
/// within `tolerance` (absolute) of the aimed fraction. Throws std::runtime_error, naming beta,
/// when every particle's weight is zero for all delta > 0.
NextTemperature FindNextTemperature(const std::vector<double>& log_weights,
                                    const std::vector<double>& log_j_hat, double beta,
                                    double final_beta, double target_fraction,
                                    double tolerance);

}  // namespace bps
