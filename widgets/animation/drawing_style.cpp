#include "animation/drawing_style.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QFont>
#include <QPainterPath>

namespace bps::widgets::drawing_style {

QFont LabelFont(const QRectF& viewport) {
  QFont font;
  font.setPixelSize(static_cast<int>(std::clamp(viewport.height() / 28.0, 11.0, 18.0)));
  return font;
}

void DrawArrow(QPainter& painter, const QPointF& from, const QPointF& to, const QColor& colour,
               double width_px, double head_px) {
  const QPointF d = to - from;
  const double length = std::hypot(d.x(), d.y());
  if (!(length >= 1.0)) return;  // also false for NaN
  const QPointF unit = d / length;
  const QPointF normal(-unit.y(), unit.x());
  // A head never longer than the arrow, so a small force still reads as an arrow.
  const double head = std::min(head_px, 0.6 * length);
  const QPointF base = to - unit * head;
  painter.save();
  painter.setPen(QPen(colour, width_px, Qt::SolidLine, Qt::FlatCap));
  painter.drawLine(from, base);
  QPainterPath tip;
  tip.moveTo(to);
  tip.lineTo(base + normal * (0.5 * head));
  tip.lineTo(base - normal * (0.5 * head));
  tip.closeSubpath();
  painter.setPen(Qt::NoPen);
  painter.setBrush(colour);
  painter.drawPath(tip);
  painter.restore();
}

void DrawTime(QPainter& painter, const QRectF& viewport, double t) {
  painter.save();
  const QFont font = LabelFont(viewport);
  painter.setFont(font);
  painter.setPen(QColor(kText));
  const double pad = 0.6 * font.pixelSize();
  const QString text = QCoreApplication::translate("bps::widgets::PlantDrawing", "t = %1 s")
                           .arg(std::isfinite(t) ? t : 0.0, 0, 'f', 2);
  painter.drawText(viewport.adjusted(pad, pad, -pad, -pad), Qt::AlignLeft | Qt::AlignTop, text);
  painter.restore();
}

void DrawMessage(QPainter& painter, const QRectF& viewport, const QString& message) {
  painter.save();
  QFont font = LabelFont(viewport);
  font.setPixelSize(font.pixelSize() + 2);
  painter.setFont(font);
  painter.setPen(QColor(kText));
  painter.drawText(viewport, Qt::AlignCenter | Qt::TextWordWrap, message);
  painter.restore();
}

bool AllFinite(const double* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

}  // namespace bps::widgets::drawing_style
