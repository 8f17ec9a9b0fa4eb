#pragma once
/// The cart-pole of SPEC.md 3.1 drawn as a teacher would sketch it: the track with its limits
/// marked (the reward's |p| <= 1.5 m box by default), the cart, the pole at its real length at
/// angle phi from upright (phi > 0 leans toward +p), the force on the cart as an arrow scaled
/// to the run's largest force, and the time.
///
/// The cart's box and wheels have no size in the model (a point mass M); they are drawn
/// 0.30 m x 0.12 m on 0.03 m wheels, which reads well next to the 0.6 m pole.

#include <QCoreApplication>

#include "animation/plant_drawing.h"
#include "animation/view_transform.h"
#include "plants/cart_pole.h"

namespace bps::widgets {

/// Where the track's ends are marked (m along p); the default preset's reward box.
struct TrackLimits {
  double lower = -1.5;
  double upper = 1.5;
};

class CartPoleDrawing final : public PlantDrawing {
  Q_DECLARE_TR_FUNCTIONS(bps::widgets::CartPoleDrawing)

 public:
  static constexpr double kCartWidth = 0.30;   ///< drawn cart body width (m)
  static constexpr double kCartHeight = 0.12;  ///< drawn cart body height (m)
  static constexpr double kWheelRadius = 0.03; ///< drawn wheel radius (m)
  /// The longest force arrow (m of world length), drawn for the run's largest |a|.
  static constexpr double kLongestArrow = 0.45;

  explicit CartPoleDrawing(const CartPoleParameters& parameters, const TrackLimits& limits = {});

  void SetTrajectory(const Trajectory& trajectory) override;
  void Paint(QPainter& painter, const QRectF& viewport, const double* state, const double* action,
             double t) const override;
  QString Caption() const override;

  /// The mapping Paint uses in `viewport` (for tests and hit testing).
  ViewTransform Transform(const QRectF& viewport) const;
  /// World position (m) of the pole's pivot (top centre of the cart) and tip for state s.
  QPointF PivotPosition(const double* s) const;
  QPointF TipPosition(const double* s) const;
  /// The force (N) drawn with the longest arrow: the largest finite |a| of the run, at least 1 N.
  double force_scale() const { return force_scale_; }

 private:
  void PaintTrack(QPainter& painter, const ViewTransform& view, const QRectF& viewport) const;
  void PaintCartAndPole(QPainter& painter, const ViewTransform& view, const double* s) const;
  void PaintForce(QPainter& painter, const ViewTransform& view, const QRectF& viewport,
                  const double* s, double force) const;
  void PaintReadout(QPainter& painter, const QRectF& viewport, const double* s,
                    double force) const;
  /// Grows world_ by everything state s puts on screen.
  void IncludeState(const double* s);

  CartPoleParameters parameters_;
  TrackLimits limits_;
  WorldBox world_;
  double force_scale_ = 1.0;
};

}  // namespace bps::widgets
