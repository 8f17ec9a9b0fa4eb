#include "experiment/types/algorithms/pmmh_adaptive_fields.h"

#include <cmath>

#include "experiment/experiment.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment/types/number_fields.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps::internal {

namespace {

using Kind = OptionEditorKind;

enum Row { kAdaptive, kPreRun, kTargetAcceptance, kStepExponent, kInitialScale, kJitter,
           kFreezeAfter };

std::string Path(Row row) { return AdaptiveRows()[row].path; }

// "(0.5, 1]": the row's range; the maximum excluded when `open_maximum`.
std::string RangeText(const OptionEntry& row, bool open_maximum) {
  return std::string(row.exclusive_minimum ? "(" : "[") + FormatNumber(row.minimum) + ", " +
         FormatNumber(row.maximum) + (open_maximum ? ")" : "]");
}

// The rows' interval ranges (CheckInRange knows only (0, 1] and half-lines): finite, above
// the minimum (strictly when the row says so), below the maximum (strictly if `open_maximum`).
void CheckInterval(double value, const OptionEntry& row, bool open_maximum) {
  const bool above = row.exclusive_minimum ? value > row.minimum : value >= row.minimum;
  const bool below = open_maximum ? value < row.maximum : value <= row.maximum;
  if (std::isfinite(value) && above && below) return;
  throw ExperimentError(row.path, "must be in " + RangeText(row, open_maximum) + ", got " +
                                     FormatNumber(value));
}

bool ReadFlag(const Json& json, const std::string& path) {
  if (!json.is_boolean()) {
    throw ExperimentError(path, "expected true or false, got " + Describe(json));
  }
  return json.get<bool>();
}

}  // namespace

const std::vector<std::string>& AdaptiveKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all;
    for (const OptionEntry& row : AdaptiveRows()) all.push_back(KeyOf(row));
    return all;
  }();
  return keys;
}

const std::vector<OptionEntry>& AdaptiveRows() {
  static const std::vector<OptionEntry> rows = {
      {"algorithm.adaptive", QT_TRANSLATE_NOOP("OptionSchema", "Adaptive MCMC"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "true: adaptive MCMC (Algorithm 8), a pre-run with the fixed Sigma_q, "
                         "then Robbins-Monro adaptation of the proposal's scale and covariance "
                         "(thesis 5.4); false: plain PMMH with Sigma_q throughout."),
       Kind::kFlag},
      {"algorithm.pre_run", QT_TRANSLATE_NOOP("OptionSchema", "Pre-run"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Iterations with the fixed Sigma_q before the adaptation starts "
                         "(thesis 5.4: 5000)."),
       Kind::kInteger, 0},
      {"algorithm.target_acceptance", QT_TRANSLATE_NOOP("OptionSchema", "Target acceptance"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "alpha*, the acceptance rate the scale is driven towards, in (0, 1) "
                         "(Algorithm 8: 0.234)."),
       Kind::kNumber, 0, 1, false, true},
      {"algorithm.step_exponent", QT_TRANSLATE_NOOP("OptionSchema", "Step-size exponent"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "a in the Robbins-Monro step lambda_k = (k + 1)^-a, in (0.5, 1] "
                         "(Algorithm 8: 0.6); larger steps shrink faster."),
       Kind::kNumber, 0.5, 1, false, true},
      {"algorithm.initial_scale", QT_TRANSLATE_NOOP("OptionSchema", "Initial scale"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "s at the start of the adaptation; proposals are N(theta, s Sigma); "
                         "> 0 (default 2.38^2 / d)."),
       Kind::kNumber, 0, kNoLimit, false, true},
      {"algorithm.jitter", QT_TRANSLATE_NOOP("OptionSchema", "Covariance jitter"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Added to Sigma's diagonal, relative to its mean diagonal, until Sigma "
                         "is positive definite; in (0, 1) (default 1e-9)."),
       Kind::kNumber, 0, 1, false, true},
      {"algorithm.freeze_after", QT_TRANSLATE_NOOP("OptionSchema", "Freeze after"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The last iteration that adapts, after the pre-run; from then on the "
                         "proposal is fixed. 0: never freeze."),
       Kind::kInteger, 0},
  };
  return rows;
}

std::optional<AdaptiveMetropolisOptions> ReadAdaptive(const ObjectFields& fields, int dimension) {
  bool adaptive = false;
  if (const Json* value = fields.Find("adaptive")) {
    adaptive = ReadFlag(*value, fields.PathOf("adaptive"));
  }
  if (!adaptive) {
    for (const std::string& key : AdaptiveKeys()) {
      if (key != "adaptive" && fields.Find(key) != nullptr) {
        throw ExperimentError(fields.PathOf(key),
                              "an adaptive-MCMC option: set \"adaptive\": true to use it");
      }
    }
    return std::nullopt;
  }
  AdaptiveMetropolisOptions options = DefaultAdaptiveOptions(dimension);
  const auto read = [&fields](const std::string& key, auto& target, auto reader) {
    if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
  };
  read("pre_run", options.pre_run, ReadInt);
  read("target_acceptance", options.target_acceptance, ReadNumber);
  read("step_exponent", options.step_exponent, ReadNumber);
  read("initial_scale", options.initial_scale, ReadNumber);
  read("jitter", options.jitter, ReadNumber);
  read("freeze_after", options.freeze_after, ReadInt);
  return options;
}

void WriteAdaptive(const std::optional<AdaptiveMetropolisOptions>& options, Json& json) {
  // A plain run says so, so that a form generated from the written document offers the switch.
  json["adaptive"] = options.has_value();
  if (!options) return;
  json["pre_run"] = options->pre_run;
  json["target_acceptance"] = options->target_acceptance;
  json["step_exponent"] = options->step_exponent;
  json["initial_scale"] = options->initial_scale;
  json["jitter"] = options->jitter;
  json["freeze_after"] = options->freeze_after;
}

void ValidateAdaptive(const AdaptiveMetropolisOptions& options) {
  const std::vector<OptionEntry>& rows = AdaptiveRows();
  CheckInRange(options.pre_run, rows[kPreRun], Path(kPreRun));
  CheckInterval(options.target_acceptance, rows[kTargetAcceptance], true);
  CheckInterval(options.step_exponent, rows[kStepExponent], false);
  CheckInRange(options.initial_scale, rows[kInitialScale], Path(kInitialScale));
  CheckInterval(options.jitter, rows[kJitter], true);
  CheckInRange(options.freeze_after, rows[kFreezeAfter], Path(kFreezeAfter));
  if (options.freeze_after > 0 && options.freeze_after <= options.pre_run) {
    throw ExperimentError(Path(kFreezeAfter),
                          "must be 0 (never freeze) or after the pre-run (> pre_run = " +
                              std::to_string(options.pre_run) + "), got " +
                              std::to_string(options.freeze_after));
  }
}

}  // namespace bps::internal
