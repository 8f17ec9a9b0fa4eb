// bps compare: every preset of a comparison group (thesis 5.1, 5.2), K independent runs each
// through the same code as `bps run`, their learning curves averaged, and a noise-free test run
// of each run's point estimate scored by its IAE (SPEC.md 5) beside the thesis' table 5.3.

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "atomic_output_file.h"
#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "io/csv_writer.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "metrics/test_run.h"
#include "experiment_run.h"
#include "experiment_source.h"
#include "interrupt.h"
#include "output_directory.h"
#include "plants/cart_pole.h"
#include "progress_reporter.h"
#include "tracking_metrics.h"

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
    "                   others), balanced runs, and the thesis' table 5.3 value where it has\n"
    "                   one (the cart-pole with the linear policy, n = 1000, interval or\n"
    "                   quadratic reward)\n"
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
    "|phi| <= 12 deg at every step.\n"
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

constexpr double kDegree = std::numbers::pi / 180.0;

struct PresetPlan {
  std::string name;
  Experiment experiment;  // overrides applied
};

// One run's results.
struct RunOutcome {
  int run = 0;  // 1-based
  std::uint64_t seed = 0;
  RunResult result;
  Trajectory test;
  std::vector<SignalIae> figures;  // the reported signals, then their total
  bool balanced = false;
  bool diverged = false;  // a non-finite test-run figure: the state or action blew up
  TrackingMetrics tracking;  // pantograph only
};

struct PresetOutcome {
  const PresetPlan* plan = nullptr;
  std::vector<RunOutcome> runs;
};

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

int AlgorithmRank(const std::string& type) {
  const char* const order[] = {"pmmh", "enac", "gpomdp", "reinforce", "adaptive_pd"};
  for (int i = 0; i < 5; ++i) {
    if (type == order[i]) return i;
  }
  return 5;
}


// The test run of one run's point estimate, scored as the workbench's comparison scores it
// (metrics/test_run.h), plus the pantograph's tracking figures.
void ScoreRun(const ExperimentModel& model, const std::vector<double>& initial_state,
              RunOutcome& outcome) {
  TestRunScore score = ScoreTestRun(model, outcome.result.point_estimate, initial_state);
  outcome.test = std::move(score.trajectory);
  outcome.figures = std::move(score.figures);
  outcome.balanced = score.balanced;
  outcome.diverged = score.diverged;
  if (IsPantograph(model.experiment())) {
    outcome.tracking = ComputeTracking(outcome.test, model.plant().state_names());
  }
}

struct MeanSd {
  double mean = NAN;
  double sd = NAN;   // n - 1; NaN for fewer than two values
  int excluded = 0;  // non-finite values left out (FiniteMoments)
  int count = 0;     // values given
};

MeanSd Moments(const std::vector<double>& values) {
  MeanSd moments;
  moments.count = static_cast<int>(values.size());
  if (values.empty()) return moments;
  double sum = 0.0;
  for (double value : values) sum += value;
  moments.mean = sum / values.size();
  if (values.size() > 1) {
    double squares = 0.0;
    for (double value : values) squares += (value - moments.mean) * (value - moments.mean);
    moments.sd = std::sqrt(squares / (values.size() - 1));
  }
  return moments;
}

// Moments of the finite values: a test run that diverged (a non-finite state) has no
// meaningful IAE, and one such run must not hide the others' figures. `excluded` counts it.
MeanSd FiniteMoments(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double value : values) {
    if (std::isfinite(value)) finite.push_back(value);
  }
  MeanSd moments = Moments(finite);
  moments.count = static_cast<int>(values.size());
  moments.excluded = moments.count - static_cast<int>(finite.size());
  return moments;
}

// Figure `index` (a signal or the total) of every run; `with_dt` picks IAE or the step sum.
std::vector<double> FigureOverRuns(const PresetOutcome& preset, int index, bool with_dt) {
  std::vector<double> values;
  for (const RunOutcome& run : preset.runs) {
    const SignalIae& figure = run.figures.at(index);
    values.push_back(with_dt ? figure.iae : figure.step_sum);
  }
  return values;
}

