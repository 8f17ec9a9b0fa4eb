#include "experiment/types/rewards/quadratic_reward_type.h"

#include <memory>
#include <type_traits>

#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/rewards/box_io.h"
#include "rewards/quadratic_reward.h"
#include "rollout/plant.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;

// Q and C, then (bounded) the box, then the failure reward.
std::vector<OptionEntry> Rows(bool bounded) {
  std::vector<OptionEntry> rows = {
      {"reward.Q", "Q", "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "State weight of r = -(s^T Q s + a^T C a), eq. (5.13); ds x ds, "
                         "positive semi-definite (thesis 5.2: diag(12, 1.25, 2, 0.25))."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"reward.C", "C", "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Action weight of eq. (5.13); da x da (thesis 5.2: c = 0.01)."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
  };
  if (bounded) rows.push_back(internal::GeneralOptionRow("reward.box"));
  rows.push_back(internal::GeneralOptionRow("reward.failure"));
  return rows;
}

// S is QuadraticRewardSpec or BoundedQuadraticRewardSpec: the same but for the box.
template <class S>
class QuadraticTypeImpl final : public RewardType {
  static constexpr bool kBounded = std::is_same_v<S, BoundedQuadraticRewardSpec>;

 public:
  const char* name() const override { return kBounded ? "bounded_quadratic" : "quadratic"; }
  TypeLabel label() const override {
    if (kBounded) {
      return {QT_TRANSLATE_NOOP("OptionSchema", "Bounded quadratic"),
              QT_TRANSLATE_NOOP("OptionSchema",
                                "Quadratic inside a box, the failure reward and the end of the "
                                "episode outside, eqs. (5.18), (5.19).")};
    }
    return {QT_TRANSLATE_NOOP("OptionSchema", "Quadratic"),
            QT_TRANSLATE_NOOP("OptionSchema", "-(s^T Q s + a^T C a), eq. (5.13).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = Rows(kBounded);
    return rows;
  }
  RewardSpec Read(const internal::ObjectFields& fields, const PlantType& plant) const override {
    if constexpr (kBounded) {
      fields.RejectUnknownKeys({"type", "Q", "C", "box", "failure"});
    } else {
      fields.RejectUnknownKeys({"type", "Q", "C", "failure"});
    }
    const TaskDefaults* defaults = plant.task_defaults();
    const bool has_defaults = defaults != nullptr;
    S spec;
    const Json* value = internal::FindOrRequire(fields, "Q", has_defaults, plant);
    spec.Q = value != nullptr ? internal::ReadMatrix(*value, fields.PathOf("Q")) : defaults->Q;
    value = internal::FindOrRequire(fields, "C", has_defaults, plant);
    spec.C = value != nullptr ? internal::ReadMatrix(*value, fields.PathOf("C")) : defaults->C;
    if constexpr (kBounded) {
      value = internal::FindOrRequire(fields, "box", has_defaults, plant);
      spec.box = value != nullptr ? internal::ReadBox(*value, fields.PathOf("box"))
                                  : defaults->region;
    }
    if ((value = fields.Find("failure"))) {
      spec.failure = internal::ReadNumber(*value, fields.PathOf("failure"));
    }
    return RewardSpec(name(), spec);
  }
  void Write(const RewardSpec& reward, Json& json) const override {
    const S& spec = reward.As<S>();
    json["Q"] = internal::MatrixToJson(spec.Q);
    json["C"] = internal::MatrixToJson(spec.C);
    if constexpr (kBounded) json["box"] = internal::BoxToJson(spec.box);
    json["failure"] = spec.failure;
  }
  void Validate(const RewardSpec& reward, const Plant& plant) const override {
    const S& spec = reward.As<S>();
    internal::CheckSize(spec.Q, plant.state_dim(), plant.state_dim(), "reward.Q");
    internal::CheckSymmetricPsd(spec.Q, "reward.Q");
    internal::CheckSize(spec.C, plant.action_dim(), plant.action_dim(), "reward.C");
    internal::CheckSymmetricPsd(spec.C, "reward.C");
    if constexpr (kBounded) internal::CheckBox(spec.box, true, plant, name());
    internal::CheckFiniteNumber(spec.failure, "reward.failure");
  }
  std::unique_ptr<Reward> Make(const RewardSpec& reward, const Plant& plant) const override {
    const S& spec = reward.As<S>();
    if constexpr (kBounded) {
      return std::make_unique<QuadraticReward>(spec.Q, spec.C,
                                               internal::MakeStateBox(spec.box, plant),
                                               spec.failure);
    } else {
      return std::make_unique<QuadraticReward>(spec.Q, spec.C, StateBox{}, spec.failure);
    }
  }
  std::vector<BoxBoundSpec>* box(RewardSpec& reward) const override {
    if constexpr (kBounded) {
      return &reward.As<S>().box;
    } else {
      (void)reward;
      return nullptr;
    }
  }
};

}  // namespace

const RewardType& QuadraticRewardType() {
  static const QuadraticTypeImpl<QuadraticRewardSpec> type;
  return type;
}

const RewardType& BoundedQuadraticRewardType() {
  static const QuadraticTypeImpl<BoundedQuadraticRewardSpec> type;
  return type;
}

}  // namespace bps
