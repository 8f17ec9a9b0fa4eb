// The balance rate from many starts: counted as the test run's own success rule counts it,
// from the plant's own initial distribution, repeatable, and safe on bad input.

#include <QTest>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "experiment/experiment.h"
#include "metrics/balance_rate.h"
#include "metrics/test_run.h"
#include "rollout/random.h"

namespace bps {

namespace {

// A gain the tempered sampler learned for thesis 5.2's quadratic task at kappa 1 (seed 1 of
// the tuning runs); it balances from every start of eta (phi within 10 deg, p within 0.5 m).
Eigen::Vector4d LearnedGain() { return {41.44, 19.74, 9.01, 18.86}; }

// The same count made independently: the same starts from the same generator, each scored by
// ScoreTestRun (the noise-free test run the comparisons use).
int CountWithTestRuns(const ExperimentModel& model, const Eigen::VectorXd& theta, int starts,
                      std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> initial(model.plant().state_dim());
  int balanced = 0;
  for (int run = 0; run < starts; ++run) {
    model.plant().SampleInitialState(initial.data(), rng);
    if (ScoreTestRun(model, theta, initial).balanced) ++balanced;
  }
  return balanced;
}

}  // namespace

class BalanceRateTest : public QObject {
  Q_OBJECT
 private slots:
  void countsAsTheTestRunDoes();
  void aLearnedGainBalancesEverywhereAndZeroNowhere();
  void sameSeedSameStarts();
  void badInputIsRefusedOrHarmless();
};

void BalanceRateTest::countsAsTheTestRunDoes() {
  const ExperimentModel model(DefaultExperiment());
  // The learned gain with a weaker angle gain k_phi: from 15 to 25 it goes from balancing
  // almost nowhere to everywhere (measured 1, 10, 60 of these 60 starts), the case where a
  // wrong start distribution or a wrong success rule would show.
  int partial = 0;
  for (const double k_phi : {15.0, 20.0, 25.0}) {
    Eigen::VectorXd theta = LearnedGain();
    theta[0] = k_phi;
    const BalanceRate rate = MeasureBalanceRate(model, theta, 60, 7);
    QCOMPARE(rate.starts, 60);
    QCOMPARE(rate.balanced, CountWithTestRuns(model, theta, 60, 7));
    if (rate.balanced > 0 && rate.balanced < rate.starts) ++partial;
  }
  QVERIFY2(partial >= 1, "no scale gave a partial rate: the cross-check saw only all or nothing");
}

void BalanceRateTest::aLearnedGainBalancesEverywhereAndZeroNowhere() {
  const ExperimentModel model(DefaultExperiment());
  const BalanceRate learned = MeasureBalanceRate(model, LearnedGain());
  QCOMPARE(learned.starts, kBalanceStarts);
  QCOMPARE(learned.balanced, kBalanceStarts);
  QCOMPARE(learned.rate(), 1.0);
  // theta = 0 pushes nothing: the pole falls from every start that is not upright.
  const BalanceRate zero = MeasureBalanceRate(model, Eigen::Vector4d::Zero());
  QCOMPARE(zero.balanced, 0);
  QCOMPARE(zero.rate(), 0.0);
}

void BalanceRateTest::sameSeedSameStarts() {
  const ExperimentModel model(DefaultExperiment());
  Eigen::VectorXd theta = LearnedGain();
  theta[0] = 20.0;  // balances from some starts only
  QCOMPARE(MeasureBalanceRate(model, theta, 40, 3).balanced,
           MeasureBalanceRate(model, theta, 40, 3).balanced);
}

void BalanceRateTest::badInputIsRefusedOrHarmless() {
  const ExperimentModel model(DefaultExperiment());
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           MeasureBalanceRate(model, Eigen::Vector3d::Zero()));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           MeasureBalanceRate(model, LearnedGain(), -1));
  Eigen::VectorXd nan_theta = LearnedGain();
  nan_theta[2] = std::numeric_limits<double>::quiet_NaN();
  const BalanceRate nan_rate = MeasureBalanceRate(model, nan_theta);
  QCOMPARE(nan_rate.starts, 0);
  QCOMPARE(nan_rate.rate(), 0.0);
  QCOMPARE(MeasureBalanceRate(model, LearnedGain(), 0).rate(), 0.0);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::BalanceRateTest)
#include "balance_rate_test.moc"
