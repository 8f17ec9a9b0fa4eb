// Several PMMH chains in one run ("chains": K, issue 12): the file key (default 4, range,
// round trip), the seeds and starts (chain 0 is the one-chain run, bit for bit), the records'
// order, the thread count changing nothing (1 and 2 threads give the same bits), the pooled
// summary, the checkpoint's refusal, and four chains from different starts on the
// linear-Gaussian plant each targeting the exact posterior (a grid over the closed-form J).
#include <QTest>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/pmmh_run.h"
#include "experiment/run/pmmh_runner.h"
#include "support/experiment_access.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_experiment.h"
#include "support/moment_check.h"
#include "support/statistics.h"

namespace bps {
namespace {

Experiment Preset(const char* name) { return ParseExperiment(*PresetJson(name)); }

// The linear-Gaussian preset with `chains` chains and `iterations` iterations.
Experiment LinearGaussian(int chains, int iterations) {
  Experiment experiment = Preset("linear-gaussian-example");
  testing::PmmhOf(experiment).chains = chains;
  testing::PmmhOf(experiment).mh.iterations = iterations;
  ValidateExperiment(experiment);
  return experiment;
}

void RunToEnd(PmmhRunner& runner) {
  runner.Initialize();
  while (!runner.done()) runner.Step();
}

// Bit for bit: the same doubles (NaN equal to NaN), not within a tolerance.
bool SameBits(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

QString RecordDifference(const std::vector<IterationRecord>& a,
                         const std::vector<IterationRecord>& b) {
  if (a.size() != b.size()) return QString::asprintf("%zu records vs %zu", a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool same = a[i].iteration == b[i].iteration && a[i].chain == b[i].chain &&
                a[i].accepted == b[i].accepted && SameBits(a[i].objective, b[i].objective) &&
                a[i].theta.size() == b[i].theta.size() && a[i].values.size() == b[i].values.size();
    for (Eigen::Index k = 0; same && k < a[i].theta.size(); ++k) {
      same = SameBits(a[i].theta[k], b[i].theta[k]);
    }
    for (std::size_t k = 0; same && k < a[i].values.size(); ++k) {
      same = SameBits(a[i].values[k], b[i].values[k]);
    }
    if (!same) return QString::asprintf("record %zu differs", i);
  }
  return QString();
}

}  // namespace

class PmmhChainsTest : public QObject {
  Q_OBJECT

 private slots:
  void FileKeyDefaultsRangeAndRoundTrip() {
    // Absent: 4 for a new file.
    nlohmann::json json = nlohmann::json::parse(*PresetJson("linear-gaussian-example"));
    json["algorithm"].erase("chains");
    QCOMPARE(testing::PmmhOf(ParseExperiment(json.dump())).chains, kDefaultChains);
    QCOMPARE(kDefaultChains, 4);
    // Every shipped PMMH preset keeps the thesis' single chain.
    for (const PresetInfo& info : ListPresets()) {
      const Experiment preset = Preset(info.name.c_str());
      if (!preset.algorithm.Holds<PmmhSpec>()) continue;
      QVERIFY2(testing::PmmhOf(preset).chains == 1, info.name.c_str());
    }
    // Round trip, the starts included.
    json["algorithm"]["chains"] = 3;
    json["algorithm"]["initial_thetas"] = {{-1.0, -1.0}, {2.0, 0.5}, {-3.0, 1.5}};
    const Experiment read = ParseExperiment(json.dump());
    QCOMPARE(testing::PmmhOf(read).chains, 3);
    const Experiment again = ParseExperiment(ExperimentToJson(read));
    QCOMPARE(testing::PmmhOf(again).chains, 3);
    QVERIFY(testing::PmmhOf(again).initial_thetas.has_value());
    QCOMPARE(*testing::PmmhOf(again).initial_thetas, *testing::PmmhOf(read).initial_thetas);
    // The writer always writes the key.
    QCOMPARE(nlohmann::json::parse(ExperimentToJson(Preset("cartpole-quadratic-default")))
                 ["algorithm"]["chains"].get<int>(),
             1);
  }

