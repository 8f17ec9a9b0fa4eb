#include "figures/figure_legend.h"

#include <algorithm>

namespace bps::widgets {

QColor SeriesColor(bps::SeriesStyle style, const QColor& palette) {
  return style == bps::SeriesStyle::kDashed ? QColor(70, 70, 70) : palette;
}

std::vector<LegendEntry> PanelLegendEntries(
    const bps::FigurePanel& panel, const std::function<QColor(const std::string&)>& color_of) {
  std::vector<LegendEntry> entries;
  for (const bps::FigureSeries& series : panel.series) {
    if (series.name.empty()) continue;
    const QString name = QString::fromStdString(series.name);
    const bool seen = std::any_of(entries.begin(), entries.end(),
                                  [&name](const LegendEntry& entry) { return entry.name == name; });
    if (seen) continue;
    entries.push_back({name, series.style, SeriesColor(series.style, color_of(series.name))});
  }
  return entries;
}

QString LegendHtml(const std::vector<LegendEntry>& entries) {
  QStringList parts;
  for (const LegendEntry& entry : entries) {
    // Box-drawing and geometric-shape glyphs (DejaVu Sans and most fonts have them).
    QString sample;
    QString background;
    switch (entry.style) {
      case bps::SeriesStyle::kLine:
        sample = QStringLiteral("\u2501\u2501");  // heavy horizontal line
        break;
      case bps::SeriesStyle::kBand: {
        sample = QStringLiteral("\u2501\u2501");
        QColor fill = entry.color;
        fill.setAlpha(70);
        // Qt's rich text takes #AARRGGBB for a translucent background.
        background = QStringLiteral("; background-color: ") + fill.name(QColor::HexArgb);
        break;
      }
      case bps::SeriesStyle::kDashed:
        sample = QStringLiteral("\u254D\u254D");  // heavy dashed line
        break;
      case bps::SeriesStyle::kScatter:
        sample = QStringLiteral("\u25CF");  // black circle
        break;
      case bps::SeriesStyle::kBars:
        sample = QStringLiteral("\u25A0");  // black square
        break;
    }
    // nowrap: a name breaks neither at its spaces nor at its hyphens.
    parts.append(QStringLiteral("<span style=\"white-space: nowrap\"><span style=\"color: "
                                "%1%2\">%3</span> %4</span>")
                     .arg(entry.color.name(), background, sample, entry.name.toHtmlEscaped()));
  }
  // Wide gaps between entries are where lines break.
  return parts.join(QStringLiteral(" &nbsp;&nbsp; "));
}

}  // namespace bps::widgets
