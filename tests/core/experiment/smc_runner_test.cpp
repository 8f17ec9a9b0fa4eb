// The "smc_tempered" experiment type and its runner (issue 13; experiment/run/smc_runner.h,
// types/algorithms/smc_tempered_type.h) on the samplers' two-gain linear-Gaussian problem
// (TwoGainExperiment, SPEC.md 3.4), whose posterior and evidence Z = E_mu[J] are known on a
// grid: through ExperimentRunner::Make, the final population (samples.csv's rows, weighted)
// matches the grid posterior and summary.json's log_evidence the grid's log Z, with the exact
// log J and with the particle filter's estimate (plain and correlated moves); the temperatures
// end exactly at final_beta; the same seed gives the same files; the records, the tables and
// the type's facts are laid out as the headers say; a stage cap stops the run done and says
// so; bad input is an ExperimentError naming the JSON path.
//
// Monte Carlo error: a population is not an iid sample (resampled duplicates, few moves), so
// the MCSE is not sd / sqrt(M). It is taken from R independent runs (seeds 500 + r): the
// spread sd(m_r) of their means is one run's MCSE, sd(m_r) / sqrt(R) the MCSE of their
// average, and likewise for Z_r / Z_exact (Z_r is unbiased; log Z_r is not, so the ratio is
// averaged). The sampler's own test (tempered_smc_test.cpp) does this at M = 1000 with more
// repeats; here M = 200 and R = 12 keep the run short.

#include <QStringList>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/run_writer.h"
#include "experiment/run/smc_runner.h"
#include "experiment/schema/option_schema.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_experiment.h"
#include "support/statistics.h"

