#pragma once
/// The experiments that ship with the program: the thesis' 5.1 (fuzzy PD tuned by policy
/// gradients) and 5.2 (cart-pole, PMMH against REINFORCE, GPOMDP and eNAC) experiments and a
/// default that learns a balancing policy within 5,000 iterations. Each is a JSON experiment
/// file kept in resources/presets/ (file stem = name) and compiled into the core library.
/// Presets compared side by side share a group (the experiment's "groups"), e.g.
/// "thesis-5.2-quadratic" holds cartpole-quadratic-n1, -enac, -gpomdp and -reinforce, which
/// spend the same 50,000 rollouts.
///
/// The thesis gives no learning rates. The 5.2 gradient presets all take the normalised step
/// with eps = 0.1, so that the methods differ only in their gradient estimate; of them only
/// GPOMDP with the interval reward learns to balance (eps 0.01-10 all work), while eNAC and
/// REINFORCE (both rewards) and GPOMDP with the quadratic reward do not for any step size
/// tried. The 5.1 presets run 200 iterations (GPOMDP and eNAC settle within about 100; longer
/// normalised-step runs can wander, the return being nearly flat in k_d with gamma = 0.9) with
/// eps = 0.1, except eNAC with the absolute reward, which converges with the fixed learning
/// rate 0.02. Each preset's description gives its outcome.

#include <optional>
#include <string>
#include <vector>

namespace bps {

struct PresetInfo {
  std::string name;         ///< e.g. "cartpole-quadratic-n1"
  std::string description;  ///< one line
  bool is_default = false;
  std::vector<std::string> groups;  ///< the preset's "groups", as in its file
};

/// All presets, sorted by name.
std::vector<PresetInfo> ListPresets();
/// The preset's experiment file (JSON text), or nullopt for an unknown name.
std::optional<std::string> PresetJson(const std::string& name);
/// The name of the default preset (the one the workbench opens with).
std::string DefaultPresetName();

/// Every group that some preset belongs to, sorted, each once (for `bps compare GROUP`).
std::vector<std::string> PresetGroups();
/// The names of the presets in `group`, sorted; empty for an unknown group.
std::vector<std::string> PresetsInGroup(const std::string& group);

}  // namespace bps
