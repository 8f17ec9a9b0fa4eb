#pragma once
/// A light live chart of a few signals over the last seconds (the Hardware dock's tracking error
/// and torques), drawn with QPainter: one polyline per signal, no scene graph, so that a
/// repaint at 25-30 Hz costs the GUI thread well under a millisecond (the Qt Charts plots of
/// the results view cost tens of ms; adaptive_refresh.h). Values outside the y range are drawn
/// at its edge; the range is fixed by the owner (limits known from the device) or grows to fit.

#include <vector>

#include <QColor>
#include <QString>
#include <QWidget>

namespace bps::widgets {

class StripChart : public QWidget {
  Q_OBJECT

 public:
  explicit StripChart(QWidget* parent = nullptr);

  /// The signals: names (with units) and colours; clears the data.
  void SetSignals(const QStringList& names, const std::vector<QColor>& colours);
  void SetTitle(const QString& title);
  /// A fixed y range, or (min >= max) a range that grows to fit the data shown.
  void SetRange(double min, double max);
  /// One column of the time axis: t (s) and one value per signal. Older points than
  /// `window_seconds` before the newest are dropped.
  void Append(double t, const std::vector<double>& values);
  void Clear();
  void SetWindow(double seconds);

  int point_count() const { return static_cast<int>(times_.size()); }
  /// The latest value of signal `index` (NaN when empty).
  double latest(int index) const;

  QSize sizeHint() const override { return QSize(240, 100); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void DropOld();

  QString title_;
  QStringList names_;
  std::vector<QColor> colours_;
  std::vector<double> times_;
  std::vector<std::vector<double>> values_;  // values_[signal][i]
  double min_ = 0.0, max_ = 0.0;
  double window_ = 5.0;
};

}  // namespace bps::widgets
