// The tempered SMC sampler over theta (issue 13, samplers/tempered_smc.h) on the samplers'
// two-gain linear-Gaussian problem (TwoGainExperiment; SPEC.md 3.4), whose posterior mu J / Z
// and evidence Z = E_mu[J] are known on a grid over the closed-form J (grid_posterior.h):
// with the exact log J and with the particle filter's estimate (N = 1 and N = 100) the final
// population's mean, sd and the evidence estimate agree with the grid within Monte Carlo error;
// temperatures increase to exactly final_beta, adaptively at the target ESS or along a given
// schedule; the same seed gives the same run, also with the particles moved one by one in
// another order; bad options and bad estimates are reported.
//
// Monte Carlo error: an SMC run's population is not an iid sample (resampled duplicates, few
// moves), so its MCSE is not sd / sqrt(M). It is estimated honestly from R independent runs
// with different seeds: each run gives a mean m_r, an sd s_r and a Z_r; the spread of the m_r
// is one run's MCSE, sd(m_r) / sqrt(R) the MCSE of their average, and likewise for Z_r.

#include <QStringList>
#include <QTest>

#include <algorithm>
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
#include "samplers/tempering_schedule.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_experiment.h"
#include "support/linear_gaussian_recursion.h"
#include "support/smc_checks.h"
#include "support/statistics.h"

