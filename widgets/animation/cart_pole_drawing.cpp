#include "animation/cart_pole_drawing.h"

#include <algorithm>
#include <cmath>


#include "animation/drawing_style.h"

namespace bps::widgets {
namespace {

namespace style = drawing_style;

constexpr double kTickSpacing = 0.5;    // m between track ticks
constexpr double kTrackOverhang = 0.2;  // m of rail drawn beyond each limit
constexpr double kRadiansToDegrees = 57.29577951308232;

double PivotHeight() {
  return CartPoleDrawing::kWheelRadius + CartPoleDrawing::kCartHeight;
}

}  // namespace

CartPoleDrawing::CartPoleDrawing(const CartPoleParameters& parameters, const TrackLimits& limits)
    : parameters_(parameters), limits_(limits) {
  if (!(limits_.upper > limits_.lower)) limits_ = TrackLimits{};
  SetTrajectory(Trajectory{});
}

void CartPoleDrawing::SetTrajectory(const Trajectory& trajectory) {
  // The default extent: the whole track, with room for the upright pole and the tick labels.
  world_ = WorldBox{};
  world_.Include(limits_.lower - kTrackOverhang, -0.1);
  world_.Include(limits_.upper + kTrackOverhang, PivotHeight() + parameters_.pole_length);
  force_scale_ = 1.0;
  if (trajectory.state_dim == CartPole::kStateDim) {
    const int rows = static_cast<int>(trajectory.states.size() / CartPole::kStateDim);
    for (int k = 0; k < rows; ++k) IncludeState(trajectory.states.data() + k * CartPole::kStateDim);
  }
  if (trajectory.action_dim == 1) {
    for (double a : trajectory.actions) {
      if (std::isfinite(a)) force_scale_ = std::max(force_scale_, std::abs(a));
    }
  }
  world_.Pad(0.05);
}

void CartPoleDrawing::IncludeState(const double* s) {
  if (!style::AllFinite(s, CartPole::kStateDim)) return;
  // A cart that runs far off the track is followed for half a track length more, then clipped:
  // fitting a diverged run's p = 1e3 would shrink everything else to a dot.
  const double half_span = 0.5 * (limits_.upper - limits_.lower);
  double clamped[CartPole::kStateDim] = {s[0], s[1], s[2], s[3]};
  clamped[CartPole::kP] =
      std::clamp(s[CartPole::kP], limits_.lower - half_span, limits_.upper + half_span);
  const double p = clamped[CartPole::kP];
  const double reach = 0.5 * kCartWidth + kLongestArrow;
  world_.Include(p - reach, kWheelRadius);
  world_.Include(p + reach, kWheelRadius);
  const QPointF tip = TipPosition(clamped);
  world_.Include(tip.x(), tip.y());
}

ViewTransform CartPoleDrawing::Transform(const QRectF& viewport) const {
  // Margins in pixels hold the labels drawn outside the world box (time, tick numbers).
  return ViewTransform(world_, viewport, 1.6 * style::LabelFont(viewport).pixelSize());
}

QPointF CartPoleDrawing::PivotPosition(const double* s) const {
  return {s[CartPole::kP], PivotHeight()};
}

QPointF CartPoleDrawing::TipPosition(const double* s) const {
  const double phi = s[CartPole::kPhi];
  const double l = parameters_.pole_length;
  // phi from upright, positive leaning toward +p (SPEC.md 3.1).
  return {s[CartPole::kP] + l * std::sin(phi), PivotHeight() + l * std::cos(phi)};
}

void CartPoleDrawing::Paint(QPainter& painter, const QRectF& viewport, const double* state,
                            const double* action, double t) const {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  painter.setClipRect(viewport);
  const ViewTransform view = Transform(viewport);
  PaintTrack(painter, view, viewport);
  if (state != nullptr && style::AllFinite(state, CartPole::kStateDim)) {
    const double force = action != nullptr && std::isfinite(action[0]) ? action[0] : 0.0;
    PaintForce(painter, view, viewport, state, force);
    PaintCartAndPole(painter, view, state);
    PaintReadout(painter, viewport, state, force);
  } else {
    style::DrawMessage(painter, viewport,
                       tr("The run diverged here: the state is not finite."));
  }
  style::DrawTime(painter, viewport, t);
  painter.restore();
}

void CartPoleDrawing::PaintTrack(QPainter& painter, const ViewTransform& view,
                                 const QRectF& viewport) const {
  const QFont font = style::LabelFont(viewport);
  painter.setFont(font);
  const double left = limits_.lower - kTrackOverhang;
  const double right = limits_.upper + kTrackOverhang;
  // The ground under the rail, then the rail.
  // The floor: everything below the rail, to the viewport's bottom, so the picture has a horizon.
  const double rail_y = view.Map(0.0, 0.0).y();
  painter.fillRect(QRectF(viewport.left(), rail_y, viewport.width(), viewport.bottom() - rail_y),
                   QColor(0xec, 0xee, 0xf2));
  painter.setPen(QPen(QColor(style::kStructure), 3.0, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(view.Map(left, 0.0), view.Map(right, 0.0));

  // Ticks every 0.5 m with their position below the rail.
  const double tick_px = 0.5 * font.pixelSize();
  painter.setPen(QPen(QColor(style::kStructure), 1.5));
  for (double x = std::ceil(limits_.lower / kTickSpacing) * kTickSpacing;
       x <= limits_.upper + 1e-9; x += kTickSpacing) {
    const QPointF at = view.Map(x, 0.0);
    painter.drawLine(at, at + QPointF(0.0, tick_px));
    const QRectF label(at.x() - 3.0 * font.pixelSize(), at.y() + tick_px,
                       6.0 * font.pixelSize(), 1.4 * font.pixelSize());
    painter.drawText(label, Qt::AlignHCenter | Qt::AlignTop,
                     QString::number(std::abs(x) < 1e-9 ? 0.0 : x, 'f', 1));
  }

  // The limits: posts as tall as the cart, labelled with their position.
  painter.setPen(QPen(QColor(style::kLimit), 4.0, Qt::SolidLine, Qt::FlatCap));
  for (double x : {limits_.lower, limits_.upper}) {
    painter.drawLine(view.Map(x, 0.0), view.Map(x, PivotHeight()));
  }
  painter.setPen(QColor(style::kLimit));
  for (double x : {limits_.lower, limits_.upper}) {
    const QPointF top = view.Map(x, PivotHeight());
    const QRectF label(top.x() - 4.0 * font.pixelSize(), top.y() - 1.5 * font.pixelSize(),
                       8.0 * font.pixelSize(), 1.4 * font.pixelSize());
    painter.drawText(label, Qt::AlignHCenter | Qt::AlignBottom,
                     tr("limit %1 m").arg(x, 0, 'f', 2));
  }
}

void CartPoleDrawing::PaintCartAndPole(QPainter& painter, const ViewTransform& view,
                                       const double* s) const {
  const double p = s[CartPole::kP];
  // Wheels behind the body.
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(style::kStructure));
  const double wheel_px = view.Length(kWheelRadius);
  for (double offset : {-0.3 * kCartWidth, 0.3 * kCartWidth}) {
    painter.drawEllipse(view.Map(p + offset, kWheelRadius), wheel_px, wheel_px);
  }
  // The body.
  const QRectF body(view.Map(p - 0.5 * kCartWidth, PivotHeight()),
                    view.Map(p + 0.5 * kCartWidth, kWheelRadius));
  painter.setPen(QPen(QColor(style::kBody).darker(140), 1.5));
  painter.setBrush(QColor(style::kBody));
  painter.drawRoundedRect(body, 0.08 * body.height(), 0.08 * body.height());

  // A faint upright line shows the angle the pole is measured from.
  const QPointF pivot = view.Map(p, PivotHeight());
  const double l = parameters_.pole_length;
  QPen upright(QColor(style::kStructure), 1.0, Qt::DashLine);
  upright.setColor(QColor(0x9a, 0xa0, 0xaa));
  painter.setPen(upright);
  painter.drawLine(pivot, view.Map(p, PivotHeight() + 0.5 * l));

  // The pole: a uniform rod of the model's length, at least 4 px wide.
  const QPointF tip_world = TipPosition(s);
  const QPointF tip = view.Map(tip_world.x(), tip_world.y());
  const double width = std::max(4.0, view.Length(0.022));
  painter.setPen(QPen(QColor(style::kLink), width, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(pivot, tip);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(style::kStructure));
  painter.drawEllipse(pivot, 0.45 * width, 0.45 * width);
}

void CartPoleDrawing::PaintForce(QPainter& painter, const ViewTransform& view,
                                 const QRectF& viewport, const double* s, double force) const {
  const double p = s[CartPole::kP];
  const double y = kWheelRadius + 0.5 * kCartHeight;
  const double length = kLongestArrow * std::clamp(force / force_scale_, -1.0, 1.0);
  // The arrow pushes the cart: it ends at the side the force acts on.
  const double end = force >= 0.0 ? p - 0.5 * kCartWidth : p + 0.5 * kCartWidth;
  const QPointF head = view.Map(end, y);
  const QPointF tail = view.Map(end - length, y);
  const QFont font = style::LabelFont(viewport);
  style::DrawArrow(painter, tail, head, QColor(style::kAction), std::max(3.0, view.Length(0.015)),
                   1.1 * font.pixelSize());
}

void CartPoleDrawing::PaintReadout(QPainter& painter, const QRectF& viewport, const double* s,
                                   double force) const {
  // The numbers a teacher reads aloud, top right: angle in degrees, position, force.
  const QFont font = style::LabelFont(viewport);
  painter.setFont(font);
  painter.setPen(QColor(style::kText));
  const double pad = 0.6 * font.pixelSize();
  const QString text = tr("φ = %1°    p = %2 m    a = %3 N")
                           .arg(s[CartPole::kPhi] * kRadiansToDegrees, 0, 'f', 1)
                           .arg(s[CartPole::kP], 0, 'f', 2)
                           .arg(force, 0, 'f', 1);
  painter.drawText(viewport.adjusted(pad, pad, -pad, -pad), Qt::AlignRight | Qt::AlignTop, text);
}

QString CartPoleDrawing::Caption() const {
  return tr("Cart-pole: pole %1 m drawn to scale, angle φ from upright; red posts: track "
            "limits; green arrow: force on the cart (longest = %2 N).")
      .arg(parameters_.pole_length, 0, 'f', 2)
      .arg(force_scale_, 0, 'f', 1);
}

}  // namespace bps::widgets
