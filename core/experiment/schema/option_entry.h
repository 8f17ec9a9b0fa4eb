#pragma once
/// Internal to the experiment layer: one row of the option schema as a type's descriptor or
/// the general table writes it. The numeric range is the one source of the rule: the
/// validator checks it (types/field_checks.h) and the schema shows it to the form's editors.

#include <string>
#include <vector>

#include "experiment/schema/option_schema.h"

namespace bps::internal {

struct OptionEntry {
  const char* path;     ///< "plant.pole_mass"
  const char* label;
  const char* unit;     ///< SI, "" when none
  const char* tooltip;
  OptionEditorKind kind = OptionEditorKind::kAuto;
  double minimum = kNoLimit;
  double maximum = kNoLimit;
  bool symmetric = false;
  /// The minimum itself is not allowed ("> 0", not ">= 0").
  bool exclusive_minimum = false;
  /// kChoice: the allowed values (a section's ".type" row takes its kind's type names).
  const std::vector<std::string>* choices = nullptr;
};

}  // namespace bps::internal

namespace bps {
using internal::OptionEntry;
}  // namespace bps
