#pragma once
/// How a regulated signal returns to zero from its start (a balancing test run: the ballbot's
/// tilt from 5 deg, the cart-pole's angle from 10 deg): the settling time and the overshoot
/// that a control engineer reads off a response.

#include <vector>

namespace bps {

struct RegulationFigures {
  double start = 0.0;  ///< x_1, the signal's first sample
  /// The time (s, t = (k - 1) dt) from which |x| stays within band_fraction |x_1| to the end;
  /// valid only when `settled`.
  double settling_time = 0.0;
  bool settled = false;  ///< false when the last sample is still outside the band (or x_1 = 0)
  /// The largest excursion past zero, to the side opposite the start, as a fraction of |x_1|
  /// (0.12 = 12%); 0 when the signal never crosses zero.
  double overshoot = 0.0;
};

/// Figures of `signal` sampled every `dt` seconds; band_fraction 0.02 is the usual 2% band.
/// An empty signal or a zero start gives settled = false and zeros.
RegulationFigures Regulation(const std::vector<double>& signal, double dt,
                             double band_fraction = 0.02);

}  // namespace bps
