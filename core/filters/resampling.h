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

}  // namespace bps
