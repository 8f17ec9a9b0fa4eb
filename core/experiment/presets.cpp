#include "experiment/presets.h"

#include <algorithm>

#include "experiment/json_document.h"
#include "experiment/preset_data.h"

namespace bps {

namespace {

// The workbench opens with this preset: the thesis' cart-pole PMMH (quadratic reward, N = 1)
// at 5,000 iterations with kappa = 0.01, which learns a balancing policy where kappa = 1 does
// not (see its description).
constexpr const char* kDefaultPreset = "cartpole-quadratic-default";

// The preset's one-line description, or "" when its file has none (the tests parse every
// preset fully, so this stays lenient and never throws).
std::string DescriptionOf(const char* json_text) {
  const internal::Json json = internal::Json::parse(json_text, nullptr, false);
  if (!json.is_object()) return {};
  const auto it = json.find("description");
  return it != json.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::vector<PresetInfo> ListPresets() {
  std::vector<PresetInfo> presets;
  for (const internal::PresetFile& file : internal::PresetFiles()) {
    presets.push_back({file.name, DescriptionOf(file.json), file.name == DefaultPresetName()});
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

}  // namespace bps
