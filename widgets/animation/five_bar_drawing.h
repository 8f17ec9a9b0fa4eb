#pragma once
/// The pantograph of SPEC.md 3.2 drawn from its joint angles: the two motors on the base, the
/// proximal links (blue) from the motors to the elbows, the distal links (orange) from the
/// elbows to the end effector, the workspace box, the reference circle and the path the end
/// effector has traced so far. The circle is 40 mm across on a 450 mm linkage, so an inset
/// magnifies the region around it: there the tracking error is visible.
///
/// State (9): (e_x, e_y, e_x_dot, e_y_dot, q1, q2, q1_dot, q2_dot, t); only q1, q2 place the
/// linkage (FiveBarLinkagePoints), e gives the error shown in millimetres.

#include <vector>

#include <QCoreApplication>
#include <QPointF>

#include "animation/plant_drawing.h"
#include "animation/view_transform.h"
#include "plants/pantograph/pantograph.h"

namespace bps::widgets {

class FiveBarDrawing final : public PlantDrawing {
  Q_DECLARE_TR_FUNCTIONS(bps::widgets::FiveBarDrawing)

 public:
  explicit FiveBarDrawing(const PantographParameters& parameters);

  void SetTrajectory(const Trajectory& trajectory) override;
  void Paint(QPainter& painter, const QRectF& viewport, const double* state, const double* action,
             double t) const override;
  QString Caption() const override;

  /// The mapping of the main picture in `viewport` (for tests and hit testing).
  ViewTransform Transform(const QRectF& viewport) const;
  /// The inset's frame (pixels) in `viewport` and its mapping (a few radii around the circle).
  QRectF InsetRect(const QRectF& viewport) const;
  ViewTransform InsetTransform(const QRectF& viewport) const;

 private:
  void PaintWorkspace(QPainter& painter, const ViewTransform& view) const;
  void PaintPaths(QPainter& painter, const ViewTransform& view, int rows_done,
                  const QPointF& now, double width_px) const;
  void PaintLinkage(QPainter& painter, const ViewTransform& view, const FiveBarPoints& points,
                    const QRectF& viewport) const;
  void PaintInset(QPainter& painter, const QRectF& viewport, int rows_done, const QPointF& now,
                  const QPointF& reference_now) const;

  PantographParameters parameters_;
  CircleReference reference_;
  WorldBox world_;
  double dt_ = 0.0;
  std::vector<QPointF> reference_path_;  ///< the reference over the run (m)
  std::vector<QPointF> traced_path_;     ///< the end effector at each sample (m; NaN if FK failed)
};

}  // namespace bps::widgets
