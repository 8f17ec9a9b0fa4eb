// The option schema's lookups over its table (option_schema_table.cpp): a row
// "section[type].key" applies to that type only and wins over "section.key".
#include "experiment/option_schema.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "experiment/experiment_defaults.h"
#include "experiment/experiment_factory.h"
#include "experiment/option_schema_table.h"

namespace bps {

namespace {

using internal::OptionEntry;
using internal::TypeEntry;

// The types the experiment reader accepts, per section.
const std::vector<std::string>* CoreTypes(const std::string& section) {
  if (section == "plant") return &internal::kPlantTypes;
  if (section == "policy") return &internal::kPolicyTypes;
  if (section == "reward") return &internal::kRewardTypes;
  if (section == "algorithm") return &internal::kAlgorithmTypes;
  return nullptr;
}

bool IsSection(const std::string& name) {
  const std::vector<std::string>& sections = OptionSections();
  return std::find(sections.begin(), sections.end(), name) != sections.end();
}

OptionInfo FromEntry(const OptionEntry& entry, int order) {
  OptionInfo info;
  info.label = entry.label;
  info.unit = entry.unit;
  info.tooltip = entry.tooltip;
  info.kind = entry.kind;
  info.minimum = entry.minimum;
  info.maximum = entry.maximum;
  info.symmetric = entry.symmetric;
  info.known = true;
  info.order = order;
  const std::string key = entry.path;
  if (key == "algorithm.resampling") info.choices = internal::kResamplingNames;
  if (key == "algorithm.baseline") info.choices = internal::kBaselineNames;
  if (key == "plant[pantograph].control_law") info.choices = internal::kControlLawNames;
  const std::size_t dot = key.find('.');
  if (key.compare(dot + 1, std::string::npos, "type") == 0) {
    for (const TypeInfo& type : SectionTypes(key.substr(0, dot))) info.choices.push_back(type.name);
  }
  return info;
}

const OptionEntry* FindEntry(const std::string& pattern, int* order) {
  const std::vector<OptionEntry>& entries = internal::OptionEntries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (pattern == entries[i].path) {
      *order = static_cast<int>(i);
      return &entries[i];
    }
  }
  return nullptr;
}

}  // namespace

const std::vector<std::string>& OptionSections() {
  static const std::vector<std::string> sections = {"plant", "policy", "reward", "algorithm"};
  return sections;
}

std::string OptionPathOf(const std::string& field) {
  const std::string plain = field.substr(0, field.find('['));
  const std::size_t dot = plain.find('.');
  if (dot == std::string::npos || !IsSection(plain.substr(0, dot))) {
    return plain.substr(0, dot);
  }
  return plain.substr(0, plain.find('.', dot + 1));
}

OptionInfo DescribeOption(const std::string& path, const std::string& section_type) {
  const std::string option = OptionPathOf(path);
  const std::size_t dot = option.find('.');
  int order = 0;
  const OptionEntry* entry = nullptr;
  if (dot != std::string::npos && !section_type.empty()) {
    entry = FindEntry(option.substr(0, dot) + "[" + section_type + "]" + option.substr(dot),
                      &order);
  }
  if (entry == nullptr) entry = FindEntry(option, &order);
  if (entry != nullptr) return FromEntry(*entry, order);
  OptionInfo generic;
  generic.label = dot == std::string::npos ? option : option.substr(dot + 1);
  return generic;
}

std::vector<TypeInfo> DescribedTypes(const std::string& section) {
  std::vector<TypeInfo> types;
  for (const TypeEntry& entry : internal::TypeEntries()) {
    if (section == entry.section) types.push_back(entry.info);
  }
  return types;
}

std::vector<TypeInfo> SectionTypes(const std::string& section) {
  const std::vector<std::string>* core = CoreTypes(section);
  if (core == nullptr) return {};
  const auto is_core = [core](const std::string& name) {
    return std::find(core->begin(), core->end(), name) != core->end();
  };
  std::vector<TypeInfo> types;
  for (const TypeInfo& type : DescribedTypes(section)) {
    if (is_core(type.name)) types.push_back(type);
  }
  for (const std::string& name : *core) {
    const bool described = std::any_of(types.begin(), types.end(),
                                       [&name](const TypeInfo& type) { return type.name == name; });
    if (!described) types.push_back({name, name, ""});
  }
  return types;
}

std::string StateUnit(const std::string& plant_type, const std::string& state) {
  // Asks a plant of that type with default parameters (state units do not depend on them).
  // The linear-Gaussian plant cannot be built without its matrices; it has no units anyway.
  PlantSpec spec;
  spec.type = plant_type;
  std::unique_ptr<Plant> plant;
  try {
    plant = internal::MakePlant(spec);
  } catch (const std::invalid_argument&) {
    return "";
  }
  for (const SignalInfo& signal : plant->StateSignals()) {
    if (signal.name == state) return signal.unit;
  }
  return "";
}

}  // namespace bps
