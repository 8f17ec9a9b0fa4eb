#pragma once
/// One unit on x as long as one on y (a path against its circle): the ranges widened about
/// their centres so that both axes have the same units per pixel of `plot_area`. Shared by the
/// Path plot and the figures' equal-aspect panels.

#include <QRectF>

namespace bps::widgets {

/// Widens [x_low, x_high] or [y_low, y_high] (whichever has fewer units per pixel) about its
/// centre; leaves both alone for a plot area under a pixel (not laid out yet).
void WidenToEqualAspect(const QRectF& plot_area, double& x_low, double& x_high, double& y_low,
                        double& y_high);

}  // namespace bps::widgets