// Tracking figure `index` (0 RMSE x, 1 RMSE y, 2 IAE x, 3 IAE y) of every run.
std::vector<double> TrackingOverRuns(const PresetOutcome& preset, int index) {
  std::vector<double> values;
  for (const RunOutcome& run : preset.runs) {
    const TrackingMetrics& m = run.tracking;
    const double figures[4] = {m.rmse_x_mm, m.rmse_y_mm, m.iae_x_mm_s, m.iae_y_mm_s};
    values.push_back(figures[index]);
  }
  return values;
}

// The first iteration whose curve value has covered 90% of the way from the first value to the
// mean of the last quarter (a convergence iteration for the report; PMMH's curve is noisy).
double SettledIteration(const RunResult& result) {
  const std::vector<double>& curve = result.curve;
  if (curve.empty()) return NAN;
  const std::size_t quarter = std::max<std::size_t>(1, curve.size() / 4);
  double tail = 0.0;
  for (std::size_t i = curve.size() - quarter; i < curve.size(); ++i) tail += curve[i];
  tail /= static_cast<double>(quarter);
  const double target = curve.front() + 0.9 * (tail - curve.front());
  const bool rising = tail >= curve.front();
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (rising ? curve[i] >= target : curve[i] <= target) {
      return static_cast<double>(result.curve_first_iteration + static_cast<int>(i));
    }
  }
  return static_cast<double>(result.curve_first_iteration + static_cast<int>(curve.size()) - 1);
}

// The pantograph's block: tracking RMSE and IAE in mm beside thesis table 5.5.
void PrintTrackingBlock(const std::vector<PresetOutcome>& presets, int name_width);

int BalancedCount(const PresetOutcome& preset) {
  int count = 0;
  for (const RunOutcome& run : preset.runs) count += run.balanced ? 1 : 0;
  return count;
}

int DivergedCount(const PresetOutcome& preset) {
  int count = 0;
  for (const RunOutcome& run : preset.runs) count += run.diverged ? 1 : 0;
  return count;
}

std::string JoinTheta(const Eigen::VectorXd& theta) {
  std::string text;
  char buffer[32];
  for (int k = 0; k < theta.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.10g", theta[k]);
    if (k > 0) text += ";";
    text += buffer;
  }
  return text;
}

void WriteCurves(std::FILE* file, const std::vector<PresetOutcome>& presets) {
  CsvWriter csv(file);
  csv.Header({"preset", "algorithm", "quantity", "iteration", "rollouts", "mean", "sd", "runs"});
  for (const PresetOutcome& preset : presets) {
    const RunResult& first = preset.runs.front().result;
    std::size_t length = first.curve.size();
    for (const RunOutcome& run : preset.runs) length = std::min(length, run.result.curve.size());
    std::vector<double> values(preset.runs.size());
    for (std::size_t i = 0; i < length; ++i) {
      for (std::size_t r = 0; r < preset.runs.size(); ++r) {
        values[r] = preset.runs[r].result.curve[i];
      }
      const MeanSd moments = Moments(values);
      const long long iteration = first.curve_first_iteration + static_cast<long long>(i);
      // PMMH's iteration 0 already ran one estimate (N rollouts); a gradient iteration k has
      // run k batches.
      const long long rollouts =
          (first.curve_first_iteration == 0 ? iteration + 1 : iteration) *
          first.rollouts_per_iteration;
      csv.Text(preset.plan->name).Text(first.algorithm).Text(first.curve_quantity);
      csv.Int(iteration).Int(rollouts).Double(moments.mean).Double(moments.sd);
      csv.Int(static_cast<long long>(preset.runs.size()));
      csv.EndRow();
    }
  }
}

std::vector<std::string> FigureNames(const PresetOutcome& preset) {
  std::vector<std::string> names;
  for (const SignalIae& figure : preset.runs.front().figures) names.push_back(figure.name);
  return names;
}

