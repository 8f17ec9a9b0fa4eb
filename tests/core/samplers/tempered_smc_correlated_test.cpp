// The tempered SMC sampler's correlated moves (issue 13 point 1, samplers/tempered_smc.h,
// "Correlated moves"): every particle carries the D standard normals u of its estimate
// log J_hat(theta, u) (the particle filter's ParticleFilter::EstimateLogJ(theta, normals)) and a
// move proposes u' = rho u + sqrt(1 - rho^2) eps with theta'. On the samplers' two-gain
// linear-Gaussian problem (TwoGainExperiment; SPEC.md 3.4; posterior and evidence on a grid,
// grid_posterior.h), with N = 1 and N = 100 filter particles and rho = 0.9 and 0, the final
// population's mean, sd and the evidence estimate agree with the grid within Monte Carlo error
// and the temperatures end exactly at 1. The mechanics are checked exactly: u drawn after theta
// at stage 0, a move's (theta', u') rebuilt from the particle's stream, u carried by the
// resampling and kept by the current population only, the same seed giving the same bits, the
// particles moved in reverse order giving Step()'s bits; bad rho, a missing target and wrong
// noise sizes are refused with messages naming them; NaN estimates count as -inf.
//
// Monte Carlo error: as in tempered_smc_test.cpp, from R independent runs (seeds 2000 + r): the
// spread of the runs' means m_r is one run's MCSE and sd(m_r) / sqrt(R) that of their average,
// likewise for the evidence ratio Z_r / Z_exact (Z_r is unbiased for Z: the extended target's
// normalising constant is E_mu E_u[J_hat(theta, u)] = E_mu[J]; its log is not, so the ratio is
// averaged).

#include <QStringList>
#include <QTest>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "filters/particle_filter.h"
#include "samplers/tempered_smc.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_experiment.h"
#include "support/linear_gaussian_recursion.h"
#include "support/smc_checks.h"
#include "support/statistics.h"

