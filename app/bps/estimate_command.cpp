// bps estimate: R independent particle-filter estimates of log J(theta) (thesis Alg. 7), for
// checking an estimator's variance before choosing the number of particles of a PMMH run.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "atomic_output_file.h"
#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "io/csv_writer.h"
#include "experiment/experiment.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment_source.h"
#include "filters/particle_filter.h"
#include "interrupt.h"
#include "progress_reporter.h"

namespace bps::cli {

const char kEstimateUsage[] =
    "Usage: bps estimate EXPERIMENT.json|--preset NAME --theta v1,v2,... [--particles N]\n"
    "                    [--repeats R] [--seed S] [--kappa KAPPA] [--quiet] --out FILE.csv\n"
    "\n"
    "Runs the experiment's particle filter (algorithm.particles, resampling, ess_threshold) R\n"
    "times at the policy parameter theta and writes the R independent estimates of\n"
    "log J(theta) = log E[exp(kappa R)], one a line under the header 'log_J_hat'. Prints their\n"
    "mean and sd, and log of the mean of J_hat (the unbiased estimate pooled over repeats).\n"
    "\n"
    "Options:\n"
    "  --preset NAME     use a preset instead of a file (see 'bps presets')\n"
    "  --theta V,...     the policy parameters, comma-separated (required; d numbers, e.g.\n"
    "                    73.8,15.8,10.9,12.7 for the cart-pole's k_phi,k_phi_dot,k_p,k_p_dot)\n"
    "  --particles N     particles per estimate (N >= 1; default algorithm.particles)\n"
    "  --repeats R       number of estimates (R >= 1; default 1)\n"
    "  --seed S          seed of the random numbers (default the experiment's seed)\n"
    "  --kappa KAPPA     override kappa > 0 (see 'bps run --help')\n"
    "  --out FILE.csv    output file (required; its directory must exist)\n"
    "  --quiet           no progress on stderr\n"
    "  -h, --help        this text\n";

int EstimateCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--preset", true},
                              {"--theta", true},
                              {"--particles", true},
                              {"--repeats", true},
                              {"--seed", true},
                              {"--kappa", true},
                              {"--out", true},
                              {"--quiet", false}},
                             1);
  if (args.help()) {
    std::fputs(kEstimateUsage, stdout);
    return kExitSuccess;
  }
  const std::string out = OutputFileOption(args);
  Experiment experiment = LoadExperimentSource(args);
  if (const auto kappa = args.PositiveDouble("--kappa")) experiment.kappa = *kappa;
  // The experiment's own filter when it is a PMMH one; else Alg. 7 with one particle.
  ParticleFilterOptions options;
  options.particles = 1;
  if (experiment.algorithm.Holds<PmmhSpec>()) options = experiment.algorithm.As<PmmhSpec>().filter;
  if (const auto particles = args.PositiveInt("--particles")) options.particles = *particles;
  const int repeats = args.PositiveInt("--repeats").value_or(1);
  const std::uint64_t seed = args.Seed("--seed").value_or(experiment.seed);
  if (std::string error; !options.IsValid(&error)) throw UsageError("--particles", error);

  const ExperimentModel model(experiment);
  const Eigen::VectorXd theta = ThetaOption(args, model.policy().parameter_dim());
  ParticleFilter filter(model.episode(), options);
  AtomicOutputFile file(out);

  Rng rng(seed);
  std::vector<double> estimates;
  estimates.reserve(repeats);
  ProgressReporter progress("bps estimate", repeats, "estimates", !args.Has("--quiet"));
  InstallInterruptHandler();
  const auto start = std::chrono::steady_clock::now();
  while (static_cast<int>(estimates.size()) < repeats && !InterruptRequested()) {
    estimates.push_back(filter.EstimateLogJ(theta.data(), rng));
    progress.Update(static_cast<int>(estimates.size()));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Finish(static_cast<int>(estimates.size()));
  if (static_cast<int>(estimates.size()) < repeats) {
    std::fprintf(stderr, "bps: interrupted after %zu of %d estimates; no output written\n",
                 estimates.size(), repeats);
    return kExitInterrupted;
  }

  CsvWriter csv(file.file());
  csv.Header({"log_J_hat"});
  for (double value : estimates) {
    csv.Double(value);
    csv.EndRow();
  }
  file.Commit();

  // Summary over the finite estimates; a NaN would be a filter bug, so count it aloud.
  int nan_count = 0;
  double sum = 0.0, sum_squares = 0.0;
  std::vector<double> finite;
  for (double value : estimates) {
    if (std::isnan(value)) {
      ++nan_count;
      continue;
    }
    finite.push_back(value);
  }
  for (double value : finite) sum += value;
  const double mean = finite.empty() ? NAN : sum / finite.size();
  for (double value : finite) sum_squares += (value - mean) * (value - mean);
  const double sd = finite.size() > 1 ? std::sqrt(sum_squares / (finite.size() - 1)) : 0.0;
  std::printf("%d estimates with %d particles (%s resampling), seed %llu, %.3f s\n", repeats,
              options.particles, ResamplingName(options.resampling).c_str(),
              static_cast<unsigned long long>(seed), seconds);
  std::printf("log J_hat: mean %.10g, sd %.6g; log mean J_hat %.10g\n", mean, sd,
              finite.empty() ? NAN : LogMeanExp(finite));
  if (nan_count > 0) std::printf("NaN estimates: %d\n", nan_count);
  std::printf("wrote %s\n", out.c_str());
  return kExitSuccess;
}

}  // namespace bps::cli