void WriteTestRuns(std::FILE* file, const std::vector<PresetOutcome>& presets) {
  CsvWriter csv(file);
  const std::vector<std::string> names = FigureNames(presets.front());
  std::vector<std::string> header = {"preset", "algorithm", "run", "seed", "seconds",
                                     "failed_at", "balanced", "diverged"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    header.push_back("iae_" + (i + 1 == names.size() ? std::string("total") : names[i]));
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    header.push_back("sum_" + (i + 1 == names.size() ? std::string("total") : names[i]));
  }
  header.insert(header.end(), {"final_curve_value", "point_estimate"});
  csv.Header(header);
  for (const PresetOutcome& preset : presets) {
    for (const RunOutcome& run : preset.runs) {
      csv.Text(preset.plan->name).Text(run.result.algorithm).Int(run.run);
      csv.Int(static_cast<long long>(run.seed)).Double(run.result.seconds);
      csv.Int(run.test.failed_at).Int(run.balanced ? 1 : 0).Int(run.diverged ? 1 : 0);
      for (const SignalIae& figure : run.figures) csv.Double(figure.iae);
      for (const SignalIae& figure : run.figures) csv.Double(figure.step_sum);
      csv.Double(run.result.curve.empty() ? NAN : run.result.curve.back());
      csv.Text(JoinTheta(run.result.point_estimate));
      csv.EndRow();
    }
  }
}

void WriteComparison(std::FILE* file, const std::vector<PresetOutcome>& presets) {
  CsvWriter csv(file);
  const std::vector<std::string> names = FigureNames(presets.front());
  const int count = static_cast<int>(names.size());
  std::vector<std::string> header = {"preset", "algorithm", "runs", "balanced", "diverged"};
  for (const char* prefix : {"iae_", "sum_"}) {
    for (int i = 0; i < count; ++i) {
      const std::string name = prefix + (i + 1 == count ? std::string("total") : names[i]);
      header.push_back(name + "_mean");
      header.push_back(name + "_sd");
    }
  }
  header.push_back("thesis_table_5_3");
  const bool tracking = IsPantograph(presets.front().plan->experiment);
  if (tracking) {
    for (const char* name : {"rmse_x_mm", "rmse_y_mm", "iae_x_mm_s", "iae_y_mm_s"}) {
      header.push_back(std::string(name) + "_mean");
      header.push_back(std::string(name) + "_sd");
    }
    header.push_back("thesis_table_5_5_iae_mm");
  }
  csv.Header(header);
  for (const PresetOutcome& preset : presets) {
    csv.Text(preset.plan->name).Text(preset.runs.front().result.algorithm);
    csv.Int(static_cast<long long>(preset.runs.size())).Int(BalancedCount(preset));
    csv.Int(DivergedCount(preset));
    for (const bool with_dt : {true, false}) {
      for (int i = 0; i < count; ++i) {
        const MeanSd moments = FiniteMoments(FigureOverRuns(preset, i, with_dt));
        csv.Double(moments.mean).Double(moments.sd);
      }
    }
    csv.Text(ThesisReferenceFigure(preset.plan->experiment));
    if (tracking) {
      for (int figure = 0; figure < 4; ++figure) {
        const MeanSd moments = FiniteMoments(TrackingOverRuns(preset, figure));
        csv.Double(moments.mean).Double(moments.sd);
      }
      csv.Text(ThesisTable55(preset.plan->experiment.algorithm.type()));
    }
    csv.EndRow();
  }
}

// Decimals that give a table number about four significant digits; -1 for the %g range.
int TableDecimals(double value) {
  const double size = std::abs(value);
  if (!std::isfinite(value) || size >= 1e7 || (size < 1e-3 && value != 0.0)) return -1;
  return size >= 1000.0 ? 0 : size >= 100.0 ? 1 : size >= 10.0 ? 2 : 3;
}

