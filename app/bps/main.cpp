// bps: the headless command line of the Bayesian policy search workbench. Dispatches to one
// subcommand per source file and turns every error into one line on stderr and an exit status
// (0 success, 1 runtime error, 2 usage error, 130 interrupted); it never ends in a crash.
//
// Under mpirun (mpi_session.h) every rank runs main: `run` and `bench` take part on every
// rank (an smc_tempered run and `bench mpi` are distributed; only rank 0 prints and writes),
// every other command runs on rank 0 alone while the others wait. At the end all ranks agree
// on one outcome (the lowest failing rank's), rank 0 prints its message, and all ranks exit
// with its status.

#include <cstdio>
#include <string>
#include <vector>

#include "cli_error.h"
#include "commands.h"
#include "mpi_session.h"

#ifndef BPS_VERSION
#define BPS_VERSION "unknown"  // set by app/CMakeLists.txt from the project version
#endif

namespace {

using bps::cli::Arguments;
using bps::cli::MpiDistributed;
using bps::cli::MpiRank;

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

int Dispatch(const std::vector<std::string>& words) {
  if (words.empty()) {
    if (MpiRank() == 0) std::fputs(kUsage, stderr);
    return bps::cli::kExitUsage;
  }
  const std::string& name = words.front();
  if (name == "--help" || name == "-h" || name == "help") {
    if (MpiRank() == 0) std::fputs(kUsage, stdout);
    return bps::cli::kExitSuccess;
  }
  if (name == "--version") {
    if (MpiRank() == 0) std::printf("bps %s\n", BPS_VERSION);
    return bps::cli::kExitSuccess;
  }
  for (const Command& command : kCommands) {
    if (name != command.name) continue;
    const bool takes_part = name == "run" || name == "bench";
    if (MpiDistributed() && !takes_part) {
      if (MpiRank() != 0) return bps::cli::kExitSuccess;
      std::fprintf(stderr, "bps: note: under mpirun only 'bps run' of an smc_tempered "
                           "experiment and 'bps bench mpi' are distributed; '%s' runs on rank "
                           "0 alone\n", name.c_str());
    }
    return command.run(Arguments(words.begin() + 1, words.end()));
  }
  throw bps::cli::UsageError(name, "unknown command (commands: presets, run, compare, "
                                   "estimate, gradient, simulate, bench, hw; see bps --help)");
}

}  // namespace

int main(int argc, char** argv) {
  const bps::cli::MpiSession session(&argc, &argv);
  const std::vector<std::string> words(argv + 1, argv + argc);
  bps::cli::CommandOutcome outcome = bps::cli::CatchOutcome([&] { return Dispatch(words); });
  outcome = bps::cli::MpiAgree(outcome);  // one process: unchanged
  if (!outcome.message.empty() && bps::cli::MpiRank() == 0) {
    std::fprintf(stderr, "bps: error: %s\n", outcome.message.c_str());
  }
  return outcome.status;
}
