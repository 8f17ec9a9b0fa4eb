#pragma once
/// The subcommands of `bps`, one source file each. Each takes the words after the command name,
/// returns the process exit status, and throws UsageError / ExperimentError / std::exception
/// for main.cpp to report.

#include <string>
#include <vector>

namespace bps::cli {

using Arguments = std::vector<std::string>;

int PresetsCommand(const Arguments& arguments);   // presets_command.cpp
int RunCommand(const Arguments& arguments);       // run_command.cpp
int EstimateCommand(const Arguments& arguments);  // estimate_command.cpp
int SimulateCommand(const Arguments& arguments);  // simulate_command.cpp
int BenchCommand(const Arguments& arguments);     // bench_command.cpp
int GradientCommand(const Arguments& arguments);  // gradient_command.cpp
int CompareCommand(const Arguments& arguments);   // compare_command.cpp

/// Usage texts, printed by `bps COMMAND --help`.
extern const char kPresetsUsage[];
extern const char kRunUsage[];
extern const char kEstimateUsage[];
extern const char kSimulateUsage[];
extern const char kBenchUsage[];
extern const char kGradientUsage[];
extern const char kCompareUsage[];

}  // namespace bps::cli