std::string TableNumber(double value, int decimals) {
  char buffer[32];
  if (decimals < 0 || !std::isfinite(value)) {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

// "mean +- sd", the sd to the mean's decimals (or %g when it would round to 0); "*" when
// some runs were left out as diverged, "diverged" when all were.
std::string MeanSdText(const MeanSd& moments) {
  if (moments.count > 0 && moments.excluded == moments.count) return "diverged";
  const std::string mark = moments.excluded > 0 ? "*" : "";
  const int decimals = TableDecimals(moments.mean);
  const std::string mean = TableNumber(moments.mean, decimals);
  if (std::isnan(moments.sd)) return mean + mark;
  const bool visible = decimals >= 0 && moments.sd >= 0.5 * std::pow(10.0, -decimals);
  return mean + " +- " + TableNumber(moments.sd, visible || moments.sd == 0.0 ? decimals : -1) +
         mark;
}

void PrintBlock(const std::vector<PresetOutcome>& presets, bool with_dt, int name_width) {
  const std::vector<std::string> names = FigureNames(presets.front());
  const int count = static_cast<int>(names.size());
  std::printf("  %-11s  %-*s", "algorithm", name_width, "preset");
  for (int i = 0; i < count; ++i) std::printf("  %18s", names[i].c_str());
  std::printf("  %8s%s\n", "balanced", with_dt ? "" : "  thesis 5.3");
  for (const PresetOutcome& preset : presets) {
    std::printf("  %-11s  %-*s", preset.runs.front().result.algorithm.c_str(), name_width,
                preset.plan->name.c_str());
    for (int i = 0; i < count; ++i) {
      std::printf("  %18s",
                  MeanSdText(FiniteMoments(FigureOverRuns(preset, i, with_dt))).c_str());
    }
    char balanced[32];
    std::snprintf(balanced, sizeof balanced, "%d/%zu", BalancedCount(preset),
                  preset.runs.size());
    std::printf("  %8s", balanced);
    if (!with_dt) {
      const std::string thesis = ThesisReferenceFigure(preset.plan->experiment);
      std::printf("  %s", thesis.empty() ? "-" : thesis.c_str());
    }
    std::printf("\n");
  }
}

void PrintTrackingBlock(const std::vector<PresetOutcome>& presets, int name_width) {
  std::printf("\ntracking error of the test run (mm; IAE = sum_t |e_t| dt in mm s), beside the\n"
              "thesis' table 5.5 IAE (mm):\n");
  std::printf("  %-11s  %-*s", "algorithm", name_width, "preset");
  for (const char* name : {"RMSE x", "RMSE y", "IAE x", "IAE y"}) std::printf("  %18s", name);
  std::printf("  %s\n", "thesis 5.5");
  for (const PresetOutcome& preset : presets) {
    std::printf("  %-11s  %-*s", preset.runs.front().result.algorithm.c_str(), name_width,
                preset.plan->name.c_str());
    for (int figure = 0; figure < 4; ++figure) {
      std::printf("  %18s", MeanSdText(FiniteMoments(TrackingOverRuns(preset, figure))).c_str());
    }
    const std::string thesis = ThesisTable55(preset.plan->experiment.algorithm.type());
    std::printf("  %s\n", thesis.empty() ? "-" : thesis.c_str());
  }
  std::printf("\nlearned gains (kp_x, kp_y, kd_x, kd_y; mean over the runs) and the iteration\n"
              "at which the learning curve first came within 10%% of its last-quarter mean\n"
              "(of its rise from the first value; mean over the runs):\n");
  for (const PresetOutcome& preset : presets) {
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(preset.runs.front().result.point_estimate.size());
    double settled = 0.0;
    for (const RunOutcome& run : preset.runs) {
      mean += run.result.point_estimate;
      settled += SettledIteration(run.result);
    }
    mean /= static_cast<double>(preset.runs.size());
    std::printf("  %-*s  theta = (%s), settled at iteration %.0f of %d\n", name_width + 13,
                preset.plan->name.c_str(), JoinTheta(mean).c_str(),
                settled / preset.runs.size(), preset.runs.front().result.iterations_done);
  }
}

void PrintTable(const std::string& group, const std::vector<PresetOutcome>& presets,
                const std::vector<std::string>& state_names,
                const std::vector<double>& initial_state, double seconds) {
  const PresetOutcome& first = presets.front();
  std::printf("bps compare %s: %zu presets x %zu runs, %s\n", group.c_str(), presets.size(),
              first.runs.size(), ProgressReporter::FormatDuration(seconds).c_str());
  std::string state;
  for (std::size_t k = 0; k < initial_state.size(); ++k) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%s = %.6g", k > 0 ? ", " : "",
                  k < state_names.size() ? state_names[k].c_str() : "?", initial_state[k]);
    state += buffer;
  }
  std::printf("test run: noise-free, %d steps from s_1 = (%s)\n"
              "(SI units) at each run's point estimate (pmmh: posterior mean of the last\n"
              "quarter; policy gradients: final theta); mean +- sd over the runs\n",
              first.plan->experiment.horizon, state.c_str());
  int width = 6;
  for (const PresetOutcome& preset : presets) {
    width = std::max(width, static_cast<int>(preset.plan->name.size()));
  }
  std::printf("\nsum_t |x_t| without dt (the scale of the thesis' table 5.3):\n");
  PrintBlock(presets, false, width);
  std::printf("\nIAE = sum_t |x_t| dt:\n");
  PrintBlock(presets, true, width);
  if (IsPantograph(first.plan->experiment)) PrintTrackingBlock(presets, width);
  int diverged = 0;
  for (const PresetOutcome& preset : presets) diverged += DivergedCount(preset);
  if (diverged > 0) {
    std::printf("\n* over the runs whose test run stayed finite; %d test run%s diverged (a\n"
                "non-finite state), 'diverged' where all of a preset's did\n",
                diverged, diverged == 1 ? "" : "s");
  }
}

