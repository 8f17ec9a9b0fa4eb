#pragma once
/// `bps bench` figures for the ballbot (issue 11, Performance): plant steps per second, one
/// state at a time (Step) and 100 at a time (StepBatch, as the particle filter steps them); the
/// wall time of one 5 s episode (500 steps through RunEpisode: policy, reward and plant); and
/// the wall time of the thesis' 5.4 preset (50,000 adaptive-MCMC iterations, N = 1)
/// extrapolated from 2,000 iterations (target under 2 minutes on one core).

namespace bps::cli {

struct BallbotBenchFigures {
  double scalar_steps_per_second = 0.0;  ///< Ballbot::Step in a closed loop at the LQR gain
  double batch_steps_per_second = 0.0;   ///< particle-steps/s of StepBatch with 100 particles
  double episode_seconds = 0.0;          ///< one 500-step RunEpisode, best of the timed runs
  int preset_iterations = 0;             ///< iterations timed of ballbot-5p4-adaptive
  double preset_seconds = 0.0;           ///< their wall time, best of the timed runs
  double preset_acceptance = 0.0;        ///< their acceptance
  double extrapolated_seconds = 0.0;     ///< preset_seconds scaled to the preset's iterations
  int full_iterations = 0;               ///< the preset's own iteration count (50,000)
};

/// Best of `repeats` timed runs of about `seconds` each after a warm-up; the preset timed over
/// `preset_iterations` (best of `preset_repeats`), started at the LQR gain of the plant's
/// linearisation so that every episode runs its full 500 steps (from theta = 0 the early
/// episodes fall within a second and cost less: the figure is an upper bound).
BallbotBenchFigures BenchBallbot(int repeats, double seconds, int preset_iterations,
                                 int preset_repeats);

}  // namespace bps::cli
