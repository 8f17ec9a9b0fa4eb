#include "experiment/types/rewards/absolute_reward_type.h"

#include <memory>

#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/rewards/box_io.h"
#include "rewards/absolute_reward.h"
#include "rollout/plant.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;
using S = AbsoluteRewardSpec;

void CheckWeights(const std::vector<double>& weights, int size, const std::string& path) {
  if (static_cast<int>(weights.size()) != size) {
    throw ExperimentError(path, "expected " + std::to_string(size) + " numbers, got " +
                                    std::to_string(weights.size()));
  }
  for (std::size_t i = 0; i < weights.size(); ++i) {
    internal::CheckNonNegative(weights[i], internal::IndexPath(path, i));
  }
}

class AbsoluteRewardTypeImpl final : public RewardType {
 public:
  const char* name() const override { return "absolute"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Absolute value"),
            QT_TRANSLATE_NOOP("OptionSchema", "Weighted absolute states and actions, eq. (5.9).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = {
        {"reward.state_weights", QT_TRANSLATE_NOOP("OptionSchema", "State weights"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "w of r = -(sum_i w_i |s_i| + sum_j v_j |a_j|), eq. (5.9), one per "
                           "state (thesis 5.1: 3, 0.85 on phi, phi_dot)."),
         Kind::kVector},
        {"reward.action_weights", QT_TRANSLATE_NOOP("OptionSchema", "Action weights"), "",
         QT_TRANSLATE_NOOP("OptionSchema", "v of eq. (5.9), one per action (thesis 5.1: 0.1)."),
         Kind::kVector},
        internal::GeneralOptionRow("reward.box"),
        {"reward.failure", QT_TRANSLATE_NOOP("OptionSchema", "Failure reward"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Reward of the step that leaves the region; the episode then ends "
                           "(thesis 5.1: -1000)."),
         Kind::kNumber},
    };
    return rows;
  }
  RewardSpec Read(const internal::ObjectFields& fields, const PlantType& plant) const override {
    fields.RejectUnknownKeys({"type", "state_weights", "action_weights", "box", "failure"});
    const TaskDefaults* defaults = plant.task_defaults();
    const bool has_defaults = defaults != nullptr;
    S spec;
    const Json* value = internal::FindOrRequire(fields, "state_weights", has_defaults, plant);
    spec.state_weights = value != nullptr
                             ? internal::ReadNumbers(*value, fields.PathOf("state_weights"))
                             : defaults->state_weights;
    value = internal::FindOrRequire(fields, "action_weights", has_defaults, plant);
    spec.action_weights = value != nullptr
                              ? internal::ReadNumbers(*value, fields.PathOf("action_weights"))
                              : defaults->action_weights;
    // No box is a valid choice for the absolute reward (only plant failures end an episode).
    if (const Json* box = fields.Find("box")) {
      spec.box = internal::ReadBox(*box, fields.PathOf("box"));
    } else if (has_defaults) {
      spec.box = defaults->absolute_region;
    }
    if ((value = fields.Find("failure"))) {
      spec.failure = internal::ReadNumber(*value, fields.PathOf("failure"));
    }
    return RewardSpec(name(), spec);
  }
  void Write(const RewardSpec& reward, Json& json) const override {
    const S& spec = reward.As<S>();
    json["state_weights"] = spec.state_weights;
    json["action_weights"] = spec.action_weights;
    json["box"] = internal::BoxToJson(spec.box);
    json["failure"] = spec.failure;
  }
  void Validate(const RewardSpec& reward, const Plant& plant) const override {
    const S& spec = reward.As<S>();
    CheckWeights(spec.state_weights, plant.state_dim(), "reward.state_weights");
    CheckWeights(spec.action_weights, plant.action_dim(), "reward.action_weights");
    internal::CheckBox(spec.box, false, plant, name());
    internal::CheckFiniteNumber(spec.failure, "reward.failure");
  }
  std::unique_ptr<Reward> Make(const RewardSpec& reward, const Plant& plant) const override {
    const S& spec = reward.As<S>();
    return std::make_unique<AbsoluteReward>(spec.state_weights, spec.action_weights,
                                            internal::MakeStateBox(spec.box, plant),
                                            spec.failure);
  }
  std::vector<BoxBoundSpec>* box(RewardSpec& reward) const override {
    return &reward.As<S>().box;
  }
};

}  // namespace

const RewardType& AbsoluteRewardType() {
  static const AbsoluteRewardTypeImpl type;
  return type;
}

}  // namespace bps
