#pragma once
/// Reading and writing experiment files (the command line's JSON format) for the GUI, with
/// messages fit for a dialog. A failed load leaves the caller's experiment untouched; a save is
/// atomic (QSaveFile), so a full disk never leaves half a file.

#include <optional>

#include <QString>

#include "experiment/experiment.h"

namespace bps::workbench {

struct LoadedExperiment {
  std::optional<bps::Experiment> experiment;  ///< empty on failure
  QString error;                              ///< "field: problem" or the I/O reason
};

LoadedExperiment LoadExperiment(const QString& path);

/// False with `error` set when the file cannot be written.
bool SaveExperiment(const bps::Experiment& experiment, const QString& path, QString* error);

}  // namespace bps::workbench
