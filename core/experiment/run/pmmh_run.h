#pragma once
/// Builds the sampler an experiment asks for: PMMH with the particle filter of the experiment's
/// model as its log-target (Alg. 6; with one particle the hardware-style Alg. 10/11), and the
/// fixed random walk N(theta, Sigma_q) or, for "adaptive": true, adaptive MCMC (Alg. 8) as its
/// proposal: one sampler, whichever the proposal and the estimator.

#include <cstdint>
#include <memory>
#include <optional>

#include "experiment/experiment.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

/// The returned sampler keeps a reference to `model`, which must outlive it. Uses
/// experiment.seed unless `seed_override` is given. Throws ExperimentError ("algorithm.type",
/// ...) for a policy-gradient experiment (see gradient_run.h).
std::unique_ptr<MetropolisHastings> MakePmmhSampler(const ExperimentModel& model,
                                                    std::optional<std::uint64_t> seed_override = {});

}  // namespace bps
