#include "experiment/types/policies/linear_gaussian_policy_type.h"

#include <memory>

#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "policies/linear_gaussian_policy.h"
#include "rollout/plant.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using S = LinearGaussianPolicySpec;

class LinearGaussianPolicyTypeImpl final : public PolicyType {
 public:
  const char* name() const override { return "linear_gaussian"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Linear Gaussian"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "a ~ N(K s, sigma^2 I), theta = K row by row (eq. 5.11).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = {internal::GeneralOptionRow("policy.sigma")};
    return rows;
  }
  PolicySpec Read(const internal::ObjectFields& fields) const override {
    fields.RejectUnknownKeys({"type", "sigma"}, "for type 'linear_gaussian'");
    S spec;
    if (const Json* value = fields.Find("sigma")) {
      spec.sigma = internal::ReadNumber(*value, fields.PathOf("sigma"));
    }
    return PolicySpec(name(), spec);
  }
  void Write(const PolicySpec& spec, Json& json) const override {
    json["sigma"] = spec.As<S>().sigma;
  }
  void Validate(const PolicySpec& spec, const Plant&) const override {
    internal::CheckInRange(spec.As<S>().sigma, internal::GeneralOptionRow("policy.sigma"), "policy.sigma");
  }
  int ParameterDim(const PolicySpec&, const PlantDimensions& plant) const override {
    return plant.states * plant.actions;
  }
  std::unique_ptr<Policy> Make(const PolicySpec& spec, const Plant& plant) const override {
    // Named gains (k_phi, k_phi_dot, ...) for CSV headers and plots.
    return std::make_unique<LinearGaussianPolicy>(plant.state_dim(), plant.action_dim(),
                                                  spec.As<S>().sigma, plant.state_names());
  }
};

}  // namespace

const PolicyType& LinearGaussianPolicyType() {
  static const LinearGaussianPolicyTypeImpl type;
  return type;
}

}  // namespace bps