  void InvalidChainsAreRejectedByName_data() {
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("path");
    QTest::newRow("zero") << "0" << "algorithm.chains";
    QTest::newRow("negative") << "-1" << "algorithm.chains";
    QTest::newRow("fraction") << "1.5" << "algorithm.chains";
    QTest::newRow("text") << "\"two\"" << "algorithm.chains";
    QTest::newRow("starts, too few rows") << "2, \"initial_thetas\": [[0, 0]]"
                                          << "algorithm.initial_thetas";
    QTest::newRow("starts, wrong width") << "1, \"initial_thetas\": [[0, 0, 0]]"
                                         << "algorithm.initial_thetas";
  }
  void InvalidChainsAreRejectedByName() {
    QFETCH(QString, value);
    QFETCH(QString, path);
    std::string text = *PresetJson("linear-gaussian-example");
    const std::string key = "\"chains\": 1";
    const std::size_t at = text.find(key);
    QVERIFY(at != std::string::npos);
    text.replace(at, key.size(), "\"chains\": " + value.toStdString());
    try {
      ParseExperiment(text);
      QFAIL(qPrintable("accepted chains " + value));
    } catch (const ExperimentError& error) {
      QVERIFY2(std::string(error.what()).find(path.toStdString()) != std::string::npos,
               error.what());
    }
  }

  void SeedsAndStarts() {
    // Chain 0 keeps the run's seed; the others get distinct SplitMix64 mixes.
    QCOMPARE(PmmhChainSeed(7, 0), std::uint64_t{7});
    QVERIFY(PmmhChainSeed(7, 1) != PmmhChainSeed(7, 2));
    QVERIFY(PmmhChainSeed(7, 1) != PmmhChainSeed(8, 1));
    QCOMPARE(SplitMix64(0), std::uint64_t{0xE220A8397B1DCDAFULL});  // the published first output
    const Experiment experiment = LinearGaussian(3, 10);
    const ExperimentModel model(experiment);
    PmmhRunner runner(model, std::nullopt);
    QCOMPARE(runner.chains(), 3);
    const auto start = [&runner](int k) { return runner.sampler(k).options().initial_theta; };
    QCOMPARE(start(0), testing::PmmhOf(experiment).mh.initial_theta);
    // Prior draws (sd 10 here): distinct, and not the initial theta.
    QVERIFY(start(1) != start(0));
    QVERIFY(start(2) != start(1));
    QCOMPARE(start(1), PmmhChainStart(model, experiment.seed, 1));
    QCOMPARE(runner.sampler(2).chain(), 2);
    // Given starts win.
    Experiment given = experiment;
    Eigen::MatrixXd starts(3, 2);
    starts << -1, -1, 2, 0.5, -3, 1.5;
    testing::PmmhOf(given).initial_thetas = starts;
    ValidateExperiment(given);
    const ExperimentModel given_model(given);
    PmmhRunner given_runner(given_model, std::nullopt);
    for (int k = 0; k < 3; ++k) {
      QCOMPARE(given_runner.sampler(k).options().initial_theta,
               Eigen::VectorXd(starts.row(k).transpose()));
    }
  }

  void OneChainIsTodaysChainAndChainZeroOfMany() {
    // One chain: the records are MakePmmhSampler's chain stepped alone, as before chains.
    const Experiment one = LinearGaussian(1, 40);
    const ExperimentModel one_model(one);
    PmmhRunner runner(one_model, std::nullopt);
    RunToEnd(runner);
    std::unique_ptr<MetropolisHastings> alone = MakePmmhSampler(one_model);
    alone->Initialize();
    while (!alone->done()) alone->Step();
    QCOMPARE(runner.records().size(), alone->samples().size());
    for (std::size_t i = 0; i < alone->samples().size(); ++i) {
      QCOMPARE(runner.records()[i].theta, alone->samples()[i].theta);
      QCOMPARE(runner.records()[i].objective, alone->samples()[i].log_j_hat);
    }
    // Chain 0 of three is that same chain.
    const Experiment three = LinearGaussian(3, 40);
    const ExperimentModel three_model(three);
    PmmhRunner many(three_model, std::nullopt);
    many.set_threads(2);
    RunToEnd(many);
    for (int i = 0; i <= 40; ++i) {
      QCOMPARE(many.records()[3 * i].chain, 0);
      QCOMPARE(many.records()[3 * i].theta, runner.records()[i].theta);
    }
  }

