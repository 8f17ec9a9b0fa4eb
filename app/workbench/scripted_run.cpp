#include "scripted_run.h"

#include <cstdio>

#include <QCoreApplication>
#include <QMetaObject>

#include "main_window.h"

namespace bps::workbench {

ScriptedRun::ScriptedRun(MainWindow& window, WorkbenchOptions options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {
  connect(&window_.controller(), &RunController::finished, this, &ScriptedRun::OnFinished);
  connect(&window_.controller(), &RunController::stopped, this,
          [this] { Fail(tr("the run was stopped")); });
  connect(&window_.controller(), &RunController::failed, this,
          [this](const QString& message) { Fail(message); });
}

bool ScriptedRun::Begin() {
  if (options_.iterations) window_.SetIterations(*options_.iterations);
  if (!window_.experiment_valid()) {
    Fail(window_.invalid_reason());
    return false;
  }
  if (!window_.StartRun()) {
    Fail(window_.controller().last_error().isEmpty() ? tr("the run could not start")
                                                     : window_.controller().last_error());
    return false;
  }
  return true;
}

void ScriptedRun::OnFinished() {
  if (!options_.export_directory.isEmpty()) {
    QString error;
    if (!window_.ExportAll(options_.export_directory, &error)) {
      Fail(tr("export to %1 failed: %2").arg(options_.export_directory, error));
      return;
    }
    std::fprintf(stdout, "%s\n",
                 qPrintable(tr("exported to %1").arg(options_.export_directory)));
  }
  if (options_.quit_when_done) QCoreApplication::exit(0);
}

void ScriptedRun::Fail(const QString& message) {
  std::fprintf(stderr, "bps-workbench: error: %s\n", qPrintable(message));
  // Queued: exit() before the event loop has started would be ignored.
  if (options_.quit_when_done) {
    QMetaObject::invokeMethod(qApp, [] { QCoreApplication::exit(1); }, Qt::QueuedConnection);
  }
}

}  // namespace bps::workbench