std::string RunDetail(int preset_index, int presets, const std::string& algorithm, int run,
                      int runs, const RunProgress& tick) {
  char buffer[160];
  if (tick.acceptance < 0.0) {
    std::snprintf(buffer, sizeof buffer, "preset %d/%d %s, run %d/%d, %s", preset_index,
                  presets, algorithm.c_str(), run, runs, tick.detail.c_str());
  } else {
    std::snprintf(buffer, sizeof buffer, "preset %d/%d %s, run %d/%d, acceptance %.1f%%",
                  preset_index, presets, algorithm.c_str(), run, runs, 100.0 * tick.acceptance);
  }
  return buffer;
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
  const std::vector<std::string> preset_names = PresetsInGroup(group);
  if (preset_names.empty()) {
    throw UsageError("GROUP", "unknown group '" + group + "'; known groups: " + KnownGroupNames());
  }
  const std::string out = args.RequiredValue("--out");
  const int runs = args.PositiveInt("--runs").value_or(5);
  const std::optional<int> iterations = args.PositiveInt("--iterations");
  const std::optional<std::uint64_t> seed = args.Seed("--seed");
  if (seed && *seed > UINT64_MAX - static_cast<std::uint64_t>(runs - 1)) {
    throw UsageError("--seed", "too large for " + std::to_string(runs) + " consecutive seeds");
  }

  std::vector<PresetPlan> plans;
  long long total_rollouts = 0;
  for (const std::string& name : preset_names) {
    PresetPlan plan{name, LoadPreset(name)};
    if (iterations) SetIterations(plan.experiment, *iterations);
    if (seed) plan.experiment.seed = *seed;
    ValidateExperiment(plan.experiment);
    total_rollouts += PlannedRollouts(plan.experiment) * runs;
    plans.push_back(std::move(plan));
  }
  // Table 5.3's order: MCMC, eNAC, GPOMDP, REINFORCE; presets of one algorithm by name.
  std::stable_sort(plans.begin(), plans.end(), [](const PresetPlan& a, const PresetPlan& b) {
    return AlgorithmRank(a.experiment.algorithm.type()) < AlgorithmRank(b.experiment.algorithm.type());
  });
  // Progress counts rollouts (episodes), the thesis' measure of equal load; in thousands if
  // the count would overflow the reporter's int.
  long long scale = 1;
  while (total_rollouts / scale > INT_MAX / 2) scale *= 1000;

  OutputDirectory directory(out);
  std::vector<std::unique_ptr<OutputDirectory>> preset_directories;
  const bool quiet = args.Has("--quiet");
  ProgressReporter progress("bps compare", static_cast<int>(total_rollouts / scale),
                            scale == 1 ? "rollouts" : "k rollouts", !quiet);
  InstallInterruptHandler();
  const Clock::time_point start = Clock::now();
  std::vector<PresetOutcome> outcomes;
  std::vector<double> initial_state;
  std::vector<std::string> state_names;
  long long rollouts_before = 0;  // of the completed runs
  long long rollouts_done = 0;    // including the run in progress
  for (std::size_t p = 0; p < plans.size(); ++p) {
    const PresetPlan& plan = plans[p];
    const ExperimentModel model(plan.experiment);
    const std::vector<double> s1 = TestRunInitialState(model);
    if (p == 0) {
      initial_state = s1;
      state_names = model.plant().state_names();
    }
    preset_directories.push_back(std::make_unique<OutputDirectory>(
        (std::filesystem::path(out) / plan.name).string()));
    PresetOutcome outcome;
    outcome.plan = &plan;
    for (int k = 1; k <= runs; ++k) {
      Experiment experiment = plan.experiment;
      experiment.seed = plan.experiment.seed + static_cast<std::uint64_t>(k - 1);
      OutputDirectory run_directory(
          (std::filesystem::path(preset_directories.back()->path()) / ("run_" + std::to_string(k)))
              .string());
      const std::string source =
          "preset " + plan.name + " (bps compare " + group + ", run " + std::to_string(k) + ")";
      const RunResult result =
          RunExperiment(experiment, source, run_directory.path(), [&](const RunProgress& tick) {
            // PMMH's initial estimate is one iteration's rollouts before iteration 1.
            const long long done =
                rollouts_before +
                static_cast<long long>(
                    tick.iterations_done +
                    (DescribeAlgorithm(experiment).evaluates_initial_state ? 1 : 0)) *
                    RolloutsPerIteration(experiment);
            rollouts_done = done;
            progress.Update(static_cast<int>(done / scale),
                            RunDetail(static_cast<int>(p + 1), static_cast<int>(plans.size()),
                                      experiment.algorithm.type(), k, runs, tick));
          });
      if (!result.complete) {
        progress.Finish(static_cast<int>(rollouts_done / scale), "interrupted");
        std::fprintf(stderr,
                     "bps: interrupted in %s run %d of %d; completed runs are kept under %s, "
                     "no combined output written\n",
                     plan.name.c_str(), k, runs, out.c_str());
        return kExitInterrupted;
      }
      run_directory.Keep();
      rollouts_before += PlannedRollouts(experiment);
      RunOutcome run;
      run.run = k;
      run.seed = experiment.seed;
      run.result = result;
      ScoreRun(model, initial_state.size() == s1.size() ? initial_state : s1, run);
      char note[256];
      std::snprintf(note, sizeof note,
                    "bps compare: %s run %d/%d (seed %llu) done in %.1f s; final %s %.6g; test "
                    "run %s %.5g (no dt), %s",
                    plan.name.c_str(), k, runs, static_cast<unsigned long long>(run.seed),
                    result.seconds, result.curve_quantity.c_str(),
                    result.curve.empty() ? NAN : result.curve.back(),
                    run.figures.back().name.c_str(), run.figures.back().step_sum,
                    run.balanced ? "balanced" : "not balanced");
      progress.Note(note);
      outcome.runs.push_back(std::move(run));
    }
    outcomes.push_back(std::move(outcome));
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  progress.Finish(static_cast<int>(rollouts_before / scale));

  const std::filesystem::path root(out);
  AtomicOutputFile curves((root / "curves.csv").string());
  AtomicOutputFile test_runs((root / "test_runs.csv").string());
  AtomicOutputFile comparison((root / "comparison.csv").string());
  WriteCurves(curves.file(), outcomes);
  WriteTestRuns(test_runs.file(), outcomes);
  WriteComparison(comparison.file(), outcomes);
  curves.Commit();
  test_runs.Commit();
  comparison.Commit();
  directory.Keep();
  for (auto& preset_directory : preset_directories) preset_directory->Keep();

  PrintTable(group, outcomes, state_names, initial_state, seconds);
  std::printf("\nwrote %s/{curves.csv,test_runs.csv,comparison.csv} and %s/PRESET/run_k/\n",
              out.c_str(), out.c_str());
  return kExitSuccess;
}

}  // namespace bps::cli