namespace bps {
namespace {

// The PMMH keys of TwoGainExperiment's section removed, the SMC type and `keys` merged in.
Experiment SmcExperiment(std::uint64_t seed, const std::string& keys) {
  nlohmann::json patch = nlohmann::json::parse(keys);
  patch["type"] = "smc_tempered";
  patch["initial_theta"] = nullptr;
  return testing::TwoGainExperiment("smc-runner", seed, patch.dump());
}

const SmcTemperedSpec& SpecOf(const Experiment& experiment) {
  return experiment.algorithm.As<SmcTemperedSpec>();
}

std::unique_ptr<ExperimentRunner> RunToEnd(const ExperimentModel& model) {
  std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
  runner->Initialize();
  while (!runner->done()) runner->Step();
  return runner;
}

int Column(const ExperimentRunner& runner, const std::string& name) {
  const std::vector<std::string> columns = runner.value_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

struct Moments2 {
  Eigen::Vector2d mean;
  Eigen::Vector2d sd;
};

// The weighted mean and sd of samples.csv's rows: the records from table_first_record().
Moments2 WeightedMoments(const ExperimentRunner& runner) {
  const int weight = Column(runner, "weight");
  const std::vector<IterationRecord>& records = runner.records();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), second = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (std::size_t r = runner.table_first_record(); r < records.size(); ++r) {
    const double w = records[r].values[static_cast<std::size_t>(weight)];
    mean += w * records[r].theta;
    second += w * records[r].theta.cwiseAbs2();
    total += w;
  }
  mean /= total;
  second /= total;
  return {mean, (second - mean.cwiseAbs2()).cwiseSqrt()};
}

nlohmann::json Summary(const ExperimentRunner& runner) {
  return nlohmann::json::parse(runner.SummaryFields(0.0));
}

std::string TableText(const std::vector<RunTable>& tables, const std::string& name) {
  for (const RunTable& table : tables) {
    if (table.name == name) return table.csv;
  }
  return "";
}

QStringList Lines(const std::string& text) {
  return QString::fromStdString(text).split('\n', Qt::SkipEmptyParts);
}

}  // namespace

class SmcRunnerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    const Experiment experiment = SmcExperiment(1, "{}");
    const testing::LinearGaussianProblem problem = testing::ProblemOf(experiment);
    const testing::GridBox box =
        testing::PriorBox(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), 8.0);
    grid_ = testing::ExactGridPosterior(problem, Eigen::Vector2d::Zero(),
                                        Eigen::Matrix2d::Identity(), box, 0.05);
    qInfo("exact posterior: mean (%.5f, %.5f), sd (%.5f, %.5f), log Z %.5f", grid_.mean[0],
          grid_.mean[1], std::sqrt(grid_.cov(0, 0)), std::sqrt(grid_.cov(1, 1)),
          grid_.log_evidence);
  }

  void finalPopulationMatchesTheGrid_data() {
    QTest::addColumn<bool>("exact");
    QTest::addColumn<int>("particles");
    QTest::addColumn<double>("rho");
    QTest::newRow("exact log J") << true << 1 << 0.0;
    QTest::newRow("filter, N 10") << false << 10 << 0.0;
    QTest::newRow("filter, N 10, rho 0.9") << false << 10 << 0.9;
  }

  void finalPopulationMatchesTheGrid() {
    QFETCH(bool, exact);
    QFETCH(int, particles);
    QFETCH(double, rho);
    constexpr int kRepeats = 12;
    const std::string keys = nlohmann::json({{"population", 200},
                                             {"particles", particles},
                                             {"rho", rho}}).dump();
    std::vector<std::vector<double>> means(2), sds(2);
    std::vector<double> ratios;
    double stages = 0.0;
    for (int r = 0; r < kRepeats; ++r) {
      const Experiment experiment = SmcExperiment(500 + static_cast<std::uint64_t>(r), keys);
      const std::unique_ptr<ExperimentModel> model =
          exact ? std::make_unique<ExperimentModel>(experiment, testing::MakeExactLogJSource)
                : std::make_unique<ExperimentModel>(experiment);
      const std::unique_ptr<ExperimentRunner> runner = RunToEnd(*model);
      const nlohmann::json summary = Summary(*runner);
      // The temperatures end exactly at final_beta, and increase.
      const auto& smc = dynamic_cast<const SmcRunner&>(*runner).sampler();
      QCOMPARE(smc.stages().back().beta, 1.0);
      for (std::size_t s = 1; s < smc.stages().size(); ++s) {
        QVERIFY(smc.stages()[s].beta > smc.stages()[s - 1].beta);
      }
      QVERIFY(summary["final_beta_reached"].get<bool>());
      QVERIFY(!summary["stopped_at_stage_limit"].get<bool>());
      const Moments2 moments = WeightedMoments(*runner);
      for (int k = 0; k < 2; ++k) {
        means[k].push_back(moments.mean[k]);
        sds[k].push_back(moments.sd[k]);
        // summary.json's posterior figures are the same rows' (its sd divides by the weights'
        // total 1, as here; rounding only).
        QVERIFY(std::abs(summary["posterior_mean"][k].get<double>() - moments.mean[k]) < 1e-12);
        QVERIFY(std::abs(summary["posterior_sd"][k].get<double>() - moments.sd[k]) < 1e-9);
      }
      ratios.push_back(std::exp(summary["log_evidence"].get<double>() - grid_.log_evidence));
      stages += summary["stages"].get<int>();
    }
    QStringList problems;
    for (int k = 0; k < 2; ++k) {
      const testing::SampleMoments mean = testing::Moments(means[k]);
      const testing::SampleMoments sd = testing::Moments(sds[k]);
      const double exact_mean = grid_.mean[k], exact_sd = std::sqrt(grid_.cov(k, k));
      qInfo("k_%d: mean %.4f +- %.4f (one run +- %.4f), exact %.4f; sd %.4f (spread %.4f), "
            "exact %.4f",
            k + 1, mean.mean, mean.standard_error, mean.sd, exact_mean, sd.mean, sd.sd,
            exact_sd);
      if (std::abs(mean.mean - exact_mean) > 4.0 * mean.standard_error) {
        problems << QString("k_%1 mean %2 +- %3, exact %4")
                        .arg(k + 1).arg(mean.mean).arg(mean.standard_error).arg(exact_mean);
      }
      // The issue's tolerance for the sd; the runs' sd spread (printed) is a few per cent of it.
      if (std::abs(sd.mean - exact_sd) > 0.1 * exact_sd) {
        problems << QString("k_%1 sd %2, exact %3").arg(k + 1).arg(sd.mean).arg(exact_sd);
      }
    }
    const testing::SampleMoments ratio = testing::Moments(ratios);
    qInfo("Z / Z_exact %.4f +- %.4f; %.1f stages per run", ratio.mean, ratio.standard_error,
          stages / kRepeats);
    if (std::abs(ratio.mean - 1.0) > 4.0 * ratio.standard_error) {
      problems << QString("Z / Z_exact %1 +- %2").arg(ratio.mean).arg(ratio.standard_error);
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void sameSeedSameFiles() {
    const Experiment experiment = SmcExperiment(7, R"({"population": 60, "particles": 2})");
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> a = RunToEnd(model);
    const std::unique_ptr<ExperimentRunner> b = RunToEnd(model);
    QCOMPARE(RunTableText(*a, a->table_first_record()), RunTableText(*b, b->table_first_record()));
    QCOMPARE(TableText(a->extra_tables(), "stages.csv"),
             TableText(b->extra_tables(), "stages.csv"));
    QCOMPARE(TableText(a->extra_tables(), "populations.csv"),
             TableText(b->extra_tables(), "populations.csv"));
    QCOMPARE(a->SummaryFields(1.0), b->SummaryFields(1.0));
    // Initialize again on the same runner repeats the run too.
    const std::string first = TableText(a->extra_tables(), "populations.csv");
    a->Initialize();
    while (!a->done()) a->Step();
    QCOMPARE(TableText(a->extra_tables(), "populations.csv"), first);
    // Another seed, another run (the check above is not vacuous).
    const std::unique_ptr<ExperimentRunner> other = ExperimentRunner::Make(model, 8);
    other->Initialize();
    while (!other->done()) other->Step();
    QVERIFY(TableText(other->extra_tables(), "populations.csv") != first);
  }

  void anotherMoverGivesTheSameBits() {
    // The MPI seam: a mover that computes the particles in reverse order (as a distributed
    // one computes them anywhere) and returns them in index order changes nothing.
    const Experiment experiment = SmcExperiment(6, R"({"population": 30, "particles": 3})");
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> plain = RunToEnd(model);
    SmcRunner reversed(model, std::nullopt);
    reversed.set_particle_mover([](const TemperedSmc& smc, const SmcStagePlan& plan) {
      const int m = smc.options().particles;
      std::vector<SmcMovedParticle> moved(static_cast<std::size_t>(m));
      for (int i = m - 1; i >= 0; --i) {
        moved[static_cast<std::size_t>(i)] = smc.MoveParticle(plan, i);
      }
      return moved;
    });
    reversed.Initialize();
    while (!reversed.done()) reversed.Step();
    QCOMPARE(TableText(reversed.extra_tables(), "populations.csv"),
             TableText(plain->extra_tables(), "populations.csv"));
    QCOMPARE(reversed.SummaryFields(1.0), plain->SummaryFields(1.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, reversed.set_particle_mover(nullptr));
    // A mover that loses a particle is refused by the sampler, not a crash.
    SmcRunner broken(model, std::nullopt);
    broken.set_particle_mover([](const TemperedSmc& smc, const SmcStagePlan& plan) {
      std::vector<SmcMovedParticle> moved = MoveParticlesInTurn(smc, plan);
      moved.pop_back();
      return moved;
    });
    broken.Initialize();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, broken.Step());
  }

  void recordsAndTablesLayout() {
    constexpr int kM = 20;
    const Experiment experiment = SmcExperiment(3, R"({"population": 20, "moves": 2})");
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    const std::vector<std::string> columns = {"stage", "particle", "weight", "log_J_hat",
                                              "log_prior", "beta", "ess", "acceptance",
                                              "log_evidence"};
    QVERIFY(runner->value_columns() == columns);
    QCOMPARE(runner->chains(), 1);
    QCOMPARE(runner->iterations_total(), 100);  // the default "stages"
    QCOMPARE(runner->rollouts_per_iteration(), kM * 2 * 1);
    runner->Initialize();
    // Stage 0's records at once; stage 1's handed out one per Step.
    QCOMPARE(static_cast<int>(runner->records().size()), kM);
    QCOMPARE(runner->iterations_done(), 0);
    QCOMPARE(runner->table_first_record(), std::size_t{0});
    runner->Step();
    QCOMPARE(static_cast<int>(runner->records().size()), kM + 1);
    QCOMPARE(runner->iterations_done(), 0);
    QCOMPARE(runner->table_first_record(), std::size_t{0});  // stage 1 not all handed out
    for (int i = 1; i < kM; ++i) runner->Step();
    QCOMPARE(runner->iterations_done(), 1);
    QCOMPARE(runner->table_first_record(), std::size_t{kM});
    while (!runner->done()) runner->Step();
    const auto& smc = dynamic_cast<const SmcRunner&>(*runner).sampler();
    const int stages = runner->iterations_done();
    QCOMPARE(static_cast<int>(smc.stages().size()), stages + 1);
    const std::vector<IterationRecord>& records = runner->records();
    QCOMPARE(static_cast<int>(records.size()), (stages + 1) * kM);
    QCOMPARE(runner->table_first_record(), static_cast<std::size_t>(stages * kM));
    for (std::size_t r = 0; r < records.size(); ++r) {
      const IterationRecord& record = records[r];
      const int stage = static_cast<int>(r) / kM, particle = static_cast<int>(r) % kM;
      QCOMPARE(record.iteration, static_cast<int>(r));  // stage * M + particle
      QCOMPARE(record.chain, 0);
      QCOMPARE(record.values.size(), columns.size());
      QCOMPARE(record.values[0], static_cast<double>(stage));
      QCOMPARE(record.values[1], static_cast<double>(particle));
      QCOMPARE(record.values[2], 1.0 / kM);
      QCOMPARE(record.values[3], record.objective);
      const SmcPopulation& population = smc.populations()[static_cast<std::size_t>(stage)];
      QVERIFY(record.theta == population.theta.row(particle).transpose());
      QCOMPARE(record.objective, population.log_j_hat[particle]);
      QCOMPARE(record.values[4], smc.LogPrior(record.theta));
      const SmcStageRecord& figures = smc.stages()[static_cast<std::size_t>(stage)];
      QCOMPARE(record.values[5], figures.beta);
      QCOMPARE(record.values[6], figures.ess_fraction);
      QCOMPARE(record.values[7], figures.acceptance_rate);
      QCOMPARE(record.values[8], figures.log_evidence);
      if (stage == 0) QVERIFY(!record.accepted);
    }
    // Some particle accepted a move in the last stage, and the flags count no more than the
    // stage's accepted moves.
    int flagged = 0;
    for (std::size_t r = runner->table_first_record(); r < records.size(); ++r) {
      flagged += records[r].accepted;
    }
    QVERIFY(flagged > 0);
    QVERIFY(flagged <= smc.stages().back().accepted);
    // acceptance(): all accepted / all decided moves.
    int accepted = 0, moves = 0;
    for (const SmcStageRecord& stage : smc.stages()) {
      accepted += stage.accepted;
      moves += stage.moves;
    }
    QCOMPARE(moves, stages * kM * 2);
    QCOMPARE(runner->acceptance(), static_cast<double>(accepted) / moves);
    QVERIFY((runner->PointEstimate() - smc.population().WeightedMean()).norm() == 0.0);

    const QStringList samples = Lines(RunTableText(*runner, runner->table_first_record()));
    QCOMPARE(samples.size(), kM + 1);
    QCOMPARE(samples.front(), QString("iteration,theta_1,theta_2,stage,particle,weight,log_J_hat,"
                                      "log_prior,beta,ess,acceptance,log_evidence,chain"));
    QVERIFY(samples[1].startsWith(QString::number(stages * kM) + ","));
    const std::vector<RunTable> tables = runner->extra_tables();
    QCOMPARE(tables.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(tables[0].name), QString("stages.csv"));
    QCOMPARE(QString::fromStdString(tables[1].name), QString("populations.csv"));
    const QStringList stage_rows = Lines(tables[0].csv);
    QCOMPARE(stage_rows.size(), stages + 2);
    QCOMPARE(stage_rows.front(), QString("stage,beta,ess,capped,moves,accepted,acceptance,"
                                         "log_evidence,estimates,rollouts,aborted,nan"));
    QVERIFY(stage_rows.last().startsWith(QString::number(stages) + ",1,"));
    const QStringList population_rows = Lines(tables[1].csv);
    QCOMPARE(population_rows.size(), static_cast<int>(records.size()) + 1);
    QCOMPARE(population_rows.front(), samples.front());
    QCOMPARE(population_rows.last(), samples.last());
    // Each stage: M estimates at stage 0, then M K more (none aborted on a simulated plant).
    QCOMPARE(stage_rows[1], QString("0,0,1,0,0,0,0,0,20,20,0,0"));
    const nlohmann::json summary = Summary(*runner);
    QCOMPARE(summary["estimates"].get<long long>(), 1LL * kM + 1LL * stages * kM * 2);
    QCOMPARE(summary["stage_table"].size(), static_cast<std::size_t>(stages + 1));
    QCOMPARE(summary["weight_ess"].get<double>(), static_cast<double>(kM));
    QVERIFY(QString::fromStdString(runner->ProgressDetail()).startsWith(
        QString("stage %1, beta 1").arg(stages)));
  }

  void stageCapStopsTheRunDone() {
    // A high ESS target takes small steps: one stage cannot reach beta = 1 from the prior.
    const Experiment experiment =
        SmcExperiment(4, R"({"population": 40, "target_ess": 0.95, "stages": 1})");
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> runner = RunToEnd(model);
    const auto& smc_runner = dynamic_cast<const SmcRunner&>(*runner);
    QVERIFY(runner->done());
    QVERIFY(smc_runner.stopped_at_stage_limit());
    QCOMPARE(runner->iterations_done(), 1);
    QVERIFY(smc_runner.sampler().beta() < 1.0);
    const nlohmann::json summary = Summary(*runner);
    QVERIFY(!summary["final_beta_reached"].get<bool>());
    QVERIFY(summary["stopped_at_stage_limit"].get<bool>());
    const QString report = QString::fromStdString(runner->Report(1.0));
    QVERIFY2(report.contains("stopped at the stage limit (stages = 1) at beta"),
             qPrintable(report));
    QVERIFY_THROWS_EXCEPTION(std::logic_error, runner->Step());
    // The same run without the cap goes on to final_beta; the report has no such line.
    const Experiment free = SmcExperiment(4, R"({"population": 40, "target_ess": 0.95})");
    const ExperimentModel free_model(free);
    const std::unique_ptr<ExperimentRunner> full = RunToEnd(free_model);
    QVERIFY(!dynamic_cast<const SmcRunner&>(*full).stopped_at_stage_limit());
    QVERIFY(full->iterations_done() > 1);
    QVERIFY(!QString::fromStdString(full->Report(1.0)).contains("stopped at the stage limit"));
  }

  void learningCurveHasOneMedianPerStage() {
    const Experiment experiment =
        SmcExperiment(6, R"({"population": 41, "target_ess": 0.8})");
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> runner = RunToEnd(model);
    const std::vector<double> curve = runner->LearningCurve();
    const int stages = runner->iterations_done();
    QVERIFY(stages >= 2);
    QCOMPARE(static_cast<int>(curve.size()), stages + 1);
    QCOMPARE(runner->learning_curve_first_iteration(), 0);
    // Stage s's value is the median of its 41 particles' objectives: the 21st smallest.
    for (int s = 0; s <= stages; ++s) {
      std::vector<double> values;
      for (int i = 0; i < 41; ++i) values.push_back(runner->records()[s * 41 + i].objective);
      std::sort(values.begin(), values.end());
      QCOMPARE(curve[s], values[20]);
    }
    // The population climbs from the prior towards the posterior's typical log J.
    QVERIFY(curve.back() > curve.front());
  }

  void fixedScheduleIsFollowed() {
    const Experiment experiment =
        SmcExperiment(5, R"({"population": 30, "schedule": [0.1, 0.4, 1.0]})");
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> runner = RunToEnd(model);
    const auto& smc = dynamic_cast<const SmcRunner&>(*runner).sampler();
    QCOMPARE(smc.stages().size(), std::size_t{4});
    QCOMPARE(smc.stages()[1].beta, 0.1);
    QCOMPARE(smc.stages()[2].beta, 0.4);
    QCOMPARE(smc.stages()[3].beta, 1.0);
  }

  void typeFactsAndRoundTrip() {
    Experiment experiment = SmcExperiment(
        9, R"({"population": 33, "particles": 4, "moves": 3, "schedule": [0.5, 1.0],
               "proposal_scale": 0.7, "rho": 0.5, "stages": 12, "target_ess": 0.6,
               "resampling": "systematic", "ess_threshold": 0.5})");
    const SmcTemperedSpec& spec = SpecOf(experiment);
    QCOMPARE(spec.smc.particles, 33);
    QCOMPARE(spec.filter.particles, 4);
    QCOMPARE(spec.smc.moves_per_stage, 3);
    QCOMPARE(spec.max_stages, 12);
    QVERIFY(spec.smc.max_stages > spec.max_stages);  // the runner's cap comes first
    const Experiment again = ParseExperiment(ExperimentToJson(experiment));
    QCOMPARE(ExperimentToJson(again), ExperimentToJson(experiment));
    QVERIFY(SpecOf(again).smc.schedule == std::vector<double>({0.5, 1.0}));
    QCOMPARE(SpecOf(again).smc.rho, 0.5);
    QCOMPARE(SpecOf(again).smc.target_ess_fraction, 0.6);
    const AlgorithmFacts facts = DescribeAlgorithm(experiment);
    QCOMPARE(QString::fromStdString(facts.table_name), QString("samples.csv"));
    QCOMPARE(facts.iterations, 12);
    QCOMPARE(facts.rollouts_per_iteration, 33 * 3 * 4);
    QVERIFY(facts.uses_kappa);
    QVERIFY(SetAlgorithmCount(experiment, "population", 50));
    QVERIFY(SetAlgorithmCount(experiment, "particles", 2));
    QVERIFY(!SetAlgorithmCount(experiment, "chains", 2));
    QCOMPARE(SpecOf(experiment).smc.particles, 50);
    QCOMPARE(SpecOf(experiment).filter.particles, 2);
    experiment.algorithm.set_iterations(7);
    QCOMPARE(SpecOf(experiment).max_stages, 7);
    QVERIFY(SpecOf(experiment).smc.max_stages > 7);
    // Registered right after pmmh (the comparisons' order).
    QCOMPARE(AlgorithmOrder("smc_tempered"), AlgorithmOrder("pmmh") + 1);
    const std::vector<std::string> with_particles = AlgorithmTypesWithCount("particles");
    QVERIFY(std::find(with_particles.begin(), with_particles.end(), "smc_tempered") !=
            with_particles.end());
    // Every key of the section has its form row.
    for (const char* key : {"population", "particles", "resampling", "ess_threshold",
                            "target_ess", "schedule", "final_beta", "moves", "proposal_scale",
                            "rho", "stages", "prior_mean", "prior_cov"}) {
      const std::vector<std::string> types = AlgorithmTypesWithOption(key);
      QVERIFY2(std::find(types.begin(), types.end(), "smc_tempered") != types.end(), key);
    }
  }

  void badInputNamesThePath_data() {
    QTest::addColumn<QString>("keys");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("message");
    QTest::newRow("population 1") << R"({"population": 1})" << "algorithm.population" << ">= 2";
    QTest::newRow("population text") << R"({"population": "many"})" << "algorithm.population"
                                     << "integer";
    QTest::newRow("particles 0") << R"({"particles": 0})" << "algorithm.particles" << ">= 1";
    QTest::newRow("target_ess 1.5") << R"({"target_ess": 1.5})" << "algorithm.target_ess"
                                    << "(0, 1)";
    QTest::newRow("target_ess 1") << R"({"target_ess": 1})" << "algorithm.target_ess" << "(0, 1)";
    QTest::newRow("target_ess text") << R"({"target_ess": "half"})" << "algorithm.target_ess"
                                     << "number";
    QTest::newRow("schedule not ending at final_beta")
        << R"({"schedule": [0.2, 0.5]})" << "algorithm.schedule" << "must end at final_beta";
    QTest::newRow("schedule decreasing")
        << R"({"schedule": [0.6, 0.3, 1.0]})" << "algorithm.schedule[1]" << "increase strictly";
    QTest::newRow("schedule above final_beta")
        << R"({"final_beta": 0.5, "schedule": [0.7, 0.5]})" << "algorithm.schedule[0]"
        << "(0, final_beta";
    QTest::newRow("schedule not an array") << R"({"schedule": 0.5})" << "algorithm.schedule"
                                           << "array";
    QTest::newRow("final_beta 0") << R"({"final_beta": 0})" << "algorithm.final_beta" << "(0, 1]";
    QTest::newRow("final_beta 1.5") << R"({"final_beta": 1.5})" << "algorithm.final_beta"
                                    << "(0, 1]";
    QTest::newRow("moves 0") << R"({"moves": 0})" << "algorithm.moves" << ">= 1";
    QTest::newRow("proposal_scale -1") << R"({"proposal_scale": -1})"
                                       << "algorithm.proposal_scale" << ">= 0";
    QTest::newRow("rho 1") << R"({"rho": 1})" << "algorithm.rho" << "[0, 1)";
    QTest::newRow("rho -0.1") << R"({"rho": -0.1})" << "algorithm.rho" << "[0, 1)";
    QTest::newRow("stages 0") << R"({"stages": 0})" << "algorithm.stages" << ">= 1";
    QTest::newRow("resampling") << R"({"resampling": "bogus"})" << "algorithm.resampling"
                                << "unknown resampling scheme";
    QTest::newRow("ess_threshold 2") << R"({"ess_threshold": 2})" << "algorithm.ess_threshold"
                                     << "(0, 1]";
    QTest::newRow("prior_cov size") << R"({"prior_cov": [[1.0]]})" << "algorithm.prior_cov"
                                    << "2x2";
    QTest::newRow("prior_cov not pd")
        << R"({"prior_cov": [[1.0, 2.0], [2.0, 1.0]]})" << "algorithm.prior_cov" << "positive";
    // The project's convention: an unknown key is the section's error, naming the key.
    QTest::newRow("unknown key") << R"({"iterations": 100})" << "algorithm" << "'iterations'";
  }

  void badInputNamesThePath() {
    QFETCH(QString, keys);
    QFETCH(QString, path);
    QFETCH(QString, message);
    try {
      SmcExperiment(1, keys.toStdString());
      QFAIL("accepted");
    } catch (const ExperimentError& error) {
      QCOMPARE(QString::fromStdString(error.field()), path);
      QVERIFY2(QString(error.what()).contains(message), error.what());
    }
  }

  void correlatedMovesNeedASimulatedPlant() {
    // The exact-log-J source stands in for a device: no random numbers to give.
    const Experiment experiment = SmcExperiment(2, R"({"population": 10, "rho": 0.9})");
    const ExperimentModel model(experiment, testing::MakeExactLogJSource);
    try {
      ExperimentRunner::Make(model);
      QFAIL("a correlated run on a non-simulated source was accepted");
    } catch (const ExperimentError& error) {
      QCOMPARE(QString::fromStdString(error.field()), QString("algorithm.rho"));
      QVERIFY(QString(error.what()).contains("device"));
    }
  }

 private:
  testing::GridPosterior grid_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::SmcRunnerTest)
#include "smc_runner_test.moc"
