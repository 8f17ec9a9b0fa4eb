#pragma once
/// The ballbot of SPEC.md 3.3 in two views and a torque panel:
///  - side view (x-z plane, looking along +y): the floor, the ball of radius r_K at
///    x = r_K theta_y rolling with a spoke that turns with theta_y, and the body as a box from
///    the ball centre along its axis projected on x-z, so a pitch phi_y of 5 deg (with
///    phi_z = 0) is a box 5 deg from the vertical; a dot marks the centre of mass at l;
///  - top view (x-y plane, looking down, +y up): the ball's track so far, the ball, the three
///    omniwheels at their azimuths 0/120/240 deg turned by the yaw phi_z, and the lean as an
///    arrow from the ball centre towards where the body's top leans, its length the tilt on a
///    scale whose dashed ring is the 20 deg failure tilt;
///  - torque panel: tau_1..tau_3 (N m) as bars from zero with their values, scaled to the run's
///    largest |tau|.
///
/// The body has no shape in the model (a rigid body with COM height l and inertias); it is drawn
/// kBodyWidth wide and 2 l tall (a uniform column with that COM), which is close to the Rezero.
///
/// State (10): (phi_x, phi_x_dot, phi_y, phi_y_dot, phi_z, phi_z_dot, theta_x, theta_x_dot,
/// theta_y, theta_y_dot); R = Rz(phi_z) Ry(phi_y) Rx(phi_x) (ballbot.h).

#include <vector>

#include <QCoreApplication>
#include <QPointF>

#include "animation/plant_drawing.h"
#include "animation/view_transform.h"
#include "plants/ballbot/ballbot.h"

namespace bps::widgets {

/// The body axis R (0, 0, 1) in world coordinates (a unit vector; z up).
struct BodyAxis {
  double x = 0.0;
  double y = 0.0;
  double z = 1.0;
};
BodyAxis BallbotBodyAxis(const double* s);

class BallbotDrawing final : public PlantDrawing {
  Q_DECLARE_TR_FUNCTIONS(bps::widgets::BallbotDrawing)

 public:
  static constexpr double kBodyWidth = 0.16;  ///< drawn body width (m)
  /// The top view's lean scale: the arrow of a tilt of max_tilt is this many ball radii long.
  static constexpr double kLeanRingRadii = 2.0;

  explicit BallbotDrawing(const BallbotParameters& parameters);

  void SetTrajectory(const Trajectory& trajectory) override;
  void Paint(QPainter& painter, const QRectF& viewport, const double* state, const double* action,
             double t) const override;
  QString Caption() const override;

  /// Where each part goes in `viewport` (pixels): side view, top view, torque panel.
  QRectF SideRect(const QRectF& viewport) const;
  QRectF TopRect(const QRectF& viewport) const;
  QRectF TorqueRect(const QRectF& viewport) const;
  /// The mappings of the two views in `viewport`.
  ViewTransform SideTransform(const QRectF& viewport) const;
  ViewTransform TopTransform(const QRectF& viewport) const;

  /// Side view (x, z in m): the ball centre and the top of the drawn body (2 l along the body
  /// axis projected on x-z). The angle of the line between them from the vertical is
  /// atan2(u_x, u_z) for the body axis u: phi_y itself when phi_z = 0.
  QPointF SideBallCentre(const double* s) const;
  QPointF SideBodyTop(const double* s) const;
  /// Side view: the point of the ball's spoke on its rim (m), turned by theta_y from the top
  /// towards +x (the way the ball turns when it rolls towards +x).
  QPointF SideSpokeEnd(const double* s) const;
  /// Top view (x, y in m): the ball centre (r_K theta_y, -r_K theta_x) and the lean arrow's
  /// head: from the centre along the body axis' horizontal part, tilt / max_tilt *
  /// kLeanRingRadii * r_K long (tilt = the axis' angle from the vertical).
  QPointF TopBallCentre(const double* s) const;
  QPointF TopLeanHead(const double* s) const;
  /// The torque (N m) drawn as a full bar: the largest finite |tau| of the run, at least 1.
  double torque_scale() const { return torque_scale_; }

 private:
  void PaintSide(QPainter& painter, const QRectF& viewport, const double* s) const;
  void PaintTop(QPainter& painter, const QRectF& viewport, const double* s, int rows_done) const;
  void PaintTorques(QPainter& painter, const QRectF& viewport, const double* tau) const;

  BallbotParameters parameters_;
  WorldBox side_world_;
  WorldBox top_world_;
  double dt_ = 0.0;
  double torque_scale_ = 1.0;
  std::vector<QPointF> track_;  ///< the ball centre at each sample (m; NaN where not finite)
};

}  // namespace bps::widgets
