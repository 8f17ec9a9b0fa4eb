#include "experiment_file.h"

#include <QCoreApplication>
#include <QSaveFile>

namespace bps::workbench {

LoadedExperiment LoadExperiment(const QString& path) {
  LoadedExperiment loaded;
  try {
    loaded.experiment = bps::LoadExperimentFile(path.toStdString());
  } catch (const bps::ExperimentError& error) {
    loaded.error = QString::fromStdString(error.what());
  } catch (const std::exception& error) {  // e.g. std::bad_alloc on an absurd file
    loaded.error = QString::fromStdString(error.what());
  }
  return loaded;
}

bool SaveExperiment(const bps::Experiment& experiment, const QString& path, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
    *error = file.errorString();
    return false;
  }
  const std::string json = bps::ExperimentToJson(experiment);
  if (file.write(json.data(), static_cast<qint64>(json.size())) !=
          static_cast<qint64>(json.size()) ||
      !file.commit()) {
    *error = file.errorString();
    return false;
  }
  return true;
}

}  // namespace bps::workbench
