#pragma once
/// The colour of chain c in every per-chain plot (traces, histograms, autocorrelation), so that
/// a chain is the same colour on every page: Okabe and Ito's palette for colour-blind readers
/// (2008), repeating after eight chains.

#include <QColor>
#include <QString>

namespace bps::widgets {

QColor ChainColor(int chain);
/// The legend's name of chain c, counted from 1 as a user counts: "chain 1" for the first,
/// then only the number ("2", "3", ...), so that a legend of four chains fits a plot of a
/// quarter of the window ("chain 1", "chain 2", ... were cut to "ch...").
QString ChainName(int chain);

}  // namespace bps::widgets
