#pragma once
/// Internal to the experiment layer: the adaptive-MCMC keys of the "pmmh" algorithm section
/// (thesis Alg. 8 as SPEC.md 6 item 7 corrects it; samplers/adaptive_metropolis.h):
///   "adaptive": true | false   (default false: plain PMMH, the other keys then not allowed)
///   "pre_run": int >= 0        (default 5000) iterations with the fixed Sigma_q first
///   "target_acceptance"        (default 0.234) in (0, 1)
///   "step_exponent"            (default 0.6) a in lambda_k = (k + 1)^-a, in (0.5, 1]
///   "initial_scale"            (default 2.38^2 / d, written resolved) > 0
///   "jitter"                   (default 1e-9) relative diagonal jitter, in (0, 1)
///   "freeze_after": int >= 0   (default 0 = never) the last iteration that adapts; > pre_run
/// "proposal_cov" stays Sigma_q, the pre-run's covariance. A plain section writes none of these
/// keys, so a plain experiment's document is what it was before adaptation existed.

#include <optional>
#include <string>
#include <vector>

#include "experiment/json/json_fields.h"
#include "experiment/schema/option_entry.h"
#include "samplers/adaptive_metropolis.h"

namespace bps::internal {

/// "adaptive" then the six options, in the documented order.
const std::vector<std::string>& AdaptiveKeys();
/// Their option-schema rows ("algorithm.adaptive", "algorithm.pre_run", ...), same order.
const std::vector<OptionEntry>& AdaptiveRows();

/// nullopt for a plain section ("adaptive" absent or false); throws ExperimentError naming
/// the key when an adaptive key appears without "adaptive": true, or a value has the wrong
/// JSON type. `dimension` (d) resolves the default initial scale 2.38^2 / d.
std::optional<AdaptiveMetropolisOptions> ReadAdaptive(const ObjectFields& fields, int dimension);
/// Writes every adaptive key when `options` is set, nothing otherwise.
void WriteAdaptive(const std::optional<AdaptiveMetropolisOptions>& options, Json& json);
/// Each value against its row's range: ExperimentError("algorithm.step_exponent", "must be in
/// (0.5, 1], got 0.3").
void ValidateAdaptive(const AdaptiveMetropolisOptions& options);

}  // namespace bps::internal
