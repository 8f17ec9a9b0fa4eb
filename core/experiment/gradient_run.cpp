#include "experiment/gradient_run.h"

namespace bps {

std::unique_ptr<PolicyGradient> MakePolicyGradient(const ExperimentModel& model,
                                                   std::optional<std::uint64_t> seed_override) {
  const Experiment& experiment = model.experiment();
  const std::optional<GradientMethod> method = ParseGradientMethod(experiment.algorithm.type);
  if (!experiment.algorithm.is_gradient() || !method) {
    throw ExperimentError("algorithm.type", "'" + experiment.algorithm.type +
                                                "' is not a policy-gradient method (known: "
                                                "reinforce, gpomdp, enac)");
  }
  PolicyGradientOptions options = experiment.algorithm.gradient;
  options.method = *method;
  return std::make_unique<PolicyGradient>(model.episode(), std::move(options),
                                          seed_override.value_or(experiment.seed));
}

}  // namespace bps
