// bps run: the learning algorithm of an experiment, driven step by step with a stop flag, its
// outputs written atomically: the PMMH sampler (thesis Alg. 6; run_outputs.h), a policy
// gradient, REINFORCE, GPOMDP or eNAC (thesis Alg. 1-3; gradient_run_outputs.h), or adaptive
// PD (thesis Alg. 9; adaptive_pd_run_outputs.h). The run
// itself is experiment_run.h, shared with `bps compare`.
//
// Ctrl-C: the run stops between two steps, the temporary output files are deleted and nothing
// is written ("interrupted", exit status 130). We chose this over a partial summary marked
// "complete": false because a samples.csv on its own cannot say that it is partial; rerun with
// fewer --iterations instead.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "experiment/experiment.h"
#include "experiment_run.h"
#include "experiment_source.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/smc_runner.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "experiment/types/descriptors.h"
#include "interrupt.h"
#include "mpi_particle_mover.h"
#include "mpi_session.h"
#include "output_directory.h"
#include "progress_reporter.h"

namespace bps::cli {

const char kRunUsage[] =
    "Usage: bps run EXPERIMENT.json|--preset NAME [--iterations K] [--seed S] [--particles N]\n"
    "               [--chains K] [--rho RHO] [--kappa KAPPA] [--episodes M] [--population M]\n"
    "               [--format csv|cmdstan] [--quiet] --out DIR\n"
    "\n"
    "Runs the learning algorithm of the experiment (algorithm.type) and writes, into DIR\n"
    "(created if missing), for \"pmmh\" (pseudo-marginal Metropolis-Hastings, thesis Alg. 6: a\n"
    "Gaussian random-walk proposal, the particle filter's estimate of J(theta) as the target):\n"
    "  samples.csv      iteration,theta_1,...,theta_d,log_J_hat,log_prior,accepted; one row per\n"
    "                   iteration, 0 being the initial state; with \"adaptive\": true (adaptive\n"
    "                   MCMC, thesis Alg. 8) also scale, the proposal's global scale s\n"
    "  summary.json     acceptance_rate, posterior_mean, posterior_sd, ess (over the last quarter\n"
    "                   of the samples, the thesis' point estimate), seconds, nan_count, ...;\n"
    "                   adaptive runs add \"adaptation\": the final scale, mean and proposal\n"
    "                   covariance and the acceptance before and after the pre-run;\n"
    "                   \"diagnostics\": per parameter the rank-normalised split R-hat, bulk\n"
    "                   and tail ESS and MCSE over the same window of every chain, and the\n"
    "                   warnings (R-hat > 1.01, bulk ESS < 100 per chain, a stuck chain), as\n"
    "                   the report prints; per chain \"acceptance_over_time\": the acceptance\n"
    "                   in windows of max(50, n/20) iterations (aborted ones left out), with\n"
    "                   their first and last iterations, and the stuck windows (none accepted,\n"
    "                   after the first quarter); \"estimator_noise\": the variance of\n"
    "                   log J_hat over 64 estimates at the pooled point estimate (efficient at\n"
    "                   about 1 to 2), the N that would bring it to ~1.5 and advice (not\n"
    "                   measured on hardware)\n"
"  output_1.csv ...  with --format cmdstan: one CmdStan CSV per chain (CmdStan's comment\n"
"                   header, lp__ = log_J_hat + log_prior, accept_stat__ = the accepted flag\n"
"                   0/1, log_J_hat__, adaptive: scale__, then the parameters by name; the\n"
"                   draws are iterations 1..K, num_warmup = 0), for ArviZ's from_cmdstan,\n"
"                   CmdStanPy, CmdStanR / posterior and ShinyStan\n"
    "for \"reinforce\", \"gpomdp\", \"enac\" (policy gradients, thesis Alg. 1-3: each iteration\n"
    "one batch of algorithm.episodes episodes, then theta += alpha g):\n"
    "  learning.csv     iteration,theta_1,...,theta_d,average_return,step_size; one row per\n"
    "                   iteration 1..K: the theta the batch ran at, the batch's mean return R\n"
    "                   and the step size alpha of the update that followed\n"
    "  summary.json     final_theta (after the last update), final_average_return (of the\n"
    "                   last batch), iterations, seconds, method, parameter_names,\n"
    "                   skipped_updates, ...\n"
    "for \"adaptive_pd\" (thesis Alg. 9: each iteration one run of the episode during which the\n"
    "gains adapt at every step by the MIT rule; it stops early when the run's cost or mean\n"
    "error settles):\n"
    "  learning.csv     iteration,kp_x,kp_y,kd_x,kd_y (gains at the run's end),cost_mm2s,\n"
    "                   mean_abs_error_mm,discounted_return,failed_at; one row per run\n"
    "  summary.json     final_theta, stop_reason, iterations, final cost and mean error, ...\n"
    "and for all\n"
    "  experiment.json  the experiment actually run, overrides included: rerun it to reproduce\n"
    "Files appear only when the run completed. Progress goes to stderr.\n"
    "Under 'mpirun -np R' (a bps built with MPI, see README): an smc_tempered run spreads each\n"
    "stage's moves over the R ranks, its files identical to one process's for the same seed;\n"
    "only rank 0 prints and writes. Other algorithms run on rank 0 alone.\n"
    "\n"
    "Options:\n"
    "  --preset NAME     run a preset instead of a file (see 'bps presets')\n"
    "  --iterations K    override algorithm.iterations (K >= 1; adaptive_pd: the limit;\n"
    "                    smc_tempered: algorithm.stages, the limit)\n"
    "  --seed S          override the experiment's seed (same seed, same run)\n"
    "  --particles N     pmmh, smc_tempered: override algorithm.particles (N >= 1; 1 is one\n"
    "                    rollout per estimate)\n"
    "  --population M    smc_tempered: override algorithm.population, the theta-particles\n"
    "                    (M >= 2)\n"
    "  --chains K        pmmh: override algorithm.chains (K >= 1 independent chains, run in\n"
    "                    parallel; chains after the first start at a draw from the prior)\n"
    "  --rho RHO         pmmh, smc_tempered: override algorithm.rho in [0, 1): with RHO > 0\n"
    "                    the moves are correlated pseudo-marginal MH (the estimator's random\n"
    "                    numbers u move with theta, u' = RHO u + sqrt(1 - RHO^2) eps, so far\n"
    "                    more proposals are accepted; try 0.99, or 0.999 at kappa = 1); 0 is\n"
    "                    ordinary PMMH\n"
    "  --kappa KAPPA     MCMC: override kappa > 0, the posterior's inverse temperature: the\n"
    "                    target is prior(theta) * E[exp(kappa R)], so a large kappa sharpens the\n"
    "                    posterior around high returns and lowers the acceptance rate; with\n"
    "                    cart-pole returns of order -100, kappa = 1 (the thesis) accepts few\n"
    "                    proposals (about 3% for cartpole-quadratic-n1); the default preset\n"
    "                    uses 0.05\n"
    "  --episodes M      policy gradients: override algorithm.episodes, the batch size (M >= 1)\n"
"  --format F        pmmh, smc_tempered: csv (the default: samples.csv) or cmdstan\n"
"                    (samples.csv and the CmdStan files output_1.csv, ..., beside it)\n"
    "  --out DIR         output directory (required)\n"
    "  --quiet           no progress on stderr\n"
    "  -h, --help        this text\n"
    "\n"
    "Ctrl-C stops the run between two iterations; nothing is written and the exit status is\n"
    "130.\n";

namespace {

// An option that only some algorithms have: refused, naming the option and those algorithms,
// for the others.
void RejectUnless(const CommandLineArgs& args, const std::string& option,
                  const Experiment& experiment, const std::vector<std::string>& types) {
  if (!args.Has(option)) return;
  std::string list;
  for (const std::string& type : types) {
    if (type == experiment.algorithm.type()) return;
    list += (list.empty() ? "" : ", ") + type;
  }
  throw UsageError(option, "only for " + list + " experiments; this one's algorithm.type is '" +
                               experiment.algorithm.type() + "'");
}

// --format: csv (also when absent) or cmdstan; anything else is a usage error naming both.
RunFormat ParseFormat(const CommandLineArgs& args) {
  const std::optional<std::string> value = args.Value("--format");
  if (!value || *value == "csv") return RunFormat::kCsv;
  if (*value == "cmdstan") return RunFormat::kCmdStan;
  throw UsageError("--format", "expected csv or cmdstan, got '" + *value + "'");
}

// --rho: a finite number; the range is the experiment's own check (algorithm.rho).
double ParseRho(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    throw UsageError("--rho", "expected a number in [0, 1), got '" + text + "'");
  }
  if (value < 0.0 || value >= 1.0) {
    throw UsageError("--rho", "must be in [0, 1), got '" + text + "'");
  }
  return value;
}

// What PrepareRun read from the command line.
struct PreparedRun {
  Experiment experiment;
  std::string source;  // "preset NAME" or the file, for summary.json
  std::string out;
  RunFormat format = RunFormat::kCsv;
  bool quiet = false;
};

// The command line read and checked, nothing created yet; nullopt for --help.
std::optional<PreparedRun> PrepareRun(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--preset", true},
                              {"--iterations", true},
                              {"--seed", true},
                              {"--particles", true},
                              {"--chains", true},
                              {"--rho", true},
                              {"--kappa", true},
                              {"--episodes", true},
                              {"--population", true},
                              {"--format", true},
                              {"--out", true},
                              {"--quiet", false}},
                             1);
  if (args.help()) {
    if (MpiRank() == 0) std::fputs(kRunUsage, stdout);
    return std::nullopt;
  }
  // Every check before any file or directory is created.
  const std::string out = args.RequiredValue("--out");
  Experiment experiment = LoadExperimentSource(args);
  RejectUnless(args, "--particles", experiment, AlgorithmTypesWithCount("particles"));
  RejectUnless(args, "--chains", experiment, AlgorithmTypesWithCount("chains"));
  RejectUnless(args, "--rho", experiment, AlgorithmTypesWithOption("rho"));
  RejectUnless(args, "--kappa", experiment, AlgorithmTypesUsingKappa());
  RejectUnless(args, "--episodes", experiment, AlgorithmTypesWithCount("episodes"));
  RejectUnless(args, "--population", experiment, AlgorithmTypesWithCount("population"));
  const RunFormat format = ParseFormat(args);
  // cmdstan needs draws: an MCMC algorithm (they are those that use kappa); csv is for all.
  if (format == RunFormat::kCmdStan) {
    RejectUnless(args, "--format", experiment, AlgorithmTypesUsingKappa());
  }
  if (const auto iterations = args.PositiveInt("--iterations")) {
    SetIterations(experiment, *iterations);
  }
  if (const auto seed = args.Seed("--seed")) experiment.seed = *seed;
  if (const auto particles = args.PositiveInt("--particles")) {
    SetAlgorithmCount(experiment, "particles", *particles);
  }
  if (const auto chains = args.PositiveInt("--chains")) {
    SetAlgorithmCount(experiment, "chains", *chains);
  }
  if (const std::optional<std::string> rho = args.Value("--rho")) {
    SetAlgorithmNumber(experiment, "rho", ParseRho(*rho));
  }
  if (const auto kappa = args.PositiveDouble("--kappa")) experiment.kappa = *kappa;
  if (const auto episodes = args.PositiveInt("--episodes")) {
    SetAlgorithmCount(experiment, "episodes", *episodes);
  }
  if (const auto population = args.PositiveInt("--population")) {
    SetAlgorithmCount(experiment, "population", *population);
  }
  ValidateExperiment(experiment);
  const std::string source =
      args.Has("--preset") ? "preset " + *args.Value("--preset") : args.positional().front();
  return PreparedRun{std::move(experiment), source, out, format, args.Has("--quiet")};
}

