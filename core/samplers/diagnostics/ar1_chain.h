#pragma once
/// A synthetic chain with known autocorrelation, for the tests and benchmarks of the
/// convergence diagnostics (never a sampler's output): the stationary Gaussian AR(1) process
///
///   x_1 ~ N(0, 1),   x_t = rho x_{t-1} + sqrt(1 - rho^2) e_t,   e_t ~ N(0, 1),
///
/// whose every x_t is N(0, 1) (no burn-in needed), whose lag-k autocorrelation is rho^k, whose
/// integrated autocorrelation time is tau = (1 + rho) / (1 - rho) and whose n draws have an
/// effective sample size of n / tau = n (1 - rho) / (1 + rho).

#include <cstdint>
#include <vector>

#include "rollout/random.h"

namespace bps {

/// n draws of the chain with coefficient rho in (-1, 1), continuing `rng`: x_1 takes the first
/// normal draw (StandardNormal), each later x_t one more, and x_{n+1} is drawn and dropped, so
/// n + 1 draws in all (the order of the generators this one replaced, whose seeded figures in
/// the tests and `bps bench` it keeps; n = 0 still takes one). Throws
/// std::invalid_argument for rho outside (-1, 1) (not finite included) or n < 0.
std::vector<double> Ar1Chain(double rho, int n, Rng& rng);

/// The same from a generator of its own seeded `seed`.
std::vector<double> Ar1Chain(double rho, int n, std::uint64_t seed);

}  // namespace bps
