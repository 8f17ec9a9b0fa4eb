#include "experiment/reference_figure.h"

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/reference_figure_json.h"

namespace bps {

void CheckReference(const ReferenceFigure& reference) {
  if (reference.figure.empty()) {
    throw ExperimentError("reference.figure", "required: what the reference measures");
  }
  if (reference.source.empty()) {
    throw ExperimentError("reference.source", "required: where the figure is reported");
  }
  if (reference.value.has_value() == !reference.note.empty()) {
    throw ExperimentError("reference", "give exactly one of \"value\" (a number) and "
                                       "\"note\" (a text such as \"did not converge\")");
  }
  if (reference.value) internal::CheckFiniteNumber(*reference.value, "reference.value");
}

namespace internal {

ReferenceFigure ReadReference(const Json& json) {
  const ObjectFields fields(json, "reference");
  fields.RejectUnknownKeys({"figure", "value", "unit", "note", "source"});
  ReferenceFigure reference;
  const Json* value = nullptr;
  if ((value = fields.Find("figure"))) reference.figure = ReadString(*value, "reference.figure");
  if ((value = fields.Find("value"))) reference.value = ReadNumber(*value, "reference.value");
  if ((value = fields.Find("unit"))) reference.unit = ReadString(*value, "reference.unit");
  if ((value = fields.Find("note"))) reference.note = ReadString(*value, "reference.note");
  if ((value = fields.Find("source"))) reference.source = ReadString(*value, "reference.source");
  return reference;
}

Json ReferenceToJson(const ReferenceFigure& reference) {
  Json json = {{"figure", reference.figure}};
  if (reference.value) json["value"] = *reference.value;
  if (!reference.note.empty()) json["note"] = reference.note;
  json["unit"] = reference.unit;
  json["source"] = reference.source;
  return json;
}

}  // namespace internal

}  // namespace bps
