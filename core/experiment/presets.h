#pragma once
/// The experiments that ship with the program: the thesis' 5.2 cart-pole experiments and a
/// default that learns a balancing policy within 5,000 iterations. Each is a JSON experiment
/// file kept in resources/presets/ and compiled into the core library.

#include <optional>
#include <string>
#include <vector>

namespace bps {

struct PresetInfo {
  std::string name;         ///< e.g. "cartpole-quadratic-n1"
  std::string description;  ///< one line
  bool is_default = false;
};

/// All presets, sorted by name.
std::vector<PresetInfo> ListPresets();
/// The preset's experiment file (JSON text), or nullopt for an unknown name.
std::optional<std::string> PresetJson(const std::string& name);
/// The name of the default preset (the one the workbench opens with).
std::string DefaultPresetName();

}  // namespace bps
