#include "mpi_session.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <thread>

#ifdef BPS_HAVE_MPI
#include <mpi.h>
#endif

#include "cli_error.h"
#include "experiment/experiment.h"

namespace bps::cli {

CommandOutcome CatchOutcome(const std::function<int()>& body) {
  try {
    return {body(), ""};
  } catch (const AgreedError& error) {
    return {error.status(), error.what()};
  } catch (const UsageError& error) {
    return {kExitUsage, error.what()};
  } catch (const ExperimentError& error) {
    // ParseTheta and friends name command-line options ("--theta"): those are usage errors;
    // everything else is a bad experiment file.
    const bool is_option = error.field().rfind("--", 0) == 0;
    return {is_option ? kExitUsage : kExitRuntimeError, error.what()};
  } catch (const std::exception& error) {
    return {kExitRuntimeError, error.what()};
  } catch (...) {
    return {kExitRuntimeError, "unexpected internal error"};
  }
}

#ifdef BPS_HAVE_MPI

namespace {

// OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMI/PMIx launchers (srun, hydra) set the others.
bool LaunchedByMpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

bool MpiRunning() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

}  // namespace

// A rank that is done early must not spin a core that the working ranks need (OpenMPI's
// blocking collectives poll). 2 ms is far below any stage's time.
void MpiSleepingBarrier() {
  if (MpiSize() == 1) return;
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  int arrived = 0;
  MPI_Test(&request, &arrived, MPI_STATUS_IGNORE);
  while (!arrived) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    MPI_Test(&request, &arrived, MPI_STATUS_IGNORE);
  }
}

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!LaunchedByMpirun()) return;
  MPI_Init(argc, argv);  // failures abort the job (MPI_ERRORS_ARE_FATAL)
  initialised_ = true;
}

MpiSession::~MpiSession() {
  if (initialised_) MPI_Finalize();
}

int MpiRank() {
  if (!MpiRunning()) return 0;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int MpiSize() {
  if (!MpiRunning()) return 1;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

CommandOutcome MpiAgree(CommandOutcome local) {
  const int size = MpiSize();
  if (size == 1) return local;
  const int rank = MpiRank();
  MpiSleepingBarrier();
  const int mine = local.status != 0 ? rank : size;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size) return local;
  int header[2] = {local.status, static_cast<int>(local.message.size())};
  MPI_Bcast(header, 2, MPI_INT, first, MPI_COMM_WORLD);
  std::string message = rank == first ? local.message : std::string(header[1], '\0');
  MPI_Bcast(message.data(), header[1], MPI_CHAR, first, MPI_COMM_WORLD);
  if (first > 0) message = "rank " + std::to_string(first) + ": " + message;
  return {header[0], message};
}

#else  // one process

namespace {

// An environment variable as a whole number; -1 when absent or malformed.
int EnvironmentNumber(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr) return -1;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return *text != '\0' && *end == '\0' && value >= 0 && value < 1 << 30 ? static_cast<int>(value)
                                                                       : -1;
}

}  // namespace

// Started by mpirun with several ranks, this build would run R independent copies, all
// printing and writing the same files: every copy refuses instead (rank 0 says why).
MpiSession::MpiSession(int*, char***) {
  const int ranks = EnvironmentNumber("OMPI_COMM_WORLD_SIZE");
  if (ranks <= 1) return;
  if (EnvironmentNumber("OMPI_COMM_WORLD_RANK") == 0) {
    std::fprintf(stderr, "bps: error: started by mpirun with %d ranks, but this bps was built "
                         "without MPI (configure with libopenmpi-dev installed and "
                         "BPS_WITH_MPI=ON); run it without mpirun\n", ranks);
  }
  std::exit(kExitUsage);
}
MpiSession::~MpiSession() = default;
int MpiRank() { return 0; }
int MpiSize() { return 1; }
void MpiSleepingBarrier() {}
CommandOutcome MpiAgree(CommandOutcome local) { return local; }

#endif

void MpiAgreeOrThrow(const std::function<void()>& step) {
  const CommandOutcome local = CatchOutcome([&] {
    step();
    return kExitSuccess;
  });
  const CommandOutcome agreed = MpiAgree(local);
  if (agreed.status != kExitSuccess) throw AgreedError(agreed.status, agreed.message);
}

}  // namespace bps::cli
