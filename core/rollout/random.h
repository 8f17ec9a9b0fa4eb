#pragma once
/// Random numbers for every stochastic part of the core.
///
/// There is no global generator: each chain, filter and thread owns an `Rng` and passes it down
/// by reference, so a run is reproducible from its seed (STYLE.md, "Randomness and numbers").

#include <cstdint>
#include <random>

namespace bps {

using Rng = std::mt19937_64;

/// A standard normal draw. Boost's ziggurat sampler (about three times faster than
/// std::normal_distribution's polar method); defined in random.cpp to keep Boost.Random out of
/// widely included headers.
double StandardNormal(Rng& rng);

/// Phi(z), the standard normal CDF: maps a standard normal to a uniform in (0, 1), so plants
/// with uniform randomness can take given normals (Plant::InitialStateFromNormals).
double StandardNormalCdf(double z);

/// A uniform draw in [0, 1).
inline double Uniform01(Rng& rng) {
  // 53 random bits scaled to [0, 1): exact and cheaper than std::generate_canonical.
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace bps
