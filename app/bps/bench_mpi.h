#pragma once
/// `bps bench mpi` (issue 13, Performance): the speed-up of a tempered SMC run's stages
/// spread over the MPI ranks against the same stages moved on one rank, for a cart-pole
/// smc_tempered run (cartpole-quadratic-default's model, N = 1). Run it as
/// `mpirun -np 2 --oversubscribe bps bench mpi`; target >= 1.8x with 2 ranks on a 2-core
/// machine. Both runs go through SmcRunner as `bps run` does: the one-rank run with the
/// default mover (MoveParticlesInTurn) on rank 0 while the other ranks sleep in a barrier, the
/// spread run with the MPI mover (mpi_particle_mover.h) on every rank; their records are
/// compared bit for bit.
///
/// The scaling law: a stage is M K N rollouts split over R ranks plus one allgather of M
/// (d + 1 + D + 5) doubles, so time per stage ~ M K N t_rollout / R + comm. The initial
/// population (M N rollouts, TemperedSmc::Initialize) is computed on every rank and not
/// spread; it is timed apart and left out of the speed-up.

#include <string>
#include <vector>

namespace bps::cli {

struct MpiBenchFigures {
  std::string preset;        ///< the model's preset (cartpole-quadratic-default)
  int ranks = 1;             ///< R
  int population = 0;        ///< M
  int particles = 1;         ///< N
  int moves = 0;             ///< K
  int stages = 0;            ///< stages after the initial one, as run
  int dimension = 0;         ///< d
  int noise_dimension = 0;   ///< D (0: no correlated moves)
  long long stage_rollouts = 0;          ///< rollouts in those stages (all ranks together)
  double initial_seconds = 0.0;          ///< best wall time of the initial population
  double one_rank_seconds = 0.0;         ///< best wall time of the stages on one rank
  double one_rank_busy_seconds = 0.0;    ///< of that run, the time in the moves
  double all_ranks_seconds = 0.0;        ///< best wall time of the stages on R ranks
  double allgather_seconds = 0.0;        ///< one stage's allgather alone (mean of many)
  /// Per rank, its time moving particles in the spread run with the best time: the balance of
  /// the contiguous blocks (rollouts that fail early are short, balancing ones long).
  std::vector<double> busy_seconds;
  bool identical = false;                ///< both runs' records equal bit for bit

  double Speedup() const { return one_rank_seconds / all_ranks_seconds; }
  /// The figure's lines (each ends with '\n'), `label` before the first.
  std::string Lines(const std::string& label) const;
};

/// Collective over MPI_COMM_WORLD (every rank calls it; the figures are rank 0's): best of
/// `repeats` runs each way, alternating, of `stages` stages (the file's "stages"; an adaptive
/// run reaching beta = 1 earlier ends there) of M = `population`, K = `moves`. Throws
/// std::runtime_error on one rank or without MPI.
MpiBenchFigures BenchMpi(int population, int moves, int stages, int repeats);

}  // namespace bps::cli
