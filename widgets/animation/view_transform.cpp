#include "animation/view_transform.h"

#include <algorithm>
#include <cmath>

namespace bps::widgets {

void WorldBox::Include(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  if (empty) {
    x_min = x_max = x;
    y_min = y_max = y;
    empty = false;
    return;
  }
  x_min = std::min(x_min, x);
  x_max = std::max(x_max, x);
  y_min = std::min(y_min, y);
  y_max = std::max(y_max, y);
}

void WorldBox::Pad(double margin) {
  if (empty) return;
  x_min -= margin;
  x_max += margin;
  y_min -= margin;
  y_max += margin;
}

ViewTransform::ViewTransform(const WorldBox& world, const QRectF& viewport, double margin_px) {
  // Below a millimetre a box is a point: show a metre around it instead of dividing by ~0.
  constexpr double kSmallest = 1e-3;
  const double width = world.empty || world.width() < kSmallest ? 1.0 : world.width();
  const double height = world.empty || world.height() < kSmallest ? 1.0 : world.height();
  world_centre_x_ = world.empty ? 0.0 : 0.5 * (world.x_min + world.x_max);
  world_centre_y_ = world.empty ? 0.0 : 0.5 * (world.y_min + world.y_max);
  const double free_width = std::max(1.0, viewport.width() - 2.0 * margin_px);
  const double free_height = std::max(1.0, viewport.height() - 2.0 * margin_px);
  pixels_per_metre_ = std::min(free_width / width, free_height / height);
  view_centre_ = viewport.center();
}

QPointF ViewTransform::Map(double x, double y) const {
  return {view_centre_.x() + (x - world_centre_x_) * pixels_per_metre_,
          view_centre_.y() - (y - world_centre_y_) * pixels_per_metre_};
}

}  // namespace bps::widgets
