#include "compare/compare_statistics.h"

#include <algorithm>
#include <cmath>

namespace bps {

MeanSd Moments(const std::vector<double>& values) {
  MeanSd moments;
  moments.count = static_cast<int>(values.size());
  if (values.empty()) return moments;
  double sum = 0.0;
  for (double value : values) sum += value;
  moments.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    // Two passes: the squares of deviations, not of values, so that large means do not cancel.
    double squares = 0.0;
    for (double value : values) squares += (value - moments.mean) * (value - moments.mean);
    moments.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return moments;
}

MeanSd FiniteMoments(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double value : values) {
    if (std::isfinite(value)) finite.push_back(value);
  }
  MeanSd moments = Moments(finite);
  moments.count = static_cast<int>(values.size());
  moments.excluded = moments.count - static_cast<int>(finite.size());
  return moments;
}

std::vector<CurvePoint> CurveStatistics(const std::vector<const std::vector<double>*>& curves,
                                        int first_iteration, int rollouts_per_iteration) {
  std::vector<CurvePoint> points;
  if (curves.empty()) return points;
  std::size_t length = curves.front()->size();
  for (const std::vector<double>* curve : curves) length = std::min(length, curve->size());
  std::vector<double> values(curves.size());
  for (std::size_t i = 0; i < length; ++i) {
    for (std::size_t r = 0; r < curves.size(); ++r) values[r] = (*curves[r])[i];
    const MeanSd moments = Moments(values);
    CurvePoint point;
    point.iteration = first_iteration + static_cast<long long>(i);
    point.rollouts =
        (first_iteration == 0 ? point.iteration + 1 : point.iteration) * rollouts_per_iteration;
    point.mean = moments.mean;
    point.sd = moments.sd;
    points.push_back(point);
  }
  return points;
}

double SettledIteration(const std::vector<double>& curve, int first_iteration) {
  if (curve.empty()) return NAN;
  const std::size_t quarter = std::max<std::size_t>(1, curve.size() / 4);
  double tail = 0.0;
  for (std::size_t i = curve.size() - quarter; i < curve.size(); ++i) tail += curve[i];
  tail /= static_cast<double>(quarter);
  const double target = curve.front() + 0.9 * (tail - curve.front());
  const bool rising = tail >= curve.front();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (rising ? curve[i] >= target : curve[i] <= target) {
      return static_cast<double>(first_iteration + static_cast<int>(i));
    }
  }
  return static_cast<double>(first_iteration + static_cast<int>(curve.size()) - 1);
}

}  // namespace bps
