#pragma once
/// `bps bench` figure for several chains (issue 12, Performance): the speed-up of K chains
/// stepped on 2 threads over the same K chains on 1 thread, on a preset's PMMH run (target
/// >= 1.8x for 4 chains on 2 cores). Both runs give the same records (PmmhRunner's chains own
/// their generators); only the wall time differs. Not yet called by bench_command.cpp: the
/// lead adds the line (BenchChains(4, 2000, 3) and its Speedup()).

#include <string>

namespace bps::cli {

struct ChainsBenchFigures {
  std::string preset;          ///< the preset timed (cartpole-quadratic-default)
  int chains = 0;              ///< K
  int iterations = 0;          ///< per chain
  int threads = 0;             ///< the parallel run's threads (2)
  double one_thread_seconds = 0.0;   ///< best wall time of K chains on 1 thread
  double many_threads_seconds = 0.0; ///< best wall time of K chains on `threads` threads

  double Speedup() const { return one_thread_seconds / many_threads_seconds; }
  /// "4 chains x 2000 iterations of cartpole-quadratic-default: 1 thread 9.1 s, 2 threads
  /// 4.8 s, speed-up 1.90x".
  std::string Line() const;
};

/// Best of `repeats` runs each way (the 1- and 2-thread runs alternate, so a burst of load on
/// the shared machine hits both alike) of `chains` chains of `iterations` iterations of the
/// preset `preset`, from Initialize() to done() (no files written).
ChainsBenchFigures BenchChains(int chains, int iterations, int repeats, int threads = 2,
                               const std::string& preset = "cartpole-quadratic-default");

}  // namespace bps::cli
