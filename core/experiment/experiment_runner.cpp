#include "experiment/experiment_runner.h"

#include "experiment/adaptive_pd_runner.h"
#include "experiment/gradient_runner.h"
#include "experiment/pmmh_runner.h"

namespace bps {

// The registry of algorithms (STYLE.md, "Adding an algorithm is a fixed small change"): one
// line per algorithm type, compared by name so that a new type is never caught by accident.
std::unique_ptr<ExperimentRunner> ExperimentRunner::Make(
    const ExperimentModel& model, std::optional<std::uint64_t> seed_override) {
  const std::string& type = model.experiment().algorithm.type;
  if (type == "pmmh") return std::make_unique<PmmhRunner>(model, seed_override);
  if (type == "reinforce" || type == "gpomdp" || type == "enac") {
    return std::make_unique<GradientRunner>(model, seed_override);
  }
  if (type == "adaptive_pd") return MakeAdaptivePdRunner(model, seed_override);
  throw ExperimentError("algorithm.type", "no runner for '" + type +
                                              "' (known: pmmh, reinforce, gpomdp, enac, adaptive_pd)");
}

}  // namespace bps
