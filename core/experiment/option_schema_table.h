#pragma once
/// Internal to the option schema: its table, one row per JSON path in the order experiment.h
/// documents the keys ("section[type].key" rows apply to that type only), and the described
/// types per section.

#include <vector>

#include "experiment/option_schema.h"

namespace bps::internal {

struct OptionEntry {
  const char* path;
  const char* label;
  const char* unit;
  const char* tooltip;
  OptionEditorKind kind = OptionEditorKind::kAuto;
  double minimum = kNoLimit;
  double maximum = kNoLimit;
  bool symmetric = false;
};

struct TypeEntry {
  const char* section;
  TypeInfo info;
};

/// Every row: the general table, then the pantograph's (option_schema_pantograph.cpp).
const std::vector<OptionEntry>& OptionEntries();
/// The pantograph plant's, task-space PD policy's and adaptive PD algorithm's rows.
const std::vector<OptionEntry>& PantographEntries();
const std::vector<TypeEntry>& TypeEntries();

}  // namespace bps::internal
