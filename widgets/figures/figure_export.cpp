// ExportFigure (declared in figure_view.h): a figure's PNG, SVG, PDF and CSV.

#include <cmath>
#include <cstdio>
#include <memory>

#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "export/plot_export.h"
#include "figures/figure_view.h"

namespace bps::widgets {
namespace {

// The translation context of this file's messages.
struct FigureExport {
  Q_DECLARE_TR_FUNCTIONS(FigureExport)
};

void SetError(QString* error, const QString& message) {
  if (error) *error = message;
}

// WriteFigureCsv writes to a FILE*; a temporary file (ISO C tmpfile, removed when closed)
// holds the table, then it goes into `path` through a QSaveFile, so a failure anywhere
// leaves no partial CSV.
bool WriteCsv(const bps::FigureData& figure, const QString& path, QString* error) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> temporary(std::tmpfile(), &std::fclose);
  if (!temporary) {
    SetError(error, FigureExport::tr("Cannot write \"%1\": no temporary file for the table.")
                        .arg(path));
    return false;
  }
  WriteFigureCsv(temporary.get(), figure);
  QByteArray table;
  if (std::fflush(temporary.get()) == 0 && std::ferror(temporary.get()) == 0) {
    std::rewind(temporary.get());
    char buffer[65536];
    std::size_t read = 0;
    while ((read = std::fread(buffer, 1, sizeof buffer, temporary.get())) > 0) {
      table.append(buffer, static_cast<qsizetype>(read));
    }
  }
  if (std::ferror(temporary.get()) != 0) {
    SetError(error, FigureExport::tr("Cannot write \"%1\": the temporary table failed.")
                        .arg(path));
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    SetError(error, FigureExport::tr("Cannot write \"%1\": %2").arg(path, file.errorString()));
    return false;
  }
  if (file.write(table) != table.size() || !file.commit()) {
    SetError(error, FigureExport::tr("Cannot write \"%1\": %2").arg(path, file.errorString()));
    return false;
  }
  return true;
}

// A figure's id is the stem of its four files: a bare file name.
bool ValidStem(const QString& id) {
  return !id.isEmpty() && id != u"." && id != u".." && !id.contains(u'/') &&
         !id.contains(u'\\');
}

}  // namespace

bool ExportFigure(const bps::FigureData& figure, const QString& directory, QString* error,
                  double png_scale) {
  const QString id = QString::fromStdString(figure.id);
  if (!ValidStem(id)) {
    SetError(error, FigureExport::tr("Cannot export the figure \"%1\": its id must be a file "
                                     "name without a directory (\"fig-5.8\").")
                        .arg(id));
    return false;
  }
  if (directory.isEmpty() || !QDir().mkpath(directory) || !QFileInfo(directory).isDir()) {
    SetError(error,
             FigureExport::tr("Cannot export the figure: the directory \"%1\" cannot be created.")
                 .arg(directory));
    return false;
  }
  const double scale = png_scale < 0.0 ? kPngScale : png_scale;  // -1: the default

  // The view as exported: laid out at ExportSize without appearing on screen. Showing it
  // (WA_DontShowOnScreen) delivers the resize events and the charts' layout requests, so
  // every chart knows its plot area (equal aspect, decimation) before it is drawn.
  FigureView view;
  view.setAttribute(Qt::WA_DontShowOnScreen);
  // Its going is not the user closing the last window: a headless run must not quit.
  view.setAttribute(Qt::WA_QuitOnClose, false);
  view.SetFigure(figure);
  view.resize(FigureView::ExportSize(view.panel_count(), figure.columns));
  view.show();
  // A chart's new labels can move its plot area once more (equal aspect): a few rounds.
  for (int round = 0; round < 4; ++round) {
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  }

  const QDir dir(directory);
  QStringList written;
  const auto fail = [&written] {
    // All four or none of this call's files: a figure without its data is no figure.
    for (const QString& path : written) QFile::remove(path);
    return false;
  };
  for (const QString& format : ExportFormats()) {
    const QString path = dir.filePath(id + u'.' + format);
    if (!ExportChart(&view, path, error, scale)) return fail();
    written.append(path);
  }
  const QString csv = dir.filePath(id + QStringLiteral(".csv"));
  if (!WriteCsv(figure, csv, error)) return fail();
  return true;
}

}  // namespace bps::widgets
