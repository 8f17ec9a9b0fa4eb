#pragma once
/// The world-to-view mapping of a plant drawing. World coordinates are metres with y up (the
/// plant's own frame); view coordinates are pixels with y down (QPainter's). One scale serves
/// both axes, so angles and circles look right, and the world box is centred in the viewport.
///
/// A drawing fits its WorldBox once per trajectory (every point the run will show), then maps
/// each frame through a ViewTransform built from that box and the current viewport: the picture
/// never jumps while a run plays, and it still follows the widget when the window is resized.

#include <QPointF>
#include <QRectF>

namespace bps::widgets {

/// An axis-aligned box in world coordinates (m). Starts empty; Include grows it.
struct WorldBox {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  bool empty = true;

  /// Grows the box to contain (x, y); non-finite points are ignored (a diverged state must not
  /// blow the picture up to infinity).
  void Include(double x, double y);
  /// Grows the box by `margin` (m) on every side; no effect on an empty box.
  void Pad(double margin);
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

class ViewTransform {
 public:
  /// Fits `world` into `viewport` leaving `margin_px` pixels free on every side. An empty or
  /// degenerate box is treated as 1 m x 1 m around its centre, so the transform is always finite.
  ViewTransform(const WorldBox& world, const QRectF& viewport, double margin_px);

  /// The view pixel of world point (x, y) (m).
  QPointF Map(double x, double y) const;
  /// A world length (m) in pixels.
  double Length(double metres) const { return metres * pixels_per_metre_; }
  double pixels_per_metre() const { return pixels_per_metre_; }

 private:
  double pixels_per_metre_ = 1.0;
  double world_centre_x_ = 0.0;
  double world_centre_y_ = 0.0;
  QPointF view_centre_;
};

}  // namespace bps::widgets
