#include "experiment/types/policies/fuzzy_pd_policy_type.h"

#include <memory>
#include <stdexcept>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/rewards/box_io.h"
#include "policies/fuzzy_pd_policy.h"
#include "rollout/plant.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using internal::NumberField;
using Kind = OptionEditorKind;
using S = FuzzyPdPolicySpec;

// E, D and C are > 0.
const std::vector<NumberField<S>>& Universes() {
  static const std::vector<NumberField<S>> fields = {
      {{"policy.error_universe", QT_TRANSLATE_NOOP("OptionSchema", "Error universe"), "",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "E: the error's membership functions span [-E, E], in the error "
                          "state's unit (thesis 5.1: pi/2 rad)."),
        Kind::kNumber, 0, kNoLimit, false, true},
       &S::error_universe},
      {{"policy.rate_universe", QT_TRANSLATE_NOOP("OptionSchema", "Error-rate universe"), "",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "D: the error rate's membership functions span [-D, D] "
                          "(thesis 5.1: pi/4 rad/s)."),
        Kind::kNumber, 0, kNoLimit, false, true},
       &S::rate_universe},
      {{"policy.consequent", QT_TRANSLATE_NOOP("OptionSchema", "Output singleton"), "",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "C: the rules' output singletons are -2C, -C, 0, C, 2C in the "
                          "action's unit (thesis 5.1: 10, i.e. -20 ... 20 N)."),
        Kind::kNumber, 0, kNoLimit, false, true},
       &S::consequent},
  };
  return fields;
}

class FuzzyPdPolicyTypeImpl final : public PolicyType {
 public:
  const char* name() const override { return "fuzzy_pd"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Fuzzy PD"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "PD-type fuzzy controller, theta = the scaling gains (k_e, k_d), "
                              "thesis 5.1.")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = [] {
      std::vector<OptionEntry> all = {
          internal::GeneralOptionRow("policy.sigma"),
          {"policy.error_state", QT_TRANSLATE_NOOP("OptionSchema", "Error state"), "",
           QT_TRANSLATE_NOOP("OptionSchema",
                             "The state whose negative is the error e (thesis 5.1: the pole "
                             "angle)."),
           Kind::kStateChoice},
          {"policy.rate_state", QT_TRANSLATE_NOOP("OptionSchema", "Error-rate state"), "",
           QT_TRANSLATE_NOOP("OptionSchema",
                             "The state whose negative is the error rate e_dot (thesis 5.1: "
                             "phi_dot)."),
           Kind::kStateChoice},
      };
      for (const OptionEntry& row : internal::RowsOf(Universes())) all.push_back(row);
      return all;
    }();
    return rows;
  }
  PolicySpec Read(const internal::ObjectFields& fields) const override {
    fields.RejectUnknownKeys({"type", "sigma", "error_state", "rate_state", "error_universe",
                              "rate_universe", "consequent"},
                             "for type 'fuzzy_pd'");
    S spec;
    if (const Json* value = fields.Find("sigma")) {
      spec.sigma = internal::ReadNumber(*value, fields.PathOf("sigma"));
    }
    if (const Json* value = fields.Find("error_state")) {
      spec.error_state = internal::ReadString(*value, fields.PathOf("error_state"));
    }
    if (const Json* value = fields.Find("rate_state")) {
      spec.rate_state = internal::ReadString(*value, fields.PathOf("rate_state"));
    }
    internal::ReadNumberFields(Universes(), fields, spec);
    return PolicySpec(name(), spec);
  }
  void Write(const PolicySpec& policy, Json& json) const override {
    const S& spec = policy.As<S>();
    json["sigma"] = spec.sigma;
    json["error_state"] = spec.error_state;
    json["rate_state"] = spec.rate_state;
    internal::WriteNumberFields(Universes(), spec, json);
  }
  void Validate(const PolicySpec& policy, const Plant& plant) const override {
    const S& spec = policy.As<S>();
    internal::CheckInRange(spec.sigma, internal::GeneralOptionRow("policy.sigma"), "policy.sigma");
    if (plant.action_dim() != 1) {
      throw ExperimentError("policy.type",
                            "a fuzzy_pd policy drives one action, but the plant has " +
                                std::to_string(plant.action_dim()) + " actions");
    }
    internal::CheckStateName(spec.error_state, plant, "policy.error_state");
    internal::CheckStateName(spec.rate_state, plant, "policy.rate_state");
    internal::CheckNumberFields(Universes(), spec);
  }
  int ParameterDim(const PolicySpec&, const PlantDimensions&) const override { return 2; }
  std::unique_ptr<Policy> Make(const PolicySpec& policy, const Plant& plant) const override {
    const S& spec = policy.As<S>();
    FuzzyPdParameters parameters;
    parameters.state_dim = plant.state_dim();
    parameters.action_dim = plant.action_dim();
    parameters.error_index = internal::StateIndex(plant, spec.error_state);
    parameters.rate_index = internal::StateIndex(plant, spec.rate_state);
    if (parameters.error_index < 0 || parameters.rate_index < 0) {
      throw std::invalid_argument(
          "unknown state '" + (parameters.error_index < 0 ? spec.error_state : spec.rate_state) +
          "'");
    }
    parameters.sigma = spec.sigma;
    parameters.error_universe = spec.error_universe;
    parameters.rate_universe = spec.rate_universe;
    parameters.consequent = spec.consequent;
    return std::make_unique<FuzzyPdPolicy>(parameters);
  }
};

}  // namespace

const PolicyType& FuzzyPdPolicyType() {
  static const FuzzyPdPolicyTypeImpl type;
  return type;
}

}  // namespace bps
