// bps simulate: one episode's time response at a given theta, its IAE per signal (SPEC.md 5)
// and its return; optionally more episodes to count failures and balanced runs.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "atomic_output_file.h"
#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "experiment/experiment.h"
#include "experiment_source.h"
#include "metrics/regulation.h"
#include "metrics/test_run.h"
#include "rollout/plant.h"
#include "time_response_csv.h"
#include "tracking_metrics.h"

namespace bps::cli {

const char kSimulateUsage[] =
    "Usage: bps simulate EXPERIMENT.json|--preset NAME --theta v1,v2,... [--noise-free]\n"
    "                    [--initial-state s1,s2,...] [--seed S] [--episodes M] --out FILE.csv\n"
    "\n"
    "Runs one episode of the experiment's plant under the policy with parameters theta and\n"
    "writes its time response: columns t (s, = (step - 1) dt), each state by name (phi,\n"
    "phi_dot, p, p_dot for the cart-pole; SI units: rad, rad/s, m, m/s), each action (a, N),\n"
    "and the reward r; for the pantograph also the joint torques tau1, tau2 (N m, after\n"
    "saturation) and the end effector and reference positions x, y, x_ref, y_ref (m), and it\n"
    "prints the tracking RMSE (mm) and IAE (mm s) in x and y (thesis table 5.5).\n"
    "An episode ended by a failure stops at the failed step. Prints the IAE\n"
    "of every signal, sum |x_t| dt, and the same sum without dt (the thesis' table 5.3 seems to\n"
    "use that), for the cart-pole also phi + p + a; the failure step and the discounted return.\n"
    "\n"
    "Options:\n"
    "  --preset NAME    use a preset instead of a file (see 'bps presets')\n"
    "  --theta V,...    the policy parameters, comma-separated (required)\n"
    "  --noise-free     act with the policy mean, no exploration noise (the thesis' test runs)\n"
    "  --initial-state S,...\n"
    "                   start the first episode from this state (SI units, in the plant's\n"
    "                   state order) instead of a draw from eta; 'bps compare' tests the\n"
    "                   cart-pole from 0.17453292519943295,0,0,0 (phi = 10 deg)\n"
    "  --seed S         seed of the initial state and the noise (default the experiment's)\n"
    "  --episodes M     also run M - 1 more episodes from random initial states and report\n"
    "                   how many failed and (cart-pole) stayed balanced; FILE.csv holds the\n"
    "                   first (M >= 1, default 1)\n"
    "  --out FILE.csv   output file (required; its directory must exist)\n"
    "  -h, --help       this text\n";

namespace {

// An episode stays in the task's region (the cart-pole's interval region, SPEC.md 5) when it
// runs the whole horizon without a failure inside the plant's region bounds.
bool StaysInRegion(const PlantTask& task, const Trajectory& trajectory, int horizon) {
  return trajectory.failed_at == 0 && trajectory.steps() == horizon &&
         KeepsBounds(task.region_bounds, trajectory.states.data(),
                     static_cast<int>(trajectory.states.size()) / trajectory.state_dim,
                     trajectory.state_dim);
}

void PrintIae(const std::vector<SignalIae>& signals) {
  std::printf("  %-12s %18s %18s\n", "signal", "IAE = sum|x| dt", "sum|x| (no dt)");
  for (const SignalIae& signal : signals) {
    std::printf("  %-12s %18.6g %18.6g\n", signal.name.c_str(), signal.iae, signal.step_sum);
  }
}

// Settling time and overshoot of the task's reported states that start away from 0 (a
// regulation test run: the ballbot's tilts, the cart-pole's angle).
void PrintRegulation(const Trajectory& trajectory, const PlantTask& task,
                     const std::vector<std::string>& state_names) {
  const int steps = trajectory.steps();
  bool header = false;
  for (const std::string& name : task.reported_signals) {
    const auto found = std::find(state_names.begin(), state_names.end(), name);
    if (found == state_names.end() || steps == 0) continue;
    const int index = static_cast<int>(found - state_names.begin());
    std::vector<double> signal(steps);
    for (int k = 0; k < steps; ++k) signal[k] = trajectory.states[k * trajectory.state_dim + index];
    const RegulationFigures figures = Regulation(signal, trajectory.dt);
    if (figures.start == 0.0) continue;
    if (!header) {
      std::printf("  regulation to 0 (settling: within 2%% of the start to the end):\n");
      header = true;
    }
    if (figures.settled) {
      std::printf("  %-12s settles after %.3g s, overshoot %.3g%%\n", name.c_str(),
                  figures.settling_time, 100.0 * figures.overshoot);
    } else {
      std::printf("  %-12s does not settle within the run, overshoot %.3g%%\n", name.c_str(),
                  100.0 * figures.overshoot);
    }
  }
}

}  // namespace

int SimulateCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments,
                             {{"--preset", true},
                              {"--theta", true},
                              {"--noise-free", false},
                              {"--initial-state", true},
                              {"--seed", true},
                              {"--episodes", true},
                              {"--out", true}},
                             1);
  if (args.help()) {
    std::fputs(kSimulateUsage, stdout);
    return kExitSuccess;
  }
  const std::string out = OutputFileOption(args);
  const Experiment experiment = LoadExperimentSource(args);
  const std::uint64_t seed = args.Seed("--seed").value_or(experiment.seed);
  const int episodes = args.PositiveInt("--episodes").value_or(1);
  const ExperimentModel model(experiment);
  const Eigen::VectorXd theta = ThetaOption(args, model.policy().parameter_dim());
  const std::vector<std::string> state_names = model.plant().state_names();
  const std::vector<std::string> action_names = model.plant().action_names();
  const PlantTask task = model.plant().task();
  const bool counts_region = !task.region_bounds.empty();

  SimulateOptions options;
  options.noise_free = args.Has("--noise-free");
  Eigen::VectorXd initial_state;
  if (const std::optional<std::string> text = args.Value("--initial-state")) {
    try {
      initial_state = ParseTheta(*text, model.plant().state_dim());
    } catch (const ExperimentError& error) {
      // ParseTheta names "--theta"; the message after it is about the list itself.
      const std::string message = error.what();
      const std::size_t colon = message.find(": ");
      throw UsageError("--initial-state",
                       colon == std::string::npos ? message : message.substr(colon + 2));
    }
    options.initial_state = initial_state.data();
  }
  Rng rng(seed);
  const EpisodeModel episode = model.episode();
  const Trajectory trajectory = SimulateEpisode(episode, theta.data(), rng, options);

  AtomicOutputFile file(out);
  WriteTimeResponseCsv(file.file(), trajectory, model.plant());
  file.Commit();

  const double dt = trajectory.dt;
  std::printf("episode: %d of %d steps (%.4g s at dt = %g s), %s, seed %llu\n",
              trajectory.steps(), experiment.horizon, experiment.horizon * dt, dt,
              options.noise_free ? "noise-free" : "with exploration noise",
              static_cast<unsigned long long>(seed));
  if (trajectory.failed_at > 0) {
    std::printf("failed_at: step %d (t = %.4g s)\n", trajectory.failed_at,
                (trajectory.failed_at - 1) * dt);
  } else {
    std::printf("failed_at: 0 (no failure)\n");
  }
  std::printf("discounted return: %.10g (gamma = %g); log J_hat (N = 1) = kappa R = %.10g\n",
              trajectory.discounted_return, experiment.gamma,
              experiment.kappa * trajectory.discounted_return);
  std::vector<SignalIae> signals = ComputeIae(trajectory, state_names, action_names);
  if (!task.combined_signals.empty()) {
    signals.push_back(CombinedIae(signals, task.combined_signals));
  }
  PrintIae(signals);
  PrintRegulation(trajectory, task, state_names);
  if (task.tracking) PrintTracking(stdout, ComputeTracking(trajectory, *task.tracking));

  if (episodes > 1) {
    int failed = trajectory.failed_at > 0 ? 1 : 0;
    int balanced = counts_region && StaysInRegion(task, trajectory, experiment.horizon) ? 1 : 0;
    double return_sum = trajectory.discounted_return;
    SimulateOptions random_start = options;
    random_start.initial_state = nullptr;  // the others start from eta
    for (int e = 1; e < episodes; ++e) {
      const Trajectory next = SimulateEpisode(episode, theta.data(), rng, random_start);
      failed += next.failed_at > 0 ? 1 : 0;
      balanced += counts_region && StaysInRegion(task, next, experiment.horizon) ? 1 : 0;
      return_sum += next.discounted_return;
    }
    std::printf("over %d episodes: %d failed, mean discounted return %.6g\n", episodes, failed,
                return_sum / episodes);
    if (counts_region) {
      std::printf("balanced: %d of %d (no failure, %s for all %d steps)\n", balanced, episodes,
                  task.region_text.c_str(), experiment.horizon);
    }
  }
  std::printf("wrote %s\n", out.c_str());
  return kExitSuccess;
}

}  // namespace bps::cli
