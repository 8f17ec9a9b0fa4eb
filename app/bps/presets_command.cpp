// bps presets [--show NAME]: the experiments that ship with the program.

#include <algorithm>
#include <cstdio>
#include <string>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment_source.h"

namespace bps::cli {

const char kPresetsUsage[] =
    "Usage: bps presets [--show NAME]\n"
    "\n"
    "Without options, lists the presets that ship with bps, one per line: the name, the word\n"
    "'default' for the one the workbench opens with, and a one-line description.\n"
    "\n"
    "Options:\n"
    "  --show NAME   print preset NAME as a complete experiment file (every default written\n"
    "                out); save it, edit it and pass it to 'bps run'\n"
    "  -h, --help    this text\n";

int PresetsCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments, {{"--show", true}}, 0);
  if (args.help()) {
    std::fputs(kPresetsUsage, stdout);
    return kExitSuccess;
  }
  if (const std::optional<std::string> name = args.Value("--show")) {
    const std::optional<std::string> json = PresetJson(*name);
    if (!json) {
      throw UsageError("--show", "unknown preset '" + *name + "'; known presets: " +
                                     KnownPresetNames());
    }
    const std::string text = ExperimentToJson(ParseExperiment(*json));
    std::fputs(text.c_str(), stdout);
    if (text.empty() || text.back() != '\n') std::fputc('\n', stdout);
    return kExitSuccess;
  }
  std::size_t width = 0;
  for (const PresetInfo& info : ListPresets()) width = std::max(width, info.name.size());
  for (const PresetInfo& info : ListPresets()) {
    std::printf("%-*s  %-7s  %s\n", static_cast<int>(width), info.name.c_str(),
                info.is_default ? "default" : "", info.description.c_str());
  }
  return kExitSuccess;
}

}  // namespace bps::cli
