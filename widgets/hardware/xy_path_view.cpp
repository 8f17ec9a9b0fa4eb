#include "hardware/xy_path_view.h"

#include <algorithm>

#include <QPainter>
#include <QPainterPath>

namespace bps::widgets {

XyPathView::XyPathView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(140, 140);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void XyPathView::SetReference(std::vector<QPointF> points) {
  reference_ = std::move(points);
  update();
}

void XyPathView::SetWorkspace(const QRectF& box) {
  workspace_ = box;
  update();
}

void XyPathView::AppendActual(const QPointF& point) {
  actual_.push_back(point);
  update();
}

void XyPathView::ClearActual() {
  actual_.clear();
  update();
}

void XyPathView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  // The view: the reference and the path, with a margin; the workspace box only when nothing
  // else is known (it is much larger than the circle, which would shrink to a dot).
  QRectF bounds;
  auto grow = [&bounds](const QPointF& p) {
    bounds = bounds.isNull() ? QRectF(p, QSizeF(1e-6, 1e-6)) : bounds.united(QRectF(p, QSizeF(1e-6, 1e-6)));
  };
  for (const QPointF& p : reference_) grow(p);
  for (const QPointF& p : actual_) grow(p);
  if (bounds.isNull()) bounds = workspace_;
  if (bounds.isNull()) return;
  const double margin = std::max(bounds.width(), bounds.height()) * 0.15 + 1e-3;
  bounds.adjust(-margin, -margin, margin, margin);
  const QRectF area = QRectF(rect()).adjusted(6, 6, -6, -6);
  const double scale = std::min(area.width() / bounds.width(), area.height() / bounds.height());
  const QPointF centre = bounds.center();
  // y up on screen, equal scale.
  auto map = [&](const QPointF& p) {
    return QPointF(area.center().x() + (p.x() - centre.x()) * scale,
                   area.center().y() - (p.y() - centre.y()) * scale);
  };
  auto polyline = [&](const std::vector<QPointF>& points) {
    QPainterPath path;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (i == 0) path.moveTo(map(points[i])); else path.lineTo(map(points[i]));
    }
    return path;
  };
  painter.setRenderHint(QPainter::Antialiasing);
  if (!workspace_.isNull()) {
    painter.setPen(QPen(QColor(200, 60, 60), 1, Qt::DashLine));
    painter.drawRect(QRectF(map(workspace_.bottomLeft()), map(workspace_.topRight())).normalized());
  }
  painter.setPen(QPen(QColor(150, 150, 150), 2));
  painter.drawPath(polyline(reference_));
  painter.setPen(QPen(QColor(25, 90, 200), 1.5));
  painter.drawPath(polyline(actual_));
  if (!actual_.empty()) {
    painter.setBrush(QColor(25, 90, 200));
    painter.drawEllipse(map(actual_.back()), 3.5, 3.5);
  }
  painter.setPen(palette().text().color());
  painter.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                   tr("path (blue) against the reference (grey)"));
}

}  // namespace bps::widgets
