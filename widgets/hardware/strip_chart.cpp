#include "hardware/strip_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPainter>
#include <QPainterPath>

namespace bps::widgets {

StripChart::StripChart(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(80);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void StripChart::SetSignals(const QStringList& names, const std::vector<QColor>& colours) {
  names_ = names;
  colours_ = colours;
  colours_.resize(static_cast<std::size_t>(names.size()), QColor(Qt::black));
  Clear();
}

void StripChart::SetTitle(const QString& title) {
  title_ = title;
  update();
}

void StripChart::SetRange(double min, double max) {
  min_ = min;
  max_ = max;
  update();
}

void StripChart::SetWindow(double seconds) {
  window_ = std::max(seconds, 0.1);
  DropOld();
  update();
}

void StripChart::Clear() {
  times_.clear();
  values_.assign(static_cast<std::size_t>(names_.size()), {});
  update();
}

void StripChart::Append(double t, const std::vector<double>& values) {
  if (!times_.empty() && t < times_.back()) Clear();  // a new episode's clock starts again
  times_.push_back(t);
  for (std::size_t k = 0; k < values_.size(); ++k) {
    values_[k].push_back(k < values.size() ? values[k] : std::nan(""));
  }
  DropOld();
  update();
}

void StripChart::DropOld() {
  if (times_.empty()) return;
  const double oldest = times_.back() - window_;
  const auto first = std::lower_bound(times_.begin(), times_.end(), oldest);
  const auto drop = first - times_.begin();
  if (drop == 0) return;
  times_.erase(times_.begin(), first);
  for (std::vector<double>& column : values_) column.erase(column.begin(), column.begin() + drop);
}

double StripChart::latest(int index) const {
  if (index < 0 || index >= static_cast<int>(values_.size()) || values_[index].empty()) {
    return std::nan("");
  }
  return values_[index].back();
}

void StripChart::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QFontMetrics metrics = painter.fontMetrics();
  const int line = metrics.height();
  const QRect plot = rect().adjusted(48, line + 4, -8, -line - 2);
  // Legend right-aligned on the title line, with the latest values; the title gets what is
  // left (elided), so the two never overlap.
  int x = width() - 6;
  for (int k = static_cast<int>(names_.size()) - 1; k >= 0; --k) {
    const double v = latest(k);
    const QString entry = std::isfinite(v) ? QStringLiteral("%1 %2").arg(names_[k]).arg(v, 0, 'f', 2)
                                           : names_[k];
    x -= metrics.horizontalAdvance(entry);
    painter.setPen(colours_[static_cast<std::size_t>(k)]);
    painter.drawText(x, 2 + metrics.ascent(), entry);
    x -= 12;
  }
  painter.setPen(palette().text().color());
  painter.drawText(QRect(4, 2, std::max(0, x - 4), line), Qt::AlignLeft,
                   metrics.elidedText(title_, Qt::ElideRight, std::max(0, x - 4)));
  painter.setPen(palette().mid().color());
  painter.drawRect(plot.adjusted(0, 0, -1, -1));
  if (plot.width() < 4 || plot.height() < 4) return;

  double low = min_, high = max_;
  if (!(low < high)) {
    low = std::numeric_limits<double>::infinity();
    high = -low;
    for (const std::vector<double>& column : values_) {
      for (double v : column) {
        if (!std::isfinite(v)) continue;
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
    if (!(low < high)) {
      low = std::isfinite(low) ? low - 1.0 : -1.0;
      high = std::isfinite(high) ? high + 1.0 : 1.0;
    }
  }
  painter.setPen(palette().text().color());
  painter.drawText(QRect(0, plot.top() - line / 2, 44, line), Qt::AlignRight,
                   QString::number(high, 'g', 3));
  painter.drawText(QRect(0, plot.bottom() - line / 2, 44, line), Qt::AlignRight,
                   QString::number(low, 'g', 3));
  // The first window fills from the left (0 .. window); then the axis scrolls with the data.
  const double t_end = times_.empty() ? window_ : std::max(times_.back(), window_);
  const double t_start = t_end - window_;
  painter.drawText(QRect(plot.left(), plot.bottom() + 2, plot.width(), line), Qt::AlignLeft,
                   tr("%1 s").arg(t_start, 0, 'f', 1));
  painter.drawText(QRect(plot.left(), plot.bottom() + 2, plot.width(), line), Qt::AlignRight,
                   tr("%1 s").arg(t_end, 0, 'f', 1));
  if (low < 0.0 && high > 0.0) {  // the zero line
    const double zero_y = plot.bottom() - (0.0 - low) / (high - low) * plot.height();
    painter.setPen(QPen(palette().mid().color(), 1, Qt::DashLine));
    painter.drawLine(QPointF(plot.left(), zero_y), QPointF(plot.right(), zero_y));
  }
  for (std::size_t k = 0; k < values_.size(); ++k) {
    QPainterPath path;
    bool open = false;
    for (std::size_t i = 0; i < times_.size(); ++i) {
      const double v = values_[k][i];
      if (!std::isfinite(v)) {
        open = false;
        continue;
      }
      const double px = plot.left() + (times_[i] - t_start) / window_ * plot.width();
      const double py =
          plot.bottom() - (std::clamp(v, low, high) - low) / (high - low) * plot.height();
      if (open) {
        path.lineTo(px, py);
      } else {
        path.moveTo(px, py);
        open = true;
      }
    }
    painter.setPen(QPen(colours_[k], 1.0));
    painter.drawPath(path);
  }
}

}  // namespace bps::widgets
