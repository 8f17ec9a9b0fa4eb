#include "rollout/random.h"

#include <cmath>

#include <boost/random/normal_distribution.hpp>

namespace bps {

double StandardNormal(Rng& rng) {
  // boost::random::normal_distribution is stateless between calls (ziggurat), so a local
  // object per call costs nothing and keeps the function thread-safe.
  boost::random::normal_distribution<double> normal;
  return normal(rng);
}

double StandardNormalCdf(double z) {
  // erfc keeps the lower tail's relative precision, where 1 + erf would cancel.
  return 0.5 * std::erfc(-z * 0.70710678118654752440);
}

}  // namespace bps
