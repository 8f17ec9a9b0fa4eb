#pragma once
/// What run, estimate and simulate share: the experiment named on the command line (the
/// positional EXPERIMENT.json or `--preset NAME`, exactly one of the two) and the --theta option.

#include <string>

#include <Eigen/Core>

#include "command_line_args.h"
#include "experiment/experiment.h"

namespace bps::cli {

/// Loads and validates the experiment. Throws UsageError when neither or both sources are
/// given or the preset is unknown, and ExperimentError for a bad file.
Experiment LoadExperimentSource(const CommandLineArgs& args);

/// The experiment of a named preset; UsageError("--preset", ...) listing the known names.
Experiment LoadPreset(const std::string& name);

/// "a, b, c": the known preset names, for error messages.
std::string KnownPresetNames();

/// The required --theta option as `dimension` comma-separated finite numbers (the policy's
/// parameters); UsageError("--theta", ...) when missing, malformed or of the wrong length.
Eigen::VectorXd ThetaOption(const CommandLineArgs& args, int dimension);

/// The --out FILE option: required, and its directory must exist (UsageError otherwise).
std::string OutputFileOption(const CommandLineArgs& args);

}  // namespace bps::cli