  void RecordsInterleaveAndProgressIsPerChain() {
    const Experiment experiment = LinearGaussian(3, 37);  // not a multiple of the block
    const ExperimentModel model(experiment);
    PmmhRunner runner(model, std::nullopt);
    runner.set_threads(2);
    runner.Initialize();
    QCOMPARE(runner.records().size(), std::size_t{3});
    QCOMPARE(runner.iterations_done(), 0);
    QCOMPARE(runner.iterations_total(), 37);
    // After the three initial states, step s hands out iteration (s - 1) / 3 + 1 of chain
    // (s - 1) % 3; an iteration counts once all three chains have handed it out.
    for (int step = 1; !runner.done(); ++step) {
      const IterationRecord& record = runner.Step();
      QCOMPARE(record.chain, (step - 1) % 3);
      QCOMPARE(record.iteration, (step - 1) / 3 + 1);
      QCOMPARE(runner.iterations_done(), step / 3);
    }
    QCOMPARE(runner.records().size(), std::size_t{3 * 38});
    QCOMPARE(runner.iterations_done(), 37);
  }

  void ThreadCountChangesNothing_data() {
    QTest::addColumn<bool>("adaptive");
    QTest::newRow("plain") << false;
    QTest::newRow("adaptive") << true;
  }
  void ThreadCountChangesNothing() {
    QFETCH(bool, adaptive);
    Experiment experiment = LinearGaussian(4, 53);
    if (adaptive) {
      AdaptiveMetropolisOptions options = DefaultAdaptiveOptions(2);
      options.pre_run = 10;
      testing::PmmhOf(experiment).adaptive = options;
    }
    ValidateExperiment(experiment);
    const ExperimentModel model(experiment);
    PmmhRunner one_thread(model, std::nullopt);
    one_thread.set_threads(1);
    RunToEnd(one_thread);
    PmmhRunner two_threads(model, std::nullopt);
    two_threads.set_threads(2);
    RunToEnd(two_threads);
    QCOMPARE(one_thread.threads(), 1);
    QCOMPARE(two_threads.threads(), 2);
    const QString difference = RecordDifference(one_thread.records(), two_threads.records());
    QVERIFY2(difference.isEmpty(), qPrintable(difference));
    QCOMPARE(one_thread.SummaryFields(1.0), two_threads.SummaryFields(1.0));
    // A restart repeats the run (fresh samplers from the same seeds).
    const std::vector<IterationRecord> first = two_threads.records();
    RunToEnd(two_threads);
    QVERIFY(RecordDifference(first, two_threads.records()).isEmpty());
  }

  void SummaryPoolsTheChains() {
    const Experiment experiment = LinearGaussian(3, 40);
    const ExperimentModel model(experiment);
    PmmhRunner runner(model, std::nullopt);
    RunToEnd(runner);
    const nlohmann::json summary = nlohmann::json::parse(runner.SummaryFields(1.0));
    QCOMPARE(summary["chains"].get<int>(), 3);
    QCOMPARE(summary["per_chain"].size(), std::size_t{3});
    QCOMPARE(summary["iterations"].get<int>(), 40);
    // The pooled point estimate: each chain's last quarter (rows 31..40), averaged.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    int accepted = 0;
    for (int k = 0; k < 3; ++k) {
      const std::vector<ChainSample>& samples = runner.sampler(k).samples();
      for (int i = 31; i <= 40; ++i) mean += samples[i].theta;
      accepted += runner.sampler(k).accepted_count();
      QCOMPARE(summary["per_chain"][k]["accepted"].get<int>(), runner.sampler(k).accepted_count());
    }
    mean /= 30.0;
    const Eigen::VectorXd point = runner.PointEstimate();
    for (int j = 0; j < 2; ++j) {
      // Sums in another order: equal to rounding.
      QVERIFY(std::abs(point[j] - mean[j]) < 1e-12 * (1.0 + std::abs(mean[j])));
      QVERIFY(std::abs(summary["pooled_point_estimate"][j].get<double>() - mean[j]) <
              1e-12 * (1.0 + std::abs(mean[j])));
      QVERIFY(std::abs(summary["posterior_mean"][j].get<double>() - mean[j]) <
              1e-12 * (1.0 + std::abs(mean[j])));
    }
    QCOMPARE(summary["accepted"].get<int>(), accepted);
    QCOMPARE(summary["acceptance_rate"].get<double>(), accepted / 120.0);
    const std::string report = runner.Report(1.0);
    QVERIFY2(report.find("3 chains") != std::string::npos, report.c_str());
  }

