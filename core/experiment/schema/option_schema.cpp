// The option schema's lookups: a type's own rows (its descriptor's, experiment/types/) win over
// the general rows (general_options.cpp) of the same path.
#include "experiment/schema/option_schema.h"

#include <algorithm>
#include <memory>

#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/registry.h"
#include "rollout/plant.h"

namespace bps {

namespace {

using internal::OptionEntry;

// Rows of a type follow their section's "type" row, before the next general row.
constexpr int kOrderStride = 1000;

bool IsSection(const std::string& name) {
  const std::vector<std::string>& sections = OptionSections();
  return std::find(sections.begin(), sections.end(), name) != sections.end();
}

// The descriptor's options and label, whichever kind it is; nullptr rows when the section or
// the type is unknown.
struct TypeRows {
  const std::vector<OptionEntry>* rows = nullptr;
  TypeLabel label{"", ""};
};

template <class Descriptor>
TypeRows RowsOf(const std::vector<const Descriptor*>& types, const std::string& name) {
  for (const Descriptor* type : types) {
    if (name == type->name()) return {&type->options(), type->label()};
  }
  return {};
}

TypeRows FindTypeRows(const std::string& section, const std::string& type) {
  if (section == "plant") return RowsOf(internal::PlantTypes(), type);
  if (section == "policy") return RowsOf(internal::PolicyTypes(), type);
  if (section == "reward") return RowsOf(internal::RewardTypes(), type);
  if (section == "algorithm") return RowsOf(internal::AlgorithmTypes(), type);
  return {};
}

template <class Descriptor>
std::vector<TypeInfo> InfosOf(const std::vector<const Descriptor*>& types) {
  std::vector<TypeInfo> infos;
  for (const Descriptor* type : types) {
    infos.push_back({type->name(), type->label().label, type->label().tooltip});
  }
  return infos;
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
  if (entry.choices != nullptr) info.choices = *entry.choices;
  const std::string key = entry.path;
  const std::size_t dot = key.find('.');
  if (dot != std::string::npos && key.compare(dot + 1, std::string::npos, "type") == 0) {
    for (const TypeInfo& type : SectionTypes(key.substr(0, dot))) info.choices.push_back(type.name);
  }
  return info;
}

// The index of the general row `path`, or -1.
int GeneralIndex(const std::string& path) {
  const std::vector<OptionEntry>& rows = internal::GeneralOptionRows();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (path == rows[i].path) return static_cast<int>(i);
  }
  return -1;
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
  if (dot != std::string::npos && !section_type.empty()) {
    const std::string section = option.substr(0, dot);
    const TypeRows type = FindTypeRows(section, section_type);
    if (type.rows != nullptr) {
      const int base = GeneralIndex(section + ".type") * kOrderStride;
      for (std::size_t k = 0; k < type.rows->size(); ++k) {
        if (option == (*type.rows)[k].path) {
          return FromEntry((*type.rows)[k], base + 1 + static_cast<int>(k));
        }
      }
    }
  }
  const int index = GeneralIndex(option);
  if (index >= 0) {
    return FromEntry(internal::GeneralOptionRows()[static_cast<std::size_t>(index)],
                     index * kOrderStride);
  }
  OptionInfo generic;
  generic.label = dot == std::string::npos ? option : option.substr(dot + 1);
  return generic;
}

std::vector<TypeInfo> SectionTypes(const std::string& section) {
  if (section == "plant") return InfosOf(internal::PlantTypes());
  if (section == "policy") return InfosOf(internal::PolicyTypes());
  if (section == "reward") return InfosOf(internal::RewardTypes());
  if (section == "algorithm") return InfosOf(internal::AlgorithmTypes());
  return {};
}

std::vector<TypeInfo> DescribedTypes(const std::string& section) { return SectionTypes(section); }

std::string StateUnit(const std::string& plant_type, const std::string& state) {
  // Asks a plant of that type built with its defaults (state units do not depend on them); a
  // plant without defaults (the linear-Gaussian one needs its matrices) names no units.
  for (const PlantType* type : internal::PlantTypes()) {
    if (plant_type != type->name()) continue;
    try {
      const internal::Json empty = internal::Json::object();
      const std::unique_ptr<Plant> plant =
          type->Make(type->Read(internal::ObjectFields(empty, "plant")));
      for (const SignalInfo& signal : plant->StateSignals()) {
        if (signal.name == state) return signal.unit;
      }
    } catch (const ExperimentError&) {
    }
  }
  return "";
}

}  // namespace bps
