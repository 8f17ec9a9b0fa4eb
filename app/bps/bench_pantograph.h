#pragma once
/// `bps bench` figures for the pantograph (issue 4, Performance): plant steps per second with
/// computed torque at dt = 0.001 s, and the wall time of one 5 s episode (5000 steps) through
/// the project's rollout (RunEpisode: policy, reward and plant), target under 2 ms on one core.

namespace bps::cli {

struct PantographBenchFigures {
  double steps_per_second = 0.0;  ///< PantographPlant::Step alone, computed torque
  double episode_seconds = 0.0;   ///< one 5000-step RunEpisode, best of the timed runs
};

/// Best of `repeats` timed runs of about `seconds` each, after a warm-up.
PantographBenchFigures BenchPantograph(int repeats, double seconds);

}  // namespace bps::cli
