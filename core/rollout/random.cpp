#include "rollout/random.h"

#include <boost/random/normal_distribution.hpp>

namespace bps {

double StandardNormal(Rng& rng) {
  // boost::random::normal_distribution is stateless between calls (ziggurat), so a local
  // object per call costs nothing and keeps the function thread-safe.
  boost::random::normal_distribution<double> normal;
  return normal(rng);
}

}  // namespace bps
