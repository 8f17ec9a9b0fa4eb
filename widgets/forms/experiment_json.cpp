#include "forms/experiment_json.h"

#include <QCoreApplication>
#include <QJsonDocument>

#include "experiment/schema/option_schema.h"

namespace bps::widgets {

QJsonObject ExperimentToObject(const bps::Experiment& experiment) {
  const std::string text = bps::ExperimentToJson(experiment);
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

bps::Experiment ParseExperimentObject(const QJsonObject& document) {
  // Qt writes doubles in their shortest round-trip form, so the numbers arrive unchanged.
  return bps::ParseExperiment(QJsonDocument(document).toJson(QJsonDocument::Compact).toStdString());
}

QString TranslateSchema(const std::string& text) {
  if (text.empty()) return {};
  return QCoreApplication::translate(bps::kOptionSchemaContext, text.c_str());
}

}  // namespace bps::widgets
