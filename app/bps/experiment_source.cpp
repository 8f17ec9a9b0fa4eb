#include "experiment_source.h"

#include <filesystem>
#include <optional>
#include <vector>

#include "cli_error.h"
#include "experiment/presets/presets.h"

namespace bps::cli {

Experiment LoadExperimentSource(const CommandLineArgs& args) {
  const std::vector<std::string>& files = args.positional();
  const std::optional<std::string> preset = args.Value("--preset");
  if (preset && !files.empty()) {
    throw UsageError("--preset", "give either EXPERIMENT.json or --preset NAME, not both");
  }
  if (preset) return LoadPreset(*preset);
  if (files.empty()) {
    throw UsageError("EXPERIMENT.json", "missing: give an experiment file or --preset NAME");
  }
  return LoadExperimentFile(files.front());
}

Experiment LoadPreset(const std::string& name) {
  const std::optional<std::string> json = PresetJson(name);
  if (!json) {
    throw UsageError("--preset", "unknown preset '" + name + "'; known presets: " +
                                     KnownPresetNames());
  }
  return ParseExperiment(*json);
}

std::string KnownPresetNames() {
  std::string names;
  for (const PresetInfo& info : ListPresets()) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return names.empty() ? "(none)" : names;
}

Eigen::VectorXd ThetaOption(const CommandLineArgs& args, int dimension) {
  const std::string text = args.RequiredValue("--theta");
  try {
    return ParseTheta(text, dimension);
  } catch (const ExperimentError& error) {
    // ParseTheta names the field "--theta" already; re-raise as a usage error (exit 2).
    const std::string message = error.what();
    const std::string prefix = "--theta: ";
    throw UsageError("--theta", message.rfind(prefix, 0) == 0 ? message.substr(prefix.size())
                                                               : message);
  }
}

std::string OutputFileOption(const CommandLineArgs& args) {
  const std::string out = args.RequiredValue("--out");
  const std::filesystem::path path(out);
  if (std::filesystem::is_directory(path)) {
    throw UsageError("--out", "'" + out + "' is a directory; expected a file name");
  }
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw UsageError("--out", "directory '" + parent.string() + "' does not exist");
  }
  return out;
}

}  // namespace bps::cli
