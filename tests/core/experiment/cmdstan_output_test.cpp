// A PMMH run as CmdStan chains (experiment/run/cmdstan_output.h): every draw of the records
// and nothing else (iteration 0, the initial state, is not a draw), lp__ = log J_hat + log
// prior of the row, accept_stat__ the accepted flag, the parameters by name, one chain per
// IterationRecord::chain in chain order; the comments name the experiment and its settings;
// PmmhLogPrior is the sampler's log_prior. Non-MCMC experiments are refused.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/cmdstan_output.h"
#include "experiment/run/experiment_runner.h"
#include "support/experiment_access.h"

using namespace bps::testing;

namespace bps {
namespace {

Experiment ShortPmmh(int iterations, bool adaptive) {
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  PmmhOf(experiment).mh.iterations = iterations;
  if (adaptive) {
    AdaptiveMetropolisOptions options = DefaultAdaptiveOptions(2);
    options.pre_run = 10;
    PmmhOf(experiment).adaptive = options;
  }
  ValidateExperiment(experiment);
  return experiment;
}

// Records written by hand, for what one real run cannot show yet (several chains).
class FakeRunner final : public ExperimentRunner {
 public:
  explicit FakeRunner(std::vector<IterationRecord> records) : records_(std::move(records)) {
    parameter_names_ = {"k.1", "k_s2"};
  }
  void Initialize() override {}
  const IterationRecord& Step() override { return records_.back(); }
  bool done() const override { return true; }
  int iterations_done() const override { return 0; }
  int iterations_total() const override { return 0; }
  const std::vector<IterationRecord>& records() const override { return records_; }
  RunObjective objective() const override { return {}; }
  double acceptance() const override { return 0.0; }
  Eigen::VectorXd PointEstimate() const override { return {}; }
  int rollouts_per_iteration() const override { return 1; }
  std::vector<std::string> value_columns() const override {
    return {"log_J_hat", "log_prior", "accepted"};
  }
  std::string SummaryFields(double) const override { return "{}"; }
  std::string Report(double) const override { return ""; }

 private:
  std::vector<IterationRecord> records_;
};

IterationRecord Record(int chain, int iteration, double x) {
  IterationRecord record;
  record.chain = chain;
  record.iteration = iteration;
  record.theta = Eigen::Vector2d(x, -x);
  record.values = {-x, -1.0, iteration % 2 == 0 ? 1.0 : 0.0};
  return record;
}

}  // namespace

class CmdStanOutputTest : public QObject {
  Q_OBJECT

 private slots:
  void ChainOfARun_data() {
    QTest::addColumn<bool>("adaptive");
    QTest::newRow("plain") << false;
    QTest::newRow("adaptive") << true;
  }

  void ChainOfARun() {
    QFETCH(bool, adaptive);
    const Experiment experiment = ShortPmmh(40, adaptive);
    const ExperimentModel model(experiment);
    const std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    runner->Initialize();
    while (!runner->done()) runner->Step();
    const std::vector<CmdStanChain> chains = PmmhCmdStanChains(*runner);
    QCOMPARE(chains.size(), std::size_t{1});
    const CmdStanChain& chain = chains.front();
    QCOMPARE(chain.id, 1);
    std::vector<std::string> sampler = {"accept_stat__", "log_J_hat__"};
    if (adaptive) sampler.push_back("scale__");
    QCOMPARE(chain.sampler_columns, sampler);
    QCOMPARE(chain.parameters, runner->parameter_names());  // k_s1, k_s2: kept as they are
    QCOMPARE(chain.draws(), 40);
    const std::vector<IterationRecord>& records = runner->records();
    QCOMPARE(records.front().iteration, 0);  // skipped: the initial state
    int accepted = 0;
    for (int i = 0; i < chain.draws(); ++i) {
      const IterationRecord& record = records[static_cast<std::size_t>(i + 1)];
      const double* row = chain.values.data() + static_cast<std::ptrdiff_t>(i) * chain.columns();
      // Exact: the same two doubles added.
      QCOMPARE(row[0], record.values[0] + record.values[1]);
      QCOMPARE(row[1], record.accepted ? 1.0 : 0.0);
      QCOMPARE(row[2], record.values[0]);
      if (adaptive) QCOMPARE(row[3], record.values[3]);
      const int first_parameter = 1 + static_cast<int>(sampler.size());
      for (int k = 0; k < 2; ++k) QCOMPARE(row[first_parameter + k], record.theta[k]);
      accepted += record.accepted ? 1 : 0;
      // The same formula as the sampler's, its operations in another order: agreement to a
      // few ulps of the log prior's magnitude (about 10), 1e-12 absolute is ample.
      QVERIFY(std::abs(PmmhLogPrior(experiment, record.theta) - record.values[1]) < 1e-12);
    }
    // The acceptance rate the run reports is accept_stat__'s mean.
    QCOMPARE(accepted / 40.0, runner->acceptance());

    const CmdStanConfig config = PmmhCmdStanConfig(experiment, 2.5);
    QCOMPARE(config.model, std::string("linear_gaussian_example"));
    QCOMPARE(config.seed, experiment.seed);
    QCOMPARE(config.algorithm, std::string("pmmh"));
    QCOMPARE(config.seconds, 2.5);
    const auto has = [&](const std::string& key, const std::string& value) {
      for (const auto& setting : config.settings) {
        if (setting.first == key) return setting.second == value;
      }
      return false;
    };
    QVERIFY(has("iterations", "40"));
    QVERIFY(has("particles", std::to_string(PmmhOf(experiment).filter.particles)));
    QVERIFY(has("adaptive", adaptive ? "1" : "0"));
    QVERIFY(has("metric", "dense_e"));
    QCOMPARE(has("pre_run", "10"), adaptive);
  }

  // Chains are grouped by IterationRecord::chain whatever the records' order, each keeping its
  // own order, ids from 1; names made valid ("k.1" would be read as element 1 of k).
  void ChainsByIndex() {
    const FakeRunner runner({Record(1, 0, 9.0), Record(0, 0, 9.0), Record(1, 1, 1.0),
                             Record(0, 1, 2.0), Record(0, 2, 3.0), Record(1, 2, 4.0)});
    const std::vector<CmdStanChain> chains = PmmhCmdStanChains(runner);
    QCOMPARE(chains.size(), std::size_t{2});
    QCOMPARE(chains[0].id, 1);
    QCOMPARE(chains[1].id, 2);
    QCOMPARE(chains[0].parameters, (std::vector<std::string>{"k_1", "k_s2"}));
    QCOMPARE(chains[0].draws(), 2);
    QCOMPARE(chains[1].draws(), 2);
    // Rows: lp__ = -x - 1, accept, log_J_hat = -x, x, -x.
    QCOMPARE(chains[0].values, (std::vector<double>{-3.0, 0.0, -2.0, 2.0, -2.0,  //
                                                    -4.0, 1.0, -3.0, 3.0, -3.0}));
    QCOMPARE(chains[1].values, (std::vector<double>{-2.0, 0.0, -1.0, 1.0, -1.0,  //
                                                    -5.0, 1.0, -4.0, 4.0, -4.0}));
  }

  void GradientRunsAreRefused() {
    Experiment experiment = ShortPmmh(10, false);
    SetSectionType(experiment, "algorithm", "reinforce");
    QVERIFY_THROWS_EXCEPTION(ExperimentError, PmmhCmdStanConfig(experiment, 1.0));
    QVERIFY_THROWS_EXCEPTION(ExperimentError,
                             PmmhLogPrior(experiment, Eigen::Vector2d::Zero()));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::CmdStanOutputTest)
#include "cmdstan_output_test.moc"
