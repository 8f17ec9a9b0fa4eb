#include "experiment/types/rewards/interval_reward_type.h"

#include <memory>

#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/rewards/box_io.h"
#include "rewards/interval_reward.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;
using S = IntervalRewardSpec;

class IntervalRewardTypeImpl final : public RewardType {
 public:
  const char* name() const override { return "interval"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Interval"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "0 inside the region, a penalty outside, eq. (5.12).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = {
        internal::GeneralOptionRow("reward.box"),
        {"reward.outside", QT_TRANSLATE_NOOP("OptionSchema", "Reward outside"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "The interval reward outside the region, eq. (5.12): -10."),
         Kind::kNumber},
    };
    return rows;
  }
  RewardSpec Read(const internal::ObjectFields& fields, const PlantType& plant) const override {
    fields.RejectUnknownKeys({"type", "box", "outside"});
    const TaskDefaults* defaults = plant.task_defaults();
    S spec;
    const Json* box = internal::FindOrRequire(fields, "box", defaults != nullptr, plant);
    spec.box = box != nullptr ? internal::ReadBox(*box, fields.PathOf("box")) : defaults->region;
    if (const Json* value = fields.Find("outside")) {
      spec.outside = internal::ReadNumber(*value, fields.PathOf("outside"));
    }
    return RewardSpec(name(), spec);
  }
  void Write(const RewardSpec& reward, Json& json) const override {
    const S& spec = reward.As<S>();
    json["box"] = internal::BoxToJson(spec.box);
    json["outside"] = spec.outside;
  }
  void Validate(const RewardSpec& reward, const Plant& plant) const override {
    const S& spec = reward.As<S>();
    internal::CheckBox(spec.box, true, plant, name());
    internal::CheckFiniteNumber(spec.outside, "reward.outside");
  }
  std::unique_ptr<Reward> Make(const RewardSpec& reward, const Plant& plant) const override {
    const S& spec = reward.As<S>();
    return std::make_unique<IntervalReward>(internal::MakeStateBox(spec.box, plant),
                                            spec.outside);
  }
  std::vector<BoxBoundSpec>* box(RewardSpec& reward) const override {
    return &reward.As<S>().box;
  }
};

}  // namespace

const RewardType& IntervalRewardType() {
  static const IntervalRewardTypeImpl type;
  return type;
}

}  // namespace bps
