// bps run: the PMMH sampler of an experiment (thesis Alg. 6), driven step by step with a stop
// flag, its outputs written atomically (run_outputs.h).
//
// Ctrl-C: the run stops between two steps, the temporary output files are deleted and nothing
// is written ("interrupted", exit status 130). We chose this over a partial summary marked
// "complete": false because a samples.csv on its own cannot say that it is partial; rerun with
// fewer --iterations instead.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "experiment/experiment.h"
#include "experiment/pmmh_run.h"
#include "experiment_source.h"
#include "interrupt.h"
#include "progress_reporter.h"
#include "run_outputs.h"

namespace bps::cli {

const char kRunUsage[] =
    "Usage: bps run EXPERIMENT.json|--preset NAME [--iterations K] [--seed S] [--particles N]\n"
    "               [--kappa KAPPA] [--quiet] --out DIR\n"
    "\n"
    "Runs the pseudo-marginal Metropolis-Hastings sampler of the experiment (thesis Alg. 6: a\n"
    "Gaussian random-walk proposal, the particle filter's estimate of J(theta) as the target)\n"
    "and writes, into DIR (created if missing):\n"
    "  samples.csv      iteration,theta_1,...,theta_d,log_J_hat,log_prior,accepted; one row per\n"
    "                   iteration, 0 being the initial state\n"
    "  summary.json     acceptance_rate, posterior_mean, posterior_sd, ess (over the last quarter\n"
    "                   of the samples, the thesis' point estimate), seconds, nan_count, ...\n"
    "  experiment.json  the experiment actually run, overrides included: rerun it to reproduce\n"
    "Files appear only when the run completed. Progress goes to stderr.\n"
    "\n"
    "Options:\n"
    "  --preset NAME     run a preset instead of a file (see 'bps presets')\n"
    "  --iterations K    override algorithm.iterations (K >= 1)\n"
    "  --seed S          override the experiment's seed (same seed, same chain)\n"
    "  --particles N     override algorithm.particles (N >= 1; 1 is one rollout per iteration)\n"
    "  --kappa KAPPA     override kappa > 0, the posterior's inverse temperature: the target is\n"
    "                    prior(theta) * E[exp(kappa R)], so a large kappa sharpens the posterior\n"
    "                    around high returns and lowers the acceptance rate; with cart-pole\n"
    "                    returns of order -100, kappa = 1 (the thesis) accepts few proposals\n"
    "                    (about 3% for cartpole-quadratic-n1); the default preset uses 0.01\n"
    "  --out DIR         output directory (required)\n"
    "  --quiet           no progress on stderr\n"
    "  -h, --help        this text\n"
    "\n"
    "Ctrl-C stops the run between two iterations; nothing is written and the exit status is\n"
    "130.\n";

namespace {

// Creates `directory` if missing; remembers whether it did, to remove it again (if still
// empty) when the run does not complete.
class OutputDirectory {
 public:
  explicit OutputDirectory(std::string path) : path_(std::move(path)) {
    std::error_code error;
    if (std::filesystem::exists(path_, error)) {
      if (!std::filesystem::is_directory(path_, error)) {
        throw UsageError("--out", "'" + path_ + "' exists and is not a directory");
      }
      return;
    }
    if (!std::filesystem::create_directories(path_, error) || error) {
      throw std::runtime_error("--out: cannot create directory '" + path_ + "': " +
                               error.message());
    }
    created_ = true;
  }
  ~OutputDirectory() {
    if (created_ && !keep_) {
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);  // only succeeds when empty
    }
  }
  void Keep() { keep_ = true; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool created_ = false;
  bool keep_ = false;
};

void PrintResult(const ChainSummary& summary, const MetropolisHastings& sampler,
                 const std::vector<std::string>& names, const std::string& directory) {
  std::printf("%s\n", summary.BriefReport().c_str());
  if (sampler.nan_count() > 0) {
    std::printf("%d NaN estimates were treated as rejections\n", sampler.nan_count());
  }
  std::printf("posterior over the last %d samples (burn-in %d):\n",
              static_cast<int>(sampler.samples().size()) - summary.burn_in, summary.burn_in);
  std::printf("  %-14s %14s %14s %10s\n", "parameter", "mean", "sd", "ESS");
  for (int k = 0; k < static_cast<int>(names.size()); ++k) {
    std::printf("  %-14s %14.6g %14.6g %10.1f\n", names[k].c_str(), summary.posterior_mean[k],
                summary.posterior_sd[k], summary.ess[k]);
  }
  std::printf("wrote %s/{samples.csv,summary.json,experiment.json}\n", directory.c_str());
}

}  // namespace

int RunCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--preset", true},
                              {"--iterations", true},
                              {"--seed", true},
                              {"--particles", true},
                              {"--kappa", true},
                              {"--out", true},
                              {"--quiet", false}},
                             1);
  if (args.help()) {
    std::fputs(kRunUsage, stdout);
    return kExitSuccess;
  }
  // Every check before any file or directory is created.
  const std::string out = args.RequiredValue("--out");
  Experiment experiment = LoadExperimentSource(args);
  if (const auto iterations = args.PositiveInt("--iterations")) {
    experiment.algorithm.mh.iterations = *iterations;
  }
  if (const auto seed = args.Seed("--seed")) experiment.seed = *seed;
  if (const auto particles = args.PositiveInt("--particles")) {
    experiment.algorithm.filter.particles = *particles;
  }
  if (const auto kappa = args.PositiveDouble("--kappa")) experiment.kappa = *kappa;
  const std::string source =
      args.Has("--preset") ? "preset " + *args.Value("--preset") : args.positional().front();

  const ExperimentModel model(experiment);
  std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(model);
  const std::vector<std::string> names = model.policy().parameter_names();

  OutputDirectory directory(out);
  RunOutputs outputs(directory.path());

  const int total = experiment.algorithm.mh.iterations;
  ProgressReporter progress("bps run", total, "it", !args.Has("--quiet"));
  InstallInterruptHandler();
  const auto start = std::chrono::steady_clock::now();
  sampler->Initialize();
  while (!sampler->done() && !InterruptRequested()) {
    sampler->Step();
    const int done = sampler->iterations_done();
    progress.Update(done, static_cast<double>(sampler->accepted_count()) / done);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int done = sampler->iterations_done();
  progress.Finish(done, done > 0 ? static_cast<double>(sampler->accepted_count()) / done : 0.0);
  if (!sampler->done()) {
    std::fprintf(stderr, "bps: interrupted after %d of %d iterations; no output written\n", done,
                 total);
    return kExitInterrupted;
  }

  RunRecord record;
  record.experiment = &experiment;
  record.source = source;
  record.parameter_names = names;
  record.sampler = sampler.get();
  record.summary = sampler->Summarize(seconds);
  outputs.Write(record);
  directory.Keep();
  PrintResult(record.summary, *sampler, names, directory.path());
  return kExitSuccess;
}

}  // namespace bps::cli
