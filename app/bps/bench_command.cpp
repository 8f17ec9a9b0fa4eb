// bps bench: the speed figures of issue 2 (Performance) for the thesis' cart-pole:
// (a) plant steps per second through the project's rollout (RunEpisode, N = 1) against the
//     hand-written scalar loop of bench_scalar_cart_pole.cpp, and their ratio (target >= 0.9);
// (b) issue 12: ns per particle-step of the particle filter with N = 100 and N = 1000, and
//     their speed against the scalar loop (targets <= 40 ns and >= 2.5x), beside a widely
//     used Python SMC library's figures on the same model;
// (c) the wall time of the thesis' 5.2 PMMH run (50,000 iterations, N = 1) extrapolated from
//     2,000 iterations (target < 10 s);
// (d) issue 3: rollouts per second of a 100-episode batch with the policy-gradient bookkeeping
//     (CollectEpisodes: discounted rewards and cumulative grad log h per step) against 100
//     plain rollouts (RunEpisode), and their ratio (target >= 0.85);
// (e) issue 4: pantograph plant steps per second (dt = 0.001, computed torque) and the wall time
//     of one 5 s episode (target < 2 ms), bench_pantograph.cpp;
// (f) issue 11: ballbot plant steps per second (Step and StepBatch), the wall time of one 5 s
//     episode, and of the thesis' 5.4 preset extrapolated from 2,000 iterations (target < 2
//     minutes), bench_ballbot.cpp;
// (g) issue 12: the chain summary's ESS of 4 x 50,000 samples by direct sums (before) and by
//     FFT (now), and the multi-chain diagnostics of the same draws, bench_diagnostics.cpp;
// (h) issue 12: 4 chains of the default preset on 2 threads against 1 (target >= 1.8x),
//     bench_chains.cpp;
// (j) issue 12: the whole `bps run --preset cartpole-quadratic-n1` in-process against the
//     scalar loop for the same episodes (target within 1.15x), and the chain summary of
//     50,000 samples of 4 parameters, bench_whole_run.cpp.
// Each figure is the best of several timed runs after a warm-up, on one thread, at the fixed
// stabilising LQR gain of SPEC.md 3.1 so that no episode ends early.
//
// `bps bench mpi` (bench_mpi.cpp, issue 13) is separate: run under `mpirun -np 2`, it times a
// tempered SMC run's stages on one rank and spread over the ranks (target >= 1.8x). Under
// mpirun the other figures run on rank 0 alone.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_ballbot.h"
#include "bench_chains.h"
#include "bench_correlated.h"
#include "bench_diagnostics.h"
#include "bench_mpi.h"
#include "bench_smc.h"
#include "bench_pantograph.h"
#include "bench_scalar_cart_pole.h"
#include "bench_whole_run.h"
#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "mpi_session.h"
#include "experiment/experiment.h"
#include "experiment/run/pmmh_run.h"
#include "filters/particle_filter.h"
#include "gradients/episode_batch.h"
#include "plants/cart_pole.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"

