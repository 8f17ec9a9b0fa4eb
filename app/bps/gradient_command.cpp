// bps gradient: R independent policy-gradient estimates at a fixed theta (thesis Alg. 1-3), for
// checking an estimator's variance and bias before choosing the batch size of a learning run.

#include <chrono>
#include <cmath>
#include <cstdio>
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
#include "gradients/policy_gradient.h"
#include "experiment_source.h"
#include "gradients/episode_batch.h"
#include "gradients/gradient_estimators.h"
#include "interrupt.h"
#include "progress_reporter.h"

namespace bps::cli {

const char kGradientUsage[] =
    "Usage: bps gradient EXPERIMENT.json|--preset NAME --method reinforce|gpomdp|enac\n"
    "                    --theta v1,v2,... [--episodes N] [--repeats R]\n"
    "                    [--baseline optimal|none] [--seed S] [--quiet] --out FILE.csv\n"
    "\n"
    "Collects R independent batches of N episodes of the experiment at the policy parameter\n"
    "theta (with exploration noise) and writes one gradient estimate per batch, one a line\n"
    "under the header g_1,...,g_d. The estimate is of the gradient of E[R] itself, R = sum_t\n"
    "gamma^(t-1) r_t (not scaled by the horizon or the number of steps):\n"
    "  reinforce  thesis Alg. 1, per-component optimal baseline\n"
    "  gpomdp     thesis Alg. 2, per-time-step, per-component optimal baselines\n"
    "  enac       thesis Alg. 3, the natural gradient w (least squares of R_e on\n"
    "             [sum_t grad log h; 1]); w = F^-1 grad E[R], not grad E[R] itself\n"
    "The baselines are estimated from the same batch, which biases the estimate by O(1/N);\n"
    "--baseline none gives the unbiased plain estimators (eNAC ignores it). All batches draw\n"
    "from one generator seeded with S. Prints each component's mean and standard error.\n"
    "\n"
    "Options:\n"
    "  --preset NAME       use a preset instead of a file (see 'bps presets')\n"
    "  --method M          reinforce, gpomdp or enac (default: the experiment's\n"
    "                      algorithm.type if it is one of these; required otherwise)\n"
    "  --theta V,...       the policy parameters, comma-separated (required; d numbers)\n"
    "  --episodes N        episodes per estimate (N >= 1; default algorithm.episodes, 100)\n"
    "  --repeats R         number of estimates (R >= 1; default 1)\n"
    "  --baseline B        optimal (default) or none\n"
    "  --seed S            seed of the random numbers (default the experiment's seed)\n"
    "  --out FILE.csv      output file (required; its directory must exist)\n"
    "  --quiet             no progress on stderr\n"
    "  -h, --help          this text\n"
    "\n"
    "Ctrl-C stops between two estimates; nothing is written and the exit status is 130.\n";

namespace {

GradientMethod MethodOption(const CommandLineArgs& args, const Experiment& experiment) {
  const std::optional<std::string> given = args.Value("--method");
  if (!given) {
    if (experiment.algorithm.Holds<PolicyGradientOptions>()) {
      return experiment.algorithm.As<PolicyGradientOptions>().method;
    }
    throw UsageError("--method", "required (reinforce, gpomdp or enac; the experiment's "
                                 "algorithm is '" + experiment.algorithm.type() + "')");
  }
  const std::optional<GradientMethod> method = ParseGradientMethod(*given);
  if (!method) {
    throw UsageError("--method",
                     "unknown method '" + *given + "'; expected reinforce, gpomdp or enac");
  }
  return *method;
}

Baseline BaselineOption(const CommandLineArgs& args) {
  const std::optional<std::string> given = args.Value("--baseline");
  if (!given) return Baseline::kOptimal;
  const std::optional<Baseline> baseline = ParseBaseline(*given);
  if (!baseline) {
    throw UsageError("--baseline", "unknown baseline '" + *given + "'; expected optimal or none");
  }
  return *baseline;
}

}  // namespace

int GradientCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--preset", true},
                              {"--method", true},
                              {"--theta", true},
                              {"--episodes", true},
                              {"--repeats", true},
                              {"--baseline", true},
                              {"--seed", true},
                              {"--out", true},
                              {"--quiet", false}},
                             1);
  if (args.help()) {
    std::fputs(kGradientUsage, stdout);
    return kExitSuccess;
  }
  // Every check before the output file is created.
  const std::string out = OutputFileOption(args);
  const Experiment experiment = LoadExperimentSource(args);
  const GradientMethod method = MethodOption(args, experiment);
  const Baseline baseline = BaselineOption(args);
  // The experiment's batch size when it is a gradient experiment, else thesis 5.2's 100.
  const int episodes = args.PositiveInt("--episodes").value_or(
      experiment.algorithm.Holds<PolicyGradientOptions>()
          ? experiment.algorithm.As<PolicyGradientOptions>().episodes
          : 100);
  const int repeats = args.PositiveInt("--repeats").value_or(1);
  const std::uint64_t seed = args.Seed("--seed").value_or(experiment.seed);
  const ExperimentModel model(experiment);
  const int d = model.policy().parameter_dim();
  const Eigen::VectorXd theta = ThetaOption(args, d);
  if (!(model.policy().noise_sd() > 0.0)) {
    throw ExperimentError("policy.sigma", "must be > 0 for a policy gradient (grad log h "
                                          "needs exploration noise)");
  }
  AtomicOutputFile file(out);

  const EpisodeModel episode = model.episode();
  Rng rng(seed);
  Eigen::MatrixXd estimates(repeats, d);
  double return_sum = 0.0;
  int done = 0;
  ProgressReporter progress("bps gradient", repeats, "estimates", !args.Has("--quiet"));
  InstallInterruptHandler();
  const auto start = std::chrono::steady_clock::now();
  std::vector<GradientEpisode> batch;  // reused: no allocation after the first estimate
  while (done < repeats && !InterruptRequested()) {
    CollectEpisodes(episode, theta.data(), episodes, rng, batch);
    for (const GradientEpisode& e : batch) return_sum += e.discounted_return;
    estimates.row(done) = EstimateGradient(method, baseline, batch, d).transpose();
    progress.Update(++done);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Finish(done);
  if (done < repeats) {
    std::fprintf(stderr, "bps: interrupted after %d of %d estimates; no output written\n", done,
                 repeats);
    return kExitInterrupted;
  }

  CsvWriter csv(file.file());
  std::vector<std::string> header;
  for (int k = 1; k <= d; ++k) header.push_back("g_" + std::to_string(k));
  csv.Header(header);
  for (int r = 0; r < repeats; ++r) {
    for (int k = 0; k < d; ++k) csv.Double(estimates(r, k));
    csv.EndRow();
  }
  file.Commit();

  const std::string method_name = GradientMethodName(method);
  std::printf("%d estimates of %s by %s%s, %d episodes each, seed %llu, %.3f s\n", repeats,
              method == GradientMethod::kEnac ? "the natural gradient w" : "grad E[R]",
              method_name.c_str(),
              method == GradientMethod::kEnac
                  ? ""
                  : (baseline == Baseline::kOptimal ? " (optimal baseline)" : " (no baseline)"),
              episodes, static_cast<unsigned long long>(seed), seconds);
  std::printf("mean return over all %lld episodes: %.10g\n",
              static_cast<long long>(repeats) * episodes,
              return_sum / (static_cast<double>(repeats) * episodes));
  const std::vector<std::string> names = model.policy().parameter_names();
  std::printf("  %-4s %-14s %14s %14s %14s %14s\n", "", "parameter", "theta", "mean", "sd",
              "std. error");
  for (int k = 0; k < d; ++k) {
    const double mean = estimates.col(k).mean();
    const double sd =
        repeats > 1
            ? std::sqrt((estimates.col(k).array() - mean).square().sum() / (repeats - 1))
            : NAN;
    std::printf("  g_%-2d %-14s %14.6g %14.6g %14.6g %14.6g\n", k + 1, names[k].c_str(), theta[k],
                mean, sd, sd / std::sqrt(static_cast<double>(repeats)));
  }
  std::printf("wrote %s\n", out.c_str());
  return kExitSuccess;
}

}  // namespace bps::cli
