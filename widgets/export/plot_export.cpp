#include "export/plot_export.h"

#include <cmath>

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>

namespace bps::widgets {
namespace {

// The translation context of this file's messages (lupdate reads PlotExport::tr calls).
struct PlotExport {
  Q_DECLARE_TR_FUNCTIONS(PlotExport)
};

void SetError(QString* error, const QString& message) {
  if (error) *error = message;
}

// Gives a widget that was never shown a layout and a sensible size.
QSize PrepareSize(QWidget* widget) {
  widget->ensurePolished();
  if (!widget->isVisible() && !widget->testAttribute(Qt::WA_WState_ExplicitShowHide)) {
    if (widget->width() < 200 || widget->height() < 150) {
      widget->resize(kDefaultExportWidth, kDefaultExportHeight);
    }
  }
  if (widget->layout()) widget->layout()->activate();
  return widget->size();
}

bool WritePng(QWidget* widget, QSize size, QIODevice* device, double scale) {
  QImage image(QSize(static_cast<int>(std::lround(size.width() * scale)),
                     static_cast<int>(std::lround(size.height() * scale))),
               QImage::Format_ARGB32_Premultiplied);
  if (image.isNull()) return false;  // too large to allocate
  image.setDevicePixelRatio(scale);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    widget->render(&painter);
  }
  return image.save(device, "PNG");
}

bool WriteSvg(QWidget* widget, QSize size, QIODevice* device, const QString& title) {
  QSvgGenerator generator;
  generator.setOutputDevice(device);
  generator.setSize(size);
  generator.setViewBox(QRect(QPoint(0, 0), size));
  generator.setTitle(title);
  generator.setDescription(PlotExport::tr("Exported by the Bayesian policy search workbench"));
  QPainter painter;
  if (!painter.begin(&generator)) return false;
  widget->render(&painter);
  return painter.end();
}

bool WritePdf(QWidget* widget, QSize size, QIODevice* device, const QString& title) {
  QPdfWriter writer(device);
  writer.setTitle(title);
  writer.setCreator(QStringLiteral("bps-workbench"));
  // 72 dpi: one PDF point per widget pixel, so the page is exactly the widget.
  writer.setResolution(72);
  writer.setPageSize(QPageSize(QSizeF(size), QPageSize::Point));
  writer.setPageMargins(QMarginsF(0, 0, 0, 0));
  QPainter painter;
  if (!painter.begin(&writer)) return false;
  widget->render(&painter);
  return painter.end();
}

}  // namespace

QStringList ExportFormats() {
  return {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")};
}

bool ExportChart(QWidget* widget, const QString& path, QString* error) {
  return ExportChart(widget, path, error, kPngScale);
}

bool ExportChart(QWidget* widget, const QString& path, QString* error, double png_scale) {
  // Up to 64 times: beyond that a plot's image is gigapixels, surely a mistake.
  constexpr double kMaxPngScale = 64.0;
  if (!(png_scale > 0.0) || !(png_scale <= kMaxPngScale)) {
    SetError(error, PlotExport::tr("Cannot export to \"%1\": the PNG scale %2 is not in (0, %3].")
                        .arg(path)
                        .arg(png_scale)
                        .arg(kMaxPngScale));
    return false;
  }
  if (!widget) {
    SetError(error, PlotExport::tr("There is no plot to export."));
    return false;
  }
  const QString format = QFileInfo(path).suffix().toLower();
  if (!ExportFormats().contains(format)) {
    SetError(error, PlotExport::tr(
                        "Cannot export to \"%1\": the file name must end in .png, .svg or .pdf.")
                        .arg(path));
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    SetError(error, PlotExport::tr("Cannot write \"%1\": %2").arg(path, file.errorString()));
    return false;
  }
  const QSize size = PrepareSize(widget);
  const QString title =
      widget->windowTitle().isEmpty() ? QFileInfo(path).baseName() : widget->windowTitle();
  bool written = false;
  if (format == u"png") {
    written = WritePng(widget, size, &file, png_scale);
  } else if (format == u"svg") {
    written = WriteSvg(widget, size, &file, title);
  } else {
    written = WritePdf(widget, size, &file, title);
  }
  if (!written) {
    file.cancelWriting();
    SetError(error, PlotExport::tr("Rendering the plot to \"%1\" failed.").arg(path));
    return false;
  }
  if (!file.commit()) {
    SetError(error, PlotExport::tr("Cannot write \"%1\": %2").arg(path, file.errorString()));
    return false;
  }
  return true;
}

}  // namespace bps::widgets
