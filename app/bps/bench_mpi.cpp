#include "bench_mpi.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_timing.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/report_text.h"
#include "experiment/run/smc_runner.h"
#include "mpi_particle_mover.h"
#include "mpi_session.h"

#ifdef BPS_HAVE_MPI
#include <mpi.h>
#endif

namespace bps::cli {


std::string MpiBenchFigures::Lines(const std::string& label) const {
  const double t_rollout = one_rank_seconds / static_cast<double>(stage_rollouts);
  const long long doubles = static_cast<long long>(population) *
                            (dimension + 1 + noise_dimension + 5);
  const double per_stage_one = one_rank_seconds / stages;
  std::string text = internal::Format(
      "%s MPI: tempered SMC on %s's model, M = %d, N = %d, K = %d, %d stages (d = %d, D = %d), "
      "%lld rollouts in the stages:\n",
      label.c_str(), preset.c_str(), population, particles, moves, stages, dimension,
      noise_dimension, stage_rollouts);
  text += internal::Format("    1 rank:   %8.3f s for the stages (the initial population, %d "
                           "rollouts on every rank, %.3f s, left out)\n",
                           one_rank_seconds, population * particles, initial_seconds);
  text += internal::Format("    %d ranks:  %8.3f s    speed-up %.2fx    target >= 1.8x  %s\n",
                           ranks, all_ranks_seconds, Speedup(),
                           Speedup() >= 1.8 ? "PASS" : "MISS");
  std::string busy;
  for (std::size_t r = 0; r < busy_seconds.size(); ++r) {
    busy += internal::Format("%s%.3f", r == 0 ? "" : ", ", busy_seconds[r]);
  }
  text += internal::Format("    1 rank moving particles: %.3f s of its %.3f s (the rest, %.3f s, is "
                           "the stages' plan, finish and records, done on every rank)\n",
                           one_rank_busy_seconds, one_rank_seconds,
                           one_rank_seconds - one_rank_busy_seconds);
  text += internal::Format("    time moving particles per rank: %s s (the rest: waiting for the "
                           "slowest block, the gather, the stage's plan and finish)\n",
                           busy.c_str());
  text += internal::Format("    outputs identical (every record, bit for bit): %s\n",
                           identical ? "yes" : "NO");
  text += internal::Format(
      "    scaling law: per stage M K N = %d rollouts / R ranks + one allgather of M (d + 1 + D "
      "+ 5) = %lld doubles;\n    time per stage ~ M K N t_rollout / R + comm = %.3g s / R + "
      "%.3g s here (t_rollout %.3g us mean, allgather measured alone); predicted %.2fx for R = "
      "%d\n",
      population * moves * particles, doubles, per_stage_one, allgather_seconds, t_rollout * 1e6,
      per_stage_one / (per_stage_one / ranks + allgather_seconds), ranks);
  return text;
}

#ifdef BPS_HAVE_MPI

namespace {

constexpr char kPreset[] = "cartpole-quadratic-default";

// The preset's model with an smc_tempered algorithm of M = population, N = 1, K = moves.
Experiment BenchExperiment(int population, int moves, int stages) {
  const std::optional<std::string> json = PresetJson(kPreset);
  if (!json) throw std::runtime_error(std::string("bench mpi: no preset '") + kPreset + "'");
  nlohmann::json file = nlohmann::json::parse(ExperimentToJson(ParseExperiment(*json)));
  file["algorithm"] = {{"type", "smc_tempered"}, {"population", population}, {"particles", 1},
                       {"moves", moves}, {"stages", stages}};
  Experiment experiment = ParseExperiment(file.dump());
  ValidateExperiment(experiment);
  return experiment;
}

bool SameRecords(const std::vector<IterationRecord>& a, const std::vector<IterationRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Exact comparison on purpose: the claim is bit-identical output. NaN never appears in a
    // record (a NaN estimate is stored as -inf), so == is the right test.
    if (a[i].iteration != b[i].iteration || a[i].accepted != b[i].accepted ||
        !(a[i].theta.array() == b[i].theta.array()).all() ||
        !(a[i].objective == b[i].objective || (std::isnan(a[i].objective) &&
                                                std::isnan(b[i].objective))) ||
        a[i].values != b[i].values) {
      return false;
    }
  }
  return true;
}

struct TimedRun {
  double initial_seconds = 0.0;
  double stage_seconds = 0.0;
  std::vector<IterationRecord> records;
  int stages = 0;
  long long stage_rollouts = 0;
  int dimension = 0;
  int noise_dimension = 0;
};

// One run through SmcRunner with `mover` (empty: the default, in turn).
TimedRun Run(const ExperimentModel& model, const ParticleMover& mover) {
  SmcRunner runner(model, std::nullopt);
  if (mover) runner.set_particle_mover(mover);
  TimedRun run;
  BenchClock::time_point start = BenchClock::now();
  runner.Initialize();
  run.initial_seconds = SecondsSince(start);
  start = BenchClock::now();
  while (!runner.done()) runner.Step();
  run.stage_seconds = SecondsSince(start);
  const TemperedSmc& smc = runner.sampler();
  run.stages = static_cast<int>(smc.stages().size()) - 1;
  run.stage_rollouts = static_cast<long long>(runner.rollouts_per_iteration()) * run.stages;
  run.dimension = smc.options().dimension();
  run.noise_dimension = smc.noise_dimension();
  run.records = runner.records();
  return run;
}

}  // namespace

