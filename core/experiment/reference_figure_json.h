#pragma once
/// Internal to the experiment layer: a ReferenceFigure from and to its JSON object.

#include "experiment/json/json_fields.h"
#include "experiment/reference_figure.h"

namespace bps::internal {

/// Reads the object at "reference" (unknown keys are errors; the rules are CheckReference's).
ReferenceFigure ReadReference(const Json& json);
Json ReferenceToJson(const ReferenceFigure& reference);

}  // namespace bps::internal
