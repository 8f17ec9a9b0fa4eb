#pragma once
/// Resampling schemes for the particle filter. Each draws N ancestor indices from normalised
/// weights W (sum 1) so that the expected number of copies of particle i is N W_i; they differ
/// in variance (multinomial > stratified >= systematic; residual in between).

#include <optional>
#include <string>
#include <vector>

#include "rollout/random.h"

namespace bps {

enum class Resampling { kMultinomial, kSystematic, kStratified, kResidual };

/// "multinomial", "systematic", "stratified", "residual".
std::string ResamplingName(Resampling scheme);
std::optional<Resampling> ParseResampling(const std::string& name);

/// Fills `ancestors` (size N, sorted ascending) from `weights` (size N, non-negative, sum 1).
/// O(N) for every scheme.
void Resample(Resampling scheme, const std::vector<double>& weights, Rng& rng,
              std::vector<int>& ancestors);

/// The correlated pseudo-marginal sampler's resampling (issue 12), continuous in its random
/// input: particles ordered by a scalar key (a one-dimensional projection of their states,
/// ties by index), then systematic resampling from the single `uniform` in [0, 1) over the
/// weights in that order. A small change of `uniform` or of the particles moves few ancestors,
/// where resampling in index order would reshuffle them (Deligiannidis, Doucet and Pitt 2018
/// sort along a Hilbert curve; a projection is the same for a one-dimensional state and a
/// cheaper stand-in otherwise). `ancestors` comes out in key order, not ascending.
void ResampleSortedSystematic(const std::vector<double>& weights, const std::vector<double>& keys,
                              double uniform, std::vector<int>& ancestors);

}  // namespace bps
