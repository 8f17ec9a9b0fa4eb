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
int HwCommand(const Arguments& arguments);        // hw_command.cpp: tune, status, estop-test
int HwTuneCommand(const Arguments& arguments);    // hw_tune_command.cpp
int HwStatusCommand(const Arguments& arguments);  // hw_status_command.cpp
int HwEstopTestCommand(const Arguments& arguments);  // hw_estop_test_command.cpp
int HwClearCommand(const Arguments& arguments);   // hw_clear_command.cpp

/// Usage texts, printed by `bps COMMAND --help`.
extern const char kPresetsUsage[];
extern const char kRunUsage[];
extern const char kEstimateUsage[];
extern const char kSimulateUsage[];
extern const char kBenchUsage[];
extern const char kGradientUsage[];
extern const char kCompareUsage[];
extern const char kHwUsage[];
extern const char kHwTuneUsage[];
extern const char kHwStatusUsage[];
extern const char kHwEstopTestUsage[];
extern const char kHwClearUsage[];

}  // namespace bps::cli
