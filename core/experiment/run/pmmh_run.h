#pragma once
/// Builds the sampler an experiment asks for: PMMH with the particle filter of the experiment's
/// model as its log-target (Alg. 6; with one particle the hardware-style Alg. 10/11), and the
/// fixed random walk N(theta, Sigma_q) or, for "adaptive": true, adaptive MCMC (Alg. 8) as its
/// proposal: one sampler, whichever the proposal and the estimator.
///
/// Several chains ("chains": K, issue 12) are K such samplers, each with its own filter,
/// proposal and generator: chain k's seed is PmmhChainSeed(seed, k) and its start
/// PmmhChainStart(...), so chain 0 is exactly the single chain of a one-chain run.

#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "math/split_mix64.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

/// Chain 0 (the experiment's single chain when "chains" is 1). The returned sampler keeps a
/// reference to `model`, which must outlive it. Uses experiment.seed unless `seed_override` is
/// given. Throws ExperimentError ("algorithm.type", ...) for a policy-gradient experiment (see
/// gradient_run.h).
std::unique_ptr<MetropolisHastings> MakePmmhSampler(const ExperimentModel& model,
                                                    std::optional<std::uint64_t> seed_override = {});

/// Chain `chain` (0 <= chain < "chains") of the run with the base seed `seed` (the experiment's
/// or the override): its options' chain index, PmmhChainSeed(seed, chain) and
/// PmmhChainStart(spec, seed, chain). Throws as MakePmmhSampler.
std::unique_ptr<MetropolisHastings> MakePmmhChain(const ExperimentModel& model, std::uint64_t seed,
                                                  int chain);

/// The generator seed of chain k: the run's seed itself for k = 0 (one chain is unchanged),
/// SplitMix64(seed + k) for k >= 1 (distinct, unrelated streams of std::mt19937_64).
std::uint64_t PmmhChainSeed(std::uint64_t seed, int chain);

/// Where chain k starts: row k of "initial_thetas" if given; else "initial_theta" for k = 0
/// and, for k >= 1, a draw from the prior N(m_mu, Sigma_mu) (overdispersed starts, as R-hat
/// wants), drawn m_mu + L z with L the Cholesky factor of Sigma_mu and z standard normal from a
/// generator of its own seeded SplitMix64(PmmhChainSeed(seed, k)), so the start does not
/// reuse the chain's own numbers.
Eigen::VectorXd PmmhChainStart(const ExperimentModel& model, std::uint64_t seed, int chain);

}  // namespace bps
