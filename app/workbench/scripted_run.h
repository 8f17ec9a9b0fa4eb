#pragma once
/// Scripted mode (issue 5, item 8): opens a preset in the live window, optionally overrides its
/// iterations, starts it, and when it ends exports everything to a folder and quits. Exit code 0
/// when the run finished and the export succeeded, 1 otherwise (the reason on stderr).

#include <QObject>
#include <QString>

#include "workbench_options.h"

namespace bps::workbench {

class MainWindow;

class ScriptedRun : public QObject {
  Q_OBJECT

 public:
  ScriptedRun(MainWindow& window, WorkbenchOptions options, QObject* parent = nullptr);

  /// Loads, starts; false (with the message on stderr) if the experiment cannot start.
  bool Begin();

 private:
  void OnFinished();
  void Fail(const QString& message);

  MainWindow& window_;
  WorkbenchOptions options_;
};

}  // namespace bps::workbench
