#include "bench_ballbot.h"
#include "bench_timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "control/lqr.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "plants/ballbot/ballbot.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"

namespace bps::cli {

namespace {

constexpr int kEpisodeSteps = 500;  // 5 s at dt = 0.01 (thesis 5.4)
constexpr int kBatchParticles = 100;
constexpr char kPreset[] = "ballbot-5p4-adaptive";

// Thesis 5.4's Q and C.
Eigen::MatrixXd ThesisQ() {
  Eigen::VectorXd q(Ballbot::kStateDim);
  q << 1000.0, 50.0, 100.0, 50.0, 20.0, 10.0, 20.0, 10.0, 20.0, 10.0;
  return q.asDiagonal();
}

// theta = -K row-major, K the discrete LQR gain of the linearisation with the thesis' weights:
// a stabilising gain, so no episode ends early.
std::vector<double> LqrTheta(const Ballbot& plant) {
  const LinearisedStep linear = LineariseStep(plant, Eigen::VectorXd::Zero(Ballbot::kStateDim),
                                              Eigen::VectorXd::Zero(Ballbot::kActionDim));
  const Eigen::MatrixXd K = DiscreteLqrGain(linear.A, linear.B, ThesisQ(),
                                            0.001 * Eigen::MatrixXd::Identity(3, 3));
  if (K.size() == 0) throw std::runtime_error("the ballbot's LQR did not converge");
  std::vector<double> theta;
  for (int i = 0; i < K.rows(); ++i) {
    for (int j = 0; j < K.cols(); ++j) theta.push_back(-K(i, j));
  }
  return theta;
}

}  // namespace

BallbotBenchFigures BenchBallbot(int repeats, double seconds, int preset_iterations,
                                 int preset_repeats) {
  const Ballbot plant;
  const std::vector<double> theta = LqrTheta(plant);
  const LinearGaussianPolicy policy(Ballbot::kStateDim, Ballbot::kActionDim, 0.2,
                                    plant.state_names());
  const QuadraticReward reward(ThesisQ(), 0.001 * Eigen::MatrixXd::Identity(3, 3));
  EpisodeModel model;
  model.plant = &plant;
  model.policy = &policy;
  model.reward = &reward;
  model.horizon = kEpisodeSteps;
  model.gamma = 0.99;

  Rng rng(7);
  double sink = 0.0;  // consumed below so that no loop is optimised away
  const auto scalar_run = [&] {
    std::vector<double> s(Ballbot::kStateDim), next(Ballbot::kStateDim);
    plant.SampleInitialState(s.data(), rng);
    double a[Ballbot::kActionDim];
    for (int t = 0; t < kEpisodeSteps; ++t) {
      policy.Mean(theta.data(), s.data(), a);
      plant.Step(s.data(), a, next.data(), rng);
      std::swap(s, next);
    }
    sink += s[0];
  };
  // The particle filter's layout: component k of particle i at [k * count + i].
  std::vector<double> batch(Ballbot::kStateDim * kBatchParticles);
  std::vector<double> batch_next(batch.size());
  std::vector<double> batch_actions(Ballbot::kActionDim * kBatchParticles);
  const auto batch_run = [&] {
    std::vector<double> one(Ballbot::kStateDim);
    for (int i = 0; i < kBatchParticles; ++i) {
      plant.SampleInitialState(one.data(), rng);
      for (int k = 0; k < Ballbot::kStateDim; ++k) batch[k * kBatchParticles + i] = one[k];
    }
    for (int t = 0; t < kEpisodeSteps; ++t) {
      policy.MeanBatch(theta.data(), batch.data(), kBatchParticles, batch_actions.data());
      plant.StepBatch(batch.data(), batch_actions.data(), kBatchParticles, batch_next.data(), rng);
      std::swap(batch, batch_next);
    }
    sink += batch[0];
  };
  const auto episode_run = [&] { sink += RunEpisode(model, theta.data(), rng).discounted_return; };
  const auto best_per_call = [&](auto&& call) {
    return BestSecondsPerCall(call, repeats, seconds);
  };
  scalar_run();
  batch_run();
  episode_run();
  BallbotBenchFigures figures;
  figures.scalar_steps_per_second = kEpisodeSteps / best_per_call(scalar_run);
  figures.batch_steps_per_second =
      static_cast<double>(kEpisodeSteps) * kBatchParticles / best_per_call(batch_run);
  figures.episode_seconds = best_per_call(episode_run);

  // The preset through the same runner as `bps run`.
  const std::optional<std::string> json = PresetJson(kPreset);
  if (!json) throw std::runtime_error(std::string("no preset ") + kPreset);
  Experiment experiment = ParseExperiment(*json);
  figures.full_iterations = experiment.algorithm.iterations();
  experiment.algorithm.set_iterations(preset_iterations);
  experiment.algorithm.As<PmmhSpec>().mh.initial_theta =
      Eigen::Map<const Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size()));
  const ExperimentModel preset_model(experiment);
  figures.preset_iterations = preset_iterations;
  for (int r = 0; r < preset_repeats; ++r) {
    std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(preset_model);
    const BenchClock::time_point start = BenchClock::now();
    runner->Initialize();
    while (!runner->done()) runner->Step();
    const double elapsed = SecondsSince(start);
    if (r == 0 || elapsed < figures.preset_seconds) figures.preset_seconds = elapsed;
    figures.preset_acceptance = runner->acceptance();
  }
  figures.extrapolated_seconds =
      figures.preset_seconds * figures.full_iterations / figures.preset_iterations;
  if (!std::isfinite(sink)) std::printf("note: a non-finite ballbot state was seen\n");
  return figures;
}

}  // namespace bps::cli