namespace bps {
namespace {

testing::LinearGaussianProblem TwoGainProblem() {
  return testing::ProblemOf(testing::TwoGainExperiment(
      "tempered-smc-correlated", 1, R"({"proposal_cov": [[0.5, 0.0], [0.0, 0.5]]})"));
}

// The particle filter's estimate at given normals, N particles; the rollout objects and the
// filter live in the callback (one filter: the tests move particles on one thread).
struct NoiseTarget {
  NoiseLogTarget target;
  int dimension = 0;
};

NoiseTarget FilterNoiseTarget(const testing::LinearGaussianProblem& problem, int particles) {
  struct Holder {
    Holder(const testing::LinearGaussianProblem& problem, int particles)
        : rollout(problem), filter(rollout.model(), Options(particles)) {}
    static ParticleFilterOptions Options(int particles) {
      ParticleFilterOptions options;
      options.particles = particles;
      return options;
    }
    testing::LinearGaussianRollout rollout;
    ParticleFilter filter;
  };
  auto holder = std::make_shared<Holder>(problem, particles);
  NoiseTarget result;
  result.dimension = holder->filter.noise_dimension();
  result.target = [holder](const Eigen::VectorXd& theta, const double* normals) {
    return holder->filter.EstimateLogJ(theta.data(), normals);
  };
  return result;
}

TemperedSmcOptions Options(int particles, int moves, double rho) {
  TemperedSmcOptions options;
  options.particles = particles;
  options.moves_per_stage = moves;
  options.rho = rho;
  options.prior_mean = Eigen::VectorXd::Zero(2);
  options.prior_cov = Eigen::MatrixXd::Identity(2, 2);
  return options;
}

void RunToEnd(TemperedSmc& smc) {
  smc.Initialize();
  while (!smc.done()) smc.Step();
}

// The temperatures' problems: from 0, strictly increasing, ending exactly at 1.
QStringList TemperatureProblems(const TemperedSmc& smc, const QString& label) {
  QStringList problems;
  const std::vector<SmcStageRecord>& stages = smc.stages();
  if (stages.front().beta != 0.0) problems << label + ": stage 0's beta is not 0";
  for (std::size_t s = 1; s < stages.size(); ++s) {
    if (!(stages[s].beta > stages[s - 1].beta)) {
      problems << QString("%1: beta does not increase at stage %2").arg(label).arg(s);
    }
  }
  if (stages.back().beta != 1.0) {
    problems << QString("%1: the last beta is %2, not exactly 1")
                    .arg(label).arg(stages.back().beta, 0, 'g', 17);
  }
  return problems;
}

// R runs against the grid; the problems found, none when all hold:
//   - the average of the R run means within 4 of its MCSE (sd(m_r) / sqrt(R)) of the exact mean;
//   - the average of the R run sds within 10% of the exact sd (the issue's tolerance);
//   - the average of Z_r / Z_exact within 4 of its MCSE of 1;
//   - every run's temperatures end exactly at 1;
// and the figures printed. The SE from R runs is itself uncertain (R - 1 degrees of freedom), so
// 4 of them is a looser bound than 4 normal SEs would be: P(|t_(R-1)| > 4) is 0.005 for R = 8
// and 3e-4 for R = 40 (per check; 6 checks per row). SMC's O(1/M) bias (self-normalised
// weights, resampled duplicates: the sd comes out a few per cent low at M = 200) is not in the
// repeats' SE; the 10% on the sd covers it, and the means' bias was below their SE here. The
// seeds are fixed; with the seed bases 3000, 4000, 5000 and 6000 instead of 2000 every row
// passed as well.
QStringList CheckRuns(const TemperedSmcOptions& options, const NoiseTarget& target, int repeats,
                      const testing::GridPosterior& exact, const QString& label) {
  std::vector<std::vector<double>> means(2), sds(2);
  std::vector<double> ratios, log_zs;
  double seconds = 0.0, stages = 0.0, moves = 0.0, accepted = 0.0;
  QStringList problems;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    TemperedSmc smc(options, target.target, target.dimension, 2000 + r);
    RunToEnd(smc);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    problems << TemperatureProblems(smc, QString("%1, run %2").arg(label).arg(r));
    const Eigen::VectorXd mean = smc.population().WeightedMean();
    const Eigen::VectorXd sd = smc.population().WeightedCovariance().diagonal().cwiseSqrt();
    for (int k = 0; k < 2; ++k) {
      means[k].push_back(mean[k]);
      sds[k].push_back(sd[k]);
    }
    ratios.push_back(std::exp(smc.log_evidence() - exact.log_evidence));
    log_zs.push_back(smc.log_evidence());
    stages += static_cast<double>(smc.stages().size() - 1);
    for (const SmcStageRecord& stage : smc.stages()) {
      moves += stage.moves;
      accepted += stage.accepted;
    }
  }
  for (int k = 0; k < 2; ++k) {
    const testing::SampleMoments mean = testing::Moments(means[k]);
    const testing::SampleMoments sd = testing::Moments(sds[k]);
    const double exact_mean = exact.mean[k], exact_sd = std::sqrt(exact.cov(k, k));
    qInfo("%s: k_%d mean %.4f +- %.4f (one run +- %.4f), exact %.4f; sd %.4f (runs' spread "
          "%.4f), exact %.4f",
          qPrintable(label), k + 1, mean.mean, mean.standard_error, mean.sd, exact_mean, sd.mean,
          sd.sd, exact_sd);
    if (std::abs(mean.mean - exact_mean) > 4.0 * mean.standard_error) {
      problems << QString("%1: k_%2 mean %3 +- %4, exact %5")
                      .arg(label).arg(k + 1).arg(mean.mean).arg(mean.standard_error)
                      .arg(exact_mean);
    }
    if (std::abs(sd.mean - exact_sd) > 0.1 * exact_sd) {
      problems << QString("%1: k_%2 sd %3, exact %4 (more than 10%% off)")
                      .arg(label).arg(k + 1).arg(sd.mean).arg(exact_sd);
    }
  }
  const testing::SampleMoments ratio = testing::Moments(ratios);
  const testing::SampleMoments log_z = testing::Moments(log_zs);
  qInfo("%s: log Z %.4f (runs' sd %.4f), exact %.4f; Z / Z_exact %.4f +- %.4f; %.1f stages, "
        "acceptance %.3f, %.2f s per run",
        qPrintable(label), log_z.mean, log_z.sd, exact.log_evidence, ratio.mean,
        ratio.standard_error, stages / repeats, accepted / moves, seconds / repeats);
  problems << testing::EvidenceProblems(label, ratios, log_zs, exact.log_evidence);
  return problems;
}

double AcceptanceRate(const TemperedSmc& smc) {
  double moves = 0.0, accepted = 0.0;
  for (const SmcStageRecord& stage : smc.stages()) {
    moves += stage.moves;
    accepted += stage.accepted;
  }
  return accepted / moves;
}

}  // namespace

class TemperedSmcCorrelatedTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    problem_ = TwoGainProblem();
    const testing::GridBox box =
        testing::PriorBox(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), 8.0);
    // A step of 0.1, as in tempered_smc_test.cpp: the trapezoid rule's error on this smooth,
    // decaying density is nothing next to the Monte Carlo error.
    grid_ = testing::ExactGridPosterior(problem_, Eigen::Vector2d::Zero(),
                                        Eigen::Matrix2d::Identity(), box, 0.1);
    qInfo("exact posterior: mean (%.5f, %.5f), sd (%.5f, %.5f), log Z %.5f", grid_.mean[0],
          grid_.mean[1], std::sqrt(grid_.cov(0, 0)), std::sqrt(grid_.cov(1, 1)),
          grid_.log_evidence);
  }

  void correlatedEstimateMatchesTheGrid_data() {
    QTest::addColumn<int>("filter_particles");
    QTest::addColumn<double>("rho");
    QTest::addColumn<int>("particles");
    QTest::addColumn<int>("moves");
    QTest::addColumn<int>("repeats");
    // N = 1: one rollout per estimate (about 0.1 s a run), J_hat heavy-tailed (log-normal
    // like), so Z_r / Z is too: 40 runs keep the SE of its average honest (as in
    // tempered_smc_test.cpp). N = 100: about 0.7 s a run, 8 runs (the test's time budget).
    QTest::newRow("N 1, rho 0.9") << 1 << 0.9 << 400 << 10 << 40;
    QTest::newRow("N 1, rho 0") << 1 << 0.0 << 400 << 10 << 40;
    QTest::newRow("N 100, rho 0.9") << 100 << 0.9 << 200 << 5 << 8;
    QTest::newRow("N 100, rho 0") << 100 << 0.0 << 200 << 5 << 8;
  }

  void correlatedEstimateMatchesTheGrid() {
    QFETCH(int, filter_particles);
    QFETCH(double, rho);
    QFETCH(int, particles);
    QFETCH(int, moves);
    QFETCH(int, repeats);
    const QStringList problems =
        CheckRuns(Options(particles, moves, rho), FilterNoiseTarget(problem_, filter_particles),
                  repeats, grid_,
                  QString("filter N %1, rho %2, M %3").arg(filter_particles).arg(rho)
                      .arg(particles));
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void correlationRaisesTheAcceptance() {
    // With N = 1 (Var log J_hat about 4 near the posterior) a fresh u per move makes the
    // estimate's noise dominate the MH ratio; rho = 0.9 keeps u' close to u, so the ratio
    // mostly sees theta's change and accepts more often (the point of correlated moves).
    // Measured over about 4500 decisions each: 0.208 (rho 0) and 0.298 (rho 0.9) with this
    // seed; with seeds 32-34 0.225-0.226 and 0.296-0.332, ratios 1.32-1.48. The bound, 1.2
    // times rho 0's rate, is below all of them by 0.03-0.06 in rate, against a seed-to-seed
    // spread of the rates of about 0.01-0.02.
    const NoiseTarget target = FilterNoiseTarget(problem_, 1);
    TemperedSmc fresh(Options(300, 5, 0.0), target.target, target.dimension, 31);
    TemperedSmc correlated(Options(300, 5, 0.9), target.target, target.dimension, 31);
    RunToEnd(fresh);
    RunToEnd(correlated);
    const double fresh_rate = AcceptanceRate(fresh), correlated_rate = AcceptanceRate(correlated);
    qInfo("acceptance over all stages: rho 0 %.3f, rho 0.9 %.3f", fresh_rate, correlated_rate);
    QVERIFY(correlated_rate > 1.2 * fresh_rate);
  }

  void initialNoiseIsDrawnAfterTheta() {
    // Stage 0: particle i's stream gives theta's d normals, then u's D; theta is therefore the
    // one a run without given normals draws with the same seed, and log J_hat is the target at
    // (theta, u).
    const NoiseTarget target = FilterNoiseTarget(problem_, 3);
    const TemperedSmcOptions options = Options(50, 1, 0.9);
    TemperedSmc correlated(options, target.target, target.dimension, 17);
    correlated.Initialize();
    TemperedSmcOptions plain_options = options;
    plain_options.rho = 0.0;
    TemperedSmc plain(plain_options, [](const Eigen::VectorXd&, Rng&) { return 0.0; }, 17);
    plain.Initialize();
    const SmcPopulation& population = correlated.population();
    QCOMPARE(correlated.noise_dimension(), target.dimension);
    QCOMPARE(population.noise.rows(), options.particles);
    QCOMPARE(population.noise.cols(), target.dimension);
    QVERIFY(population.theta == plain.population().theta);
    QCOMPARE(plain.population().noise.size(), Eigen::Index{0});
    QCOMPARE(plain.noise_dimension(), 0);
    for (int i = 0; i < options.particles; ++i) {
      Rng rng(ParticleStreamSeed(17, 0, i));
      for (int k = 0; k < 2; ++k) StandardNormal(rng);
      Eigen::VectorXd u(target.dimension);
      for (int k = 0; k < target.dimension; ++k) u[k] = StandardNormal(rng);
      QVERIFY2(population.noise.row(i) == u.transpose(), qPrintable(QString("particle %1").arg(i)));
      QCOMPARE(population.log_j_hat[i],
               target.target(population.theta.row(i).transpose(), u.data()));
    }
  }

  void moveFollowsTheDeclaredProposal() {
    // One move per particle, rebuilt from the particle's stream (z, then eps, then the MH
    // uniform): theta' = theta_a + L z, u' = rho u_a + sqrt(1 - rho^2) eps (a = the ancestor),
    // log J_hat' = the target at (theta', u'), accepted by the tempered MH rule; the moved
    // particle is (theta', u', log J_hat') if accepted, else its ancestor. Exact comparisons:
    // the same operations in the same order give the same bits.
    const NoiseTarget target = FilterNoiseTarget(problem_, 2);
    const double rho = 0.9;
    const TemperedSmcOptions options = Options(100, 1, rho);
    TemperedSmc smc(options, target.target, target.dimension, 23);
    smc.Initialize();
    const SmcPopulation before = smc.population();
    const SmcStagePlan plan = smc.PlanStage();
    const double beta = plan.record.beta;
    int accepted = 0;
    for (int i = 0; i < options.particles; ++i) {
      const SmcMovedParticle moved = smc.MoveParticle(plan, i);
      const int a = plan.ancestors[i];
      Rng rng(ParticleStreamSeed(23, 1, i));
      Eigen::VectorXd z(2), u(target.dimension);
      for (int k = 0; k < 2; ++k) z[k] = StandardNormal(rng);
      const Eigen::VectorXd theta = before.theta.row(a).transpose();
      const Eigen::VectorXd theta_new = theta + plan.factor * z;
      const Eigen::VectorXd u_old = before.noise.row(a).transpose();
      for (int k = 0; k < target.dimension; ++k) {
        u[k] = rho * u_old[k] + std::sqrt(1.0 - rho * rho) * StandardNormal(rng);
      }
      const double log_j_new = target.target(theta_new, u.data());
      const double log_u = std::log(Uniform01(rng));
      const bool accept = log_u < smc.LogPrior(theta_new) + beta * log_j_new -
                                      smc.LogPrior(theta) - beta * before.log_j_hat[a];
      const QString which = QString("particle %1").arg(i);
      QCOMPARE(moved.moves, 1);
      QCOMPARE(moved.estimates, 1);
      QCOMPARE(moved.accepted, accept ? 1 : 0);
      QVERIFY2(moved.theta == (accept ? theta_new : theta), qPrintable(which));
      QVERIFY2(moved.noise == (accept ? u : u_old), qPrintable(which));
      QCOMPARE(moved.log_j_hat, accept ? log_j_new : before.log_j_hat[a]);
      accepted += accept ? 1 : 0;
    }
    qInfo("%d of %d accepted at beta %.4f", accepted, options.particles, beta);
    QVERIFY(accepted > 0 && accepted < options.particles);  // both branches were checked
  }

  void onlyTheCurrentPopulationKeepsItsNoise() {
    const NoiseTarget target = FilterNoiseTarget(problem_, 3);
    TemperedSmcOptions options = Options(100, 2, 0.5);
    options.target_ess_fraction = 0.8;
    TemperedSmc smc(options, target.target, target.dimension, 5);
    RunToEnd(smc);
    const std::vector<SmcPopulation>& populations = smc.populations();
    QVERIFY(populations.size() >= 3);
    for (std::size_t s = 0; s + 1 < populations.size(); ++s) {
      QCOMPARE(populations[s].noise.rows(), Eigen::Index{0});
      QCOMPARE(populations[s].noise.cols(), Eigen::Index{0});
    }
    QCOMPARE(populations.back().noise.rows(), options.particles);
    QCOMPARE(populations.back().noise.cols(), target.dimension);
    // The current noise still gives the stored estimates (each particle's u is the one its
    // log J_hat was made with, through resampling and moves).
    for (int i = 0; i < options.particles; ++i) {
      const Eigen::VectorXd u = populations.back().noise.row(i).transpose();
      QCOMPARE(populations.back().log_j_hat[i],
               target.target(populations.back().theta.row(i).transpose(), u.data()));
    }
  }

  void sameSeedSameRun() {
    const NoiseTarget target = FilterNoiseTarget(problem_, 5);
    const TemperedSmcOptions options = Options(200, 2, 0.9);
    TemperedSmc a(options, target.target, target.dimension, 42);
    TemperedSmc b(options, target.target, target.dimension, 42);
    TemperedSmc c(options, target.target, target.dimension, 43);
    RunToEnd(a);
    RunToEnd(b);
    RunToEnd(c);
    QVERIFY(testing::SameSmcRun(a, b));
    QVERIFY(!testing::SameSmcRun(a, c));
  }

  void particlesMoveIndependently() {
    // tempered_smc_test.cpp's reverse-order check for a correlated run: moving the particles in
    // reverse order through MoveParticle gives Step()'s bits, the normals included.
    const NoiseTarget target = FilterNoiseTarget(problem_, 5);
    TemperedSmcOptions options = Options(200, 3, 0.9);
    options.target_ess_fraction = 0.8;
    TemperedSmc stepped(options, target.target, target.dimension, 21);
    TemperedSmc split(options, target.target, target.dimension, 21);
    RunToEnd(stepped);
    split.Initialize();
    while (!split.done()) {
      SmcStagePlan plan = split.PlanStage();
      std::vector<SmcMovedParticle> moved(options.particles);
      for (int i = options.particles - 1; i >= 0; --i) moved[i] = split.MoveParticle(plan, i);
      split.FinishStage(std::move(plan), std::move(moved));
    }
    QVERIFY(stepped.stages().size() >= 3);
    QVERIFY(testing::SameSmcRun(stepped, split));
  }

  void finishStageChecksTheNoise() {
    const NoiseTarget target = FilterNoiseTarget(problem_, 2);
    const TemperedSmcOptions options = Options(50, 1, 0.9);
    TemperedSmc smc(options, target.target, target.dimension, 3);
    smc.Initialize();
    SmcStagePlan plan = smc.PlanStage();
    std::vector<SmcMovedParticle> moved;
    for (int i = 0; i < options.particles; ++i) moved.push_back(smc.MoveParticle(plan, i));
    moved[7].noise.resize(target.dimension - 1);
    try {
      smc.FinishStage(plan, moved);
      QFAIL("a particle with the wrong number of normals was accepted");
    } catch (const std::invalid_argument& error) {
      QVERIFY2(QString(error.what()).contains("particle 7"), error.what());
      QVERIFY2(QString(error.what()).contains(QString("expected %1").arg(target.dimension)),
               error.what());
    }
    QCOMPARE(smc.stages().size(), std::size_t{1});  // refused: nothing changed
    QCOMPARE(smc.population().noise.rows(), options.particles);
    // A run without given normals refuses normals it does not have.
    TemperedSmc plain(Options(50, 1, 0.0), [](const Eigen::VectorXd&, Rng&) { return 0.0; }, 3);
    plain.Initialize();
    SmcStagePlan plain_plan = plain.PlanStage();
    std::vector<SmcMovedParticle> plain_moved;
    for (int i = 0; i < 50; ++i) plain_moved.push_back(plain.MoveParticle(plain_plan, i));
    plain_moved[3].noise = Eigen::VectorXd::Zero(4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             plain.FinishStage(plain_plan, plain_moved));
    // Fixed, the same moves are taken.
    moved[7] = smc.MoveParticle(plan, 7);
    QCOMPARE(smc.FinishStage(plan, moved).stage, 1);
  }

  void badRhoIsRefused() {
    const NoiseTarget target = FilterNoiseTarget(problem_, 1);
    for (const double rho : {-0.1, 1.0, 1.5, std::nan(""),
                             std::numeric_limits<double>::infinity()}) {
      const TemperedSmcOptions options = Options(50, 1, rho);
      std::string error;
      QVERIFY(!options.IsValid(&error));
      QVERIFY2(QString::fromStdString(error).startsWith("rho: must be in [0, 1)"), error.c_str());
      try {
        TemperedSmc smc(options, target.target, target.dimension, 1);
        QFAIL(qPrintable(QString("rho %1 accepted").arg(rho)));
      } catch (const std::invalid_argument& e) {
        QCOMPARE(QString(e.what()), QString::fromStdString(error));
      }
    }
    QVERIFY(Options(50, 1, 0.0).IsValid(nullptr));
    QVERIFY(Options(50, 1, 0.999).IsValid(nullptr));
    // rho > 0 needs given normals: the other two constructors refuse it, naming rho.
    const LogTarget plain = [](const Eigen::VectorXd&, Rng&) { return 0.0; };
    const AbortableLogTarget abortable = [](const Eigen::VectorXd&, Rng&) {
      return LogTargetResult{0.0, false};
    };
    for (int which = 0; which < 2; ++which) {
      try {
        if (which == 0) {
          TemperedSmc smc(Options(50, 1, 0.5), plain, 1);
        } else {
          TemperedSmc smc(Options(50, 1, 0.5), abortable, 1);
        }
        QFAIL("rho 0.5 accepted without given normals");
      } catch (const std::invalid_argument& e) {
        QVERIFY2(QString(e.what()).startsWith("rho: 0.5"), e.what());
        QVERIFY2(QString(e.what()).contains("NoiseLogTarget"), e.what());
      }
    }
  }

  void missingTargetIsRefused() {
    try {
      TemperedSmc smc(Options(50, 1, 0.9), NoiseLogTarget(), 10, 1);
      QFAIL("an empty NoiseLogTarget was accepted");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(QString(e.what()).contains("no log-target"), e.what());
    }
    const NoiseTarget target = FilterNoiseTarget(problem_, 1);
    for (const int dimension : {0, -1}) {
      try {
        TemperedSmc smc(Options(50, 1, 0.9), target.target, dimension, 1);
        QFAIL("a noise dimension below 1 was accepted");
      } catch (const std::invalid_argument& e) {
        QVERIFY2(QString(e.what()).contains("noise_dimension must be >= 1"), e.what());
      }
    }
  }

  void nanEstimatesCountAsMinusInfinity() {
    // NaN where k_2 > 1.5 (a few per cent of the prior): those particles get weight 0 and no
    // move goes there, so from stage 1 on every particle has k_2 <= 1.5 and a finite estimate.
    const NoiseTarget filter = FilterNoiseTarget(problem_, 1);
    const NoiseLogTarget target = [filter](const Eigen::VectorXd& theta, const double* normals) {
      if (theta[1] > 1.5) return std::numeric_limits<double>::quiet_NaN();
      return filter.target(theta, normals);
    };
    TemperedSmc smc(Options(300, 3, 0.9), target, filter.dimension, 5);
    RunToEnd(smc);
    QVERIFY(smc.stages().front().nan > 0);
    QVERIFY(smc.stages().back().nan > smc.stages().front().nan);  // moves proposed there too
    for (const SmcStageRecord& stage : smc.stages()) {
      QVERIFY(std::isfinite(stage.log_evidence));
      QVERIFY(std::isfinite(stage.ess_fraction));
    }
    for (std::size_t s = 1; s < smc.populations().size(); ++s) {
      const SmcPopulation& population = smc.populations()[s];
      for (int i = 0; i < population.theta.rows(); ++i) {
        QVERIFY(population.theta(i, 1) <= 1.5);
        QVERIFY(std::isfinite(population.log_j_hat[i]));
      }
    }
  }

 private:
  testing::LinearGaussianProblem problem_;
  testing::GridPosterior grid_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::TemperedSmcCorrelatedTest)
#include "tempered_smc_correlated_test.moc"
