// The plan of a comparison (core/compare/compare_plan.h): a group's presets in table 5.3's
// order, run k's seed s + k - 1, the overrides, the planned counts, and the refusals.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <QtTest>

#include "compare/compare_plan.h"
#include "experiment/presets/presets.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {

class ComparePlanTest : public QObject {
  Q_OBJECT

 private slots:
  void GroupInTableOrderWithItsNames() {
    CompareOptions options;
    options.runs = 3;
    const ComparePlan plan = PlanGroup("thesis-5.2-interval", options);
    QCOMPARE(plan.runs, 3);
    std::vector<std::string> algorithms;
    std::vector<std::string> names;
    for (const CompareEntry& entry : plan.entries) {
      algorithms.push_back(entry.experiment.algorithm.type());
      names.push_back(entry.name);
    }
    // Table 5.3's order, the tempered SMC sampler (issue 13) beside the thesis' MCMC.
    QVERIFY(algorithms == std::vector<std::string>(
                              {"pmmh", "smc_tempered", "enac", "gpomdp", "reinforce"}));
    QVERIFY(names == std::vector<std::string>({"cartpole-interval-n1", "cartpole-interval-n1-smc",
                                               "cartpole-interval-enac",
                                               "cartpole-interval-gpomdp",
                                               "cartpole-interval-reinforce"}));
    // The pantograph group: adaptive PD last.
    const ComparePlan pantograph = PlanGroup("thesis-5.3", options);
    QCOMPARE(pantograph.entries.back().experiment.algorithm.type(), std::string("adaptive_pd"));
    QVERIFY(PlanGroup("no-such-group", options).entries.empty());
  }

  void RunSeedsFollowTheFirst() {
    CompareOptions options;
    options.runs = 4;
    const ComparePlan plan = PlanGroup("thesis-5.2-quadratic", options);
    for (const CompareEntry& entry : plan.entries) {
      const std::uint64_t preset_seed = ParseExperiment(*PresetJson(entry.name)).seed;
      QCOMPARE(entry.experiment.seed, preset_seed);
      for (int k = 1; k <= 4; ++k) {
        QCOMPARE(RunExperimentOf(entry, k).seed, preset_seed + static_cast<std::uint64_t>(k - 1));
      }
    }
    options.seed = 100;
    for (const CompareEntry& entry : PlanGroup("thesis-5.2-quadratic", options).entries) {
      QCOMPARE(RunExperimentOf(entry, 1).seed, std::uint64_t{100});
      QCOMPARE(RunExperimentOf(entry, 4).seed, std::uint64_t{103});
    }
    QCOMPARE(RunSeed(7, 1), std::uint64_t{7});
    QCOMPARE(RunSeed(7, 3), std::uint64_t{9});
  }

  void OverridesAndPlannedCounts() {
    CompareOptions options;
    options.runs = 2;
    options.iterations = 5;
    const ComparePlan plan = PlanGroup("thesis-5.2-interval", options);
    long long iterations = 0;
    long long rollouts = 0;
    for (const CompareEntry& entry : plan.entries) {
      QCOMPARE(entry.iterations, 5);
      const AlgorithmSpec& algorithm = entry.experiment.algorithm;
      // PMMH: K + 1 estimates of N rollouts; tempered SMC its M estimates of N rollouts and K
      // stages of M moves (5 per particle in the preset) of N; a gradient method K batches.
      long long expected = 0;
      if (algorithm.Holds<PmmhSpec>()) {
        expected = 6LL * PmmhOf(entry.experiment).filter.particles;
      } else if (algorithm.Holds<SmcTemperedSpec>()) {
        const SmcTemperedSpec& smc = algorithm.As<SmcTemperedSpec>();
        QCOMPARE(smc.smc.moves_per_stage, 5);
        expected = (1LL + 5LL * 5LL) * smc.smc.particles * smc.filter.particles;
      } else {
        expected = 5LL * GradientOf(entry.experiment).episodes;
      }
      QCOMPARE(entry.rollouts_per_run, expected);
      iterations += 2 * 5;
      rollouts += 2 * expected;
    }
    QCOMPARE(plan.iterations_planned(), iterations);
    QCOMPARE(plan.rollouts_planned(), rollouts);
  }

  void RefusesWhatCannotRun() {
    CompareOptions options;
    options.runs = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PlanGroup("thesis-5.3", options));
    options.runs = 3;
    options.iterations = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PlanGroup("thesis-5.3", options));
    options.iterations.reset();
    options.seed = std::numeric_limits<std::uint64_t>::max() - 1;  // 3 seeds would wrap
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PlanGroup("thesis-5.3", options));
    options.seed = std::numeric_limits<std::uint64_t>::max() - 2;  // exactly fits
    QCOMPARE(PlanGroup("thesis-5.3", options).entries.size(), std::size_t{3});
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ComparePlanTest)
#include "compare_plan_test.moc"
