#pragma once
/// A reward's region: bounds on named states, {"phi": [lower, upper], "p": [-1.5, 1.5]} in an
/// experiment file. The interval, absolute and bounded quadratic rewards share it.

#include <string>
#include <vector>

namespace bps {

class Plant;

struct BoxBoundSpec {
  std::string state;  ///< a state name of the plant, e.g. "phi"
  double lower = 0.0;
  double upper = 0.0;
};

}  // namespace bps