MpiBenchFigures BenchMpi(int population, int moves, int stages, int repeats) {
  const int rank = MpiRank(), ranks = MpiSize();
  const Experiment experiment = BenchExperiment(population, moves, stages);
  const ExperimentModel model(experiment);
  double busy = 0.0;
  const ParticleMover mover = MakeMpiParticleMover(MPI_COMM_WORLD, &busy);
  MpiBenchFigures figures;
  figures.preset = kPreset;
  figures.ranks = ranks;
  figures.population = population;
  figures.moves = moves;
  figures.one_rank_seconds = INFINITY;
  figures.all_ranks_seconds = INFINITY;
  figures.initial_seconds = INFINITY;
  std::vector<IterationRecord> one_rank_records;
  figures.identical = true;
  for (int r = 0; r < std::max(repeats, 1); ++r) {
    // One rank: rank 0 moves every particle; the others sleep until it is done.
    if (rank == 0) {
      // The default mover, timed: what a stage costs besides the moves is the serial part.
      double moving = 0.0;
      TimedRun run = Run(model, [&moving](const TemperedSmc& smc, const SmcStagePlan& plan) {
        const BenchClock::time_point start = BenchClock::now();
        std::vector<SmcMovedParticle> moved = MoveParticlesInTurn(smc, plan);
        moving += SecondsSince(start);
        return moved;
      });
      if (run.stage_seconds < figures.one_rank_seconds) figures.one_rank_busy_seconds = moving;
      figures.one_rank_seconds = std::min(figures.one_rank_seconds, run.stage_seconds);
      figures.initial_seconds = std::min(figures.initial_seconds, run.initial_seconds);
      figures.stages = run.stages;
      figures.stage_rollouts = run.stage_rollouts;
      figures.dimension = run.dimension;
      figures.noise_dimension = run.noise_dimension;
      if (r == 0) one_rank_records = std::move(run.records);
    }
    MpiSleepingBarrier();
    // Every rank.
    MPI_Barrier(MPI_COMM_WORLD);
    busy = 0.0;
    TimedRun spread = Run(model, mover);
    // Rank 0's clock decides which spread run was best; every rank follows its choice.
    int best = spread.stage_seconds < figures.all_ranks_seconds ? 1 : 0;
    MPI_Bcast(&best, 1, MPI_INT, 0, MPI_COMM_WORLD);
    figures.all_ranks_seconds = std::min(figures.all_ranks_seconds, spread.stage_seconds);
    std::vector<double> busy_all(ranks);
    MPI_Gather(&busy, 1, MPI_DOUBLE, busy_all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (best) figures.busy_seconds = busy_all;
    if (rank == 0) figures.identical = figures.identical &&
                                       SameRecords(spread.records, one_rank_records);
  }
  // One stage's allgather alone: the same buffer sizes as the mover's.
  int dimensions[2] = {figures.dimension, figures.noise_dimension};
  MPI_Bcast(dimensions, 2, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> counts(ranks), offsets(ranks);
  int total = 0;
  for (int r = 0; r < ranks; ++r) {
    counts[r] = 1 + ParticleDoubles(dimensions[0], dimensions[1]) *
                        ParticleBlockOf(population, ranks, r).size();
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<double> send(counts[rank], 1.0), all(total);
  constexpr int kGathers = 200;
  MPI_Barrier(MPI_COMM_WORLD);
  const BenchClock::time_point start = BenchClock::now();
  for (int g = 0; g < kGathers; ++g) {
    MPI_Allgatherv(send.data(), counts[rank], MPI_DOUBLE, all.data(), counts.data(),
                   offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  }
  figures.allgather_seconds = SecondsSince(start) / kGathers;
  return figures;
}

#else

MpiBenchFigures BenchMpi(int, int, int, int) {
  throw std::runtime_error("bench mpi: this bps was built without MPI (cmake -DBPS_WITH_MPI=ON "
                           "with libopenmpi-dev installed)");
}

#endif

}  // namespace bps::cli
