#include "plots/series_decimation.h"

#include <algorithm>
#include <cmath>

namespace bps::widgets {
namespace {

template <typename XAt>
std::vector<QPointF> Decimate(XAt x_at, const double* y, int count, int columns) {
  std::vector<QPointF> out;
  if (count <= 0) return out;
  if (columns < 1) columns = 1;
  if (count <= 2 * columns) {
    out.reserve(count);
    for (int i = 0; i < count; ++i) {
      if (std::isfinite(y[i])) out.emplace_back(x_at(i), y[i]);
    }
    return out;
  }
  out.reserve(2 * columns + 2);
  const double x0 = x_at(0);
  const double span = x_at(count - 1) - x0;
  // Bin of a point: floor((x - x0) / span * columns), the last point in the last bin.
  const double scale = span > 0.0 ? columns / span : 0.0;
  int i = 0;
  while (i < count) {
    const int bin = std::min(columns - 1, static_cast<int>((x_at(i) - x0) * scale));
    int min_index = -1;
    int max_index = -1;
    int j = i;
    for (; j < count && std::min(columns - 1, static_cast<int>((x_at(j) - x0) * scale)) == bin;
         ++j) {
      if (!std::isfinite(y[j])) continue;
      if (min_index < 0 || y[j] < y[min_index]) min_index = j;
      if (max_index < 0 || y[j] > y[max_index]) max_index = j;
    }
    if (min_index >= 0) {
      // Keep the two extremes in time order, so a trace keeps its shape within the column.
      const int first = std::min(min_index, max_index);
      const int second = std::max(min_index, max_index);
      out.emplace_back(x_at(first), y[first]);
      if (second != first) out.emplace_back(x_at(second), y[second]);
    }
    i = j;
  }
  // The first and last finite points stay, so the line spans the data's full x range and a
  // running statistic ends at its final value.
  int first_finite = 0;
  while (first_finite < count && !std::isfinite(y[first_finite])) ++first_finite;
  int last_finite = count - 1;
  while (last_finite >= 0 && !std::isfinite(y[last_finite])) --last_finite;
  if (last_finite < 0) return out;
  const QPointF first_point(x_at(first_finite), y[first_finite]);
  const QPointF last_point(x_at(last_finite), y[last_finite]);
  if (out.front() != first_point) out.insert(out.begin(), first_point);
  if (out.back() != last_point) out.push_back(last_point);
  return out;
}

}  // namespace

std::vector<QPointF> DecimateMinMax(const double* x, const double* y, int count, int columns) {
  return Decimate([x](int i) { return x[i]; }, y, count, columns);
}

std::vector<QPointF> DecimateMinMax(const double* y, int count, double first_x, int columns) {
  return Decimate([first_x](int i) { return first_x + i; }, y, count, columns);
}

bool FiniteMinMax(const double* y, int count, double* low, double* high) {
  bool found = false;
  double lo = 0.0;
  double hi = 0.0;
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(y[i])) continue;
    if (!found || y[i] < lo) lo = y[i];
    if (!found || y[i] > hi) hi = y[i];
    found = true;
  }
  if (found) {
    *low = lo;
    *high = hi;
  }
  return found;
}

}  // namespace bps::widgets
