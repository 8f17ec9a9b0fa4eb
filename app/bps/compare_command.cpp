// bps compare: the command-line view of a comparison (core/compare): parses the arguments,
// drives the Comparison step by step with progress and Ctrl-C, writes each run's `bps run`
// files and the combined CSV files (compare_report.h), and prints the table.

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "atomic_output_file.h"
#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "compare/compare_plan.h"
#include "compare/comparison.h"
#include "compare_report.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment_source.h"
#include "interrupt.h"
#include "output_directory.h"
#include "progress_reporter.h"
#include "run_outputs.h"

namespace bps::cli {

const char kCompareUsage[] =
    "Usage: bps compare GROUP [--runs K] [--iterations N] [--seed S] [--quiet] --out DIR\n"
    "       bps compare --list\n"
    "\n"
    "Runs every preset of the comparison group GROUP (see --list; e.g. thesis-5.2-quadratic:\n"
    "PMMH against eNAC, GPOMDP and REINFORCE at the thesis' equal number of rollouts) K times\n"
    "with the seeds s, s + 1, ..., s + K - 1 (s = each preset's seed, or --seed), each run\n"
    "exactly as 'bps run' would, and writes into DIR (created if missing):\n"
    "  PRESET/run_k/    each run's own files (samples.csv or learning.csv, summary.json,\n"
    "                   experiment.json; see 'bps run --help'), k = 1..K\n"
    "  curves.csv       the learning curves, long format, one row per preset and iteration:\n"
    "                   preset,algorithm,quantity,iteration,rollouts,mean,sd,runs\n"
    "                   quantity is log_J_hat (PMMH: the chain's stored estimate, iterations\n"
    "                   0..N, 0 the initial state) or average_return (policy gradients: the\n"
    "                   batch's mean return R, iterations 1..N); rollouts = episodes simulated\n"
    "                   up to and including that iteration, for plots at equal computational\n"
    "                   load; mean and sd (n - 1; nan for one run) over the K runs\n"
    "  test_runs.csv    one row per run: its noise-free test run (below)\n"
    "  comparison.csv   one row per preset: mean and sd over the runs of each test-run figure\n"
    "                   (over the runs whose test run stayed finite; 'diverged' counts the\n"
    "                   others), balanced runs, and the figure the preset's \"reference\"\n"
    "                   gives (the thesis' table 5.3 or 5.5 value), where it has one\n"
    "and prints the comparison table.\n"
    "\n"
    "The test run: the run's point estimate (PMMH: the posterior mean over the last quarter of\n"
    "the samples; policy gradients: the final theta), acting noise-free for the whole horizon\n"
    "from one fixed initial state shared by every preset and run: for the cart-pole phi = 10 deg,\n"
    "phi_dot = 0, p = 0, p_dot = 0 (the edge of eta's angle range; the thesis says only 'a given\n"
    "random state'); for other plants one draw from the plant's eta with the fixed seed 1. Its\n"
    "figures: IAE = sum_t |x_t| dt for phi, p and a (cart-pole; all states and actions for\n"
    "other plants) and their total, and the same sums without dt, which is the scale of the\n"
    "thesis' table 5.3 (interval reward: MCMC 1256.1, eNAC 821.7, GPOMDP 2210.1, REINFORCE\n"
    "2349.1; quadratic: MCMC 378.2, eNAC 418.8, GPOMDP 454.8, REINFORCE did not converge).\n"
    "A run counts as balanced when its test run has no failure and, for the cart-pole,\n"
    "|phi| <= 12 deg at every step. \"100 starts\": the share of 100 noise-free test runs\n"
    "of the run's point estimate, from starts drawn from the plant's initial distribution\n"
    "(the same starts for every run), that balanced, averaged over the runs.\n"
    "\n"
    "Options:\n"
    "  --runs K          runs per preset (K >= 1; default 5, as the thesis' 5.2 curves)\n"
    "  --iterations N    override every preset's algorithm.iterations (N >= 1; for quick\n"
    "                    looks: the presets' equal-load iteration counts no longer hold)\n"
    "  --seed S          the first run's seed for every preset (default each preset's seed)\n"
    "  --out DIR         output directory (required)\n"
    "  --list            list the groups and their presets\n"
    "  --quiet           no progress on stderr\n"
    "  -h, --help        this text\n"
    "\n"
    "Takes the sum of its runs' times: the thesis' 5.2 group, 4 presets x 5 runs, a few\n"
    "minutes. Ctrl-C stops between two iterations: the run in progress writes nothing, the\n"
    "completed runs keep their directories, and no combined file is written (exit status 130).\n";

namespace {

using Clock = std::chrono::steady_clock;

std::string KnownGroupNames() {
  std::string names;
  for (const std::string& group : PresetGroups()) {
    if (!names.empty()) names += ", ";
    names += group;
  }
  return names.empty() ? "(none)" : names;
}

int ListGroups() {
  for (const std::string& group : PresetGroups()) {
    std::printf("%s\n", group.c_str());
    for (const std::string& preset : PresetsInGroup(group)) {
      const Experiment experiment = LoadPreset(preset);
      std::printf("  %-40s %s\n", preset.c_str(), experiment.algorithm.type().c_str());
    }
  }
  return kExitSuccess;
}

// The progress line's detail for the run in progress.
std::string RunDetail(const Comparison& comparison) {
  const ExperimentRunner& runner = *comparison.runner();
  const AlgorithmSpec& algorithm = comparison.current_experiment().algorithm;
  const int preset = comparison.current_entry() + 1;
  const int presets = static_cast<int>(comparison.plan().entries.size());
  const int run = comparison.current_run();
  const int runs = comparison.plan().runs;
  const char* type = algorithm.type().c_str();
  char buffer[160];
  if (runner.acceptance() < 0.0) {
    std::snprintf(buffer, sizeof buffer, "preset %d/%d %s, run %d/%d, %s", preset, presets, type,
                  run, runs, runner.ProgressDetail().c_str());
  } else {
    std::snprintf(buffer, sizeof buffer, "preset %d/%d %s, run %d/%d, acceptance %.1f%%", preset,
                  presets, type, run, runs, 100.0 * runner.acceptance());
  }
  return buffer;
}

// ", 97 of 100 starts balanced", or "" for a task that does not balance.
std::string BalanceNote(const CompareRun& run) {
  if (run.balance.starts == 0) return "";
  return ", " + std::to_string(run.balance.balanced) + " of " +
         std::to_string(run.balance.starts) + " starts balanced";
}

// One line on stderr per finished run.
std::string RunNote(const Comparison& comparison) {
  const CompareRun& run = comparison.finished_runs().back();
  const CompareEntry& entry = comparison.plan().entries[run.entry];
  const SignalIae& total = run.score.figures.back();
  char note[256];
  std::snprintf(note, sizeof note,
                "bps compare: %s run %d/%d (seed %llu) done in %.1f s; final %s %.6g; test "
                "run %s %.5g (no dt), %s%s",
                entry.name.c_str(), run.run, comparison.plan().runs,
                static_cast<unsigned long long>(run.seed), run.seconds,
                run.curve_quantity.c_str(), run.curve.empty() ? NAN : run.curve.back(),
                total.name.c_str(), total.step_sum,
                run.score.balanced ? "balanced" : "not balanced", BalanceNote(run).c_str());
  return note;
}

}  // namespace

int CompareCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--runs", true},
                              {"--iterations", true},
                              {"--seed", true},
                              {"--out", true},
                              {"--list", false},
                              {"--quiet", false}},
                             1);
  if (args.help()) {
    std::fputs(kCompareUsage, stdout);
    return kExitSuccess;
  }
  if (args.Has("--list")) return ListGroups();
  // Every check before any directory is created.
  if (args.positional().empty()) {
    throw UsageError("GROUP", "missing; known groups: " + KnownGroupNames());
  }
  const std::string group = args.positional().front();
  if (PresetsInGroup(group).empty()) {
    throw UsageError("GROUP", "unknown group '" + group + "'; known groups: " + KnownGroupNames());
  }
  const std::string out = args.RequiredValue("--out");
  CompareOptions options;
  options.runs = args.PositiveInt("--runs").value_or(5);
  options.iterations = args.PositiveInt("--iterations");
  options.seed = args.Seed("--seed");
  if (options.seed && *options.seed > UINT64_MAX - static_cast<std::uint64_t>(options.runs - 1)) {
    throw UsageError("--seed",
                     "too large for " + std::to_string(options.runs) + " consecutive seeds");
  }
  Comparison comparison(PlanGroup(group, options));
  const ComparePlan& plan = comparison.plan();
  // Progress counts rollouts (episodes), the thesis' measure of equal load; in thousands if
  // the count would overflow the reporter's int.
  const long long total_rollouts = plan.rollouts_planned();
  long long scale = 1;
  while (total_rollouts / scale > INT_MAX / 2) scale *= 1000;
  // Rollouts an adaptive-PD run planned but did not need count as done: the bar ends full.
  const auto rollouts_done = [&comparison, total_rollouts, scale] {
    return static_cast<int>(
        (comparison.rollouts_done() + total_rollouts - comparison.rollouts_planned()) / scale);
  };

  OutputDirectory directory(out);
  std::vector<std::unique_ptr<OutputDirectory>> preset_directories;
  ProgressReporter progress("bps compare", static_cast<int>(total_rollouts / scale),
                            scale == 1 ? "rollouts" : "k rollouts", !args.Has("--quiet"));
  InstallInterruptHandler();
  const Clock::time_point start = Clock::now();
  std::unique_ptr<OutputDirectory> run_directory;
  std::unique_ptr<RunOutputs> run_files;
  while (!comparison.done()) {
    const bool starting = comparison.between_runs();
    if (starting) {
      // The run's directory and files are opened before it starts.
      const CompareEntry& entry = plan.entries[comparison.next_entry()];
      if (comparison.next_run() == 1) {
        preset_directories.push_back(std::make_unique<OutputDirectory>(
            (std::filesystem::path(out) / entry.name).string()));
      }
      run_files.reset();
      run_directory = std::make_unique<OutputDirectory>(
          (std::filesystem::path(preset_directories.back()->path()) /
           ("run_" + std::to_string(comparison.next_run())))
              .string());
      // Exactly the files `bps run` writes for the same experiment.
      run_files = std::make_unique<RunOutputs>(run_directory->path(),
                                               DescribeAlgorithm(entry.experiment).table_name);
    }
    if (InterruptRequested()) {
      progress.Finish(rollouts_done(), "interrupted");
      const CompareEntry& entry =
          plan.entries[starting ? comparison.next_entry() : comparison.current_entry()];
      std::fprintf(stderr,
                   "bps: interrupted in %s run %d of %d; completed runs are kept under %s, "
                   "no combined output written\n",
                   entry.name.c_str(), starting ? comparison.next_run() : comparison.current_run(),
                   plan.runs, out.c_str());
      return kExitInterrupted;
    }
    const bool finished = comparison.Step();
    progress.Update(rollouts_done(), RunDetail(comparison));
    if (!finished) continue;
    const std::string source = "preset " + plan.entries[comparison.current_entry()].name +
                               " (bps compare " + group + ", run " +
                               std::to_string(comparison.current_run()) + ")";
    run_files->Write(*comparison.runner(), comparison.current_experiment(), source,
                     comparison.finished_runs().back().seconds);
    run_directory->Keep();
    progress.Note(RunNote(comparison));
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  progress.Finish(rollouts_done());

  const std::filesystem::path root(out);
  AtomicOutputFile curves((root / "curves.csv").string());
  AtomicOutputFile test_runs((root / "test_runs.csv").string());
  AtomicOutputFile table((root / "comparison.csv").string());
  WriteCurves(curves.file(), comparison);
  WriteTestRuns(test_runs.file(), comparison);
  WriteComparison(table.file(), comparison);
  curves.Commit();
  test_runs.Commit();
  table.Commit();
  directory.Keep();
  for (auto& preset_directory : preset_directories) preset_directory->Keep();

  PrintCompareTable(group, comparison, seconds);
  std::printf("\nwrote %s/{curves.csv,test_runs.csv,comparison.csv} and %s/PRESET/run_k/\n",
              out.c_str(), out.c_str());
  return kExitSuccess;
}

}  // namespace bps::cli
