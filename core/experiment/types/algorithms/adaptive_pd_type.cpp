#include "experiment/types/algorithms/adaptive_pd_type.h"

#include <memory>

#include "algorithms/adaptive_pd.h"
#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/run/adaptive_pd_runner.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/policies/task_space_pd_policy_type.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using internal::NumberField;
using Kind = OptionEditorKind;
using O = AdaptivePdOptions;

const OptionEntry kIterationsRow = {
    "algorithm.iterations", QT_TRANSLATE_NOOP("OptionSchema", "Runs"), "",
    QT_TRANSLATE_NOOP("OptionSchema", "Largest number of runs of Algorithm 9 (200)."),
    Kind::kInteger, 1};

const std::vector<NumberField<O>>& Fields() {
  static const std::vector<NumberField<O>> fields = {
      {{"algorithm.eta", QT_TRANSLATE_NOOP("OptionSchema", "Adaptation rate"), "",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "eta of the MIT rule theta += eta e de/dtheta per time step "
                          "(Alg. 9: 0.001)."),
        Kind::kNumber, 0, kNoLimit, false, true},
       &O::eta},
      {{"algorithm.error_unit", QT_TRANSLATE_NOOP("OptionSchema", "Error unit"), "m",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "The errors enter the update in this unit (1e-4 m = 0.1 mm), which "
                          "sets eta's scale."),
        Kind::kNumber, 0, kNoLimit, false, true},
       &O::error_unit},
      {{"algorithm.epsilon", QT_TRANSLATE_NOOP("OptionSchema", "Cost tolerance"), "mm² s",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "Stop when J = 1/2 sum |e|^2 dt changes by less than this between "
                          "runs."),
        Kind::kNumber, 0},
       &O::epsilon},
      {{"algorithm.delta", QT_TRANSLATE_NOOP("OptionSchema", "Error tolerance"), "mm",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "Stop when the mean |e| changes by less than this between runs."),
        Kind::kNumber, 0},
       &O::delta},
      {{"algorithm.gain_floor", QT_TRANSLATE_NOOP("OptionSchema", "Gain floor"), "",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "Every gain is kept >= this (the projection of adaptive control)."),
        Kind::kNumber},
       &O::gain_floor},
  };
  return fields;
}

class AdaptivePdType final : public AlgorithmType {
 public:
  const char* name() const override { return "adaptive_pd"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Adaptive PD"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "Online gradient adaptation of PD gains by the MIT rule "
                              "(Algorithm 9).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = [] {
      std::vector<OptionEntry> all = {kIterationsRow};
      for (const OptionEntry& row : internal::RowsOf(Fields())) all.push_back(row);
      all.push_back(internal::GeneralOptionRow("algorithm.initial_theta"));
      return all;
    }();
    return rows;
  }

  AlgorithmSpec Read(const internal::ObjectFields& fields,
                     const AlgorithmContext& context) const override {
    fields.RejectUnknownKeys({"type", "iterations", "eta", "error_unit", "epsilon", "delta",
                              "gain_floor", "initial_theta"},
                             "for type 'adaptive_pd'");
    O options;
    if (const Json* value = fields.Find("iterations")) {
      options.max_iterations = internal::ReadInt(*value, fields.PathOf("iterations"));
    }
    internal::ReadNumberFields(Fields(), fields, options);
    options.initial_theta = Eigen::VectorXd::Zero(context.parameter_dim);
    if (const Json* value = fields.Find("initial_theta")) {
      options.initial_theta = internal::ReadVector(*value, fields.PathOf("initial_theta"));
    }
    return AlgorithmSpec(name(), options);
  }

  void Write(const AlgorithmSpec& algorithm, Json& json) const override {
    const O& options = algorithm.As<O>();
    json["iterations"] = options.max_iterations;
    internal::WriteNumberFields(Fields(), options, json);
    json["initial_theta"] = internal::VectorToJson(options.initial_theta);
  }

  void Validate(const AlgorithmSpec& algorithm, const AlgorithmContext& context) const override {
    if (context.policy != &TaskSpacePdPolicyType()) {
      throw ExperimentError("algorithm.type",
                            std::string("adaptive_pd adapts the gains of a task_space_pd "
                                        "policy, but the policy is '") +
                                context.policy->name() + "'");
    }
    const O& options = algorithm.As<O>();
    internal::CheckInRange(options.max_iterations, kIterationsRow, "algorithm.iterations");
    internal::CheckNumberFields(Fields(), options);
    internal::CheckSize(options.initial_theta, context.parameter_dim, "algorithm.initial_theta");
    internal::CheckFinite(options.initial_theta, "algorithm.initial_theta");
    for (Eigen::Index k = 0; k < options.initial_theta.size(); ++k) {
      if (options.initial_theta[k] < options.gain_floor) {
        throw ExperimentError(
            internal::IndexPath("algorithm.initial_theta", static_cast<std::size_t>(k)),
            "must be >= gain_floor " + internal::FormatNumber(options.gain_floor) + ", got " +
                internal::FormatNumber(options.initial_theta[k]));
      }
    }
    std::string error;
    if (!options.IsValid(&error)) throw ExperimentError("algorithm", error);
  }

  int iterations(const AlgorithmSpec& spec) const override {
    return spec.As<O>().max_iterations;
  }
  void set_iterations(AlgorithmSpec& spec, int count) const override {
    spec.As<O>().max_iterations = count;
  }
  const char* table_name() const override { return "learning.csv"; }
  int rollouts_per_iteration(const AlgorithmSpec&) const override { return 1; }
  std::unique_ptr<ExperimentRunner> MakeRunner(
      const ExperimentModel& model, std::optional<std::uint64_t> seed_override) const override {
    return std::make_unique<AdaptivePdRunner>(model, seed_override);
  }
};

}  // namespace

const AlgorithmType& AdaptivePdAlgorithmType() {
  static const AdaptivePdType type;
  return type;
}

}  // namespace bps
