#include "scripted_figure.h"

#include <cstdio>

#include <QCoreApplication>
#include <QDir>
#include <QMetaObject>

#include "duration_text.h"
#include "figures/figure_catalog.h"
#include "figures/figure_view.h"

namespace bps::workbench {
namespace {

// A progress line at most this often per figure (a log, not a live display).
constexpr qint64 kReportEveryMs = 2000;

void PrintLine(const QString& line) {
  std::fprintf(stderr, "%s\n", qPrintable(line));
  std::fflush(stderr);
}

}  // namespace

ScriptedFigure::ScriptedFigure(WorkbenchOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)) {
  connect(&worker_, &FigureWorker::progress, this, &ScriptedFigure::OnProgress);
  connect(&worker_, &FigureWorker::finished, this, &ScriptedFigure::OnFinished);
  connect(&worker_, &FigureWorker::failed, this, &ScriptedFigure::Fail);
  connect(&worker_, &FigureWorker::stopped, this, [this] { Fail(tr("stopped")); });
}

void ScriptedFigure::Begin() {
  total_.start();
  // Queued: the loop's exit() only counts once the event loop runs.
  QMetaObject::invokeMethod(this, &ScriptedFigure::StartNext, Qt::QueuedConnection);
}

void ScriptedFigure::StartNext() {
  while (next_ < options_.figures.size()) {
    current_ = options_.figures.at(next_++);
    const bps::FigureSpec* spec = bps::FindFigure(current_.toStdString());
    if (spec == nullptr) {  // the parser resolved every name; kept for a direct caller
      Fail(tr("unknown figure"));
      continue;
    }
    bps::FigureOptions figure_options;
    figure_options.runs = options_.runs;
    figure_options.iteration_fraction = options_.fraction;
    clock_.start();
    last_report_ = -1;
    starting_ = true;
    const bool started = worker_.Start(*spec, figure_options);
    starting_ = false;
    if (started) {
      PrintLine(tr("%1 (Fig. %2): %3 rollouts…")
                    .arg(current_, QString::fromStdString(spec->numbers))
                    .arg(worker_.rollouts_planned()));
      return;
    }
    // Start emitted failed(): counted there; go on with the next.
  }
  PrintLine(failures_ == 0
                ? tr("%1 figure(s) made in %2, written to %3")
                      .arg(options_.figures.size())
                      .arg(FormatDuration(total_.elapsed() / 1000.0), options_.export_directory)
                : tr("%1 of %2 figure(s) failed").arg(failures_).arg(options_.figures.size()));
  QCoreApplication::exit(failures_ == 0 ? 0 : 1);
}

void ScriptedFigure::OnProgress(double fraction, long long done, long long total) {
  const qint64 now = clock_.elapsed();
  if (last_report_ >= 0 && now - last_report_ < kReportEveryMs) return;
  last_report_ = now;
  PrintLine(tr("%1: %2% (%3 of %4 rollouts), %5")
                .arg(current_)
                .arg(static_cast<int>(100.0 * fraction))
                .arg(done)
                .arg(total)
                .arg(FormatDuration(now / 1000.0)));
}

void ScriptedFigure::OnFinished(const bps::FigureData& figure) {
  QString error;
  if (!bps::widgets::ExportFigure(figure, options_.export_directory, &error,
                                  options_.png_scale)) {
    Fail(tr("export to %1 failed: %2").arg(options_.export_directory, error));
    return;
  }
  const QString stem = QDir(options_.export_directory).filePath(QString::fromStdString(figure.id));
  PrintLine(tr("%1: made in %2, wrote %3.png, .svg, .pdf, .csv")
                .arg(current_, FormatDuration(clock_.elapsed() / 1000.0), stem));
  QMetaObject::invokeMethod(this, &ScriptedFigure::StartNext, Qt::QueuedConnection);
}

void ScriptedFigure::Fail(const QString& message) {
  ++failures_;
  PrintLine(tr("bps-workbench: error: %1: %2").arg(current_, message));
  // After a failed Start() StartNext's loop goes on by itself; after a failed run, queue it.
  if (!starting_) {
    QMetaObject::invokeMethod(this, &ScriptedFigure::StartNext, Qt::QueuedConnection);
  }
}

}  // namespace bps::workbench
