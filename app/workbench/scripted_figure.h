#pragma once
/// `bps-workbench --figure ID|NUMBER|all [--runs K] [--fraction F] [--png-scale S] --export DIR`
/// (issue 14): makes the figures one after another with the same FigureWorker as the Figures
/// window, writes DIR/ID.png, .svg, .pdf and .csv for each (ExportFigure), prints progress to
/// stderr and exits 0, or 1 when a figure failed (the others are still made).

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>

#include "figure_worker.h"
#include "workbench_options.h"

namespace bps::workbench {

class ScriptedFigure : public QObject {
  Q_OBJECT

 public:
  explicit ScriptedFigure(WorkbenchOptions options, QObject* parent = nullptr);

  /// Starts the first figure; the event loop then runs them all and exits.
  void Begin();
  int failures() const { return failures_; }

 private:
  void StartNext();
  void OnProgress(double fraction, long long done, long long total);
  void OnFinished(const bps::FigureData& figure);
  void Fail(const QString& message);

  WorkbenchOptions options_;
  FigureWorker worker_;
  int next_ = 0;
  int failures_ = 0;
  bool starting_ = false;   // inside worker_.Start(), whose failure is reported at once
  QString current_;         // the id being made
  QElapsedTimer clock_;     // since the current figure started
  QElapsedTimer total_;     // since Begin
  qint64 last_report_ = -1;  // clock_'s ms at the last progress line
};

}  // namespace bps::workbench
