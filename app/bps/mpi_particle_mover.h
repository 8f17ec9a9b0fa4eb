#pragma once
/// The tempered SMC's moves spread over MPI ranks (issue 13, point 4): a ParticleMover
/// (experiment/run/smc_runner.h) for SmcRunner::set_particle_mover. Rank r of R moves the
/// contiguous block ParticleBlockOf(M, R, r) of the M particles (TemperedSmc::MoveParticle:
/// a particle's moves depend only on the plan, the population and its index, each particle
/// drawing from its own stream), then every rank gathers all M results in index order with one
/// MPI_Iallgatherv of a flat double buffer (its wait sleeping between polls, so that an early
/// rank leaves the core to a slower one), so every rank's FinishStage gets the same input and
/// every rank's sampler stays identical to a single process's, bit for bit.
///
/// Per particle the buffer holds ParticleDoubles(d, D) = d + 1 + D + 5 doubles: theta, the
/// stored log J_hat (-inf kept), the normals u (D of a correlated run, else none) and the
/// counts moves, accepted, estimates, aborted, nan (integers, exact in a double). Each rank's
/// block starts with one more double, its status: if MoveParticle threw on a rank, every rank
/// learns it from the same gather, the lowest failing rank broadcasts its message, and every
/// rank throws std::runtime_error("rank r: <message>"), so no rank is left waiting.
///
/// Cost per stage: the ranks' M K N rollouts / R each, plus one allgather of M (d + 1 + D + 5)
/// doubles: time per stage ~ M K N t_rollout / R + comm.
///
/// Only with MPI (BPS_HAVE_MPI); the block arithmetic and the packing are plain C++.

#include <vector>

#include "experiment/run/smc_runner.h"
#include "samplers/tempered_smc.h"

#ifdef BPS_HAVE_MPI
#include <mpi.h>
#endif

namespace bps::cli {

/// The particles [first, end) one rank moves.
struct ParticleBlock {
  int first = 0;
  int end = 0;
  int size() const { return end - first; }
};

/// Rank `rank` of `ranks`'s block of `particles`: contiguous, sizes differing by at most one,
/// the larger ones first, covering 0 .. particles - 1 in rank order.
ParticleBlock ParticleBlockOf(int particles, int ranks, int rank);

/// Doubles per particle in the gathered buffer: d + 1 + D + 5.
int ParticleDoubles(int dimension, int noise_dimension);

/// Writes `moved` at `out` (ParticleDoubles(d, D) doubles). Throws std::invalid_argument when
/// its theta does not have d entries or its noise not D.
void PackMovedParticle(const SmcMovedParticle& moved, int dimension, int noise_dimension,
                       double* out);
/// The inverse of PackMovedParticle.
SmcMovedParticle UnpackMovedParticle(const double* in, int dimension, int noise_dimension);

#ifdef BPS_HAVE_MPI
/// The mover over the ranks of `comm` (collective: every rank of `comm` must call it for the
/// same stage of identical samplers, as SmcRunner does on every rank). `busy_seconds`, if
/// given, accumulates this rank's wall time in MoveParticle (the bench's load balance); it
/// must outlive the mover.
ParticleMover MakeMpiParticleMover(MPI_Comm comm = MPI_COMM_WORLD,
                                   double* busy_seconds = nullptr);
#endif

}  // namespace bps::cli
