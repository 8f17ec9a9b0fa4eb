#include "metrics/regulation.h"

#include <algorithm>
#include <cmath>

namespace bps {

RegulationFigures Regulation(const std::vector<double>& signal, double dt,
                             double band_fraction) {
  RegulationFigures figures;
  if (signal.empty()) return figures;
  figures.start = signal.front();
  const double magnitude = std::abs(figures.start);
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return figures;
  const double band = band_fraction * magnitude;
  const double side = figures.start > 0.0 ? 1.0 : -1.0;
  // The last sample outside the band (or non-finite) decides the settling time.
  int last_outside = -1;
  for (int k = 0; k < static_cast<int>(signal.size()); ++k) {
    const double x = signal[k];
    if (!(std::abs(x) <= band)) last_outside = k;
    if (std::isfinite(x)) figures.overshoot = std::max(figures.overshoot, -side * x / magnitude);
  }
  figures.settled = last_outside + 1 < static_cast<int>(signal.size());
  if (figures.settled) figures.settling_time = (last_outside + 1) * dt;
  return figures;
}

}  // namespace bps