  void CheckpointsRefuseSeveralChains() {
    const Experiment experiment = LinearGaussian(2, 5);
    const ExperimentModel model(experiment);
    PmmhRunner runner(model, std::nullopt);
    QVERIFY(!runner.can_checkpoint());
    runner.Initialize();
    QVERIFY_THROWS_EXCEPTION(std::logic_error, runner.SaveCheckpoint());
    // A one-chain checkpoint does not restore into a two-chain run.
    const Experiment single = LinearGaussian(1, 5);
    const ExperimentModel single_model(single);
    PmmhRunner one(single_model, std::nullopt);
    QVERIFY(one.can_checkpoint());
    one.Initialize();
    one.Step();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runner.RestoreCheckpoint(one.SaveCheckpoint()));
  }

  void FourChainsFromDifferentStartsTargetThePosterior() {
    // Not the linear-Gaussian preset: its posterior (prior N(0, 100 I), a weak likelihood) is
    // wider than its random walk crosses in thousands of iterations, so no chain of a test's
    // length has mixed. The samplers' two-gain problem instead (prior N(0, I),
    // exact posterior mean (-0.717, -0.763), sd (0.772, 0.680)), plain PMMH with N = 20
    // particles and Sigma_q = 0.5 I, four chains: chain 0 from (0, 0), the others from prior
    // draws (overdispersed: the prior's sd is about 1.4 times the posterior's).
    const Experiment experiment = testing::TwoGainExperiment("chains-posterior-check", 11, R"({
        "chains": 4, "iterations": 12000, "particles": 20,
        "proposal_cov": [[0.5, 0.0], [0.0, 0.5]]})");
    const Eigen::Vector2d exact =
        testing::ExactGridPosterior(testing::ProblemOf(experiment),
                                    testing::PmmhOf(experiment).mh.prior_mean,
                                    testing::PmmhOf(experiment).mh.prior_cov,
                                    {Eigen::Vector2d(-8.0, -8.0), Eigen::Vector2d(8.0, 8.0)}, 0.05)
            .mean;
    qInfo("exact posterior mean (%.4f, %.4f)", exact[0], exact[1]);
    const ExperimentModel model(experiment);
    PmmhRunner runner(model, std::nullopt);
    runner.set_threads(2);
    RunToEnd(runner);
    for (int k = 1; k < 4; ++k) {
      const Eigen::VectorXd start = runner.sampler(k).options().initial_theta;
      qInfo("chain %d starts at (%.3f, %.3f)", k, start[0], start[1]);
    }
    constexpr int kBurnIn = 1000;  // iterations per chain dropped: the walk from the starts
    std::vector<double> pooled[2];
    for (int k = 0; k < 4; ++k) {
      const std::vector<ChainSample>& samples = runner.sampler(k).samples();
      for (int j = 0; j < 2; ++j) {
        std::vector<double> values;
        for (std::size_t i = kBurnIn; i < samples.size(); ++i) {
          values.push_back(samples[i].theta[j]);
        }
        // Each chain on its own: within 4 of its batch-means standard errors (the draws are
        // correlated; moment_check.h).
        const QString problem = testing::MomentProblem(
            values, exact[j], QString::asprintf("chain %d, k_%d", k, j + 1));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        pooled[j].insert(pooled[j].end(), values.begin(), values.end());
      }
    }
    for (int j = 0; j < 2; ++j) {
      // The pooled mean's SE: the chains are independent, so the per-chain batch-means
      // variances of the mean add (1/16 of their sum for the mean of four equal chains).
      double variance = 0.0;
      for (int k = 0; k < 4; ++k) {
        const std::vector<double> chain(pooled[j].begin() + k * (12001 - kBurnIn),
                                        pooled[j].begin() + (k + 1) * (12001 - kBurnIn));
        variance += std::pow(testing::BatchMeansStandardError(chain), 2);
      }
      const double se = std::sqrt(variance) / 4.0;
      const QString problem = testing::WithinStandardErrors(
          testing::Moments(pooled[j]).mean, exact[j], se, QString::asprintf("pooled k_%d", j + 1));
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhChainsTest)
#include "pmmh_chains_test.moc"
