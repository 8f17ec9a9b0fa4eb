#include "animation/five_bar_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPolygonF>

#include "animation/drawing_style.h"

namespace bps::widgets {
namespace {

namespace style = drawing_style;
using Index = PantographPlant::StateIndex;

// Samples per revolution of the drawn reference: a 20 mm circle shown 200 px across stays round.
constexpr int kReferenceSamplesPerPeriod = 240;
// Times set from a row index (k * dt) land on row k (as in playback_clock.cpp).
constexpr double kRowSlack = 1e-9;

// A wide viewport has a free column at its right for the inset; otherwise the inset overlaps
// the picture's top right corner (the workspace box's, rarely a link's) and is kept smaller.
bool IsWide(const QRectF& viewport) { return viewport.width() >= 1.6 * viewport.height(); }

QPointF ToPoint(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

bool IsFinite(const QPointF& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// The points of `path` (world, m) up to and including `last`, then `now`, mapped to pixels; a
// non-finite point breaks the line into separate polylines.
void DrawPath(QPainter& painter, const ViewTransform& view, const std::vector<QPointF>& path,
              int last, const QPointF* now) {
  QPolygonF line;
  auto flush = [&]() {
    if (line.size() >= 2) painter.drawPolyline(line);
    line.clear();
  };
  const int end = std::min<int>(last + 1, static_cast<int>(path.size()));
  for (int i = 0; i < end; ++i) {
    if (!IsFinite(path[i])) {
      flush();
      continue;
    }
    line << view.Map(path[i].x(), path[i].y());
  }
  if (now != nullptr && IsFinite(*now)) line << view.Map(now->x(), now->y());
  flush();
}

void DrawJoint(QPainter& painter, const QPointF& at, double radius_px) {
  painter.setPen(QPen(QColor(style::kStructure), 1.5));
  painter.setBrush(Qt::white);
  painter.drawEllipse(at, radius_px, radius_px);
}

}  // namespace

FiveBarDrawing::FiveBarDrawing(const PantographParameters& parameters)
    : parameters_(parameters), reference_(parameters.Reference()) {
  SetTrajectory(Trajectory{});
}

void FiveBarDrawing::SetTrajectory(const Trajectory& trajectory) {
  dt_ = trajectory.dt;
  traced_path_.clear();
  world_ = WorldBox{};
  world_.Include(parameters_.workspace_x_min, parameters_.workspace_y_min);
  world_.Include(parameters_.workspace_x_max, parameters_.workspace_y_max);
  const FiveBarGeometry& g = parameters_.geometry;
  world_.Include(-0.5 * g.base, 0.0);
  world_.Include(0.5 * g.base, 0.0);

  const int rows = trajectory.state_dim == PantographPlant::kStateDim
                       ? static_cast<int>(trajectory.states.size() / PantographPlant::kStateDim)
                       : 0;
  traced_path_.reserve(rows);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < rows; ++k) {
    const double* s = trajectory.states.data() + k * PantographPlant::kStateDim;
    FiveBarPoints points;
    if (!std::isfinite(s[Index::kQ1]) || !std::isfinite(s[Index::kQ2]) ||
        !FiveBarLinkagePoints(g, s[Index::kQ1], s[Index::kQ2], &points)) {
      traced_path_.emplace_back(nan, nan);
      continue;
    }
    traced_path_.push_back(ToPoint(points.end_effector));
    for (const Eigen::Vector2d& p : {points.elbow_left, points.elbow_right, points.end_effector}) {
      world_.Include(p.x(), p.y());
    }
  }
  // With no run yet: a 1 s ramp-and-circle preview, so the picture is not empty.
  const double duration = rows > 1 && dt_ > 0.0 ? (rows - 1) * dt_
                                                : reference_.ramp_time + reference_.period;
  const double period = reference_.period > 0.0 ? reference_.period : 1.0;
  const int samples = std::clamp(
      static_cast<int>(std::ceil(duration / period * kReferenceSamplesPerPeriod)), 2, 20000);
  reference_path_.clear();
  reference_path_.reserve(samples + 1);
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector2d p = reference_.Evaluate(duration * i / samples).position;
    reference_path_.push_back(ToPoint(p));
    world_.Include(p.x(), p.y());
  }
  // Room for the joints' circles, and below the motors for their housings and label.
  world_.Include(0.0, -0.045);
  world_.Pad(0.02);
}

QRectF FiveBarDrawing::InsetRect(const QRectF& viewport) const {
  const double side = std::clamp((IsWide(viewport) ? 0.42 : 0.3) * std::min(viewport.width(),
                                                                viewport.height()),
                                 100.0, 320.0);
  const double gap = 0.5 * style::LabelFont(viewport).pixelSize();
  return {viewport.right() - side - gap, viewport.top() + gap, side, side};
}

ViewTransform FiveBarDrawing::Transform(const QRectF& viewport) const {
  QRectF main = viewport;
  if (IsWide(viewport)) main.setRight(InsetRect(viewport).left());
  return ViewTransform(world_, main, 1.6 * style::LabelFont(viewport).pixelSize());
}

ViewTransform FiveBarDrawing::InsetTransform(const QRectF& viewport) const {
  WorldBox box;
  const double reach = 1.6 * std::max(reference_.radius, 1e-3);
  box.Include(reference_.centre.x() - reach, reference_.centre.y() - reach);
  box.Include(reference_.centre.x() + reach, reference_.centre.y() + reach);
  return ViewTransform(box, InsetRect(viewport), 6.0);
}

void FiveBarDrawing::Paint(QPainter& painter, const QRectF& viewport, const double* state,
                           const double* /*action*/, double t) const {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  painter.setClipRect(viewport);
  const ViewTransform view = Transform(viewport);
  PaintWorkspace(painter, view);

  FiveBarPoints points;
  const bool drawable = state != nullptr && style::AllFinite(state, PantographPlant::kStateDim) &&
                        FiveBarLinkagePoints(parameters_.geometry, state[Index::kQ1],
                                             state[Index::kQ2], &points);
  const int rows_done =
      dt_ > 0.0 && std::isfinite(t) ? static_cast<int>(std::floor(t / dt_ + kRowSlack)) : 0;
  const QPointF reference_now = ToPoint(reference_.Evaluate(t).position);
  if (!drawable) {
    PaintPaths(painter, view, rows_done, QPointF(), 2.0);
    style::DrawMessage(painter, viewport,
                       tr("The run diverged here: the state is not finite or the linkage cannot "
                          "close."));
    style::DrawTime(painter, viewport, t);
    painter.restore();
    return;
  }
  const QPointF now = ToPoint(points.end_effector);
  PaintPaths(painter, view, rows_done, now, 2.0);
  PaintLinkage(painter, view, points, viewport);
  // The reference point now: a ring the end effector should sit in.
  painter.setPen(QPen(QColor(style::kReference).darker(115), 2.0));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(view.Map(reference_now.x(), reference_now.y()), 6.0, 6.0);
  PaintInset(painter, viewport, rows_done, now, reference_now);

  style::DrawTime(painter, viewport, t);
  const QFont font = style::LabelFont(viewport);
  painter.setFont(font);
  painter.setPen(QColor(style::kText));
  const double error_mm = 1e3 * std::hypot(state[Index::kEx], state[Index::kEy]);
  const double pad = 0.6 * font.pixelSize();
  painter.drawText(viewport.adjusted(pad, pad + 1.4 * font.pixelSize(), -pad, -pad),
                   Qt::AlignLeft | Qt::AlignTop,
                   tr("tracking error %1 mm").arg(error_mm, 0, 'f', 2));
  painter.restore();
}

void FiveBarDrawing::PaintWorkspace(QPainter& painter, const ViewTransform& view) const {
  const QRectF box(view.Map(parameters_.workspace_x_min, parameters_.workspace_y_max),
                   view.Map(parameters_.workspace_x_max, parameters_.workspace_y_min));
  painter.setPen(QPen(QColor(style::kLimit), 1.5, Qt::DashLine));
  painter.setBrush(QColor(0xd5, 0x5e, 0x00, 14));
  painter.drawRect(box);
}

void FiveBarDrawing::PaintPaths(QPainter& painter, const ViewTransform& view, int rows_done,
                                const QPointF& now, double width_px) const {
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(style::kReference), width_px, Qt::DashLine, Qt::RoundCap));
  DrawPath(painter, view, reference_path_, static_cast<int>(reference_path_.size()), nullptr);
  painter.setPen(QPen(QColor(style::kPath), width_px, Qt::SolidLine, Qt::RoundCap,
                      Qt::RoundJoin));
  DrawPath(painter, view, traced_path_, rows_done, &now);
}

