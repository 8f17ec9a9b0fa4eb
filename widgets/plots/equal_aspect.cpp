#include "plots/equal_aspect.h"

namespace bps::widgets {

void WidenToEqualAspect(const QRectF& plot_area, double& x_low, double& x_high, double& y_low,
                        double& y_high) {
  if (plot_area.width() < 1.0 || plot_area.height() < 1.0) return;
  const double x_per_pixel = (x_high - x_low) / plot_area.width();
  const double y_per_pixel = (y_high - y_low) / plot_area.height();
  if (x_per_pixel < y_per_pixel) {
    const double half = 0.5 * y_per_pixel * plot_area.width();
    const double centre = 0.5 * (x_low + x_high);
    x_low = centre - half;
    x_high = centre + half;
  } else {
    const double half = 0.5 * x_per_pixel * plot_area.height();
    const double centre = 0.5 * (y_low + y_high);
    y_low = centre - half;
    y_high = centre + half;
  }
}

}  // namespace bps::widgets
