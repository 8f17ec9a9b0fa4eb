#include "mpi_particle_mover.h"

#include <chrono>
#include <climits>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

namespace bps::cli {

namespace {

constexpr int kCounts = 5;  // moves, accepted, estimates, aborted, nan

}  // namespace

ParticleBlock ParticleBlockOf(int particles, int ranks, int rank) {
  const int base = particles / ranks, extra = particles % ranks;
  ParticleBlock block;
  block.first = rank * base + (rank < extra ? rank : extra);
  block.end = block.first + base + (rank < extra ? 1 : 0);
  return block;
}

int ParticleDoubles(int dimension, int noise_dimension) {
  return dimension + 1 + noise_dimension + kCounts;
}

void PackMovedParticle(const SmcMovedParticle& moved, int dimension, int noise_dimension,
                       double* out) {
  if (moved.theta.size() != dimension || moved.noise.size() != noise_dimension) {
    throw std::invalid_argument(
        "MPI mover: a moved particle has theta of size " + std::to_string(moved.theta.size()) +
        " and noise of size " + std::to_string(moved.noise.size()) + ", expected " +
        std::to_string(dimension) + " and " + std::to_string(noise_dimension));
  }
  for (int j = 0; j < dimension; ++j) *out++ = moved.theta[j];
  *out++ = moved.log_j_hat;
  for (int j = 0; j < noise_dimension; ++j) *out++ = moved.noise[j];
  *out++ = moved.moves;
  *out++ = moved.accepted;
  *out++ = moved.estimates;
  *out++ = moved.aborted;
  *out++ = moved.nan;
}

SmcMovedParticle UnpackMovedParticle(const double* in, int dimension, int noise_dimension) {
  SmcMovedParticle moved;
  moved.theta.resize(dimension);
  for (int j = 0; j < dimension; ++j) moved.theta[j] = *in++;
  moved.log_j_hat = *in++;
  moved.noise.resize(noise_dimension);
  for (int j = 0; j < noise_dimension; ++j) moved.noise[j] = *in++;
  moved.moves = static_cast<int>(*in++);
  moved.accepted = static_cast<int>(*in++);
  moved.estimates = static_cast<int>(*in++);
  moved.aborted = static_cast<int>(*in++);
  moved.nan = static_cast<int>(*in++);
  return moved;
}

#ifdef BPS_HAVE_MPI

ParticleMover MakeMpiParticleMover(MPI_Comm comm, double* busy_seconds) {
  return [comm, busy_seconds](const TemperedSmc& smc, const SmcStagePlan& plan) {
    int rank = 0, ranks = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &ranks);
    const int m = smc.options().particles;
    const int d = smc.options().dimension(), noise = smc.noise_dimension();
    const long long stride = ParticleDoubles(d, noise);
    // Every rank computes the same sizes, so this throws on all ranks alike or on none.
    if (ranks + stride * m > INT_MAX) {
      throw std::runtime_error("MPI mover: " + std::to_string(m) + " particles of " +
                               std::to_string(stride) + " doubles exceed one MPI_Allgatherv");
    }
    std::vector<int> counts(ranks), offsets(ranks);
    int total = 0;
    for (int r = 0; r < ranks; ++r) {
      counts[r] = 1 + static_cast<int>(stride) * ParticleBlockOf(m, ranks, r).size();
      offsets[r] = total;
      total += counts[r];
    }

    const ParticleBlock mine = ParticleBlockOf(m, ranks, rank);
    std::vector<double> send(counts[rank], 0.0);
    std::string error;
    const double busy_start = MPI_Wtime();
    try {
      for (int i = mine.first; i < mine.end; ++i) {
        PackMovedParticle(smc.MoveParticle(plan, i), d, noise,
                          send.data() + 1 + (i - mine.first) * stride);
      }
    } catch (const std::exception& caught) {
      error = caught.what();
      send[0] = 1.0;
    } catch (...) {
      error = "unexpected internal error";
      send[0] = 1.0;
    }
    if (busy_seconds != nullptr) *busy_seconds += MPI_Wtime() - busy_start;
    std::vector<double> all(total);
    // Non-blocking, and the wait sleeps: a rank whose block is done early must not spin the
    // core a slower rank needs (OpenMPI's blocking collectives poll; on a shared machine that
    // steals from the straggler). 100 us is far below a stage's time.
    MPI_Request request;
    MPI_Iallgatherv(send.data(), counts[rank], MPI_DOUBLE, all.data(), counts.data(),
                    offsets.data(), MPI_DOUBLE, comm, &request);
    int gathered = 0;
    MPI_Test(&request, &gathered, MPI_STATUS_IGNORE);
    while (!gathered) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      MPI_Test(&request, &gathered, MPI_STATUS_IGNORE);
    }

    for (int r = 0; r < ranks; ++r) {
      if (all[offsets[r]] == 0.0) continue;
      // Rank r failed: it tells the others why, and every rank throws the same error.
      int length = static_cast<int>(error.size());
      MPI_Bcast(&length, 1, MPI_INT, r, comm);
      std::string message = rank == r ? error : std::string(length, '\0');
      MPI_Bcast(message.data(), length, MPI_CHAR, r, comm);
      throw std::runtime_error("rank " + std::to_string(r) + ": " + message);
    }

    std::vector<SmcMovedParticle> moved;
    moved.reserve(m);
    for (int r = 0; r < ranks; ++r) {
      const double* block = all.data() + offsets[r] + 1;
      const int size = ParticleBlockOf(m, ranks, r).size();
      for (int k = 0; k < size; ++k) {
        moved.push_back(UnpackMovedParticle(block + k * stride, d, noise));
      }
    }
    return moved;
  };
}

#endif

}  // namespace bps::cli
