#include "bench_pantograph.h"
#include "bench_timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "plants/pantograph/pantograph.h"
#include "policies/task_space_pd_policy.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"

namespace bps::cli {

namespace {

// Stable gains (1/s^2, 1/s) that track the circle within a fraction of a mm: no early end.
constexpr double kGains[4] = {400.0, 400.0, 40.0, 40.0};
constexpr int kEpisodeSteps = 5000;  // 5 s at 1 kHz

}  // namespace

PantographBenchFigures BenchPantograph(int repeats, double seconds) {
  const PantographPlant plant;  // the default: computed torque, dt = 0.001 s
  TaskSpacePdParameters parameters;
  parameters.sigma = 0.03;
  const TaskSpacePdPolicy policy(parameters);
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(PantographPlant::kStateDim, PantographPlant::kStateDim);
  q.diagonal().head(4) << 1e6, 1e6, 1e3, 1e3;
  const QuadraticReward reward(q, 1e-5 * Eigen::MatrixXd::Identity(2, 2));
  EpisodeModel model;
  model.plant = &plant;
  model.policy = &policy;
  model.reward = &reward;
  model.horizon = kEpisodeSteps;
  model.gamma = 0.999;

  Rng rng(7);
  double sink = 0.0;  // consumed below so that no loop is optimised away
  // Plant steps alone: the closed loop's own states, the action held at the PD mean.
  const auto plant_run = [&] {
    std::vector<double> s(PantographPlant::kStateDim), next(PantographPlant::kStateDim);
    plant.SampleInitialState(s.data(), rng);
    double a[2];
    for (int t = 0; t < kEpisodeSteps; ++t) {
      policy.Mean(kGains, s.data(), a);
      plant.Step(s.data(), a, next.data(), rng);
      std::swap(s, next);
    }
    sink += s[0];
  };
  const auto episode_run = [&] { sink += RunEpisode(model, kGains, rng).discounted_return; };
  const auto best_per_call = [&](auto&& call) {
    return BestSecondsPerCall(call, repeats, seconds);
  };
  plant_run();
  episode_run();
  PantographBenchFigures figures;
  figures.steps_per_second = kEpisodeSteps / best_per_call(plant_run);
  figures.episode_seconds = best_per_call(episode_run);
  if (!std::isfinite(sink)) std::printf("note: a non-finite pantograph state was seen\n");
  return figures;
}

}  // namespace bps::cli
