#pragma once
/// The end effector's live path against its reference in the plane (the Hardware dock), drawn
/// with QPainter at equal scale on both axes: the reference in grey, the measured path in blue,
/// the latest point as a dot, and the device's workspace box when known. Cheap to repaint at
/// telemetry rate, unlike a Qt Charts plot (strip_chart.h says why that matters).

#include <vector>

#include <QPointF>
#include <QRectF>
#include <QWidget>

namespace bps::widgets {

class XyPathView : public QWidget {
  Q_OBJECT

 public:
  explicit XyPathView(QWidget* parent = nullptr);

  /// The reference path (m), drawn whole.
  void SetReference(std::vector<QPointF> points);
  /// The workspace box (m, absolute end-effector coordinates); an empty rect hides it.
  void SetWorkspace(const QRectF& box);
  /// The measured path so far (m).
  void AppendActual(const QPointF& point);
  void ClearActual();

  int actual_count() const { return static_cast<int>(actual_.size()); }
  QSize sizeHint() const override { return QSize(260, 220); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<QPointF> reference_;
  std::vector<QPointF> actual_;
  QRectF workspace_;
};

}  // namespace bps::widgets