namespace bps::cli {

const char kBenchUsage[] =
    "Usage: bps bench [--quick]\n"
    "       bps bench smc [--quick]      (l) alone\n"
    "       mpirun -np R bps bench mpi [--quick]\n"
    "\n"
    "Measures, for the thesis' cart-pole (n = 1000, dt = 0.01 s, RK4; linear policy with\n"
    "sigma = 2; quadratic reward; theta = the LQR gain 73.8,15.8,10.9,12.7), on one thread:\n"
    "  (a) plant steps/s of the project's rollout with N = 1 and of a hand-written scalar\n"
    "      loop, and their ratio (target >= 0.9)\n"
    "  (b) ns per particle-step of the particle filter (multinomial resampling at every step)\n"
    "      with N = 100 and N = 1000 (target <= 40 ns), its speed against the scalar loop's\n"
    "      ns per step (target >= 2.5x), and for reference a widely used Python SMC\n"
    "      library's figures on the same model (1165 ns at N = 100, 215 ns at N = 1000)\n"
    "  (c) wall time of the thesis' 5.2 PMMH run, 50,000 iterations with N = 1, extrapolated\n"
    "      from 2,000 iterations (target < 10 s)\n"
    "  (d) rollouts/s of a 100-episode batch with policy-gradient bookkeeping (CollectEpisodes:\n"
    "      per step the discounted reward and the running sum of grad log h) and of 100 plain\n"
    "      rollouts (RunEpisode), and their ratio (target >= 0.85)\n"
    "  (e) the pantograph (default plant, computed torque, dt = 0.001 s, task-space PD at\n"
    "      400,400,40,40): plant steps/s, and the wall time of one 5 s episode (5000 steps\n"
    "      through RunEpisode; target < 2 ms)\n"
    "  (f) the ballbot (thesis 5.4, dt = 0.01 s, RK4; linear policy at the LQR gain of its\n"
    "      linearisation): plant steps/s one state at a time (Step) and 100 at a time\n"
    "      (StepBatch), the wall time of one 5 s episode (500 steps through RunEpisode), and\n"
    "      the wall time of the preset ballbot-5p4-adaptive (50,000 iterations, N = 1)\n"
    "      extrapolated from 2,000 iterations started at that gain, so that no episode ends\n"
    "      early (an upper bound; target < 120 s)\n"
    "  (g) the chain summary: the ESS of 4 parameters x 50,000 samples by the direct sums it\n"
    "      used before and by FFT (now), on AR(1) draws and on a stuck PMMH-like chain, and the\n"
    "      rank-normalised R-hat, bulk and tail ESS and MCSE of the same draws as 4 chains\n"
    "  (h) 4 chains x 2,000 iterations of cartpole-quadratic-default on 2 threads against\n"
    "      1 thread (best of 3, alternating; target >= 1.8x on an otherwise idle 2-core machine)\n"
    "  (j) the whole bps run --preset cartpole-quadratic-n1 (50,000 iterations, N = 1) in\n"
    "      process, as bps run does it (outputs to a temporary directory), against the scalar\n"
    "      loop running as many episodes (best of 2, alternating; target <= 1.15x), and the\n"
    "      chain summary of 50,000 samples x 4 parameters (ESS, R-hat, bulk/tail ESS, MCSE)\n"
    "  (l) from theta = 0 at the thesis' kappa = 1 with N = 1, quadratic and interval reward,\n"
    "      seeds 1-3: the rollouts and wall time until the answer balances the pole (the\n"
    "      noise-free test run from phi = 10 deg) for the tempered SMC sampler\n"
    "      (cartpole-REWARD-n1-smc, its population's mean after each stage) and for plain\n"
    "      PMMH (cartpole-REWARD-n1, its point estimate every 500 iterations) given the\n"
    "      rollouts the SMC run spent; and both final answers' balance rate from 100 starts\n"
    "Each figure of (a)-(j) is the best of 9 interleaved timed runs after a warm-up; (l) is one\n"
    "run per seed and sampler (its times are single runs). Takes about 4 minutes on an idle\n"
    "machine.\n"
    "\n"
    "bps bench mpi, under mpirun with R >= 2 ranks (e.g. mpirun -np 2 --oversubscribe bps\n"
    "bench mpi), times instead a tempered SMC run of cartpole-quadratic-default's model\n"
    "(M = 400, N = 1, K = 5, 4 stages; --quick: M = 100, K = 2) with every particle moved on\n"
    "rank 0 and spread over the R ranks (best of 3, alternating): the wall times of the stages,\n"
    "the speed-up (target >= 1.8x with 2 ranks on a 2-core machine), whether both runs' records\n"
    "are identical, and the scaling law M K N t_rollout / R + one allgather per stage.\n"
    "\n"
    "Options:\n"
    "  --quick      one short run each, (j) with 2,000 iterations (a smoke test; the figures\n"
    "               are noisy)\n"
    "  -h, --help   this text\n";

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kLqrGain[4] = {73.8, 15.8, 10.9, 12.7};  // SPEC.md 3.1, stabilising
constexpr int kThesisIterations = 50000;                  // thesis 5.2 PMMH run
constexpr int kGradientBatch = 100;                       // thesis 5.2: episodes per batch

struct BenchSettings {
  int repeats = 9;             // timed runs per figure, interleaved; the best is reported
  double seconds = 0.3;        // length of one timed run
  int pmmh_iterations = 2000;  // for (c)
  int pmmh_repeats = 3;
};

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Calls `batch` (which returns the steps it ran) until `seconds` have passed; steps per second.
template <typename Batch>
double Throughput(Batch&& batch, double seconds) {
  const Clock::time_point start = Clock::now();
  long long steps = 0;
  double elapsed = 0.0;
  do {
    steps += batch();
    elapsed = SecondsSince(start);
  } while (elapsed < seconds);
  return steps / elapsed;
}

// The thesis' cart-pole built from the project's own classes.
struct BenchModel {
  CartPole plant;
  LinearGaussianPolicy policy{CartPole::kStateDim, 1, kScalarSigma, plant.state_names()};
  QuadraticReward reward{Eigen::Vector4d(12.0, 1.25, 2.0, 0.25).asDiagonal().toDenseMatrix(),
                         Eigen::MatrixXd::Constant(1, 1, 0.01)};
  EpisodeModel episode() const {
    EpisodeModel model;
    model.plant = &plant;
    model.policy = &policy;
    model.reward = &reward;
    model.horizon = kScalarHorizon;
    model.gamma = kScalarGamma;
    model.kappa = 1.0;
    return model;
  }
};

// The same experiment as an experiment file, for the PMMH figure: thesis 5.2 with N = 1,
// Sigma_q = diag(10, 1, 1, 1), prior N(0, 1000 I), started at the LQR gain.
std::string ThesisPmmhJson(int iterations) {
  const nlohmann::json json = {
      {"name", "bench-thesis-5.2-pmmh-n1"},
      {"plant", {{"type", "cart_pole"}}},
      {"policy", {{"type", "linear_gaussian"}, {"sigma", kScalarSigma}}},
      {"reward",
       {{"type", "quadratic"},
        {"Q", {{12.0, 0, 0, 0}, {0, 1.25, 0, 0}, {0, 0, 2.0, 0}, {0, 0, 0, 0.25}}},
        {"C", {{0.01}}}}},
      {"horizon", kScalarHorizon},
      {"gamma", kScalarGamma},
      {"kappa", 1.0},
      {"seed", 1},
      {"algorithm",
       {{"type", "pmmh"},
        {"iterations", iterations},
        {"particles", 1},
        {"proposal_cov", {{10.0, 0, 0, 0}, {0, 1.0, 0, 0}, {0, 0, 1.0, 0}, {0, 0, 0, 1.0}}},
        {"prior_mean", {0.0, 0.0, 0.0, 0.0}},
        {"prior_cov", {{1000.0, 0, 0, 0}, {0, 1000.0, 0, 0}, {0, 0, 1000.0, 0}, {0, 0, 0, 1000.0}}},
        {"initial_theta", {kLqrGain[0], kLqrGain[1], kLqrGain[2], kLqrGain[3]}}}}};
  return json.dump();
}

const char* Verdict(bool pass) { return pass ? "PASS" : "MISS"; }

// Largest relative difference of the returns of the rollout and the scalar loop over the same
// seeds: checks that the reference computes the same thing.
double ReturnDifference(const EpisodeModel& model, int episodes) {
  double largest = 0.0;
  for (int e = 0; e < episodes; ++e) {
    Rng rollout_rng(1000 + e), scalar_rng(1000 + e);
    const double rollout = RunEpisode(model, kLqrGain, rollout_rng).discounted_return;
    const double scalar = ScalarCartPoleEpisode(kLqrGain, scalar_rng).discounted_return;
    largest = std::max(largest, std::abs(rollout - scalar) / std::max(1.0, std::abs(scalar)));
  }
  return largest;
}

// (l) issue 13: the tempered SMC sampler against plain PMMH from theta = 0 at kappa = 1.
void PrintSmcBench(bool quick) {
  std::printf("\n(l) to a balancing policy at the thesis' kappa = 1, N = 1: tempered SMC from the\n"
              "    prior against plain PMMH from theta = 0 with the rollouts the SMC run spent\n");
  for (const char* reward : {"quadratic", "interval"}) {
    if (quick && std::string(reward) == "interval") break;
    const SmcBenchFigures smc = BenchSmc(reward, quick ? 1 : 3, quick ? 200 : 0);
    std::printf("  %s reward, seeds 1-%d, M = %d:\n%s", reward, smc.seeds, smc.population,
                smc.Lines().c_str());
    std::fflush(stdout);
  }
}

// bps bench mpi: collective on every rank; rank 0 prints.
int BenchMpiCommand(bool quick) {
  if (!MpiDistributed()) {
    throw UsageError("mpi", "needs two or more MPI ranks: run it as 'mpirun -np 2 "
                            "--oversubscribe bps bench mpi' (add --allow-run-as-root as root)");
  }
  const MpiBenchFigures figures =
      quick ? BenchMpi(100, 2, 4, 1) : BenchMpi(400, 5, 4, 3);
  if (MpiRank() == 0) {
    std::fputs(figures.Lines("(k)").c_str(), stdout);
    std::fflush(stdout);
  }
  return kExitSuccess;
}

}  // namespace

int BenchCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments, {{"--quick", false}}, 1);
  if (args.help()) {
    if (MpiRank() == 0) std::fputs(kBenchUsage, stdout);
    return kExitSuccess;
  }
  if (!args.positional().empty()) {
    if (args.positional().front() == "smc") {
      if (MpiDistributed() && MpiRank() != 0) return kExitSuccess;
      PrintSmcBench(args.Has("--quick"));
      return kExitSuccess;
    }
    if (args.positional().front() != "mpi") {
      throw UsageError(args.positional().front(), "unknown figure (bps bench [--quick], bps "
                                                  "bench smc [--quick], or mpirun -np 2 bps "
                                                  "bench mpi [--quick])");
    }
    return BenchMpiCommand(args.Has("--quick"));
  }
  // The single-process figures: on rank 0 alone under mpirun.
  if (MpiDistributed()) {
    if (MpiRank() != 0) return kExitSuccess;
    std::fprintf(stderr, "bps bench: note: under mpirun only 'bps bench mpi' uses the ranks; "
                         "these figures run on rank 0 alone\n");
  }
  BenchSettings settings;
  if (args.Has("--quick")) settings = {1, 0.05, 100, 1};

  const BenchModel bench_model;
  const EpisodeModel model = bench_model.episode();
  std::printf("bps bench: thesis cart-pole, n = %d, dt = %g s, RK4; linear policy sigma = %g;\n"
              "quadratic reward; theta = (%g, %g, %g, %g); one thread; best of %d runs of "
              "%.2g s%s\n",
              kScalarHorizon, kScalarDt, kScalarSigma, kLqrGain[0], kLqrGain[1], kLqrGain[2],
              kLqrGain[3], settings.repeats, settings.seconds,
              args.Has("--quick") ? " (--quick: noisy)" : "");
  std::fflush(stdout);

  // (a) and (b): interleave the contenders so that a frequency change hits all of them.
  Rng rollout_rng(1), scalar_rng(2), filter_rng(3), single_rng(4);
  double return_sum = 0.0;  // consumed below, so no loop can be optimised away
  auto rollout_batch = [&] {
    long long steps = 0;
    for (int e = 0; e < 10; ++e) {
      const EpisodeReturn result = RunEpisode(model, kLqrGain, rollout_rng);
      return_sum += result.discounted_return;
      steps += result.failed_at > 0 ? result.failed_at : kScalarHorizon;
    }
    return steps;
  };
  auto scalar_batch = [&] {
    long long steps = 0;
    for (int e = 0; e < 10; ++e) {
      const ScalarEpisodeResult result = ScalarCartPoleEpisode(kLqrGain, scalar_rng);
      return_sum += result.discounted_return;
      steps += result.steps;
    }
    return steps;
  };
  ParticleFilter filter(model, {100, Resampling::kMultinomial, 1.0});
  auto filter_batch = [&] {
    return_sum += filter.EstimateLogJ(kLqrGain, filter_rng);
    return static_cast<long long>(filter.options().particles) * kScalarHorizon;
  };
  ParticleFilter large_filter(model, {1000, Resampling::kMultinomial, 1.0});
  auto large_filter_batch = [&] {
    return_sum += large_filter.EstimateLogJ(kLqrGain, filter_rng);
    return static_cast<long long>(large_filter.options().particles) * kScalarHorizon;
  };
  ParticleFilter single(model, {1, Resampling::kMultinomial, 1.0});
  auto single_batch = [&] {
    long long steps = 0;
    for (int e = 0; e < 10; ++e) {
      return_sum += single.EstimateLogJ(kLqrGain, single_rng);
      steps += kScalarHorizon;
    }
    return steps;
  };
  const double warm_up = std::min(0.2, settings.seconds);
  Throughput(rollout_batch, warm_up);
  Throughput(scalar_batch, warm_up);
  Throughput(filter_batch, warm_up);
  Throughput(large_filter_batch, warm_up);
  Throughput(single_batch, warm_up);
  double rollout = 0.0, scalar = 0.0, particles = 0.0, large_particles = 0.0, single_rate = 0.0;
  for (int r = 0; r < settings.repeats; ++r) {
    rollout = std::max(rollout, Throughput(rollout_batch, settings.seconds));
    scalar = std::max(scalar, Throughput(scalar_batch, settings.seconds));
    particles = std::max(particles, Throughput(filter_batch, settings.seconds));
    large_particles = std::max(large_particles, Throughput(large_filter_batch, settings.seconds));
    single_rate = std::max(single_rate, Throughput(single_batch, settings.seconds));
  }
  const double rollout_ratio = rollout / scalar;
  std::printf("(a) rollout N = 1 (RunEpisode):        %8.3f M steps/s\n", rollout * 1e-6);
  std::printf("    scalar loop (hand-written):        %8.3f M steps/s\n", scalar * 1e-6);
  std::printf("    ratio rollout/scalar:              %8.3f    target >= 0.9   %s\n",
              rollout_ratio, Verdict(rollout_ratio >= 0.9));
  std::printf("    (particle filter N = 1:            %8.3f M steps/s, ratio %.3f; info only)\n",
              single_rate * 1e-6, single_rate / scalar);
  std::printf("    same seeds, |R_rollout - R_scalar| / |R| <= %.3g over 20 episodes\n",
              ReturnDifference(model, 20));
  // Per particle-step against the scalar loop's per step: how many times faster one particle
  // moves through a step in the filter than the one state of the hand-written rollout.
  const double filter_ns = 1e9 / particles, large_filter_ns = 1e9 / large_particles;
  const double scalar_ns = 1e9 / scalar;
  const double filter_speedup = particles / scalar, large_filter_speedup = large_particles / scalar;
  constexpr double kPythonSmcNs100 = 1165.0, kPythonSmcNs1000 = 215.0;  // issue 12, measured
  std::printf("(b) particle filter N = 100:           %8.1f ns/particle-step (%.3f M "
              "particle-steps/s)  target <= 40 ns  %s\n",
              filter_ns, particles * 1e-6, Verdict(filter_ns <= 40.0));
  std::printf("    particle filter N = 1000:          %8.1f ns/particle-step (%.3f M "
              "particle-steps/s)  target <= 40 ns  %s\n",
              large_filter_ns, large_particles * 1e-6, Verdict(large_filter_ns <= 40.0));
  std::printf("    scalar loop:                       %8.1f ns/step\n", scalar_ns);
  std::printf("    ratio filter/scalar:               %8.2fx (N = 100), %.2fx (N = 1000)    "
              "target >= 2.5x  %s\n",
              filter_speedup, large_filter_speedup,
              Verdict(filter_speedup >= 2.5 && large_filter_speedup >= 2.5));
  std::printf("    reference, a widely used Python SMC library on this model (issue 12): %.0f ns "
              "at N = 100, %.0f ns at N = 1000 (%.0fx and %.0fx this filter's time)\n",
              kPythonSmcNs100, kPythonSmcNs1000, kPythonSmcNs100 / filter_ns,
              kPythonSmcNs1000 / large_filter_ns);
  std::fflush(stdout);

  // (c) the PMMH run through the same path as `bps run`.
  const Experiment experiment = ParseExperiment(ThesisPmmhJson(settings.pmmh_iterations));
  const ExperimentModel pmmh_model(experiment);
  double best_seconds = 0.0;
  double acceptance = 0.0;
  for (int r = 0; r < settings.pmmh_repeats; ++r) {
    std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(pmmh_model);
    const Clock::time_point start = Clock::now();
    sampler->Initialize();
    while (!sampler->done()) sampler->Step();
    const double seconds = SecondsSince(start);
    if (r == 0 || seconds < best_seconds) best_seconds = seconds;
    acceptance = static_cast<double>(sampler->accepted_count()) / sampler->iterations_done();
  }
  const double extrapolated = best_seconds * kThesisIterations / settings.pmmh_iterations;
  std::printf("(c) PMMH thesis 5.2, %d iterations, N = 1: %.3f s measured (acceptance %.1f%%)\n",
              settings.pmmh_iterations, best_seconds, 100.0 * acceptance);
  std::printf("    extrapolated to %d iterations:   %8.2f s     target < 10 s   %s\n",
              kThesisIterations, extrapolated, Verdict(extrapolated < 10.0));
  std::fflush(stdout);

  // (d) the policy-gradient batch against as many plain rollouts, interleaved.
  Rng gradient_rng(5), plain_rng(6);
  // The batch's storage is reused from one batch to the next, as PolicyGradient::Step does:
  // that is the learning loop's real cost (a fresh 4 MB batch pays first-touch page faults).
  std::vector<GradientEpisode> batch;
  auto gradient_batch = [&] {
    CollectEpisodes(model, kLqrGain, kGradientBatch, gradient_rng, batch);
    for (const GradientEpisode& episode : batch) return_sum += episode.discounted_return;
    return static_cast<long long>(batch.size());
  };
  auto plain_batch = [&] {
    for (int e = 0; e < kGradientBatch; ++e) {
      return_sum += RunEpisode(model, kLqrGain, plain_rng).discounted_return;
    }
    return static_cast<long long>(kGradientBatch);
  };
  Throughput(gradient_batch, warm_up);
  Throughput(plain_batch, warm_up);
  double gradient_rate = 0.0, plain_rate = 0.0;
  for (int r = 0; r < settings.repeats; ++r) {
    gradient_rate = std::max(gradient_rate, Throughput(gradient_batch, settings.seconds));
    plain_rate = std::max(plain_rate, Throughput(plain_batch, settings.seconds));
  }
  const double gradient_ratio = gradient_rate / plain_rate;
  char batch_label[64], plain_label[64];
  std::snprintf(batch_label, sizeof batch_label, "(d) gradient batch, %d episodes:",
                kGradientBatch);
  std::snprintf(plain_label, sizeof plain_label, "    plain, %d x RunEpisode:", kGradientBatch);
  std::printf("%-39s%8.1f rollouts/s (CollectEpisodes)\n", batch_label, gradient_rate);
  std::printf("%-39s%8.1f rollouts/s\n", plain_label, plain_rate);
  std::printf("    ratio gradient/plain:              %8.3f    target >= 0.85  %s\n",
              gradient_ratio, Verdict(gradient_ratio >= 0.85));
  std::fflush(stdout);

  // (e) the pantograph.
  const PantographBenchFigures pantograph = BenchPantograph(settings.repeats, settings.seconds);
  std::printf("(e) pantograph plant steps/s (dt = 0.001, computed torque): %8.3f M steps/s\n",
              pantograph.steps_per_second * 1e-6);
  std::printf("    one 5 s episode wall time:         %8.3f ms    target < 2 ms   %s\n",
              pantograph.episode_seconds * 1e3, Verdict(pantograph.episode_seconds < 2e-3));
  std::fflush(stdout);

  // (f) the ballbot.
  const BallbotBenchFigures ballbot = BenchBallbot(
      settings.repeats, settings.seconds, settings.pmmh_iterations, settings.pmmh_repeats);
  std::printf("(f) ballbot plant steps/s (dt = 0.01, RK4): %8.3f M steps/s (Step), %8.3f M "
              "particle-steps/s (StepBatch, 100 particles)\n",
              ballbot.scalar_steps_per_second * 1e-6, ballbot.batch_steps_per_second * 1e-6);
  std::printf("    one 5 s episode wall time:         %8.3f ms\n", ballbot.episode_seconds * 1e3);
  std::printf("    preset ballbot-5p4-adaptive, %d iterations: %.3f s measured (acceptance "
              "%.1f%%)\n",
              ballbot.preset_iterations, ballbot.preset_seconds, 100.0 * ballbot.preset_acceptance);
  std::printf("    extrapolated to %d iterations:   %8.2f s     target < 120 s  %s\n",
              ballbot.full_iterations, ballbot.extrapolated_seconds,
              Verdict(ballbot.extrapolated_seconds < 120.0));
  std::fflush(stdout);

  // (g) the chain summary's diagnostics.
  PrintDiagnosticsBench(BenchDiagnostics(args.Has("--quick") ? 1 : 3, settings.seconds), "(g)");
  std::fflush(stdout);

  // (h) several chains in parallel.
  const ChainsBenchFigures chains =
      BenchChains(4, args.Has("--quick") ? 200 : 2000, args.Has("--quick") ? 1 : 3);
  std::printf("(h) %s    target >= 1.8x  %s\n", chains.Line().c_str(),
              Verdict(chains.Speedup() >= 1.8));
  std::fflush(stdout);

  // (i) correlated pseudo-marginal MH against ordinary PMMH on the same budget.
  const bool quick = args.Has("--quick");
  const CorrelatedBenchFigures correlated =
      BenchCorrelated("cartpole-quadratic-default", quick ? 15000 : 50000, quick ? 1 : 2, true,
                      0.99);
  std::printf("(i) ESS/s, %s, N = 1, one chain, adaptive proposal (Alg. 8 from the preset's "
              "Sigma_q), %d iterations x %d seeds each:\n%s",
              correlated.preset.c_str(), correlated.iterations, correlated.seeds,
              correlated.Lines().c_str());
  std::printf("    ratio CPM/ordinary:            %8.2fx    target >= 3x    %s\n",
              correlated.Ratio(), Verdict(correlated.Ratio() >= 3.0));
  // Where the estimator's noise dominates: kappa = 0.2, four times the default's (Var(log
  // J_hat) grows as kappa^2), from the balancing gain the other figures use.
  const CorrelatedBenchFigures sharper =
      BenchCorrelated("cartpole-quadratic-default", quick ? 10000 : 30000, 1, true, 0.99, 0.2,
                      {73.8, 15.8, 10.9, 12.7});
  std::printf("    at kappa = 0.2 from theta = (73.8, 15.8, 10.9, 12.7), %d iterations, "
              "one seed:\n%s    ratio CPM/ordinary:            %8.2fx    (info)\n",
              sharper.iterations, sharper.Lines().c_str(), sharper.Ratio());
  std::fflush(stdout);

  // (j) the whole thesis run against the scalar loop, and the summary on its own.
  PrintWholeRunBench(BenchWholeRun(quick ? 2000 : 0, quick ? 1 : 2), "(j)", quick);

  PrintSmcBench(quick);
  // Uses the sink, and says so if any episode diverged (it should not at the LQR gain).
  if (!std::isfinite(return_sum)) std::printf("note: a non-finite return or estimate was seen\n");
  return kExitSuccess;
}

}  // namespace bps::cli
