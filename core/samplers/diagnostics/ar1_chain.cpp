#include "samplers/diagnostics/ar1_chain.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bps {

std::vector<double> Ar1Chain(double rho, int n, Rng& rng) {
  if (!(rho > -1.0 && rho < 1.0)) {
    throw std::invalid_argument("AR(1) chain: rho must be in (-1, 1), got " + std::to_string(rho));
  }
  if (n < 0) {
    throw std::invalid_argument("AR(1) chain: the length must be >= 0, got " + std::to_string(n));
  }
  std::vector<double> chain(static_cast<std::size_t>(n));
  const double innovation = std::sqrt(1.0 - rho * rho);
  double x = StandardNormal(rng);  // from the stationary N(0, 1)
  for (double& value : chain) {
    value = x;
    // Also after the last draw: the copies this replaced did so, and seeded figures stay put.
    x = rho * x + innovation * StandardNormal(rng);
  }
  return chain;
}

std::vector<double> Ar1Chain(double rho, int n, std::uint64_t seed) {
  Rng rng(seed);
  return Ar1Chain(rho, n, rng);
}

}  // namespace bps
