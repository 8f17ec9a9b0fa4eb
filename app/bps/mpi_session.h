#pragma once
/// MPI for bps (issue 13, point 4): `mpirun -np R bps run FILE` spreads a tempered SMC run's
/// moves over R ranks (mpi_particle_mover.h). This file owns MPI's lifetime and the rule that
/// keeps R processes in step when something fails: every rank runs the same command, and at
/// the points where one rank could fail alone (the setup, which reads files and creates the
/// output directory on its own machine; the end of the command) all ranks agree on one outcome,
/// the lowest failing rank's, so that every rank exits with the same status, rank 0 prints the
/// message and no rank waits forever in a collective the others have left.
///
/// MPI is initialised only when the process was started by mpirun (OpenMPI's or a PMI/PMIx
/// launcher's environment variables are set), so a plain `bps ...` never touches MPI and
/// behaves exactly as a build without it. Built without MPI (BPS_HAVE_MPI undefined) every
/// function here is the single-process no-op: rank 0 of 1.

#include <functional>
#include <stdexcept>
#include <string>

namespace bps::cli {

/// How a command ended on one rank: its exit status and, for a failure, the message main.cpp
/// prints as "bps: error: <message>".
struct CommandOutcome {
  int status = 0;
  std::string message;
};

/// A failure all ranks agreed on (MpiAgreeOrThrow): every rank throws the same one.
class AgreedError : public std::runtime_error {
 public:
  AgreedError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// Runs `body` and turns what it throws into an outcome, as bps always has: UsageError 2, an
/// ExperimentError naming a command-line option ("--theta") 2, any other ExperimentError or
/// std::exception 1, AgreedError its own status, anything else 1 "unexpected internal error".
CommandOutcome CatchOutcome(const std::function<int()>& body);

/// MPI_Init on construction and MPI_Finalize on destruction when started by mpirun; nothing
/// otherwise. One per process, in main().
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool initialised_ = false;
};

/// This process's rank in MPI_COMM_WORLD; 0 without MPI.
int MpiRank();
/// The number of ranks; 1 without MPI (or a plain `bps` not started by mpirun).
int MpiSize();
/// More than one rank: a distributed run.
inline bool MpiDistributed() { return MpiSize() > 1; }

/// Collective over all ranks (every rank must call it at the same point): the outcome of the
/// lowest rank whose status is non-zero, its message prefixed "rank r: " when r > 0, or
/// `local` when every rank succeeded. Waits without spinning a core (a rank that finished
/// early sleeps while the others work). With one rank: `local`.
CommandOutcome MpiAgree(CommandOutcome local);

/// Collective: MPI_Barrier that sleeps between polls (2 ms) instead of spinning a core, for a
/// rank with nothing to do while the others work. No-op with one rank.
void MpiSleepingBarrier();

/// Collective: runs `step` here, then agrees (MpiAgree) on whether it failed on any rank; if it
/// did, throws that AgreedError on every rank. A step that can fail on one rank alone (reading
/// a file, creating a directory) goes through this before the ranks start talking.
void MpiAgreeOrThrow(const std::function<void()>& step);

}  // namespace bps::cli
