#include "experiment/types/policies/task_space_pd_policy_type.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/rewards/box_io.h"
#include "policies/task_space_pd_policy.h"
#include "rollout/plant.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;
using S = TaskSpacePdPolicySpec;

// The state names the policy reads, in the order of TaskSpacePdParameters::error_indices.
const std::vector<std::string> kErrorStates = {"e_x", "e_y", "e_x_dot", "e_y_dot"};

std::string StateList(const Plant& plant) {
  std::string list;
  for (const std::string& name : plant.state_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

class TaskSpacePdPolicyTypeImpl final : public PolicyType {
 public:
  const char* name() const override { return "task_space_pd"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Task-space PD"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "Computed-torque PD on the end-effector error, theta = (kp_x, "
                              "kp_y, kd_x, kd_y), thesis 5.3.")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = {
        {"policy.sigma", QT_TRANSLATE_NOOP("OptionSchema", "Exploration noise"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "sigma of the Gaussian noise on the task-space command (m/s² with "
                           "computed torque, N with plain PD); test runs are noise-free."),
         Kind::kNumber, 0, kNoLimit, false, true},
    };
    return rows;
  }
  PolicySpec Read(const internal::ObjectFields& fields) const override {
    fields.RejectUnknownKeys({"type", "sigma"}, "for type 'task_space_pd'");
    S spec;
    if (const Json* value = fields.Find("sigma")) {
      spec.sigma = internal::ReadNumber(*value, fields.PathOf("sigma"));
    }
    return PolicySpec(name(), spec);
  }
  void Write(const PolicySpec& spec, Json& json) const override {
    json["sigma"] = spec.As<S>().sigma;
  }
  void Validate(const PolicySpec& spec, const Plant& plant) const override {
    internal::CheckInRange(spec.As<S>().sigma, internal::GeneralOptionRow("policy.sigma"), "policy.sigma");
    if (plant.action_dim() != 2) {
      throw ExperimentError("policy.type",
                            "a task_space_pd policy drives two actions, but the plant has " +
                                std::to_string(plant.action_dim()));
    }
    for (const std::string& name : kErrorStates) {
      if (internal::StateIndex(plant, name) < 0) {
        throw ExperimentError("policy.type", "a task_space_pd policy reads the state '" + name +
                                                 "', which the plant lacks (states: " +
                                                 StateList(plant) + ")");
      }
    }
  }
  int ParameterDim(const PolicySpec&, const PlantDimensions&) const override { return 4; }
  std::unique_ptr<Policy> Make(const PolicySpec& spec, const Plant& plant) const override {
    TaskSpacePdParameters parameters;
    parameters.state_dim = plant.state_dim();
    parameters.sigma = spec.As<S>().sigma;
    for (std::size_t k = 0; k < kErrorStates.size(); ++k) {
      const int index = internal::StateIndex(plant, kErrorStates[k]);
      if (index < 0) throw std::invalid_argument("unknown state '" + kErrorStates[k] + "'");
      parameters.error_indices[k] = index;
    }
    return std::make_unique<TaskSpacePdPolicy>(parameters);
  }
};

}  // namespace

const PolicyType& TaskSpacePdPolicyType() {
  static const TaskSpacePdPolicyTypeImpl type;
  return type;
}

}  // namespace bps
