#pragma once
/// An axis-aligned region of the state space: lower[k] <= s[k] <= upper[k] for the listed
/// components; the rest are unbounded. Shared by the rewards that have an allowed region.

#include <vector>

namespace bps {

struct StateBoxBound {
  int index = 0;        ///< state component
  double lower = 0.0;   ///< SI units of that component
  double upper = 0.0;
};

struct StateBox {
  std::vector<StateBoxBound> bounds;

  /// True when every bounded component is inside its interval (a NaN is never inside).
  bool Contains(const double* s) const {
    for (const StateBoxBound& bound : bounds) {
      const double value = s[bound.index];
      if (!(value >= bound.lower && value <= bound.upper)) return false;
    }
    return true;
  }
};

}  // namespace bps
