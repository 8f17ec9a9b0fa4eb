#pragma once
/// A figure's legend as rich text (FigureView puts it in a word-wrapped label above the
/// panels, or above one panel): a sample of each series' style in its colour, then its name.
/// Qt Charts' own legend lays its entries out in one row and cuts long names to "cart...";
/// preset names ("cartpole-fuzzy-absolute-enac") need to wrap instead, and a label above
/// the chart never covers data.

#include <functional>
#include <string>
#include <vector>

#include <QColor>
#include <QString>

#include "figures/figure_data.h"

namespace bps::widgets {

/// The colour a series is drawn in: `palette` (its name's colour in this figure), except a
/// reference (kDashed), which is dark grey: it reads as "not a result" beside the palette.
QColor SeriesColor(bps::SeriesStyle style, const QColor& palette);

struct LegendEntry {
  QString name;
  bps::SeriesStyle style = bps::SeriesStyle::kLine;
  QColor color;  ///< as drawn (SeriesColor)
};

/// A panel's entries in drawing order: one per name, nameless series left out.
std::vector<LegendEntry> PanelLegendEntries(
    const bps::FigurePanel& panel, const std::function<QColor(const std::string&)>& color_of);

/// The entries as HTML: a style sample (line, dashed line, band, dot, bar) in the entry's
/// colour, a non-breaking space and the escaped name; entries break between, never inside.
QString LegendHtml(const std::vector<LegendEntry>& entries);

}  // namespace bps::widgets
