#include "experiment/presets/presets.h"

#include <algorithm>
#include <set>

#include "experiment/json/json_document.h"
#include "experiment/presets/preset_data.h"

namespace bps {

namespace {

// The workbench opens with this preset: the thesis' cart-pole PMMH (quadratic reward, N = 1)
// at 5,000 iterations with kappa = 0.01, which learns a balancing policy where kappa = 1 does
// not (see its description).
constexpr const char* kDefaultPreset = "cartpole-quadratic-default";

// The preset's one-line description and groups, empty when its file has none (the tests
// parse every preset fully, so this stays lenient and never throws).
PresetInfo InfoOf(const internal::PresetFile& file) {
  PresetInfo info;
  info.name = file.name;
  info.is_default = info.name == DefaultPresetName();
  const internal::Json json = internal::Json::parse(file.json, nullptr, false);
  if (!json.is_object()) return info;
  const auto description = json.find("description");
  if (description != json.end() && description->is_string()) {
    info.description = description->get<std::string>();
  }
  const auto groups = json.find("groups");
  if (groups != json.end() && groups->is_array()) {
    for (const internal::Json& group : *groups) {
      if (group.is_string()) info.groups.push_back(group.get<std::string>());
    }
  }
  return info;
}

}  // namespace

std::vector<PresetInfo> ListPresets() {
  std::vector<PresetInfo> presets;
  for (const internal::PresetFile& file : internal::PresetFiles()) {
    presets.push_back(InfoOf(file));
  }
  std::sort(presets.begin(), presets.end(),
            [](const PresetInfo& a, const PresetInfo& b) { return a.name < b.name; });
  return presets;
}

std::optional<std::string> PresetJson(const std::string& name) {
  for (const internal::PresetFile& file : internal::PresetFiles()) {
    if (name == file.name) return std::string(file.json);
  }
  return std::nullopt;
}

std::string DefaultPresetName() { return kDefaultPreset; }

std::vector<std::string> PresetGroups() {
  std::set<std::string> groups;
  for (const PresetInfo& info : ListPresets()) {
    groups.insert(info.groups.begin(), info.groups.end());
  }
  return {groups.begin(), groups.end()};
}

std::vector<std::string> PresetsInGroup(const std::string& group) {
  std::vector<std::string> names;  // ListPresets is sorted by name
  for (const PresetInfo& info : ListPresets()) {
    if (std::find(info.groups.begin(), info.groups.end(), group) != info.groups.end()) {
      names.push_back(info.name);
    }
  }
  return names;
}

}  // namespace bps
