#pragma once
/// Min/max decimation of a long series for a plot a few hundred pixels wide (STYLE.md, "Live
/// data"): the x range is cut into `columns` equal bins and each bin keeps the two points with
/// its minimum and maximum y, at their own x and in the order they occur, so a line drawn
/// through the result covers the pixels the full series would. The first and last finite
/// points are kept too, so at most 2 * columns + 2 points reach the series. Non-finite y values
/// are skipped (a diverged run must not blank the plot).

#include <vector>

#include <QPointF>

namespace bps::widgets {

/// Points (x[i], y[i]) for i in [0, count), x non-decreasing. With count <= 2 * columns the
/// finite points are returned as they are.
std::vector<QPointF> DecimateMinMax(const double* x, const double* y, int count, int columns);

/// The same for y sampled at x = first_x, first_x + 1, ... (iteration numbers).
std::vector<QPointF> DecimateMinMax(const double* y, int count, double first_x, int columns);

/// The smallest and largest finite y[i] of i in [0, count); false (outputs untouched) when
/// there is none. Plots use it to fit their axes to the full, undecimated data.
bool FiniteMinMax(const double* y, int count, double* low, double* high);

}  // namespace bps::widgets
