#pragma once
/// A PMMH run's chains as CmdStan output files (io/cmdstan_csv.h): what `bps run --format
/// cmdstan` and the workbench's Export Everything write, output_1.csv, output_2.csv, ... one
/// per chain (IterationRecord::chain + 1). The columns:
///   lp__           log J_hat + log mu(theta): the log of the (estimated) target that MH
///                  samples, the stored estimate of the chain's state; CmdStan's lp__ is
///                  the log density up to a constant too
///   accept_stat__  the iteration's accepted flag, 0 or 1: the records keep the decision,
///                  not the MH ratio min(1, r) CmdStan writes; its mean is the acceptance
///                  rate either way, which is what readers report
///   log_J_hat__    the estimator's log J_hat alone (its spread is what decides a
///                  pseudo-marginal chain's efficiency)
///   scale__        adaptive MCMC only: the proposal's global scale s of the iteration
///   <parameters>   the policy's parameter names (CmdStanNames: "k1_phi_x" stays as it is)
/// Draws are iterations 1..K of each chain; iteration 0, the initial state, is not a draw (a
/// CmdStan file holds no initial values either). num_warmup is 0: the burn-in of the summary
/// (the last quarter) is a reporting window, and even an adaptive chain's pre-run is part of
/// its draws as samples.csv has them; a reader drops a burn-in by slicing the draws.
///
/// A tempered SMC run ("smc_tempered") is one chain, output_1.csv, whose draws are the final
/// population (the records from table_first_record(), samples.csv's rows): lp__ is its
/// stage's target log mu(theta) + beta log J_hat, accept_stat__ whether any of the
/// particle's last moves was accepted, log_J_hat__ as above, and weight__ the particle's
/// normalised weight (an extra sampler column: readers take every "__" column as a sampler
/// statistic; weight them, or not: after the final resampling they are all 1/M).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "io/cmdstan_csv.h"

namespace bps {

/// The comments of a PMMH experiment's files: model = CmdStanName(name) ("bps" if empty),
/// seed, algorithm = pmmh with iterations, particles, kappa, adaptive (0/1) and metric =
/// dense_e (our proposal covariance is a full matrix, as CmdStan's dense_e metric; CmdStanPy
/// needs a metric to read a sample file at all), and `seconds`, the run's wall time (chains
/// that ran together each get it). A tempered SMC experiment's: algorithm = smc_tempered
/// with population, particles, moves, stages, kappa, final_beta, metric. Throws
/// ExperimentError ("algorithm.type") for an experiment whose algorithm is neither.
CmdStanConfig PmmhCmdStanConfig(const Experiment& experiment, double seconds);

/// An empty chain `id` (from 1) with the columns above.
CmdStanChain PmmhCmdStanChain(int id, const std::vector<std::string>& parameter_names,
                              bool has_scale);
/// Appends one draw to `chain` (made by PmmhCmdStanChain; `scale` unused without scale__).
void AppendPmmhDraw(CmdStanChain& chain, const Eigen::VectorXd& theta, double log_j_hat,
                    double log_prior, bool accepted, double scale);

/// The chains of a PMMH runner's records, in chain order (chain c is id c + 1; records of
/// iteration 0 are skipped); a tempered SMC runner's one chain (see above). Throws
/// std::invalid_argument for a runner with neither the PMMH value columns log_J_hat,
/// log_prior, accepted nor the SMC ones log_J_hat, log_prior, weight, beta.
std::vector<CmdStanChain> PmmhCmdStanChains(const ExperimentRunner& runner);

/// log mu(theta) of a PMMH experiment's Gaussian prior N(prior_mean, prior_cov), normalised:
/// the log_prior the sampler records, for a caller that has the thetas but not that column
/// (the workbench's run buffer).
double PmmhLogPrior(const Experiment& experiment, const Eigen::VectorXd& theta);

}  // namespace bps
