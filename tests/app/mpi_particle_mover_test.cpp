// The MPI mover's arithmetic and buffer layout without MPI (app/bps/mpi_particle_mover.h): the
// rank blocks tile the population; a moved particle survives packing into doubles exactly
// (-inf, the normals, the counts); and the gathered buffer of R ranks' blocks, laid out as
// MakeMpiParticleMover lays it out (per rank one status double, then its block), unpacks to
// MoveParticlesInTurn's results, so FinishStage gives the same record bit for bit. The MPI
// calls themselves are checked end to end by bps_mpi_test (registered when MPI is found).
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "experiment/run/smc_runner.h"
#include "mpi_particle_mover.h"
#include "samplers/tempered_smc.h"

using bps::SmcMovedParticle;
using bps::TemperedSmc;
using bps::cli::PackMovedParticle;
using bps::cli::ParticleBlock;
using bps::cli::ParticleBlockOf;
using bps::cli::ParticleDoubles;
using bps::cli::UnpackMovedParticle;

namespace {

bool Same(const SmcMovedParticle& a, const SmcMovedParticle& b) {
  // Exact on purpose: the claim is bit-identical transport (no NaN occurs: NaN is stored -inf).
  return a.theta.size() == b.theta.size() && (a.theta.array() == b.theta.array()).all() &&
         a.log_j_hat == b.log_j_hat && a.noise.size() == b.noise.size() &&
         (a.noise.array() == b.noise.array()).all() && a.moves == b.moves &&
         a.accepted == b.accepted && a.estimates == b.estimates && a.aborted == b.aborted &&
         a.nan == b.nan;
}

// A noisy Gaussian log-target in d = 2: log J_hat = -0.5 |theta - 1|^2 + 0.3 eps.
TemperedSmc MakeSampler() {
  bps::TemperedSmcOptions options;
  options.particles = 23;  // not a multiple of 2 or 3
  options.moves_per_stage = 3;
  options.prior_mean = Eigen::VectorXd::Zero(2);
  options.prior_cov = 4.0 * Eigen::MatrixXd::Identity(2, 2);
  return TemperedSmc(
      options,
      [](const Eigen::VectorXd& theta, bps::Rng& rng) {
        std::normal_distribution<double> normal;
        return -0.5 * (theta.array() - 1.0).square().sum() + 0.3 * normal(rng);
      },
      11);
}

}  // namespace

class MpiParticleMoverTest : public QObject {
  Q_OBJECT

 private slots:
  void BlocksTileThePopulation() {
    for (int particles : {1, 2, 7, 20, 401}) {
      for (int ranks : {1, 2, 3, 5}) {
        int next = 0, smallest = particles, largest = 0;
        for (int r = 0; r < ranks; ++r) {
          const ParticleBlock block = ParticleBlockOf(particles, ranks, r);
          QCOMPARE(block.first, next);
          QVERIFY(block.end >= block.first);
          next = block.end;
          smallest = std::min(smallest, block.size());
          largest = std::max(largest, block.size());
        }
        QCOMPARE(next, particles);
        QVERIFY2(largest - smallest <= 1, qPrintable(QString("M %1, R %2").arg(particles)
                                                        .arg(ranks)));
      }
    }
  }

  void PackingIsExact() {
    SmcMovedParticle moved;
    moved.theta = Eigen::Vector3d(0.1, -2.5e-300, 1e300);
    moved.log_j_hat = -std::numeric_limits<double>::infinity();
    moved.noise = Eigen::Vector2d(std::nextafter(1.0, 2.0), -0.0);
    moved.moves = 7;
    moved.accepted = 3;
    moved.estimates = 123456789;
    moved.aborted = 2;
    moved.nan = 1;
    std::vector<double> buffer(ParticleDoubles(3, 2));
    QCOMPARE(static_cast<int>(buffer.size()), 3 + 1 + 2 + 5);
    PackMovedParticle(moved, 3, 2, buffer.data());
    QVERIFY(Same(UnpackMovedParticle(buffer.data(), 3, 2), moved));
    // Wrong sizes are refused, naming both.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             PackMovedParticle(moved, 3, 0, buffer.data()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             PackMovedParticle(moved, 2, 2, buffer.data()));
  }

  void GatheredBlocksEqualMovingInTurn() {
    TemperedSmc in_turn = MakeSampler(), spread = MakeSampler();
    in_turn.Initialize();
    spread.Initialize();
    for (int stage = 1; stage <= 3 && !in_turn.done(); ++stage) {
      const bps::SmcStagePlan plan = in_turn.PlanStage();
      const std::vector<SmcMovedParticle> expected = bps::MoveParticlesInTurn(in_turn, plan);
      // Three ranks, each packing its block, concatenated in rank order as Allgatherv does;
      // the ranks run in reverse order to show that the order of the work does not matter.
      const int m = spread.options().particles, d = 2, noise = 0, ranks = 3;
      const int stride = ParticleDoubles(d, noise);
      const bps::SmcStagePlan spread_plan = spread.PlanStage();
      std::vector<std::vector<double>> blocks(ranks);
      for (int r = ranks - 1; r >= 0; --r) {
        const ParticleBlock block = ParticleBlockOf(m, ranks, r);
        blocks[r].assign(1 + block.size() * stride, 0.0);
        for (int i = block.end - 1; i >= block.first; --i) {
          PackMovedParticle(spread.MoveParticle(spread_plan, i), d, noise,
                            blocks[r].data() + 1 + (i - block.first) * stride);
        }
      }
      std::vector<SmcMovedParticle> gathered;
      for (int r = 0; r < ranks; ++r) {
        QCOMPARE(blocks[r][0], 0.0);  // the status: no error
        for (int k = 0; k < ParticleBlockOf(m, ranks, r).size(); ++k) {
          gathered.push_back(UnpackMovedParticle(blocks[r].data() + 1 + k * stride, d, noise));
        }
      }
      QCOMPARE(static_cast<int>(gathered.size()), m);
      for (int i = 0; i < m; ++i) QVERIFY2(Same(gathered[i], expected[i]), qPrintable(
                                               QString("stage %1 particle %2").arg(stage).arg(i)));
      const bps::SmcStageRecord a = in_turn.FinishStage(plan, expected);
      const bps::SmcStageRecord b = spread.FinishStage(spread_plan, gathered);
      QCOMPARE(b.beta, a.beta);
      QCOMPARE(b.log_evidence, a.log_evidence);
      QCOMPARE(b.accepted, a.accepted);
      QVERIFY(a.moves > 0);
      QVERIFY((spread.population().theta.array() == in_turn.population().theta.array()).all());
    }
  }
};

QTEST_MAIN(MpiParticleMoverTest)
#include "mpi_particle_mover_test.moc"