void FiveBarDrawing::PaintLinkage(QPainter& painter, const ViewTransform& view,
                                  const FiveBarPoints& points, const QRectF& viewport) const {
  auto at = [&view](const Eigen::Vector2d& p) { return view.Map(p.x(), p.y()); };
  const double link_px = std::max(5.0, view.Length(0.012));
  const double joint_px = 0.75 * link_px;

  // The base: a plate under the motors and a housing on each motor axis.
  const QPointF left = at(points.motor_left);
  const QPointF right = at(points.motor_right);
  const double housing = 2.2 * link_px;
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(style::kStructure));
  painter.drawRoundedRect(QRectF(left.x() - housing, left.y() + 0.6 * housing,
                                 right.x() - left.x() + 2.0 * housing, 0.5 * housing),
                          2.0, 2.0);
  for (const QPointF& motor : {left, right}) {
    painter.drawEllipse(motor, housing, housing);
  }

  painter.setPen(QPen(QColor(style::kLink), link_px, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(at(points.elbow_left), at(points.end_effector));
  painter.drawLine(at(points.elbow_right), at(points.end_effector));
  painter.setPen(QPen(QColor(style::kBody), link_px, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(left, at(points.elbow_left));
  painter.drawLine(right, at(points.elbow_right));

  for (const Eigen::Vector2d& joint :
       {points.motor_left, points.motor_right, points.elbow_left, points.elbow_right}) {
    DrawJoint(painter, at(joint), joint_px);
  }
  // The end effector: the pen that traces the path.
  painter.setPen(QPen(Qt::white, 1.5));
  painter.setBrush(QColor(style::kPath).darker(130));
  painter.drawEllipse(at(points.end_effector), 1.2 * joint_px, 1.2 * joint_px);

  const QFont font = style::LabelFont(viewport);
  painter.setFont(font);
  painter.setPen(QColor(style::kText));
  const double middle = 0.5 * (left.x() + right.x());
  const QRectF label(middle - 0.5 * viewport.width(), left.y() + 1.3 * housing, viewport.width(),
                     1.4 * font.pixelSize());
  painter.drawText(label, Qt::AlignHCenter | Qt::AlignTop, tr("motors q1 (left), q2 (right)"));
}

void FiveBarDrawing::PaintInset(QPainter& painter, const QRectF& viewport, int rows_done,
                                const QPointF& now, const QPointF& reference_now) const {
  const QRectF frame = InsetRect(viewport);
  const ViewTransform zoom = InsetTransform(viewport);
  painter.save();
  painter.setPen(QPen(QColor(style::kStructure), 1.0));
  painter.setBrush(Qt::white);
  painter.drawRect(frame);
  painter.setClipRect(frame.adjusted(1, 1, -1, -1), Qt::IntersectClip);
  PaintPaths(painter, zoom, rows_done, now, 2.0);
  painter.setPen(QPen(QColor(style::kReference).darker(115), 2.0));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(zoom.Map(reference_now.x(), reference_now.y()), 5.0, 5.0);
  painter.setPen(QPen(Qt::white, 1.0));
  painter.setBrush(QColor(style::kPath).darker(130));
  painter.drawEllipse(zoom.Map(now.x(), now.y()), 4.0, 4.0);

  // Title and a scale bar of half the radius.
  QFont font = style::LabelFont(viewport);
  font.setPixelSize(std::max(9, font.pixelSize() - 2));
  painter.setFont(font);
  painter.setPen(QColor(style::kText));
  const double pad = 0.5 * font.pixelSize();
  painter.drawText(frame.adjusted(pad, pad, -pad, -pad), Qt::AlignLeft | Qt::AlignTop,
                   tr("zoom on the circle"));
  const double bar_m = 0.5 * reference_.radius;
  const double bar_px = zoom.Length(bar_m);
  const QPointF bar_end(frame.right() - pad, frame.bottom() - pad);
  const QPointF bar_start = bar_end - QPointF(bar_px, 0.0);
  painter.setPen(QPen(QColor(style::kText), 2.0, Qt::SolidLine, Qt::FlatCap));
  painter.drawLine(bar_start, bar_end);
  painter.drawText(QRectF(bar_start.x() - 2.0 * font.pixelSize(),
                          bar_end.y() - 1.6 * font.pixelSize(), bar_px + 2.0 * font.pixelSize(),
                          1.4 * font.pixelSize()),
                   Qt::AlignRight | Qt::AlignBottom, tr("%1 mm").arg(1e3 * bar_m, 0, 'f', 0));
  painter.restore();
}

QString FiveBarDrawing::Caption() const {
  return tr("Pantograph (five-bar): blue proximal links turned by the motors, orange distal "
            "links; dashed blue: the reference (%1 mm circle); purple: the path traced so far; "
            "dashed red: the workspace box. The inset magnifies the circle.")
      .arg(1e3 * reference_.radius, 0, 'f', 0);
}

}  // namespace bps::widgets