// The run into `directory`, reporting on stderr and stdout: what `bps run` has always done on
// one process, and rank 0's part of a distributed run (`prepare` gives the runner its mover;
// there the interrupt handler stays out: mpirun kills every rank on Ctrl-C, leaving the
// output directory with its empty hidden temporaries).
int RunAndReport(const PreparedRun& run, OutputDirectory& directory,
                 bool install_interrupt_handler, const RunnerPreparation& prepare = {}) {
  const int total = PlannedIterations(run.experiment);
  ProgressReporter progress("bps run", total, "it", !run.quiet);
  RunProgress last;
  if (install_interrupt_handler) InstallInterruptHandler();
  // The acceptance rate for MCMC, the runner's own figure for the others.
  const RunResult result =
      RunExperiment(
          run.experiment, run.source, directory.path(),
          [&](const RunProgress& tick) {
            last = tick;
            if (tick.acceptance < 0.0) {
              progress.Update(tick.iterations_done, tick.detail);
            } else {
              progress.Update(tick.iterations_done, tick.acceptance);
            }
          },
          run.format, prepare);
  if (last.acceptance < 0.0) {
    progress.Finish(result.iterations_done, last.detail);
  } else {
    progress.Finish(result.iterations_done, last.acceptance);
  }
  if (!result.complete) {
    std::fprintf(stderr, "bps: interrupted after %d of %d iterations; no output written\n",
                 result.iterations_done, total);
    return kExitInterrupted;
  }
  directory.Keep();
  std::fputs(result.report.c_str(), stdout);
  return kExitSuccess;
}

