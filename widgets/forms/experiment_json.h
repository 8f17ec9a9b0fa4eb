#pragma once
/// The bridge between an experiment and the Qt JSON the forms edit: the text crosses through
/// ExperimentToJson / ParseExperiment (nlohmann-json stays private to the core), so the form
/// checks exactly what `bps run` checks.

#include <string>

#include <QJsonObject>
#include <QString>

#include "experiment/experiment.h"

namespace bps::widgets {

/// The complete document of an experiment, every default written out.
QJsonObject ExperimentToObject(const bps::Experiment& experiment);

/// Parses and validates a document; throws bps::ExperimentError naming the bad field.
bps::Experiment ParseExperimentObject(const QJsonObject& document);

/// A schema string (label, unit, tooltip of core/experiment/schema/option_schema.h) in the user's
/// language.
QString TranslateSchema(const std::string& text);

}  // namespace bps::widgets
