#pragma once
/// SplitMix64's output function (Steele, Lea and Flood 2014): a bijection of 64-bit words whose
/// outputs for neighbouring inputs look independent. The samplers derive their streams' seeds
/// with it (a PMMH chain's, an SMC particle's, the estimator-noise measurement's).

#include <cstdint>

namespace bps {

std::uint64_t SplitMix64(std::uint64_t x);

}  // namespace bps
