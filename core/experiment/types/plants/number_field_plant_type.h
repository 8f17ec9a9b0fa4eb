#pragma once
/// Internal to the experiment layer: a plant type whose keys are all numbers of its parameter
/// struct P (the cart-pole's, the ballbot's). One table of NumberFields gives its option rows,
/// the keys the reader accepts (every absent one its default), what the writer writes and what
/// the validator checks; the concrete type adds its name, label, dimensions, factory and task
/// defaults.

#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"

namespace bps::internal {

template <class P>
class NumberFieldPlantType : public PlantType {
 public:
  const std::vector<OptionEntry>& options() const override { return rows_; }
  PlantSpec Read(const ObjectFields& fields) const override {
    std::vector<std::string> keys = KeysOf(fields_);
    keys.insert(keys.begin(), "type");
    fields.RejectUnknownKeys(keys);
    P parameters;
    ReadNumberFields(fields_, fields, parameters);
    return PlantSpec(name(), parameters);
  }
  void Write(const PlantSpec& spec, Json& json) const override {
    WriteNumberFields(fields_, spec.As<P>(), json);
  }
  void Validate(const PlantSpec& spec) const override {
    CheckNumberFields(fields_, spec.As<P>());
  }

 protected:
  /// `fields` must outlive the type (a function-local static table).
  explicit NumberFieldPlantType(const std::vector<NumberField<P>>& fields)
      : fields_(fields), rows_(RowsOf(fields)) {}

 private:
  const std::vector<NumberField<P>>& fields_;
  std::vector<OptionEntry> rows_;
};

}  // namespace bps::internal
