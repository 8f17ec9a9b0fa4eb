#pragma once
/// Saving any plot (a ChartPlot, a QChartView, a whole panel: any QWidget) to a file, the
/// format chosen by the extension:
///   .png  a raster image rendered at kPngScale times the widget's size (crisp when printed),
///   .svg  vector graphics (QSvgGenerator),
///   .pdf  one vector page the size of the widget (QPdfWriter, 1 point per widget pixel).
/// The file is written atomically (QSaveFile): a failed export leaves no partial file behind.

#include <QString>
#include <QStringList>

class QWidget;

namespace bps::widgets {

/// PNG render scale: a 600 x 400 plot becomes a 1800 x 1200 image.
inline constexpr double kPngScale = 3.0;

/// A widget that has never been laid out (never shown) is first resized to this, so a
/// scripted export of a hidden plot is not a 100 x 30 stamp.
inline constexpr int kDefaultExportWidth = 800;
inline constexpr int kDefaultExportHeight = 500;

/// Writes `widget` to `path`. Returns false and sets `*error` (if given) to a translated
/// message when the extension is not png/svg/pdf (any case), the widget is null, or the file
/// cannot be written (e.g. the directory does not exist or is not writable).
bool ExportChart(QWidget* widget, const QString& path, QString* error = nullptr);
/// The same with the PNG rendered at `png_scale` times the widget's size instead of
/// kPngScale (the README's gallery uses 1); SVG and PDF ignore it. A scale that is not a
/// positive finite number, or an image too large to allocate, is reported as an error.
bool ExportChart(QWidget* widget, const QString& path, QString* error, double png_scale);

/// The extensions ExportChart understands, lower case without the dot: "png", "svg", "pdf".
QStringList ExportFormats();

}  // namespace bps::widgets
