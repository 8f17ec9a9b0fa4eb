#include "animation/ballbot_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPolygonF>

#include "animation/drawing_style.h"

namespace bps::widgets {
namespace {

namespace style = drawing_style;
using Index = Ballbot::StateIndex;

constexpr double kRadiansToDegrees = 57.29577951308232;
constexpr double kPi = 3.14159265358979323846;
// A ball that runs far away (a diverged run) is followed this far (m), then clipped: fitting
// x = 1e3 would shrink the robot to a dot.
constexpr double kFollowLimit = 3.0;
// Times set from a row index (k * dt) land on row k (as in playback_clock.cpp).
constexpr double kRowSlack = 1e-9;

// An angle in degrees for a label; -0.0 reads as 0.0.
double Degrees(double radians) {
  const double degrees = radians * kRadiansToDegrees;
  return std::abs(degrees) < 0.05 ? 0.0 : degrees;
}

bool IsFinite(const QPointF& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

QPointF Clamped(const QPointF& p) {
  return {std::clamp(p.x(), -kFollowLimit, kFollowLimit),
          std::clamp(p.y(), -kFollowLimit, kFollowLimit)};
}

// The angle of the body axis from the vertical (rad), in [0, pi].
double Tilt(const BodyAxis& u) { return std::acos(std::clamp(u.z, -1.0, 1.0)); }

}  // namespace

BodyAxis BallbotBodyAxis(const double* s) {
  // R (0, 0, 1) with R = Rz(phi_z) Ry(phi_y) Rx(phi_x): Rx gives (0, -sin phi_x, cos phi_x),
  // Ry turns it to (sin phi_y cos phi_x, -sin phi_x, cos phi_y cos phi_x), Rz about z.
  const double cx = std::cos(s[Index::kPhiX]);
  const double a = std::sin(s[Index::kPhiY]) * cx;
  const double b = -std::sin(s[Index::kPhiX]);
  const double cz = std::cos(s[Index::kPhiZ]);
  const double sz = std::sin(s[Index::kPhiZ]);
  return {cz * a - sz * b, sz * a + cz * b, std::cos(s[Index::kPhiY]) * cx};
}

BallbotDrawing::BallbotDrawing(const BallbotParameters& parameters) : parameters_(parameters) {
  SetTrajectory(Trajectory{});
}

void BallbotDrawing::SetTrajectory(const Trajectory& trajectory) {
  const double r = parameters_.ball_radius;
  const double height = 2.0 * parameters_.body_com_height;
  // The side view always holds the floor, the ball and the body leaning to the failure tilt
  // either way; the top view the ball and the lean scale's ring.
  const double side_reach = std::max(r, height * std::sin(parameters_.max_tilt) + kBodyWidth);
  const double top_reach = 1.15 * kLeanRingRadii * r;
  dt_ = trajectory.dt;
  track_.clear();
  torque_scale_ = 1.0;
  side_world_ = WorldBox{};
  top_world_ = WorldBox{};
  auto include = [&](const QPointF& centre) {
    const QPointF c = Clamped(centre);
    side_world_.Include(c.x() - side_reach, -0.06);
    side_world_.Include(c.x() + side_reach, r + height);
    top_world_.Include(c.x() - top_reach, c.y() - top_reach);
    top_world_.Include(c.x() + top_reach, c.y() + top_reach);
  };
  include(QPointF(0.0, 0.0));
  const int rows = trajectory.state_dim == Ballbot::kStateDim
                       ? static_cast<int>(trajectory.states.size() / Ballbot::kStateDim)
                       : 0;
  track_.reserve(static_cast<std::size_t>(rows));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < rows; ++k) {
    const double* s = trajectory.states.data() + static_cast<std::size_t>(k) * Ballbot::kStateDim;
    if (!style::AllFinite(s, Ballbot::kStateDim)) {
      track_.emplace_back(nan, nan);
      continue;
    }
    track_.push_back(TopBallCentre(s));
    include(track_.back());
  }
  if (trajectory.action_dim == Ballbot::kActionDim) {
    for (double tau : trajectory.actions) {
      if (std::isfinite(tau)) torque_scale_ = std::max(torque_scale_, std::abs(tau));
    }
  }
  side_world_.Pad(0.02);
  top_world_.Pad(0.02);
}

QRectF BallbotDrawing::TorqueRect(const QRectF& viewport) const {
  const double line = 1.7 * style::LabelFont(viewport).pixelSize();
  const double height = 3.0 * line + 0.8 * line;
  return {viewport.left(), viewport.bottom() - height, viewport.width(), height};
}

// The views share what the torque panel leaves: side by side in a wide area, else stacked.
QRectF BallbotDrawing::SideRect(const QRectF& viewport) const {
  QRectF area = viewport;
  area.setBottom(TorqueRect(viewport).top());
  if (area.width() >= area.height()) return {area.left(), area.top(), 0.5 * area.width(), area.height()};
  return {area.left(), area.top(), area.width(), 0.5 * area.height()};
}

QRectF BallbotDrawing::TopRect(const QRectF& viewport) const {
  QRectF area = viewport;
  area.setBottom(TorqueRect(viewport).top());
  if (area.width() >= area.height()) {
    return {area.left() + 0.5 * area.width(), area.top(), 0.5 * area.width(), area.height()};
  }
  return {area.left(), area.top() + 0.5 * area.height(), area.width(), 0.5 * area.height()};
}

ViewTransform BallbotDrawing::SideTransform(const QRectF& viewport) const {
  // The pane's top holds three lines of text (time, title, angle), its bottom the tick
  // numbers: the picture fits between them.
  const double font = style::LabelFont(viewport).pixelSize();
  const QRectF pane = SideRect(viewport);
  // A tiny viewport keeps most of its pane for the picture.
  return ViewTransform(side_world_,
                       pane.adjusted(0.0, std::min(3.6 * font, 0.4 * pane.height()), 0.0, 0.0),
                       std::min(1.4 * font, 0.1 * pane.height()));
}

ViewTransform BallbotDrawing::TopTransform(const QRectF& viewport) const {
  // Two lines of title and the +y label at the top.
  const double font = style::LabelFont(viewport).pixelSize();
  const QRectF pane = TopRect(viewport);
  return ViewTransform(top_world_,
                       pane.adjusted(0.0, std::min(3.4 * font, 0.4 * pane.height()), 0.0, 0.0),
                       std::min(1.0 * font, 0.1 * pane.height()));
}

QPointF BallbotDrawing::SideBallCentre(const double* s) const {
  return {parameters_.ball_radius * s[Index::kThetaY], parameters_.ball_radius};
}

QPointF BallbotDrawing::SideBodyTop(const double* s) const {
  const BodyAxis u = BallbotBodyAxis(s);
  const double length = 2.0 * parameters_.body_com_height;
  return SideBallCentre(s) + QPointF(length * u.x, length * u.z);
}

QPointF BallbotDrawing::SideSpokeEnd(const double* s) const {
  const double r = parameters_.ball_radius;
  const double theta = s[Index::kThetaY];
  return SideBallCentre(s) + QPointF(r * std::sin(theta), r * std::cos(theta));
}

QPointF BallbotDrawing::TopBallCentre(const double* s) const {
  const double r = parameters_.ball_radius;
  return {r * s[Index::kThetaY], -r * s[Index::kThetaX]};
}

QPointF BallbotDrawing::TopLeanHead(const double* s) const {
  const BodyAxis u = BallbotBodyAxis(s);
  const QPointF centre = TopBallCentre(s);
  const double horizontal = std::hypot(u.x, u.y);
  if (!(horizontal > 0.0)) return centre;
  const double length = Tilt(u) / std::max(parameters_.max_tilt, 1e-6) * kLeanRingRadii *
                        parameters_.ball_radius;
  return centre + QPointF(length * u.x / horizontal, length * u.y / horizontal);
}

void BallbotDrawing::Paint(QPainter& painter, const QRectF& viewport, const double* state,
                           const double* action, double t) const {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  painter.setClipRect(viewport);
  const bool drawable = state != nullptr && style::AllFinite(state, Ballbot::kStateDim);
  if (drawable) {
    const int rows_done =
        dt_ > 0.0 && std::isfinite(t) ? static_cast<int>(std::floor(t / dt_ + kRowSlack)) : 0;
    PaintSide(painter, viewport, state);
    PaintTop(painter, viewport, state, rows_done);
  } else {
    style::DrawMessage(painter, SideRect(viewport).united(TopRect(viewport)),
                       tr("The run diverged here: the state is not finite."));
  }
  const double zero[Ballbot::kActionDim] = {0.0, 0.0, 0.0};
  const bool has_torques = action != nullptr && style::AllFinite(action, Ballbot::kActionDim);
  PaintTorques(painter, viewport, has_torques ? action : zero);
  style::DrawTime(painter, viewport, t);
  painter.restore();
}

void BallbotDrawing::PaintSide(QPainter& painter, const QRectF& viewport, const double* s) const {
  const ViewTransform view = SideTransform(viewport);
  const QRectF pane = SideRect(viewport);
  const QFont font = style::LabelFont(viewport);
  painter.save();
  painter.setClipRect(pane, Qt::IntersectClip);
  painter.setFont(font);

  // The floor, with ticks under it: the finest of 0.1, 0.25, 0.5, 1 m whose labels do not touch.
  const double floor_y = view.Map(0.0, 0.0).y();
  painter.fillRect(QRectF(pane.left(), floor_y, pane.width(), pane.bottom() - floor_y),
                   QColor(0xec, 0xee, 0xf2));
  painter.setPen(QPen(QColor(style::kStructure), 2.0));
  painter.drawLine(QPointF(pane.left(), floor_y), QPointF(pane.right(), floor_y));
  const double tick_px = 0.4 * font.pixelSize();
  painter.setPen(QPen(QColor(style::kStructure), 1.0));
  double spacing = 1.0;
  for (double candidate : {0.5, 0.25, 0.1}) {
    if (view.Length(candidate) >= 4.2 * font.pixelSize()) spacing = candidate;
  }
  for (double x = std::ceil(side_world_.x_min / spacing) * spacing;
       x <= side_world_.x_max + 1e-9; x += spacing) {
    const QPointF at = view.Map(x, 0.0);
    painter.drawLine(at, at + QPointF(0.0, tick_px));
    painter.drawText(QRectF(at.x() - 3.0 * font.pixelSize(), at.y() + tick_px,
                            6.0 * font.pixelSize(), 1.4 * font.pixelSize()),
                     Qt::AlignHCenter | Qt::AlignTop,
                     tr("%1 m").arg(std::abs(x) < 1e-9 ? 0.0 : x, 0, 'f', 2));
  }

  const QPointF centre_world = SideBallCentre(s);
  const QPointF centre = view.Map(centre_world.x(), centre_world.y());
  const QPointF top_world = SideBodyTop(s);
  const QPointF top = view.Map(top_world.x(), top_world.y());
  const double height = 2.0 * parameters_.body_com_height;
  // The vertical the tilt is measured from.
  painter.setPen(QPen(QColor(0x9a, 0xa0, 0xaa), 1.0, Qt::DashLine));
  painter.drawLine(centre, view.Map(centre_world.x(), centre_world.y() + 0.8 * height));

  // The body: a box from the ball centre along the projected axis.
  const QPointF along = top - centre;
  const double length = std::hypot(along.x(), along.y());
  if (length >= 1.0) {
    const QPointF normal = QPointF(-along.y(), along.x()) / length * (0.5 * view.Length(kBodyWidth));
    const QPolygonF box({centre + normal, top + normal, top - normal, centre - normal});
    painter.setPen(QPen(QColor(style::kBody).darker(140), 1.5));
    painter.setBrush(QColor(style::kBody));
    painter.drawPolygon(box);
    // The centre of mass at l along the axis.
    const QPointF com = centre + along * (parameters_.body_com_height / height);
    const double com_px = std::max(4.0, 0.25 * view.Length(kBodyWidth));
    painter.setPen(QPen(QColor(style::kStructure), 1.5));
    painter.setBrush(Qt::white);
    painter.drawEllipse(com, com_px, com_px);
  }

  // The ball over the body's foot, with its spoke.
  const double r_px = view.Length(parameters_.ball_radius);
  painter.setPen(QPen(QColor(style::kLink).darker(140), 1.5));
  painter.setBrush(QColor(style::kLink));
  painter.drawEllipse(centre, r_px, r_px);
  const QPointF spoke_world = SideSpokeEnd(s);
  painter.setPen(QPen(QColor(style::kStructure), std::max(2.0, 0.08 * r_px), Qt::SolidLine,
                      Qt::RoundCap));
  painter.drawLine(centre, view.Map(spoke_world.x(), spoke_world.y()));
  painter.setBrush(QColor(style::kStructure));
  painter.setPen(Qt::NoPen);
  painter.drawEllipse(centre, 0.1 * r_px, 0.1 * r_px);

  // Under the time: the view's name and its angle.
  painter.setPen(QColor(style::kText));
  const double pad = 0.6 * font.pixelSize();
  painter.drawText(pane.adjusted(pad, pad + 1.5 * font.pixelSize(), -pad, -pad),
                   Qt::AlignLeft | Qt::AlignTop,
                   tr("side view (x–z)\nφy = %1°   ball x = %2 m")
                       .arg(Degrees(s[Index::kPhiY]), 0, 'f', 1)
                       .arg(centre_world.x(), 0, 'f', 2));
  painter.restore();
}

void BallbotDrawing::PaintTop(QPainter& painter, const QRectF& viewport, const double* s,
                              int rows_done) const {
  const ViewTransform view = TopTransform(viewport);
  const QRectF pane = TopRect(viewport);
  const QFont font = style::LabelFont(viewport);
  const double r = parameters_.ball_radius;
  painter.save();
  painter.setClipRect(pane, Qt::IntersectClip);
  painter.setFont(font);
  // A faint frame parts the views.
  painter.setPen(QPen(QColor(0xd0, 0xd4, 0xdc), 1.0));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(pane.adjusted(1.0, 1.0, -1.0, -1.0));

  // The axes through the origin, labelled at their positive ends.
  painter.setPen(QPen(QColor(0xb0, 0xb6, 0xc0), 1.0, Qt::DotLine));
  const QPointF origin = view.Map(0.0, 0.0);
  painter.drawLine(QPointF(pane.left(), origin.y()), QPointF(pane.right(), origin.y()));
  painter.drawLine(QPointF(origin.x(), pane.top()), QPointF(origin.x(), pane.bottom()));
  painter.setPen(QColor(style::kText));
  const double pad = 0.6 * font.pixelSize();
  painter.drawText(QRectF(pane.right() - 3.0 * font.pixelSize() - pad, origin.y(),
                          3.0 * font.pixelSize(), 1.4 * font.pixelSize()),
                   Qt::AlignRight | Qt::AlignTop, QStringLiteral("+x"));
  // Below the pane's two title lines.
  painter.drawText(QRectF(origin.x() + 0.3 * font.pixelSize(),
                          pane.top() + pad + 3.0 * font.pixelSize(), 3.0 * font.pixelSize(),
                          1.4 * font.pixelSize()),
                   Qt::AlignLeft | Qt::AlignTop, QStringLiteral("+y"));

  // The ball's track so far (a non-finite sample breaks it).
  painter.setPen(QPen(QColor(style::kPath), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  QPolygonF line;
  const int end = std::min<int>(rows_done + 1, static_cast<int>(track_.size()));
  for (int i = 0; i < end; ++i) {
    if (!IsFinite(track_[i])) {
      if (line.size() >= 2) painter.drawPolyline(line);
      line.clear();
      continue;
    }
    line << view.Map(track_[i].x(), track_[i].y());
  }
  const QPointF centre_world = TopBallCentre(s);
  line << view.Map(centre_world.x(), centre_world.y());
  if (line.size() >= 2) painter.drawPolyline(line);

  const QPointF centre = view.Map(centre_world.x(), centre_world.y());
  // The lean scale: the dashed ring is the failure tilt.
  const double ring_px = view.Length(kLeanRingRadii * r);
  painter.setPen(QPen(QColor(style::kLimit), 1.5, Qt::DashLine));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(centre, ring_px, ring_px);
  painter.setPen(QColor(style::kLimit));
  painter.drawText(QRectF(centre.x() + 0.72 * ring_px, centre.y() - 0.72 * ring_px - 1.4 * font.pixelSize(),
                          6.0 * font.pixelSize(), 1.4 * font.pixelSize()),
                   Qt::AlignLeft | Qt::AlignBottom,
                   tr("%1° fails").arg(parameters_.max_tilt * kRadiansToDegrees, 0, 'f', 0));

  // The ball, and the omniwheels at their azimuths turned by the yaw, numbered.
  const double r_px = view.Length(r);
  painter.setPen(QPen(QColor(style::kLink).darker(140), 1.5));
  painter.setBrush(QColor(0xe6, 0x9f, 0x00, 110));
  painter.drawEllipse(centre, r_px, r_px);
  const double wheel_ring = r * std::sin(parameters_.wheel_zenith);
  QFont small = font;
  small.setPixelSize(std::max(9, font.pixelSize() - 3));
  painter.setFont(small);
  for (int i = 0; i < Ballbot::kActionDim; ++i) {
    const double azimuth = s[Index::kPhiZ] + i * 2.0 * kPi / 3.0;
    const QPointF at = view.Map(centre_world.x() + wheel_ring * std::cos(azimuth),
                                centre_world.y() + wheel_ring * std::sin(azimuth));
    const double wheel_px = std::max(7.0, 0.22 * r_px);
    painter.setPen(QPen(Qt::white, 1.0));
    painter.setBrush(QColor(style::kStructure));
    painter.drawEllipse(at, wheel_px, wheel_px);
    painter.setPen(Qt::white);
    painter.drawText(QRectF(at.x() - wheel_px, at.y() - wheel_px, 2.0 * wheel_px, 2.0 * wheel_px),
                     Qt::AlignCenter, QString::number(i + 1));
  }
  painter.setFont(font);

  // The lean: where the body's top leans, as long as the tilt on the ring's scale.
  const QPointF head_world = TopLeanHead(s);
  style::DrawArrow(painter, centre, view.Map(head_world.x(), head_world.y()),
                   QColor(style::kBody), std::max(3.0, 0.1 * r_px), 1.1 * font.pixelSize());

  painter.setPen(QColor(style::kText));
  painter.drawText(pane.adjusted(pad, pad, -pad, -pad), Qt::AlignLeft | Qt::AlignTop,
                   tr("top view (x–y)\nφx = %1°   φz = %2°   tilt %3°")
                       .arg(Degrees(s[Index::kPhiX]), 0, 'f', 1)
                       .arg(Degrees(s[Index::kPhiZ]), 0, 'f', 1)
                       .arg(Degrees(Tilt(BallbotBodyAxis(s))), 0, 'f', 1));
  painter.restore();
}

void BallbotDrawing::PaintTorques(QPainter& painter, const QRectF& viewport,
                                  const double* tau) const {
  const QRectF panel = TorqueRect(viewport);
  const QFont font = style::LabelFont(viewport);
  const double line = 1.7 * font.pixelSize();
  const double pad = 0.6 * font.pixelSize();
  painter.save();
  painter.setFont(font);
  painter.fillRect(panel, QColor(0xf3, 0xf4, 0xf7));
  const double label_w = 3.0 * font.pixelSize();
  const double value_w = 7.0 * font.pixelSize();
  const double bar_left = panel.left() + pad + label_w;
  const double bar_right = panel.right() - pad - value_w;
  const double zero_x = 0.5 * (bar_left + bar_right);
  const double half = 0.5 * (bar_right - bar_left);
  const double top = panel.top() + 0.4 * line;
  for (int i = 0; i < Ballbot::kActionDim; ++i) {
    const double y = top + i * line;
    painter.setPen(QColor(style::kText));
    painter.drawText(QRectF(panel.left() + pad, y, label_w, line), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("τ%1").arg(i + 1));
    // The bar's track, then the bar from zero.
    painter.fillRect(QRectF(bar_left, y + 0.2 * line, bar_right - bar_left, 0.6 * line),
                     QColor(0xe2, 0xe5, 0xea));
    const double fraction = std::clamp(tau[i] / torque_scale_, -1.0, 1.0);
    const double x_end = zero_x + fraction * half;
    painter.fillRect(QRectF(QPointF(std::min(zero_x, x_end), y + 0.2 * line),
                            QPointF(std::max(zero_x, x_end), y + 0.8 * line)),
                     QColor(style::kAction));
    painter.setPen(QPen(QColor(style::kStructure), 1.0));
    painter.drawLine(QPointF(zero_x, y + 0.1 * line), QPointF(zero_x, y + 0.9 * line));
    painter.setPen(QColor(style::kText));
    painter.drawText(QRectF(bar_right + pad, y, value_w - pad, line),
                     Qt::AlignRight | Qt::AlignVCenter,
                     tr("%1 N m").arg(tau[i], 0, 'f', 2));
  }
  painter.restore();
}

QString BallbotDrawing::Caption() const {
  return tr("Ballbot: side view (x–z) with the body (blue, COM dot at %1 m) and the ball "
            "(orange, r = %2 m) to scale, tilt from the dashed vertical; top view: the lean "
            "arrow (its length the tilt, the dashed ring %3°), wheels 1–3 turned by the yaw, the "
            "ball's track; bars: motor torques (full bar = %4 N m).")
      .arg(parameters_.body_com_height, 0, 'f', 3)
      .arg(parameters_.ball_radius, 0, 'f', 3)
      .arg(parameters_.max_tilt * kRadiansToDegrees, 0, 'f', 0)
      .arg(torque_scale_, 0, 'f', 1);
}

}  // namespace bps::widgets
