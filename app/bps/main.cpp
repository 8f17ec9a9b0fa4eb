// bps: the headless command line of the Bayesian policy search workbench. Dispatches to one
// subcommand per source file and turns every error into one line on stderr and an exit status
// (0 success, 1 runtime error, 2 usage error, 130 interrupted); it never ends in a crash.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_error.h"
#include "commands.h"
#include "experiment/experiment.h"

#ifndef BPS_VERSION
#define BPS_VERSION "unknown"  // set by app/CMakeLists.txt from the project version
#endif

namespace {

using bps::cli::Arguments;

constexpr char kUsage[] =
    "Usage: bps COMMAND [OPTIONS]\n"
    "\n"
    "Bayesian policy search by MCMC (pseudo-marginal Metropolis-Hastings over controller gains)\n"
    "and its policy-gradient baselines (REINFORCE, GPOMDP, eNAC), headless: runs the same\n"
    "experiment files as the workbench, for batch work and CI.\n"
    "\n"
    "Commands:\n"
    "  presets    list the experiment presets, or print one as an experiment file\n"
    "  run        run an experiment's PMMH sampler (samples.csv) or policy gradient\n"
    "             (learning.csv), and its summary.json\n"
    "  compare    every preset of a comparison group, K runs each: curves and test-run IAE\n"
    "  estimate   repeated particle-filter estimates of log J(theta)\n"
    "  gradient   repeated policy-gradient estimates of grad E[R] at theta\n"
    "  simulate   one episode's time response, its IAE and return\n"
    "  bench      speed of the rollout, the particle filter, a PMMH run, a gradient batch\n"
    "  hw         the pantograph over a serial line or UDP: tune, status, estop-test\n"
    "\n"
    "Run 'bps COMMAND --help' for a command's options.\n"
    "Exit status: 0 success, 1 runtime error (bad experiment file, I/O), 2 bad command line,\n"
    "130 interrupted (Ctrl-C).\n";

struct Command {
  const char* name;
  int (*run)(const Arguments&);
};

constexpr Command kCommands[] = {
    {"presets", bps::cli::PresetsCommand},   {"run", bps::cli::RunCommand},
    {"estimate", bps::cli::EstimateCommand}, {"simulate", bps::cli::SimulateCommand},
    {"bench", bps::cli::BenchCommand},       {"gradient", bps::cli::GradientCommand},
    {"compare", bps::cli::CompareCommand},   {"hw", bps::cli::HwCommand},
};

int PrintError(const std::string& message, int status) {
  std::fprintf(stderr, "bps: error: %s\n", message.c_str());
  return status;
}

int Dispatch(const std::vector<std::string>& words) {
  if (words.empty()) {
    std::fputs(kUsage, stderr);
    return bps::cli::kExitUsage;
  }
  const std::string& name = words.front();
  if (name == "--help" || name == "-h" || name == "help") {
    std::fputs(kUsage, stdout);
    return bps::cli::kExitSuccess;
  }
  if (name == "--version") {
    std::printf("bps %s\n", BPS_VERSION);
    return bps::cli::kExitSuccess;
  }
  for (const Command& command : kCommands) {
    if (name == command.name) return command.run(Arguments(words.begin() + 1, words.end()));
  }
  throw bps::cli::UsageError(name, "unknown command (commands: presets, run, compare, "
                                   "estimate, gradient, simulate, bench, hw; see bps --help)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const bps::cli::UsageError& error) {
    return PrintError(error.what(), bps::cli::kExitUsage);
  } catch (const bps::ExperimentError& error) {
    // ParseTheta and friends name command-line options ("--theta"): those are usage errors;
    // everything else is a bad experiment file.
    const bool is_option = error.field().rfind("--", 0) == 0;
    return PrintError(error.what(),
                      is_option ? bps::cli::kExitUsage : bps::cli::kExitRuntimeError);
  } catch (const std::exception& error) {
    return PrintError(error.what(), bps::cli::kExitRuntimeError);
  } catch (...) {
    return PrintError("unexpected internal error", bps::cli::kExitRuntimeError);
  }
}
