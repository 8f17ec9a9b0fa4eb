#pragma once
/// `bps bench` figures for the whole of `bps run --preset cartpole-quadratic-n1` (issue 12,
/// Performance): the run as `bps run` does it (RunExperiment: the runner's steps, then the
/// summary with its diagnostics, samples.csv, summary.json and experiment.json written to a
/// temporary directory, removed afterwards) against the hand-written scalar loop running as
/// many 1000-step episodes (target: within 1.15x); and the chain summary of 50,000 samples of
/// 4 parameters on its own.

#include <string>

namespace bps::cli {

struct WholeRunBenchFigures {
  std::string preset;          ///< cartpole-quadratic-n1
  int iterations = 0;          ///< 50,000 (the preset's), fewer with --quick
  long long episodes = 0;      ///< estimates the run makes: iterations + 1 (its initial state)
  double run_seconds = 0.0;    ///< RunExperiment from start to files written
  double loop_seconds = 0.0;   ///< of which the runner's steps
  double scalar_seconds = 0.0; ///< the scalar loop, `episodes` episodes at the preset's start
  double summary_seconds = 0.0;  ///< SummarizeDraws + DiagnoseParameter, 50,000 x 4 samples
  int summary_samples = 0;
  /// run / scalar; the figure the target is about
  double Ratio() const { return run_seconds / scalar_seconds; }
};

/// Runs the preset with `iterations` iterations (<= 0: the preset's own), best of `repeats`
/// for the run and for the scalar loop (alternating), and the summary best of `repeats`.
WholeRunBenchFigures BenchWholeRun(int iterations, int repeats);

/// Prints the figures as `bps bench` lines under `label` (e.g. "(j)").
void PrintWholeRunBench(const WholeRunBenchFigures& figures, const char* label, bool quick);

}  // namespace bps::cli
