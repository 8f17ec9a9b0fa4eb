#include "experiment/run/gradient_run.h"

#include <utility>

namespace bps {

std::unique_ptr<PolicyGradient> MakePolicyGradient(const ExperimentModel& model,
                                                   std::optional<std::uint64_t> seed_override) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.Holds<PolicyGradientOptions>()) {
    throw ExperimentError("algorithm.type", "'" + experiment.algorithm.type() +
                                                "' is not a policy-gradient method (known: "
                                                "reinforce, gpomdp, enac)");
  }
  // The type decides the method, whatever a spec changed in code says (the type's name is the
  // method's name, gradient_estimators.h).
  PolicyGradientOptions options = experiment.algorithm.As<PolicyGradientOptions>();
  options.method = ParseGradientMethod(experiment.algorithm.type()).value_or(options.method);
  return std::make_unique<PolicyGradient>(model.episode_source(), std::move(options),
                                          seed_override.value_or(experiment.seed));
}

}  // namespace bps