#ifdef BPS_HAVE_MPI
// A rank other than 0 of a distributed smc_tempered run: the same runner with the same mover,
// stepped to the end in silence (every rank's sampler is identical; rank 0 writes the files).
void RunSilently(const Experiment& experiment, const RunnerPreparation& prepare) {
  const ExperimentModel model(experiment);
  const std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
  prepare(*runner);
  runner->Initialize();
  while (!runner->done()) runner->Step();
}
#endif

// Under mpirun with R > 1 ranks (mpi_session.h): the setup agreed on by all ranks (a file
// missing on one machine fails every rank), then an smc_tempered run on all ranks with the
// MPI mover, or any other algorithm on rank 0 alone (the others wait).
int RunDistributed(const Arguments& arguments) {
  std::optional<PreparedRun> prepared;
  std::optional<OutputDirectory> directory;
  const int rank = MpiRank();
  MpiAgreeOrThrow([&] {
    prepared = PrepareRun(arguments);
    if (prepared && rank == 0) directory.emplace(prepared->out);
  });
  if (!prepared) return kExitSuccess;  // --help, printed by rank 0
  const bool smc = prepared->experiment.algorithm.type() == SmcTemperedAlgorithmType().name();
  if (!smc) {
    if (rank != 0) return kExitSuccess;
    std::fprintf(stderr, "bps run: note: only smc_tempered runs are distributed over MPI "
                         "ranks; this '%s' run goes on rank 0 alone\n",
                 prepared->experiment.algorithm.type().c_str());
    return RunAndReport(*prepared, *directory, false);
  }
#ifdef BPS_HAVE_MPI
  const ParticleMover mover = MakeMpiParticleMover();
  const RunnerPreparation prepare = [&mover](ExperimentRunner& runner) {
    auto* smc_runner = dynamic_cast<SmcRunner*>(&runner);
    if (smc_runner == nullptr) {
      throw std::logic_error("bps run: an smc_tempered experiment without an SmcRunner");
    }
    smc_runner->set_particle_mover(mover);
  };
  if (rank != 0) {
    RunSilently(prepared->experiment, prepare);
    return kExitSuccess;
  }
  if (!prepared->quiet) {
    std::fprintf(stderr, "bps run: the moves of each stage spread over %d MPI ranks\n",
                 MpiSize());
  }
  return RunAndReport(*prepared, *directory, false, prepare);
#else
  throw std::logic_error("bps run: MPI ranks in a build without MPI");
#endif
}

}  // namespace

int RunCommand(const Arguments& arguments) {
  if (MpiDistributed()) return RunDistributed(arguments);
  const std::optional<PreparedRun> run = PrepareRun(arguments);
  if (!run) return kExitSuccess;
  OutputDirectory directory(run->out);
  return RunAndReport(*run, directory, true);
}

}  // namespace bps::cli