namespace bps {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

testing::LinearGaussianProblem TwoGainProblem() {
  return testing::ProblemOf(testing::TwoGainExperiment(
      "tempered-smc", 1, R"({"proposal_cov": [[0.5, 0.0], [0.0, 0.5]]})"));
}

// theta = K = (k_1, k_2) as a 1 x 2 gain.
Eigen::MatrixXd Gain(const Eigen::VectorXd& theta) { return theta.transpose(); }

LogTarget ExactTarget(const testing::LinearGaussianProblem& problem) {
  auto recursion = std::make_shared<testing::LogJRecursion>(problem);
  return [recursion](const Eigen::VectorXd& theta, Rng&) { return recursion->LogJ(Gain(theta)); };
}

// The particle filter's estimate with N particles; the rollout objects live in the callback.
AbortableLogTarget FilterTarget(const testing::LinearGaussianProblem& problem, int particles) {
  struct Holder {
    explicit Holder(const testing::LinearGaussianProblem& problem) : rollout(problem) {}
    testing::LinearGaussianRollout rollout;
  };
  auto holder = std::make_shared<Holder>(problem);
  ParticleFilterOptions options;
  options.particles = particles;
  auto filter = std::make_shared<ParticleFilter>(holder->rollout.model(), options);
  AbortableLogTarget target = MakePmmhLogTarget(filter);
  return [holder, target](const Eigen::VectorXd& theta, Rng& rng) { return target(theta, rng); };
}

TemperedSmcOptions Options(int particles, int moves) {
  TemperedSmcOptions options;
  options.particles = particles;
  options.moves_per_stage = moves;
  options.prior_mean = Eigen::VectorXd::Zero(2);
  options.prior_cov = Eigen::MatrixXd::Identity(2, 2);
  return options;
}

void RunToEnd(TemperedSmc& smc) {
  smc.Initialize();
  while (!smc.done()) smc.Step();
}

struct RunResult {
  Eigen::VectorXd mean, sd;
  double log_z = 0.0;
  int stages = 0;
  std::int64_t estimates = 0;
  double seconds = 0.0;
};

RunResult RunOnce(const TemperedSmcOptions& options, const AbortableLogTarget& target,
                  std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  TemperedSmc smc(options, target, seed);
  RunToEnd(smc);
  RunResult result;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.mean = smc.population().WeightedMean();
  result.sd = smc.population().WeightedCovariance().diagonal().cwiseSqrt();
  result.log_z = smc.log_evidence();
  result.stages = static_cast<int>(smc.stages().size()) - 1;
  result.estimates = smc.stages().back().estimates;
  return result;
}

AbortableLogTarget Abortable(LogTarget target) {
  return [target](const Eigen::VectorXd& theta, Rng& rng) {
    return LogTargetResult{target(theta, rng), false};
  };
}

// R runs with seeds 1000 + r against the grid; the problems found, none when all hold:
//   - the average of the R run means within 4 of its MCSE (sd(m_r) / sqrt(R)) of the exact
//     mean, and each run's mean within 4 single-run MCSEs (sd(m_r));
//   - the average of the R run sds within 10% of the exact sd (the issue's tolerance; the
//     runs' sd spread, printed, is a few per cent);
//   - Z: the average of Z_r / Z_exact within 4 of its MCSE of 1 (Z_r is unbiased, its log is
//     not, so the ratio is averaged rather than log Z);
// and the figures printed. SMC estimates also carry an O(1/M) bias (self-normalised weights,
// adaptive temperatures) that the repeats' SE does not contain; at M = 1000 it was not
// distinguishable from noise when measured (7 other seed bases, M = 250 and 4000).
// The seeds are fixed. With 3 other seed bases the whole test failed once (N = 1, k_1 at
// 4.1 SE, the SE itself estimated from 40 runs): for ~30 pooled-mean checks with t tails
// that is a 1-in-100 event, so a small bias with N = 1 (about 0.003, 0.4% of the sd) is not
// excluded.
QStringList CheckRuns(const TemperedSmcOptions& options, const AbortableLogTarget& target,
                      int repeats, const testing::GridPosterior& exact, const QString& label) {
  std::vector<std::vector<double>> means(2), sds(2);
  std::vector<double> ratios, log_zs;
  double seconds = 0.0, stages = 0.0, estimates = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const RunResult run = RunOnce(options, target, 1000 + r);
    for (int k = 0; k < 2; ++k) {
      means[k].push_back(run.mean[k]);
      sds[k].push_back(run.sd[k]);
    }
    ratios.push_back(std::exp(run.log_z - exact.log_evidence));
    log_zs.push_back(run.log_z);
    seconds += run.seconds;
    stages += run.stages;
    estimates += static_cast<double>(run.estimates);
  }
  QStringList problems;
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
    for (int r = 0; r < repeats; ++r) {
      if (std::abs(means[k][r] - exact_mean) > 4.0 * mean.sd) {
        problems << QString("%1: run %2's k_%3 mean %4 is more than 4 x %5 from %6")
                        .arg(label).arg(r).arg(k + 1).arg(means[k][r]).arg(mean.sd)
                        .arg(exact_mean);
      }
    }
    if (std::abs(sd.mean - exact_sd) > 0.1 * exact_sd) {
      problems << QString("%1: k_%2 sd %3, exact %4 (more than 10%% off)")
                      .arg(label).arg(k + 1).arg(sd.mean).arg(exact_sd);
    }
  }
  const testing::SampleMoments ratio = testing::Moments(ratios);
  const testing::SampleMoments log_z = testing::Moments(log_zs);
  qInfo("%s: log Z %.4f (runs' sd %.4f), exact %.4f; Z / Z_exact %.4f +- %.4f; %.1f stages, "
        "%.0f estimates, %.2f s per run",
        qPrintable(label), log_z.mean, log_z.sd, exact.log_evidence, ratio.mean,
        ratio.standard_error, stages / repeats, estimates / repeats, seconds / repeats);
  problems << testing::EvidenceProblems(label, ratios, log_zs, exact.log_evidence);
  return problems;
}

}  // namespace

class TemperedSmcTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    problem_ = TwoGainProblem();
    const testing::GridBox box =
        testing::PriorBox(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), 8.0);
    // A step of 0.1 (an eighth of the sd or less): for a smooth density decaying inside the
    // box the trapezoid rule's error is of order exp(-2 pi^2 sd^2 / h^2), nothing next to the
    // Monte Carlo error.
    grid_ = testing::ExactGridPosterior(problem_, Eigen::Vector2d::Zero(),
                                        Eigen::Matrix2d::Identity(), box, 0.1);
    qInfo("exact posterior: mean (%.5f, %.5f), sd (%.5f, %.5f), log Z %.5f", grid_.mean[0],
          grid_.mean[1], std::sqrt(grid_.cov(0, 0)), std::sqrt(grid_.cov(1, 1)),
          grid_.log_evidence);
  }

  void exactTargetMatchesTheGrid() {
    const QStringList problems = CheckRuns(Options(1000, 5), Abortable(ExactTarget(problem_)),
                                           20, grid_, "exact log J, M 1000");
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void manyStagesMatchTheGrid() {
    // At the default target two stages reach beta = 1 on this problem; a target ESS of 0.95
    // takes several, so the tempering itself (reweight, resample, move, repeated) is what is
    // checked. (A sharper problem, kappa = 3, would do the same, but the grid's closed form
    // breaks down at the unstable gains on the edges of a box wide enough for it.)
    TemperedSmcOptions options = Options(1000, 5);
    options.target_ess_fraction = 0.95;
    const QStringList problems = CheckRuns(options, Abortable(ExactTarget(problem_)), 20, grid_,
                                           "exact log J, target ESS 0.95, M 1000");
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void fixedScheduleMatchesTheGrid() {
    TemperedSmcOptions options = Options(1000, 5);
    options.schedule = {0.05, 0.15, 0.3, 0.5, 0.75, 1.0};
    const QStringList problems = CheckRuns(options, Abortable(ExactTarget(problem_)), 20, grid_,
                                           "exact log J, fixed schedule, M 1000");
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void filterEstimateMatchesTheGrid_data() {
    QTest::addColumn<int>("filter_particles");
    QTest::addColumn<int>("particles");
    QTest::addColumn<int>("moves");
    QTest::addColumn<int>("repeats");
    // N = 1: Var(log J_hat) about 4 near the posterior mean, so the moves at beta near 1 accept
    // rarely; 10 moves per stage keep the resampled duplicates apart.
    // J_hat with N = 1 is heavy-tailed (log-normal-like), so Z_r / Z is too: 40 runs keep the
    // SE of its average honest.
    QTest::newRow("N 1") << 1 << 1000 << 10 << 40;
    QTest::newRow("N 100") << 100 << 500 << 5 << 8;
  }

  void filterEstimateMatchesTheGrid() {
    QFETCH(int, filter_particles);
    QFETCH(int, particles);
    QFETCH(int, moves);
    QFETCH(int, repeats);
    const QStringList problems =
        CheckRuns(Options(particles, moves), FilterTarget(problem_, filter_particles), repeats,
                  grid_, QString("filter N %1, M %2").arg(filter_particles).arg(particles));
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void adaptiveTemperaturesHitTheTarget_data() {
    QTest::addColumn<double>("final_beta");
    QTest::addColumn<double>("target");
    QTest::addColumn<bool>("filter");
    // Targets that need at least two stages (the test checks that the target binds).
    QTest::newRow("final 1, target 0.5, exact") << 1.0 << 0.5 << false;
    QTest::newRow("final 1, target 0.9, exact") << 1.0 << 0.9 << false;
    QTest::newRow("final 0.5, target 0.9, exact") << 0.5 << 0.9 << false;
    QTest::newRow("final 1, target 0.8, filter N 1") << 1.0 << 0.8 << true;
  }

  void adaptiveTemperaturesHitTheTarget() {
    QFETCH(double, final_beta);
    QFETCH(double, target);
    QFETCH(bool, filter);
    TemperedSmcOptions options = Options(500, 2);
    options.final_beta = final_beta;
    options.target_ess_fraction = target;
    TemperedSmc smc(options,
                    filter ? FilterTarget(problem_, 1) : Abortable(ExactTarget(problem_)), 7);
    RunToEnd(smc);
    const std::vector<SmcStageRecord>& stages = smc.stages();
    qInfo("%d stages", static_cast<int>(stages.size()) - 1);
    QVERIFY(stages.size() >= 3);  // at least two stages: the ESS target binds before the end
    QCOMPARE(stages.front().beta, 0.0);
    QVERIFY(stages.back().beta == final_beta);  // exactly, not to rounding
    for (std::size_t s = 1; s < stages.size(); ++s) {
      qInfo("%s", stages[s].BriefReport().c_str());
      QVERIFY2(stages[s].beta > stages[s - 1].beta, qPrintable(QString("stage %1").arg(s)));
      // Every move decided (nothing aborts here), some accepted and some not.
      QCOMPARE(stages[s].moves, options.particles * options.moves_per_stage);
      QVERIFY(stages[s].acceptance_rate > 0.0 && stages[s].acceptance_rate < 1.0);
      QVERIFY(std::isfinite(stages[s].log_evidence));
      QCOMPARE(stages[s].stage, static_cast<int>(s));
      if (stages[s].capped) {
        // Only the last stage can be capped, and there the target was not binding.
        QCOMPARE(s, stages.size() - 1);
        QVERIFY(stages[s].ess_fraction >= target - options.ess_tolerance);
      } else {
        // The bisection's tolerance, plus rounding between its CESS formula and the record's
        // 1 / (M sum W^2) (equal in exact arithmetic since W = 1/M before every stage).
        QVERIFY2(std::abs(stages[s].ess_fraction - target) <= options.ess_tolerance + 1e-9,
                 qPrintable(QString("stage %1: ESS %2").arg(s).arg(stages[s].ess_fraction)));
      }
    }
    // Populations: one per stage, weights normalised, 1/M after the moves.
    QCOMPARE(smc.populations().size(), stages.size());
    for (const SmcPopulation& population : smc.populations()) {
      QCOMPARE(population.theta.rows(), options.particles);
      QVERIFY(std::abs(population.weights.sum() - 1.0) < 1e-12);  // rounding of M terms
    }
  }

  void fixedScheduleIsFollowedExactly() {
    TemperedSmcOptions options = Options(200, 1);
    options.final_beta = 0.5;
    options.schedule = {0.1, 0.2, 0.35, 0.5};
    TemperedSmc smc(options, ExactTarget(problem_), 3);
    RunToEnd(smc);
    QCOMPARE(static_cast<int>(smc.stages().size()), 5);
    for (int s = 1; s <= 4; ++s) {
      QVERIFY(smc.stages()[s].beta == options.schedule[s - 1]);
      QVERIFY(!smc.stages()[s].capped);
    }
    // Rollouts: M at stage 0, then M * K per stage.
    QCOMPARE(smc.stages().back().estimates, std::int64_t{200 + 4 * 200});
  }

  void proposalScaleIsUsed() {
    // c defaults to 2.38 / sqrt(d); a c ten times larger proposes far outside the posterior
    // (sd 0.7 against steps of about 17 sds), so its moves accept far less often. Averaged
    // over all stages' moves (M K = 1000 per stage), the default accepts about 0.4, the wide
    // one under 1 per cent (measured 0.36 and 0.007): the ordering is far beyond chance.
    TemperedSmcOptions options = Options(200, 5);
    QCOMPARE(options.scale(), 2.38 / std::sqrt(2.0));
    const auto acceptance = [this](const TemperedSmcOptions& o) {
      TemperedSmc smc(o, ExactTarget(problem_), 11);
      RunToEnd(smc);
      int moves = 0, accepted = 0;
      for (const SmcStageRecord& stage : smc.stages()) {
        moves += stage.moves;
        accepted += stage.accepted;
      }
      return static_cast<double>(accepted) / moves;
    };
    const double default_rate = acceptance(options);
    options.proposal_scale = 10.0 * options.scale();
    QCOMPARE(options.scale(), 23.8 / std::sqrt(2.0));
    const double wide_rate = acceptance(options);
    qInfo("acceptance: default c %.3f, 10 c %.3f", default_rate, wide_rate);
    QVERIFY(wide_rate < 0.5 * default_rate);
  }

  void sameSeedSameRun() {
    TemperedSmcOptions options = Options(300, 2);
    const AbortableLogTarget target = FilterTarget(problem_, 5);
    TemperedSmc a(options, target, 42), b(options, target, 42), c(options, target, 43);
    RunToEnd(a);
    RunToEnd(b);
    RunToEnd(c);
    QVERIFY(testing::SameSmcRun(a, b));
    QVERIFY(!testing::SameSmcRun(a, c));
  }

  void particlesMoveIndependently() {
    // The seam of a distributed run: moving the particles in reverse order, each through
    // MoveParticle, gives the bits of Step() (each particle has its own stream and the sums are
    // taken in index order by FinishStage). The filter's target draws from the stream it is
    // given, so its estimates are part of the check.
    TemperedSmcOptions options = Options(200, 3);
    options.target_ess_fraction = 0.8;
    const AbortableLogTarget target = FilterTarget(problem_, 5);
    TemperedSmc stepped(options, target, 21), split(options, target, 21);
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
    // FinishStage refuses a wrong number of particles.
    TemperedSmc short_of_one(options, target, 21);
    short_of_one.Initialize();
    SmcStagePlan plan = short_of_one.PlanStage();
    std::vector<SmcMovedParticle> moved;
    for (int i = 0; i + 1 < options.particles; ++i) {
      moved.push_back(short_of_one.MoveParticle(plan, i));
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             short_of_one.FinishStage(std::move(plan), std::move(moved)));
  }

  void streamsArePerStageAndParticle() {
    // The seeds of the per-particle generators differ across particles, stages and seeds (a
    // collision would make two particles share their randomness).
    std::vector<std::uint64_t> seeds;
    for (std::uint64_t seed : {1u, 2u})
      for (int stage = 0; stage < 20; ++stage)
        for (int particle = -1; particle < 200; ++particle)
          seeds.push_back(ParticleStreamSeed(seed, stage, particle));
    std::sort(seeds.begin(), seeds.end());
    QVERIFY(std::adjacent_find(seeds.begin(), seeds.end()) == seeds.end());
  }

  void badOptionsAreRefused() {
    const auto refused = [this](const std::function<void(TemperedSmcOptions&)>& change,
                                const char* field) {
      TemperedSmcOptions options = Options(100, 2);
      change(options);
      std::string error;
      QVERIFY(!options.IsValid(&error));
      QVERIFY2(QString::fromStdString(error).startsWith(field), error.c_str());
      try {
        TemperedSmc smc(options, ExactTarget(problem_), 1);
        QFAIL(qPrintable(QString("accepted: %1").arg(field)));
      } catch (const std::invalid_argument& e) {
        QCOMPARE(QString(e.what()), QString::fromStdString(error));
      }
    };
    refused([](TemperedSmcOptions& o) { o.particles = 1; }, "particles");
    refused([](TemperedSmcOptions& o) { o.target_ess_fraction = 0.0; }, "target_ess_fraction");
    refused([](TemperedSmcOptions& o) { o.target_ess_fraction = 1.0; }, "target_ess_fraction");
    refused([](TemperedSmcOptions& o) { o.target_ess_fraction = std::nan(""); },
            "target_ess_fraction");
    refused([](TemperedSmcOptions& o) { o.moves_per_stage = 0; }, "moves_per_stage");
    refused([](TemperedSmcOptions& o) { o.final_beta = 0.0; }, "final_beta");
    refused([](TemperedSmcOptions& o) { o.schedule = {0.2, 0.1, 1.0}; }, "schedule");
    refused([](TemperedSmcOptions& o) { o.schedule = {0.2, 0.2, 1.0}; }, "schedule");
    refused([](TemperedSmcOptions& o) { o.schedule = {0.2, 0.5, 0.9}; }, "schedule");
    refused([](TemperedSmcOptions& o) { o.schedule = {0.0, 0.5, 1.0}; }, "schedule");
    refused([](TemperedSmcOptions& o) { o.schedule = {0.5, 1.0 + 1e-15}; }, "schedule");
    refused([](TemperedSmcOptions& o) { o.proposal_scale = -1.0; }, "proposal_scale");
    refused([](TemperedSmcOptions& o) { o.covariance_jitter = 0.0; }, "covariance_jitter");
    refused([](TemperedSmcOptions& o) { o.prior_mean = Eigen::VectorXd(); }, "prior_mean");
    refused([](TemperedSmcOptions& o) { o.prior_cov = -o.prior_cov; }, "prior_cov");
    refused([](TemperedSmcOptions& o) { o.prior_cov = Eigen::MatrixXd::Identity(3, 3); },
            "prior_cov");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             TemperedSmc(Options(100, 2), LogTarget(), 1));
    TemperedSmc smc(Options(100, 2), ExactTarget(problem_), 1);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, smc.Step());  // before Initialize
  }

  void failingPoliciesGetZeroWeight() {
    // A "failure region": log J_hat = -inf where k_1 > 0 (about half the prior's mass) and NaN
    // where k_2 > 1.5; the posterior then lives on k_1 <= 0 and no weight is NaN.
    const LogTarget exact = ExactTarget(problem_);
    const LogTarget failing = [exact](const Eigen::VectorXd& theta, Rng& rng) {
      if (theta[1] > 1.5) return std::numeric_limits<double>::quiet_NaN();
      return theta[0] > 0.0 ? kMinusInfinity : exact(theta, rng);
    };
    TemperedSmc smc(Options(500, 3), failing, 5);
    RunToEnd(smc);
    QVERIFY(smc.stages().back().nan > 0);
    for (const SmcStageRecord& stage : smc.stages()) {
      QVERIFY(std::isfinite(stage.log_evidence));
      QVERIFY(std::isfinite(stage.ess_fraction));
    }
    for (std::size_t s = 1; s < smc.populations().size(); ++s) {
      const SmcPopulation& population = smc.populations()[s];
      QVERIFY(population.weights.allFinite());
      for (int i = 0; i < population.theta.rows(); ++i) {
        QVERIFY(population.theta(i, 0) <= 0.0);
        QVERIFY(population.log_j_hat[i] > kMinusInfinity);
      }
    }
  }

  void allFailingIsAClearError() {
    const LogTarget failing = [](const Eigen::VectorXd&, Rng&) { return kMinusInfinity; };
    TemperedSmc smc(Options(50, 1), failing, 5);
    smc.Initialize();
    try {
      smc.Step();
      QFAIL("a population with zero weight everywhere was accepted");
    } catch (const std::runtime_error& error) {
      QVERIFY2(QString(error.what()).contains("stage 1"), error.what());
      QVERIFY2(QString(error.what()).contains("beta"), error.what());
    }
  }

  void abortedMovesAreSkipped() {
    // Every third estimate aborts (a counter, not randomness): the aborted moves are no
    // decisions, counted; the run still reaches beta = 1 with finite numbers.
    const LogTarget exact = ExactTarget(problem_);
    auto calls = std::make_shared<int>(0);
    const AbortableLogTarget target = [exact, calls](const Eigen::VectorXd& theta, Rng& rng) {
      if (++*calls % 3 == 0) return LogTargetResult::Aborted();
      return LogTargetResult{exact(theta, rng), false};
    };
    TemperedSmcOptions options = Options(200, 3);
    TemperedSmc smc(options, target, 9);
    RunToEnd(smc);
    const SmcStageRecord& last = smc.stages().back();
    QCOMPARE(static_cast<std::int64_t>(*calls), last.estimates);
    QCOMPARE(last.aborted, *calls / 3);
    // Stage 0's aborted estimates leave their particles at -inf (weight 0 from stage 1 on).
    QCOMPARE(smc.stages().front().aborted, options.particles / 3);
    int moves = 0;
    for (const SmcStageRecord& stage : smc.stages()) moves += stage.moves;
    // Stage 0 makes M estimates and no moves; every later estimate is a move, decided or not.
    QCOMPARE(static_cast<std::int64_t>(moves + last.aborted - smc.stages().front().aborted),
             last.estimates - options.particles);
    QVERIFY(std::isfinite(smc.log_evidence()));
  }

  void conditionalEssFormula() {
    // Uniform W, two particles with J_hat = 1 and e: w = (1, e^delta); ESS fraction
    // (1 + e^delta)^2 / (2 (1 + e^(2 delta))). A dead particle drops out for delta > 0.
    const std::vector<double> log_w = {std::log(0.5), std::log(0.5)};
    const double delta = 0.7;
    const double expected =
        std::pow(1.0 + std::exp(delta), 2) / (2.0 * (1.0 + std::exp(2.0 * delta)));
    QVERIFY(std::abs(ConditionalEssFraction(log_w, {0.0, 1.0}, delta) - expected) < 1e-14);
    QCOMPARE(ConditionalEssFraction(log_w, {0.0, kMinusInfinity}, 0.0), 1.0);
    QVERIFY(std::abs(ConditionalEssFraction(log_w, {0.0, kMinusInfinity}, 0.1) - 0.5) < 1e-14);
    // Aimed at 0.8 with half the particles dead: the aim becomes 0.4 and is met.
    const std::vector<double> log_w4(4, std::log(0.25));
    const NextTemperature next = FindNextTemperature(log_w4, {0.0, -3.0, kMinusInfinity,
                                                              kMinusInfinity},
                                                     0.0, 1.0, 0.8, 1e-6);
    QVERIFY(std::abs(next.aimed_fraction - 0.4) < 1e-12);
    QVERIFY(std::abs(next.ess_fraction - 0.4) <= 1e-6);
    QVERIFY(next.beta > 0.0 && next.beta < 1.0 && !next.capped);
  }

 private:
  testing::LinearGaussianProblem problem_;
  testing::GridPosterior grid_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::TemperedSmcTest)
#include "tempered_smc_test.moc"
